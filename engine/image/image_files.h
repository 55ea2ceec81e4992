#pragma once
// One image format each, through the format's own library (libpng, OpenEXR, libtiff,
// libjpeg), for image_io.cpp. Writers take values already encoded for the file and
// write `file` in place; image_io.cpp picks the format, writes to a temporary and
// renames. Failures throw Error naming `file`.

#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "engine/image/image.h"
#include "engine/image/image_io.h"

namespace illum {

// 8- or 16-bit codes, `channels` per pixel interleaved, rows from the top; 16-bit
// codes as native uint16_t.
struct QuantizedPixels {
    int width = 0, height = 0, channels = 3, bitsPerChannel = 8;
    const void* codes = nullptr;
};

// Float values, `names.size()` per pixel interleaved, rows from the top.
struct FloatChannels {
    int width = 0, height = 0;
    std::vector<std::string> names;
    const float* values = nullptr;
};

// What a reader returns: values interleaved per pixel, integer formats normalized to
// [0, 1] (still encoded as stored: PNGs stay sRGB).
struct StoredImage {
    int width = 0, height = 0;
    std::vector<std::string> channelNames;
    std::vector<float> values;
    ImageMetadata metadata;
};

struct ExrSettings {
    ExrCompression compression = ExrCompression::None;
    bool half = false;  // 16-bit half floats, magnitudes clamped to half's largest
    int threads = 0;    // OpenEXR's worker threads for compression; 0: one per core
};

// Every reader checks a file's size before it allocates, so that a hostile header cannot
// make it allocate gigabytes: at most kMaxReadSide a side and kMaxReadPixels in all (what
// illum writes, settings.h), with at most kMaxReadChannels channels and kMaxReadValues
// values (1 GiB of floats: 8192 x 8192 RGBA, or 4096 x 4096 of 16 channels). The problem,
// "a 70000 x 2 image is past the 16384-pixel side illum reads", or "" for a size it
// reads.
inline constexpr long long kMaxReadSide = 16384;
inline constexpr long long kMaxReadPixels = 67108864;  // 8192 x 8192
inline constexpr long long kMaxReadChannels = 64;
inline constexpr long long kMaxReadValues = 268435456;  // 8192 x 8192 x 4
std::string imageSizeProblem(long long width, long long height, long long channels);

// PNG: 8 or 16 bits, an sRGB chunk, metadata as tEXt chunks; `zlibLevel` 0..9.
void writePng(const std::string& file, const QuantizedPixels& pixels,
              const ImageMetadata& metadata, int zlibLevel);
StoredImage readPng(const std::string& file);

// OpenEXR scanline file; metadata as string attributes.
void writeExr(const std::string& file, const FloatChannels& channels,
              const ImageMetadata& metadata, const ExrSettings& settings);
StoredImage readExr(const std::string& file);

// TIFF: 8 or 16 bits, Deflate with the horizontal predictor; metadata in
// ImageDescription ("key=value; key=value").
void writeTiff(const std::string& file, const QuantizedPixels& pixels,
               const ImageMetadata& metadata);
StoredImage readTiff(const std::string& file);

// JPEG: 8 bits, baseline; metadata in a comment ("key=value; key=value").
void writeJpeg(const std::string& file, const QuantizedPixels& pixels,
               const ImageMetadata& metadata, int quality);
StoredImage readJpeg(const std::string& file);

// A C FILE for the C libraries, closed when dropped; openFile throws Error naming `file`
// if it cannot be opened. closeWritten closes a written file and throws if any write
// or the close failed.
struct FileCloser {
    void operator()(std::FILE* file) const { std::fclose(file); }
};
using FilePointer = std::unique_ptr<std::FILE, FileCloser>;
FilePointer openFile(const std::string& file, const char* mode);
void closeWritten(FilePointer handle, const std::string& file);

// "key=value; key=value", for the formats that keep one description string.
std::string describeMetadata(const ImageMetadata& metadata);

}  // namespace illum
