#include "engine/image/image_io.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <optional>
#include <system_error>

#include "engine/core/atomic_file.h"
#include "engine/core/error.h"
#include "engine/core/threads.h"
#include "engine/image/image_files.h"
#include "engine/image/srgb.h"

namespace illum {

std::string imageSizeProblem(long long width, long long height, long long channels) {
    std::string size =
        "a " + std::to_string(width) + " x " + std::to_string(height) + " image";
    if (width < 1 || height < 1) return size + " is empty";
    if (width > kMaxReadSide || height > kMaxReadSide)
        return size + " is past the " + std::to_string(kMaxReadSide) +
               "-pixel side illum reads";
    if (width * height > kMaxReadPixels)
        return size + " is past the " + std::to_string(kMaxReadPixels) +
               " pixels illum reads";
    if (channels < 1 || channels > kMaxReadChannels)
        return size + " of " + std::to_string(channels) + " channels is past the " +
               std::to_string(kMaxReadChannels) + " channels illum reads";
    if (width * height * channels > kMaxReadValues)
        return size + " of " + std::to_string(channels) + " channels is past the " +
               std::to_string(kMaxReadValues) + " values illum reads";
    return "";
}

// Pixels are read as packed floats, three per pixel.
static_assert(sizeof(Color) == 3 * sizeof(float));

namespace {

constexpr int kJpegQuality = 98;  // near-lossless: compare renders in PNG or EXR

enum class FileKind { Png, Tiff, Jpeg, Exr };

std::string lowerExtension(const std::string& path) {
    std::string extension = std::filesystem::path(path).extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(), ::tolower);
    return extension;
}

FileKind fileKind(const std::string& path) {
    std::string extension = lowerExtension(path);
    if (extension == ".png") return FileKind::Png;
    if (extension == ".tif" || extension == ".tiff") return FileKind::Tiff;
    if (extension == ".jpg" || extension == ".jpeg") return FileKind::Jpeg;
    if (extension == ".exr") return FileKind::Exr;
    throw Error(path + ": unknown output format '" + extension +
                "'; expected .png, .tif, .tiff, .jpg, .jpeg or .exr");
}

// Runs body(rows) over the image's rows on at most `threads` threads (0: all).
template <typename Body>
void forRows(int height, int threads, Body body) {
    auto run = [&] {
        tbb::parallel_for(tbb::blocked_range<int>(0, height, 16),
                          [&](const tbb::blocked_range<int>& rows) { body(rows); });
    };
    if (threads <= 0) {
        run();
    } else {
        tbb::task_arena arena(arenaThreads(threads));
        arena.execute(run);
    }
}

template <typename Code>
using Codes = std::vector<Code, HugePageAllocator<Code>>;

template <typename Code>
Codes<Code> quantize(const Image& image, int threads) {
    Codes<Code> codes(image.pixels().size() * 3);
    int width = image.width();
    const Srgb8Table& table = srgb8Table();
    forRows(image.height(), threads, [&](const tbb::blocked_range<int>& rows) {
        for (int y = rows.begin(); y < rows.end(); ++y) {
            const float* value = &image.pixels()[size_t(y) * size_t(width)].r;
            Code* out = &codes[size_t(y) * size_t(width) * 3];
            for (int i = 0; i < width * 3; ++i) {
                if constexpr (sizeof(Code) == 1) {
                    out[i] = table.code(value[i]);
                } else {
                    out[i] = Code(std::lround(linearToSrgb(value[i]) * 65535.0f));
                }
            }
        }
    });
    return codes;
}

}  // namespace

namespace {

// The folder `path` would be written into exists, is a folder and takes new files.
void checkWritableFolder(const std::string& path) {
    std::filesystem::path target(path);
    std::filesystem::path folder = target.parent_path();
    std::string shown = folder.empty() ? std::string(".") : folder.string();
    if (folder.empty()) folder = ".";
    std::error_code error;
    std::filesystem::file_status status = std::filesystem::status(folder, error);
    if (!std::filesystem::exists(status)) {
        throw Error(path + ": cannot write: the folder '" + shown + "' does not exist");
    }
    if (!std::filesystem::is_directory(status)) {
        throw Error(path + ": cannot write: '" + shown + "' is not a folder");
    }
    if (::access(folder.c_str(), W_OK | X_OK) != 0) {
        throw Error(path + ": cannot write: the folder '" + shown + "' is not writable");
    }
    if (std::filesystem::is_directory(std::filesystem::status(target, error))) {
        throw Error(path + ": cannot write: it is a folder");
    }
}

}  // namespace

void checkOutputPath(const std::string& path, int bitsPerChannel) {
    checkWritableFolder(path);
    FileKind kind = fileKind(path);
    int bits = bitsPerChannelFor(path, bitsPerChannel);
    if (kind == FileKind::Exr) {
        if (bits != 16 && bits != 32)
            throw Error(path +
                        ": EXR stores 32-bit float or 16-bit half channels; --bit-depth "
                        "expected 32 or 16, got " +
                        std::to_string(bits));
    } else if (bits != 8 && bits != 16) {
        throw Error(path + ": --bit-depth: expected 8 or 16, got " +
                    std::to_string(bits));
    } else if (kind == FileKind::Jpeg && bits != 8) {
        throw Error(path + ": JPEG stores 8 bits per channel only");
    }
}

void checkNamedChannelsPath(const std::string& path) {
    checkWritableFolder(path);
    if (fileKind(path) != FileKind::Exr) {
        throw Error(path + ": named channels need an .exr file");
    }
}

void checkOutputFolder(const std::string& folder) {
    std::error_code error;
    std::filesystem::path existing = std::filesystem::absolute(folder, error);
    while (!std::filesystem::exists(existing, error) && existing.has_relative_path()) {
        existing = existing.parent_path();  // the nearest folder that exists
    }
    if (!std::filesystem::is_directory(existing, error)) {
        throw Error(folder + ": cannot write: '" + existing.string() +
                    "' is not a folder");
    }
    if (::access(existing.c_str(), W_OK | X_OK) != 0) {
        throw Error(folder + ": cannot write: the folder '" + existing.string() +
                    "' is not writable");
    }
}

int bitsPerChannelFor(const std::string& path, int requested) {
    if (requested != 0) return requested;
    return fileKind(path) == FileKind::Exr ? 32 : 8;
}

void writeImage(const std::string& path, const Image& linear,
                const WriteOptions& options) {
    checkOutputPath(path, options.bitsPerChannel);
    FileKind kind = fileKind(path);
    // The exposure (and for a display format the tone curve); `linear` itself when
    // there is nothing to do.
    Image toned;
    const Image& image =
        forOutput(linear, options.tone,
                  kind == FileKind::Exr ? OutputKind::Linear : OutputKind::Display, toned,
                  options.threads);
    int bits = bitsPerChannelFor(path, options.bitsPerChannel);
    const HalftoneSettings& halftone = options.halftone;
    bool halftoned = halftone.method != HalftoneMethod::Off;
    if (halftoned) {
        if (std::optional<HalftoneProblem> problem = validate(halftone))
            throw Error(path + ": halftone: " + problem->message);
    }
    writeFileAtomically(path, [&](const std::string& file) {
        if (kind == FileKind::Exr) {
            Image tones;
            if (halftoned) tones = halftoneLinear(image, halftone, options.threads);
            const Image& stored = halftoned ? tones : image;
            FloatChannels channels{stored.width(),
                                   stored.height(),
                                   {"R", "G", "B"},
                                   &stored.pixels().data()->r};
            writeExr(file, channels, options.metadata,
                     ExrSettings{options.exrCompression, bits == 16, options.threads});
            return;
        }
        Codes<uint8_t> codes8;
        Codes<uint16_t> codes16;
        QuantizedPixels pixels{image.width(), image.height(), 3, bits, nullptr};
        if (bits == 16) {
            codes16 = quantize<uint16_t>(image, options.threads);
            if (halftoned)
                halftoneCodes(codes16.data(), image.width(), image.height(), halftone,
                              options.threads);
            pixels.codes = codes16.data();
        } else {
            codes8 = quantize<uint8_t>(image, options.threads);
            if (halftoned)
                halftoneCodes(codes8.data(), image.width(), image.height(), halftone,
                              options.threads);
            pixels.codes = codes8.data();
        }
        if (kind == FileKind::Png)
            writePng(file, pixels, options.metadata, options.pngLevel);
        if (kind == FileKind::Tiff) writeTiff(file, pixels, options.metadata);
        if (kind == FileKind::Jpeg)
            writeJpeg(file, pixels, options.metadata, kJpegQuality);
    });
}

void writeNamedChannels(const std::string& path, int width, int height,
                        const std::vector<std::string>& names,
                        const std::vector<float>& values, const ImageMetadata& metadata) {
    checkNamedChannelsPath(path);
    writeFileAtomically(path, [&](const std::string& file) {
        writeExr(file, FloatChannels{width, height, names, values.data()}, metadata,
                 ExrSettings{ExrCompression::Zip, false, 0});
    });
}

namespace {

StoredImage readStored(const std::string& path) {
    std::string extension = lowerExtension(path);
    if (extension == ".png") return readPng(path);
    if (extension == ".exr") return readExr(path);
    if (extension == ".tif" || extension == ".tiff") return readTiff(path);
    if (extension == ".jpg" || extension == ".jpeg") return readJpeg(path);
    throw Error(path + ": cannot read '" + extension +
                "' images; expected .png, .exr, .tif, .tiff, .jpg or .jpeg");
}

}  // namespace

Image readImage(const std::string& path) {
    StoredImage stored = readStored(path);
    int count = int(stored.channelNames.size());
    if (count == 0) throw Error(path + ": the image has no channels");
    // R, G and B by name where the file has them, else the first three (the last
    // repeated when there are fewer).
    std::array<int, 3> source{};
    for (int c = 0; c < 3; ++c) {
        const char* wanted[3] = {"R", "G", "B"};
        auto named =
            std::find(stored.channelNames.begin(), stored.channelNames.end(), wanted[c]);
        source[size_t(c)] = named != stored.channelNames.end()
                                ? int(named - stored.channelNames.begin())
                                : std::min(c, count - 1);
    }
    Image image(stored.width, stored.height);
    for (int y = 0; y < stored.height; ++y) {
        for (int x = 0; x < stored.width; ++x) {
            const float* p =
                &stored.values[(size_t(y) * size_t(stored.width) + size_t(x)) *
                               size_t(count)];
            for (int c = 0; c < 3; ++c) image.at(x, y)[c] = p[source[size_t(c)]];
        }
    }
    return image;
}

std::vector<std::string> readChannelNames(const std::string& path) {
    return readStored(path).channelNames;
}

ImageMetadata readImageMetadata(const std::string& path) {
    return readStored(path).metadata;
}

FilePointer openFile(const std::string& file, const char* mode) {
    FilePointer handle(std::fopen(file.c_str(), mode));
    if (!handle) throw Error(file + ": cannot open: " + std::strerror(errno));
    return handle;
}

void closeWritten(FilePointer handle, const std::string& file) {
    std::FILE* raw = handle.release();
    bool failed = std::ferror(raw) != 0;
    if (std::fclose(raw) != 0 || failed)
        throw Error(file + ": write failed: " + std::strerror(errno));
}

std::string describeMetadata(const ImageMetadata& metadata) {
    std::string description;
    for (const auto& [key, value] : metadata)
        description += (description.empty() ? "" : "; ") + key + "=" + value;
    return description;
}

}  // namespace illum
