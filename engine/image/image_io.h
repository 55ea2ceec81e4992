#pragma once
// Image files through OpenImageIO, chosen by extension: .png .tif .tiff .jpg .jpeg are
// sRGB-encoded from linear and quantized to 8 or 16 bits (JPEG: 8 only); .exr keeps
// linear 32-bit float. Files are written to a temporary beside the target, then renamed,
// so an output is never left truncated.

#include <string>
#include <vector>

#include "engine/image/image.h"

namespace illum {

struct WriteOptions {
    int bitsPerChannel = 8;  // 8 or 16, for the quantized formats
    ImageMetadata metadata;
};

// Throws Error naming the path if the extension is unknown or writing fails.
void writeImage(const std::string& path, const Image& image, const WriteOptions& options);

// A 32-bit float EXR with named channels, values interleaved per pixel (names.size()
// per pixel, rows from the top); written to a temporary and renamed like writeImage.
void writeNamedChannels(const std::string& path, int width, int height,
                        const std::vector<std::string>& names,
                        const std::vector<float>& values, const ImageMetadata& metadata);

// Reads any format OIIO knows, first three channels, values as stored (integer formats
// normalized to [0, 1], so PNGs stay sRGB-encoded). Throws Error if unreadable.
Image readImage(const std::string& path);

// The channel names of an image file, in the order stored (EXR sorts them by name).
std::vector<std::string> readChannelNames(const std::string& path);

// Reads metadata strings (for tests and `illum`'s own checks).
ImageMetadata readImageMetadata(const std::string& path);

// Before any work: checks that writeImage can write `path` (a known extension, a bit
// depth the format stores, an existing writable folder, not itself a folder); throws
// Error naming `path` as given if not.
void checkOutputPath(const std::string& path, int bitsPerChannel);
// The same for writeNamedChannels: an .exr in an existing writable folder.
void checkNamedChannelsPath(const std::string& path);
// Checks that `folder` exists as a writable folder or can be created (its nearest
// existing ancestor is a writable folder).
void checkOutputFolder(const std::string& folder);

// Display values: every channel clamped to [0, 1] and sRGB-encoded, as a PNG stores
// them (before quantizing); and back.
Image encodeSrgb(const Image& linear);
Image decodeSrgb(const Image& encoded);

// sRGB transfer function (IEC 61966-2-1) for a linear value clamped to [0, 1].
float linearToSrgb(float linear);
float srgbToLinear(float encoded);

}  // namespace illum
