#include "engine/texture/oiio/memory_input.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/half.h>

#include <algorithm>
#include <memory>
#include <vector>

namespace illum {
namespace {

constexpr const char* kProxy = "oiio:ioproxy";
constexpr const char* kSrgb = "illum:srgb";
constexpr const char* kDecoder = "illum:srgbToLinear";

void* pointerAttribute(const OIIO::ImageSpec& spec, const char* name) {
    const OIIO::ParamValue* p = spec.find_attribute(name, OIIO::TypeDesc::PTR);
    return p ? *static_cast<void* const*>(p->data()) : nullptr;
}

// Forwards to the reader of the bytes' format, decoding sRGB codes when asked.
class MemoryInput final : public OIIO::ImageInput {
  public:
    const char* format_name() const override {
        return inner_ ? inner_->format_name() : "illum-memory";
    }
    int supports(OIIO::string_view feature) const override {
        return inner_ ? inner_->supports(feature) : 0;
    }
    bool open(const std::string& name, OIIO::ImageSpec& newspec) override {
        return open(name, newspec, OIIO::ImageSpec());
    }
    bool open(const std::string& name, OIIO::ImageSpec& newspec,
              const OIIO::ImageSpec& config) override {
        auto* proxy =
            static_cast<OIIO::Filesystem::IOProxy*>(pointerAttribute(config, kProxy));
        if (!proxy) {
            errorfmt("{}: no bytes given (illum's texture input reads memory only)",
                     name);
            return false;
        }
        decoder_ = reinterpret_cast<float (*)(float)>(pointerAttribute(config, kDecoder));
        srgb_ = config.get_int_attribute(kSrgb) != 0 && decoder_;
        proxy->seek(0);
        // The name's extension is the first guess; OpenImageIO then tries every reader
        // on the bytes.
        inner_ = OIIO::ImageInput::create(name, true, &config, proxy);
        if (!inner_) {
            // OpenImageIO's own words here speak of a file name with no reader.
            std::string reason = OIIO::geterror();
            errorfmt("{}", reason.find("does not exist") != std::string::npos
                               ? "not an image of any format OpenImageIO reads"
                               : reason);
            return false;
        }
        takeSpec();
        newspec = m_spec;
        return true;
    }
    bool close() override {
        if (inner_) inner_->close();
        inner_.reset();
        return true;
    }
    int current_subimage() const override {
        return inner_ ? inner_->current_subimage() : 0;
    }
    int current_miplevel() const override {
        return inner_ ? inner_->current_miplevel() : 0;
    }
    bool seek_subimage(int subimage, int miplevel) override {
        if (!inner_ || !inner_->seek_subimage(subimage, miplevel)) return false;
        takeSpec();
        return true;
    }

    bool read_native_scanline(int subimage, int miplevel, int y, int z,
                              void* data) override {
        return read_native_scanlines(subimage, miplevel, y, y + 1, z, 0, m_spec.nchannels,
                                     data);
    }
    bool read_native_scanlines(int subimage, int miplevel, int ybegin, int yend, int z,
                               void* data) override {
        return read_native_scanlines(subimage, miplevel, ybegin, yend, z, 0,
                                     m_spec.nchannels, data);
    }
    bool read_native_scanlines(int subimage, int miplevel, int ybegin, int yend, int z,
                               int chbegin, int chend, void* data) override {
        if (!srgb_)
            return forward(inner_->read_native_scanlines(subimage, miplevel, ybegin, yend,
                                                         z, chbegin, chend, data));
        std::vector<float> values(size_t(yend - ybegin) * m_spec.width *
                                  (chend - chbegin));
        if (!inner_->read_scanlines(subimage, miplevel, ybegin, yend, z, chbegin, chend,
                                    OIIO::TypeFloat, values.data()))
            return forward(false);
        decode(values, chbegin, chend, data);
        return true;
    }
    bool read_native_tile(int subimage, int miplevel, int x, int y, int z,
                          void* data) override {
        if (!srgb_)
            return forward(inner_->read_native_tile(subimage, miplevel, x, y, z, data));
        std::vector<float> values(m_spec.tile_pixels() * m_spec.nchannels);
        const int xend = std::min(x + m_spec.tile_width, m_spec.x + m_spec.width);
        const int yend = std::min(y + m_spec.tile_height, m_spec.y + m_spec.height);
        const int zend =
            std::min(z + std::max(m_spec.tile_depth, 1), m_spec.z + m_spec.depth);
        // A tile at the image's edge is still a whole tile: the strides say so.
        const OIIO::stride_t pixel = OIIO::stride_t(sizeof(float)) * m_spec.nchannels;
        const OIIO::stride_t row = pixel * m_spec.tile_width;
        if (!inner_->read_tiles(subimage, miplevel, x, xend, y, yend, z, zend, 0,
                                m_spec.nchannels, OIIO::TypeFloat, values.data(), pixel,
                                row, row * m_spec.tile_height))
            return forward(false);
        decode(values, 0, m_spec.nchannels, data);
        return true;
    }

  private:
    // The inner reader's spec; decoded images hold half floats (or floats, if stored so).
    void takeSpec() {
        m_spec = inner_->spec();
        if (srgb_ && !m_spec.format.is_floating_point())
            m_spec.set_format(OIIO::TypeHalf);
        if (srgb_ && m_spec.format == OIIO::TypeDesc::DOUBLE)
            m_spec.set_format(OIIO::TypeFloat);
    }

    // Channels chbegin..chend of pixels, interleaved, decoded into the spec's format.
    void decode(std::vector<float>& values, int chbegin, int chend, void* data) const {
        const int channels = chend - chbegin;
        for (size_t i = 0; i < values.size(); ++i) {
            if (chbegin + int(i % channels) != m_spec.alpha_channel)
                values[i] = decoder_(values[i]);
        }
        if (m_spec.format == OIIO::TypeHalf) {
            auto* out = static_cast<half*>(data);
            for (size_t i = 0; i < values.size(); ++i) out[i] = half(values[i]);
        } else {
            std::copy(values.begin(), values.end(), static_cast<float*>(data));
        }
    }

    bool forward(bool ok) {
        if (!ok && inner_ && inner_->has_error()) errorfmt("{}", inner_->geterror());
        return ok;
    }

    std::unique_ptr<OIIO::ImageInput> inner_;
    float (*decoder_)(float) = nullptr;
    bool srgb_ = false;
};

}  // namespace

OIIO::ImageInput* createMemoryInput() { return new MemoryInput; }

OIIO::ImageSpec memoryInputConfig(OIIO::Filesystem::IOProxy* proxy, bool srgb,
                                  float (*srgbToLinear)(float)) {
    OIIO::ImageSpec config;
    config.attribute(kProxy, OIIO::TypeDesc::PTR, &proxy);
    config.attribute(kSrgb, srgb ? 1 : 0);
    void* decoder = reinterpret_cast<void*>(srgbToLinear);
    config.attribute(kDecoder, OIIO::TypeDesc::PTR, &decoder);
    return config;
}

bool storesMipLevels(const std::string& name, const std::string& bytes) {
    OIIO::Filesystem::IOMemReader proxy(bytes.data(), bytes.size());
    std::unique_ptr<OIIO::ImageInput> input =
        OIIO::ImageInput::open(name, nullptr, &proxy);
    OIIO::ImageSpec second;
    const bool stores = input && input->seek_subimage(0, 1, second);
    OIIO::geterror();  // a probe's failure is no one's error
    return stores;
}

}  // namespace illum
