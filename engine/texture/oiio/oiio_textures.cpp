// The texture plugin, libillum_textures.so: TextureLookup over OpenImageIO's
// TextureSystem (MIP-mapping, filtering by the footprint's derivatives, a bounded tile
// cache, wrap modes). The only code that includes OpenImageIO's texture headers; the
// engine loads it (texture_lookup.cpp) only for a scene with textures.

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imagecache.h>
#include <OpenImageIO/texture.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "engine/texture/oiio/memory_input.h"
#include "engine/texture/oiio/tiled_copy.h"
#include "engine/texture/texel_grid.h"
#include "engine/texture/texel_grid_wide.h"
#include "engine/texture/texture_plugin.h"

namespace illum {
namespace {

using OIIO::TextureOpt;
using OIIO::TextureSystem;
using OIIO::ustring;

TextureOpt::Wrap singleWrap(TextureWrap wrap) {
    switch (wrap) {
        case TextureWrap::Repeat:
            return TextureOpt::WrapPeriodic;
        case TextureWrap::Clamp:
            return TextureOpt::WrapClamp;
        case TextureWrap::Mirror:
            return TextureOpt::WrapMirror;
        case TextureWrap::Black:
            return TextureOpt::WrapBlack;
    }
    return TextureOpt::WrapPeriodic;
}

// render.textureFilter as OpenImageIO's pair: how texels within a level are
// interpolated, and how MIP levels are chosen. Closest and bilinear read the finest
// level.
struct FilterModes {
    TextureOpt::InterpMode interp;
    TextureOpt::MipMode mip;
};

FilterModes filterModes(TextureFilter filter) {
    switch (filter) {
        case TextureFilter::Closest:
            return {TextureOpt::InterpClosest, TextureOpt::MipModeNoMIP};
        case TextureFilter::Bilinear:
            return {TextureOpt::InterpBilinear, TextureOpt::MipModeNoMIP};
        case TextureFilter::Trilinear:
            return {TextureOpt::InterpBilinear, TextureOpt::MipModeTrilinear};
        case TextureFilter::Anisotropic:
            return {TextureOpt::InterpBilinear, TextureOpt::MipModeAniso};
    }
    return {TextureOpt::InterpBilinear, TextureOpt::MipModeTrilinear};
}

// The one place t turns over: TextureBinding's t runs up the image (OBJ's vt, glTF's
// after the readers' flip), OpenImageIO's t runs down from the top row. Its derivatives
// change sign with it.
float oiioT(float t) { return 1.0f - t; }

// A channel the image lacks reads 1: an RGB image's alpha is opaque. A grey image's
// channels 0 to 2 are its grey (OpenImageIO's gray_to_rgb).
constexpr float kMissingChannel = 1.0f;

// Untiled images (PNG, JPEG, scanline TIFF and OpenEXR) are cached as tiles of this many
// texels a side, read a band of rows at a time, instead of as one tile the size of the
// image (OpenImageIO's default): a cache smaller than the image then keeps the tiles in
// use instead of reading the whole image again at nearly every lookup.
constexpr int kAutotile = 64;

// OpenImageIO 2.4 keeps at least this much in its tile cache, whatever max_memory_MB
// says.
constexpr size_t kLeastCacheBytes = size_t(10) << 20;

constexpr size_t kMegabyte = size_t(1) << 20;

constexpr TextureWrap kWraps[] = {TextureWrap::Repeat, TextureWrap::Clamp,
                                  TextureWrap::Mirror, TextureWrap::Black};

// A query's footprint for TexelPyramid::trilinear: its largest |derivative|.
inline float footprintOf(float dsdx, float dtdx, float dsdy, float dtdy) {
    return std::max(std::max(std::abs(dsdx), std::abs(dsdy)),
                    std::max(std::abs(dtdx), std::abs(dtdy)));
}

// A pair of wraps' bit in a 16-bit set of them.
inline int wrapBit(TextureWrap s, TextureWrap t) { return 4 * int(s) + int(t); }

// A number no other OiioTextures of this process has had.
uint64_t nextGeneration() {
    static std::atomic<uint64_t> counter{0};
    return counter.fetch_add(1);
}

class OiioTextures final : public TextureLookup {
  public:
    explicit OiioTextures(TexturePluginInput& input)
        : images_(std::move(input.images)),
          modes_(filterModes(input.options.filter)),
          filter_(input.options.filter),
          cacheBytes_(size_t(input.options.cacheMegabytes) << 20),
          // The process's shared system: OpenImageIO 2.4's TextureSystem::destroy of a
          // system of its own deletes it through the wrong type (AddressSanitizer's
          // new-delete-type-mismatch), so none is made or destroyed. Each instance's
          // images get names of their own and are invalidated when it goes.
          system_(TextureSystem::create(/*shared=*/true)),
          generation_(nextGeneration()) {
        system_->attribute("max_memory_MB", float(input.options.cacheMegabytes));
        system_->attribute("autotile", kAutotile);
        system_->attribute("automip", 1);            // MIP levels for images without
        system_->attribute("gray_to_rgb", 1);        // a grey image read as RGB
        system_->attribute("unassociatedalpha", 1);  // colours as stored, not times alpha
        system_->attribute("max_errors_per_file", 1);
        for (TexturePluginImage& image : images_) {
            proxies_.push_back(std::make_unique<OIIO::Filesystem::IOMemReader>(
                image.bytes.data(), image.bytes.size()));
        }
        srgbToLinear_ = input.srgbToLinear;
        activeIsa_ = input.activeIsa;
    }

    // Its images leave the shared cache with it (before the bytes its files read).
    ~OiioTextures() override {
        for (const ustring& name : names_) system_->imagecache()->invalidate(name, true);
        for (const std::string& path : tiledCopies_) {
            system_->imagecache()->close(ustring(path));
            std::error_code ignored;
            std::filesystem::remove(path, ignored);
        }
    }

    size_t imageCount() const { return images_.size(); }

    // Each image added to the cache from its bytes, opened and read now, so that a bad
    // one is named before the render; "" or the reason.
    std::string open(size_t index) {
        // The cache's name for the image: unique per instance and entry, no UDIM pattern.
        ustring name(std::to_string(generation_) + "/" + std::to_string(index) + ":" +
                     images_[index].name);
        names_.push_back(name);
        OIIO::ImageSpec config =
            memoryInputConfig(proxies_[index].get(), images_[index].srgb, srgbToLinear_);
        const bool added =
            system_->imagecache()->add_file(name, createMemoryInput, &config);
        TextureSystem::TextureHandle* handle = system_->get_texture_handle(name);
        const OIIO::ImageSpec* spec =
            handle ? system_->imagespec(handle, nullptr) : nullptr;
        if (!added || !spec || spec->nchannels < 1) {
            std::string reason = system_->geterror();
            if (reason.empty()) reason = system_->imagecache()->geterror();
            return described(reason, name, "not an image OpenImageIO can read");
        }
        // Its last pixel read now: an untiled image (PNG, JPEG) is one tile, read whole,
        // so a file cut short fails here and not in the render; a tiled one's last tile
        // is the end of its file.
        std::vector<float> pixel(size_t(spec->nchannels));
        const int x = spec->x + spec->width - 1, y = spec->y + spec->height - 1;
        if (!system_->imagecache()->get_pixels(name, 0, 0, x, x + 1, y, y + 1, spec->z,
                                               spec->z + 1, OIIO::TypeFloat,
                                               pixel.data())) {
            return described(system_->imagecache()->geterror(), name,
                             "its pixels cannot be read");
        }
        handles_.push_back(handle);
        channelCounts_.push_back(spec->nchannels);
        return "";
    }

    // The images held whole (TexelPyramid: the finest level for closest and bilinear,
    // every MIP level for trilinear), while they fit the cache bound together, in the
    // order opened; the others, and every image under the anisotropic filter, stay in
    // the cache alone, which gets what the held levels leave of the bound (but never
    // less than OpenImageIO's least). While the levels are copied out, the cache keeps
    // its least.
    void holdLevels() {
        held_.resize(names_.size());
        wideWraps_.resize(names_.size(), {});
        if (filter_ != TextureFilter::Anisotropic) {
            setCacheBytes(0);
            for (size_t i = 0; i < names_.size(); ++i)
                heldBytes_ += hold(i, cacheBytes_ - heldBytes_);
        }
        setCacheBytes(cacheBytes_ - heldBytes_);
        if (modes_.mip == TextureOpt::MipModeNoMIP) {  // (MIP levels: boundProblem)
            for (size_t i = 0; i < names_.size(); ++i)
                if (!heldOf(uint32_t(i))) readTiledIfUntiled(i);
        }
    }

    // Image i, untiled and more than half what the cache may hold, read from now on from
    // a tiled copy in the temporary folder (tiled_copy.h), removed with this lookup. If
    // the copy cannot be written, the original is read as before.
    void readTiledIfUntiled(size_t i) {
        OIIO::ImageSpec native;
        if (!system_->imagecache()->get_imagespec(names_[i], native, 0, 0, true)) return;
        if (native.tile_width > 0 || size_t(native.image_bytes()) <= cacheBytesNow_ / 2)
            return;
        std::error_code error;
        const std::filesystem::path folder = std::filesystem::temp_directory_path(error);
        if (error) return;
        const std::string stem =
            (folder / ("illum-texture-" + std::to_string(getpid()) + "-" +
                       std::to_string(generation_) + "-" + std::to_string(i)))
                .string();
        std::string path;
        const std::string problem =
            writeTiledCopy(images_[i].bytes, images_[i].name, images_[i].srgb,
                           srgbToLinear_, stem, kAutotile, path);
        if (!problem.empty()) return;
        tiledCopies_.push_back(path);
        const ustring copy(path);
        TextureSystem::TextureHandle* handle = system_->get_texture_handle(copy);
        if (!handle) return;
        system_->imagecache()->invalidate(names_[i], true);
        names_[i] = copy;
        handles_[i] = handle;
    }

    // Why image `index` cannot stay within the cache's bound, or "". OpenImageIO makes
    // the MIP levels of an image stored without them (automip) from its finest level, in
    // a cache it grows to twice that level's size whatever max_memory_MB says; so under
    // trilinear and anisotropic filtering, an image the cache reads must store its own
    // levels or be small enough for that.
    std::string boundProblem(size_t index) const {
        if (heldOf(uint32_t(index)) != nullptr) return "";
        if (modes_.mip == TextureOpt::MipModeNoMIP) return "";
        OIIO::ImageSpec finest;
        if (!system_->imagecache()->get_imagespec(names_[index], finest, 0, 0)) return "";
        const size_t needed = 2 * size_t(finest.image_bytes());
        if (needed <= cacheBytesNow_) return "";
        if (storesMipLevels(images_[index].name, images_[index].bytes)) return "";
        auto megabytes = [](size_t bytes) {
            return std::to_string((bytes + kMegabyte - 1) / kMegabyte) + " MB";
        };
        return std::to_string(finest.width) + " x " + std::to_string(finest.height) +
               ", stored without MIP levels: the " +
               (filter_ == TextureFilter::Trilinear ? "trilinear" : "anisotropic") +
               " filter needs them, and OpenImageIO makes them in a cache of twice the "
               "image (" +
               megabytes(needed) + "), more than render.textureCacheMB (" +
               megabytes(cacheBytes_) + ") leaves the cache (" +
               megabytes(cacheBytesNow_) + "); raise it to " +
               megabytes(heldBytes_ + needed) +
               ", choose the closest or bilinear filter, or store the image with MIP "
               "levels (a tiled, MIP-mapped TIFF or OpenEXR, as OpenImageIO's maketx "
               "writes)";
    }

    void lookup(const TextureBinding& binding, const TextureQuery& q, int channels,
                float* values) const override {
        int first = firstChannel(binding);
        if (first < 0) return std::fill(values, values + channels, kMissingChannel);
        if (const TexelPyramid* pyramid = heldFor(binding))
            return readHeld(*pyramid, binding, first, q, channels, values);
        TextureOpt options;
        options.firstchannel = first;
        options.swrap = singleWrap(binding.wrapS);
        options.twrap = singleWrap(binding.wrapT);
        const FilterModes modes = modesOf(binding);
        options.interpmode = modes.interp;
        options.mipmode = modes.mip;
        options.fill = kMissingChannel;
        if (!system_->texture(handles_[binding.image], nullptr, options, q.s, oiioT(q.t),
                              q.dsdx, -q.dtdx, q.dsdy, -q.dtdy, channels, values))
            std::fill(values, values + channels, 0.0f);
    }

    void lookup16(const TextureBinding& binding, const QueryLanes& queries,
                  uint16_t active, int channels, float* values) const override {
        const int first = firstChannel(binding);
        const TexelPyramid* pyramid = heldFor(binding);
        if (pyramid && first >= 0) {  // the lanes' reads in one loop, their loads at once
            readHeld16(*pyramid, binding, first, queries, active, channels, values);
        } else if (!pyramid && OIIO::Tex::BatchWidth == 16) {
            lookupBatch(binding, queries, active, channels, values);
        } else {
            TextureLookup::lookup16(binding, queries, active, channels, values);
        }
    }

  private:
    // An image held whole read as the cache would read it (texel_grid.h), under the
    // binding's filter.
    void readHeld(const TexelPyramid& pyramid, const TextureBinding& binding, int first,
                  const TextureQuery& q, int channels, float* values) const {
        const TextureFilter filter = binding.filter.value_or(filter_);
        const TexelGrid& finest = pyramid.levels[0];
        const float t = oiioT(q.t);
        if (filter == TextureFilter::Closest) {
            finest.closest(q.s, t, binding.wrapS, binding.wrapT, first, channels,
                           kMissingChannel, values);
        } else if (filter == TextureFilter::Bilinear) {
            finest.bilinear(q.s, t, binding.wrapS, binding.wrapT, first, channels,
                            kMissingChannel, values);
        } else {
            pyramid.trilinear(q.s, t, footprintOf(q.dsdx, q.dtdx, q.dsdy, q.dtdy),
                              binding.wrapS, binding.wrapT, first, channels,
                              kMissingChannel, values);
        }
    }

    // readHeld at each active lane: closest and bilinear with the finest level's layout
    // resolved once for the lanes.
    void readHeld16(const TexelPyramid& pyramid, const TextureBinding& binding, int first,
                    const QueryLanes& q, uint16_t active, int channels,
                    float* values) const {
        const TextureFilter filter = binding.filter.value_or(filter_);
        if (filter == TextureFilter::Closest || filter == TextureFilter::Bilinear) {
            const WideReads wide = wideReadsFor(binding, /*everyLevel=*/false);
            alignas(64) float t[16];
            for (int lane = 0; lane < 16; ++lane) t[lane] = oiioT(q.t[lane]);
            const TexelGrid& finest = pyramid.levels[0];
            if (filter == TextureFilter::Closest)
                finest.closest16(q.s, t, active, binding.wrapS, binding.wrapT, first,
                                 channels, kMissingChannel, values, wide);
            else
                finest.bilinear16(q.s, t, active, binding.wrapS, binding.wrapT, first,
                                  channels, kMissingChannel, values, wide);
            return;
        }
        alignas(64) float t[16], footprint[16];
        for (int lane = 0; lane < 16; ++lane) {
            t[lane] = oiioT(q.t[lane]);
            footprint[lane] =
                footprintOf(q.dsdx[lane], q.dtdx[lane], q.dsdy[lane], q.dtdy[lane]);
        }
        const WideReads wide = wideReadsFor(binding, /*everyLevel=*/true);
        pyramid.trilinear16(q.s, t, footprint, active, binding.wrapS, binding.wrapT,
                            first, channels, kMissingChannel, values, wide);
    }

    // The vector reads (texel_grid_wide.h) a held image's 16-lane read takes under the
    // binding's wraps: the render's ISA's (none under Sse4), where they serve the image's
    // finest level (or with `everyLevel`, each of its levels); else none, the scalar
    // reads. The one place that decides it.
    WideReads wideReadsFor(const TextureBinding& binding, bool everyLevel) const {
        const Isa isa = activeIsa_ ? activeIsa_() : Isa::Sse4;
        const WideReads reads = isa == Isa::Avx512 ? WideReads::Avx512
                                : isa == Isa::Avx2 ? WideReads::Avx2
                                                   : WideReads::None;
        const uint32_t wraps = wideWraps_[binding.image][size_t(reads)] >>
                               wrapBit(binding.wrapS, binding.wrapT);
        return (wraps >> (everyLevel ? 16 : 0) & 1) ? reads : WideReads::None;
    }

    // The binding's image held whole where its levels serve the binding's filter:
    // closest and bilinear, and the render's own filter; a binding's own trilinear or
    // anisotropic reads through the cache. Null otherwise.
    const TexelPyramid* heldFor(const TextureBinding& binding) const {
        const TextureFilter filter = binding.filter.value_or(filter_);
        const TexelPyramid* pyramid = heldOf(binding.image);
        return pyramid && (filter == TextureFilter::Closest ||
                           filter == TextureFilter::Bilinear || filter == filter_)
                   ? pyramid
                   : nullptr;
    }

    // The binding's own filter's modes (TextureBinding::filter), else the render's.
    FilterModes modesOf(const TextureBinding& binding) const {
        return binding.filter ? filterModes(*binding.filter) : modes_;
    }

    // OpenImageIO's bound on its tiles (the process's one system: the last opened sets
    // it), at least its least.
    void setCacheBytes(size_t bytes) {
        cacheBytesNow_ = std::max(bytes, kLeastCacheBytes);
        system_->attribute("max_memory_MB", float(double(cacheBytesNow_) / kMegabyte));
    }

    // Image i's levels held, if they fit in `room` bytes: the bytes held, or 0.
    size_t hold(size_t i, size_t room) {
        auto pyramid = std::make_unique<TexelPyramid>();
        size_t bytes = 0;
        OIIO::ImageSpec spec;
        for (int m = 0; system_->imagecache()->get_imagespec(names_[i], spec, 0, m);
             ++m) {
            if (spec.x != 0 || spec.y != 0 || spec.depth != 1) break;
            const size_t count =
                size_t(spec.width) * size_t(spec.height) * size_t(spec.nchannels);
            // Read as floats only where they fit, then held as codes if they pack
            // (TexelGrid::pack): the room is never passed, even while a level is read.
            if (bytes + count * sizeof(float) > room) break;
            TexelGrid level{spec.width, spec.height, spec.nchannels,
                            std::vector<float>(count)};
            if (!system_->imagecache()->get_pixels(names_[i], 0, m, 0, spec.width, 0,
                                                   spec.height, spec.z, spec.z + 1,
                                                   OIIO::TypeFloat, level.texels.data()))
                break;
            level.pack();
            bytes += level.bytes();
            pyramid->levels.push_back(std::move(level));
            if (filter_ != TextureFilter::Trilinear) break;  // the finest alone
        }
        int levels = 0;  // what the filter reads: OpenImageIO's count for trilinear
        system_->get_texture_info(names_[i], 0, ustring("miplevels"), OIIO::TypeInt,
                                  &levels);
        const bool whole = filter_ == TextureFilter::Trilinear
                               ? levels > 0 && int(pyramid->levels.size()) == levels
                               : pyramid->levels.size() == 1;
        if (!whole) return 0;
        // Which wraps each ISA's wide reads serve, found here once for every lookup.
        for (WideReads reads : {WideReads::Avx2, WideReads::Avx512})
            for (TextureWrap s : kWraps)
                for (TextureWrap t : kWraps) {
                    uint32_t& wraps = wideWraps_[i][size_t(reads)];
                    const uint32_t bit = 1u << wrapBit(s, t);
                    if (wideReads(pyramid->levels[0], s, t, reads)) wraps |= bit;
                    if (pyramid->readsWide(s, t, reads)) wraps |= bit << 16;
                }
        held_[i] = std::move(pyramid);
        // Read from the levels alone from now on: its tiles leave the cache.
        system_->imagecache()->invalidate(names_[i], true);
        return bytes;
    }

    const TexelPyramid* heldOf(uint32_t image) const {
        return image < held_.size() ? held_[image].get() : nullptr;
    }

    // OpenImageIO's message without the cache's name for the image (the caller names
    // the path), or `otherwise` when there is none.
    static std::string described(std::string reason, ustring name,
                                 const char* otherwise) {
        // Each of its lines once: OpenImageIO repeats a reason under the cache's name
        // ("Invalid image file \"NAME\": Not a PNG file").
        std::vector<std::string> lines;
        for (size_t start = 0; start <= reason.size();) {
            size_t end = std::min(reason.find('\n', start), reason.size());
            std::string line = reason.substr(start, end - start);
            start = end + 1;
            for (const std::string& quoted :
                 {"\"" + name.string() + "\" ", "\"" + name.string() + "\"",
                  name.string() + ": ", name.string()})
                for (size_t at; (at = line.find(quoted)) != std::string::npos;)
                    line.erase(at, quoted.size());
            if (line.rfind("is ", 0) == 0) line.erase(0, 3);  // "is not a JPEG file"
            if (line.empty()) continue;
            bool repeated = false;
            for (const std::string& kept : lines)
                repeated |= line.find(kept) != std::string::npos;
            if (!repeated) lines.push_back(line);
        }
        std::string described;
        for (const std::string& line : lines)
            described += (described.empty() ? "" : "; ") + line;
        return described.empty() ? otherwise : described;
    }

    // The channel OpenImageIO starts at for `binding`, or -1 when the image has none of
    // the channels asked for (OpenImageIO asserts a first channel within the image).
    int firstChannel(const TextureBinding& binding) const {
        const int count = channelCounts_[binding.image];
        if (count == 1 && binding.channel < 3) return 0;  // grey
        return binding.channel < count ? binding.channel : -1;
    }

    // OpenImageIO's batched lookup: the same texture and options for every lane, the
    // results laid out [channel][lane] as lookup16's.
    void lookupBatch(const TextureBinding& binding, const QueryLanes& q, uint16_t active,
                     int channels, float* values) const {
        constexpr int kWidth = OIIO::Tex::BatchWidth;
        const int first = firstChannel(binding);
        if (first < 0) {
            for (int c = 0; c < channels; ++c)
                for (int lane = 0; lane < 16; ++lane)
                    if (active >> lane & 1) values[c * 16 + lane] = kMissingChannel;
            return;
        }
        OIIO::TextureOptBatch options;
        alignas(OIIO::Tex::BatchAlign) float s[kWidth], t[kWidth], dsdx[kWidth],
            dtdx[kWidth], dsdy[kWidth], dtdy[kWidth];
        for (int lane = 0; lane < kWidth; ++lane) {
            options.sblur[lane] = options.tblur[lane] = options.rblur[lane] = 0.0f;
            options.swidth[lane] = options.twidth[lane] = options.rwidth[lane] = 1.0f;
            const bool on = active >> lane & 1;  // inactive lanes may be uninitialized
            s[lane] = on ? q.s[lane] : 0.0f;
            t[lane] = on ? oiioT(q.t[lane]) : 0.0f;
            dsdx[lane] = on ? q.dsdx[lane] : 0.0f;
            dtdx[lane] = on ? -q.dtdx[lane] : 0.0f;
            dsdy[lane] = on ? q.dsdy[lane] : 0.0f;
            dtdy[lane] = on ? -q.dtdy[lane] : 0.0f;
        }
        options.firstchannel = first;
        options.swrap = OIIO::Tex::Wrap(singleWrap(binding.wrapS));
        options.twrap = OIIO::Tex::Wrap(singleWrap(binding.wrapT));
        const FilterModes modes = modesOf(binding);
        options.interpmode = OIIO::Tex::InterpMode(modes.interp);
        options.mipmode = OIIO::Tex::MipMode(modes.mip);
        options.fill = kMissingChannel;
        if (!system_->texture(handles_[binding.image], nullptr, options,
                              OIIO::Tex::RunMask(active), s, t, dsdx, dtdx, dsdy, dtdy,
                              channels, values)) {
            for (int c = 0; c < channels; ++c)
                for (int lane = 0; lane < 16; ++lane)
                    if (active >> lane & 1) values[c * 16 + lane] = 0.0f;
        }
    }

    std::vector<TexturePluginImage> images_;  // the bytes the proxies read
    std::vector<std::unique_ptr<OIIO::Filesystem::IOMemReader>> proxies_;
    std::vector<TextureSystem::TextureHandle*> handles_;
    std::vector<ustring> names_;  // in the shared cache, invalidated when this goes
    std::vector<int> channelCounts_;
    FilterModes modes_;
    TextureFilter filter_;
    size_t cacheBytes_;         // render.textureCacheMB
    size_t cacheBytesNow_ = 0;  // what OpenImageIO's cache may hold now
    size_t heldBytes_ = 0;      // the held levels' floats
    std::vector<std::unique_ptr<TexelPyramid>> held_;  // per image, or null
    // Per held image and WideReads, bit wrapBit(s, t): those reads serve its finest level
    // (bits 0 to 15) or every level (16 to 31) under those wraps (none for None).
    std::vector<std::array<uint32_t, 3>> wideWraps_;
    std::vector<std::string> tiledCopies_;  // readTiledIfUntiled's files
    float (*srgbToLinear_)(float) = nullptr;
    Isa (*activeIsa_)() = nullptr;
    TextureSystem* system_;
    uint64_t generation_;
};

}  // namespace
}  // namespace illum

// The plugin's one entry point (engine/texture/texture_plugin.h).
extern "C" illum::TextureLookup* illumOpenTextures(illum::TexturePluginInput& input,
                                                   illum::TexturePluginFailure& failure) {
    try {
        auto lookup = std::make_unique<illum::OiioTextures>(input);
        for (size_t i = 0; i < lookup->imageCount(); ++i) {
            std::string problem = lookup->open(i);
            if (!problem.empty()) {
                failure.image = int(i);
                failure.message = problem;
                return nullptr;
            }
        }
        lookup->holdLevels();
        for (size_t i = 0; i < lookup->imageCount(); ++i) {
            std::string problem = lookup->boundProblem(i);
            if (!problem.empty()) {
                failure.image = int(i);
                failure.message = problem;
                return nullptr;
            }
        }
        return lookup.release();
    } catch (const std::exception& e) {
        failure.image = -1;
        failure.message = e.what();
        return nullptr;
    }
}
