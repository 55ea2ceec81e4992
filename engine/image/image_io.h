#pragma once
// Image files by extension, each through its format's own library (image_files.h):
// .png .tif .tiff .jpg .jpeg are sRGB-encoded from linear and quantized to 8 or 16 bits
// (JPEG: 8 only); .exr keeps linear float, 32-bit or half. The exposure and tone curve
// (WriteOptions::tone) are applied here, once for every command. Files are written to a
// temporary beside the target, then renamed, so an output is never left truncated.

#include <string>
#include <vector>

#include "engine/image/halftone.h"
#include "engine/image/image.h"
#include "engine/image/tone_map.h"

namespace illum {

// OpenEXR's compressions: the first five lossless, the DWA two lossy.
enum class ExrCompression { None, Rle, Zips, Zip, Piz, Dwaa, Dwab };

struct WriteOptions {
    // 8 or 16 for PNG and TIFF, 8 for JPEG, 32 (float) or 16 (half) for EXR; 0 takes
    // the format's default: 8, or 32 for EXR.
    int bitsPerChannel = 0;
    ImageMetadata metadata;
    ExrCompression exrCompression = ExrCompression::None;
    int pngLevel = 2;  // zlib's level, 0 (stored) to 9
    int threads = 0;   // for quantizing and EXR compression; 0: every core
    // Off by default. On, the codes are halftoned before they are stored (halftone.h);
    // an EXR stores the tones of a 16-bit halftone, decoded to linear.
    HalftoneSettings halftone;
    // Exposure for every format, the tone curve for PNG, TIFF and JPEG only (tone_map.h);
    // by default neither, and no pass over the image.
    ToneSettings tone;
};

// `requested` (0 for the default) resolved for `path`'s format: 8, 16 or 32.
int bitsPerChannelFor(const std::string& path, int requested);

// Throws Error naming the path if the extension is unknown or writing fails.
void writeImage(const std::string& path, const Image& image, const WriteOptions& options);

// A 32-bit float EXR with named channels, values interleaved per pixel (names.size()
// per pixel, rows from the top), zip-compressed (ids and counts compress well); written
// to a temporary and renamed like writeImage.
void writeNamedChannels(const std::string& path, int width, int height,
                        const std::vector<std::string>& names,
                        const std::vector<float>& values, const ImageMetadata& metadata);

// Reads .png, .exr, .tif/.tiff (8- or 16-bit RGB scanlines) and .jpg/.jpeg: the R, G
// and B channels (or the first three), values as stored (integer formats normalized to
// [0, 1], so PNGs stay sRGB-encoded). Throws Error naming `path` if unreadable.
Image readImage(const std::string& path);

// The channel names of an image file, in the order stored (EXR sorts them by name).
std::vector<std::string> readChannelNames(const std::string& path);

// Reads metadata strings: PNG text chunks, EXR string attributes, and the TIFF and JPEG
// description (as "ImageDescription").
ImageMetadata readImageMetadata(const std::string& path);

// Before any work: checks that writeImage can write `path` (a known extension, a bit
// depth the format stores (0: its default), an existing writable folder, not itself a
// folder); throws Error naming `path` as given if not.
void checkOutputPath(const std::string& path, int bitsPerChannel);
// The same for writeNamedChannels: an .exr in an existing writable folder.
void checkNamedChannelsPath(const std::string& path);
// Checks that `folder` exists as a writable folder or can be created (its nearest
// existing ancestor is a writable folder).
void checkOutputFolder(const std::string& folder);

}  // namespace illum
