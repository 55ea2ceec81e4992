// TIFF through libtiff. libtiff reports errors to a process-wide handler and returns
// failure; the handler keeps the last message per thread for the Error.

#include <tiffio.h>

#include <algorithm>
#include <cstdarg>
#include <cstdio>
#include <memory>

#include "engine/core/error.h"
#include "engine/image/image_files.h"

namespace illum {

namespace {

thread_local std::string tiffMessage;

void keepTiffError(const char* module, const char* format, va_list arguments) {
    char text[512];
    std::vsnprintf(text, sizeof text, format, arguments);
    tiffMessage = module ? std::string(module) + ": " + text : std::string(text);
}

struct TiffCloser {
    void operator()(TIFF* tiff) const { TIFFClose(tiff); }
};
using TiffPointer = std::unique_ptr<TIFF, TiffCloser>;

TiffPointer openTiff(const std::string& file, const char* mode) {
    TIFFSetErrorHandler(keepTiffError);
    TIFFSetWarningHandler(nullptr);
    tiffMessage.clear();
    TiffPointer tiff(TIFFOpen(file.c_str(), mode));
    if (!tiff) throw Error(file + ": cannot open as TIFF: " + tiffMessage);
    return tiff;
}

[[noreturn]] void tiffFailed(const std::string& file) {
    throw Error(file + ": " + (tiffMessage.empty() ? "libtiff failed" : tiffMessage));
}

}  // namespace

void writeTiff(const std::string& file, const QuantizedPixels& pixels,
               const ImageMetadata& metadata) {
    TiffPointer tiff = openTiff(file, "w");
    TIFF* t = tiff.get();
    TIFFSetField(t, TIFFTAG_IMAGEWIDTH, uint32_t(pixels.width));
    TIFFSetField(t, TIFFTAG_IMAGELENGTH, uint32_t(pixels.height));
    TIFFSetField(t, TIFFTAG_SAMPLESPERPIXEL, uint16_t(pixels.channels));
    TIFFSetField(t, TIFFTAG_BITSPERSAMPLE, uint16_t(pixels.bitsPerChannel));
    TIFFSetField(t, TIFFTAG_PHOTOMETRIC, PHOTOMETRIC_RGB);
    TIFFSetField(t, TIFFTAG_PLANARCONFIG, PLANARCONFIG_CONTIG);
    TIFFSetField(t, TIFFTAG_ORIENTATION, ORIENTATION_TOPLEFT);
    TIFFSetField(t, TIFFTAG_COMPRESSION, COMPRESSION_ADOBE_DEFLATE);
    TIFFSetField(t, TIFFTAG_PREDICTOR, PREDICTOR_HORIZONTAL);
    TIFFSetField(t, TIFFTAG_SOFTWARE, "illum");
    if (pixels.channels == 4) {
        uint16_t extra = EXTRASAMPLE_UNASSALPHA;
        TIFFSetField(t, TIFFTAG_EXTRASAMPLES, 1, &extra);
    }
    std::string description = describeMetadata(metadata);
    if (!description.empty())
        TIFFSetField(t, TIFFTAG_IMAGEDESCRIPTION, description.c_str());
    TIFFSetField(t, TIFFTAG_ROWSPERSTRIP, TIFFDefaultStripSize(t, 0));
    size_t rowBytes = size_t(pixels.width) * size_t(pixels.channels) *
                      size_t(pixels.bitsPerChannel / 8);
    // TIFFWriteScanline may change the row (the predictor works in place): copy it.
    std::vector<unsigned char> row(rowBytes);
    const auto* codes = static_cast<const unsigned char*>(pixels.codes);
    for (int y = 0; y < pixels.height; ++y) {
        std::copy_n(codes + rowBytes * size_t(y), rowBytes, row.data());
        if (TIFFWriteScanline(t, row.data(), uint32_t(y), 0) < 0) tiffFailed(file);
    }
    if (!TIFFFlush(t)) tiffFailed(file);
}

StoredImage readTiff(const std::string& file) {
    TiffPointer tiff = openTiff(file, "r");
    TIFF* t = tiff.get();
    uint32_t width = 0, height = 0;
    uint16_t bits = 8, channels = 1, planar = PLANARCONFIG_CONTIG;
    TIFFGetField(t, TIFFTAG_IMAGEWIDTH, &width);
    TIFFGetField(t, TIFFTAG_IMAGELENGTH, &height);
    TIFFGetFieldDefaulted(t, TIFFTAG_BITSPERSAMPLE, &bits);
    TIFFGetFieldDefaulted(t, TIFFTAG_SAMPLESPERPIXEL, &channels);
    TIFFGetFieldDefaulted(t, TIFFTAG_PLANARCONFIG, &planar);
    if ((bits != 8 && bits != 16) || (channels != 3 && channels != 4) ||
        planar != PLANARCONFIG_CONTIG || TIFFIsTiled(t) || width == 0 || height == 0) {
        throw Error(file + ": reads TIFFs of 8- or 16-bit RGB or RGBA scanlines only");
    }
    if (std::string problem = imageSizeProblem(width, height, channels); !problem.empty())
        throw Error(file + ": " + problem);
    StoredImage image;
    image.width = int(width);
    image.height = int(height);
    image.channelNames = channels == 4 ? std::vector<std::string>{"R", "G", "B", "A"}
                                       : std::vector<std::string>{"R", "G", "B"};
    size_t perRow = size_t(width) * channels;
    image.values.resize(perRow * height);
    std::vector<unsigned char> row(size_t(TIFFScanlineSize(t)));
    if (row.size() < perRow * (bits / 8)) tiffFailed(file);
    for (uint32_t y = 0; y < height; ++y) {
        if (TIFFReadScanline(t, row.data(), y, 0) < 0) tiffFailed(file);
        float* out = image.values.data() + perRow * y;
        if (bits == 16) {
            const auto* codes = reinterpret_cast<const uint16_t*>(row.data());
            for (size_t i = 0; i < perRow; ++i) out[i] = float(codes[i]) / 65535.0f;
        } else {
            for (size_t i = 0; i < perRow; ++i) out[i] = float(row[i]) / 255.0f;
        }
    }
    char* text = nullptr;
    if (TIFFGetField(t, TIFFTAG_IMAGEDESCRIPTION, &text) && text)
        image.metadata.emplace_back("ImageDescription", text);
    if (TIFFGetField(t, TIFFTAG_SOFTWARE, &text) && text)
        image.metadata.emplace_back("Software", text);
    return image;
}

}  // namespace illum
