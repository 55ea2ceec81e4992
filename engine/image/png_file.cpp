// PNG through libpng. libpng reports errors by longjmp to the setjmp in the function
// that called it, so those functions hold only trivially destructible locals, and the
// C++ objects (rows, texts, the FILE) live in their callers.

#include <png.h>

#include <algorithm>
#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>

#include "engine/core/error.h"
#include "engine/image/image_files.h"

namespace illum {

namespace {

// libpng's error callback: keeps the message, then returns to the setjmp.
void keepErrorAndJump(png_structp png, png_const_charp message) {
    auto* kept = static_cast<char*>(png_get_error_ptr(png));
    std::snprintf(kept, 256, "%s", message);
    png_longjmp(png, 1);
}
void ignoreWarning(png_structp, png_const_charp) {}

struct PngWrite {
    std::FILE* file;
    const QuantizedPixels* pixels;
    png_text* texts;
    int textCount;
    int zlibLevel;
    png_bytep* rows;
};

// Returns false with `message` set on a libpng error.
bool writePngStream(const PngWrite& write, char* message) {
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, message,
                                              keepErrorAndJump, ignoreWarning);
    if (!png) return false;
    png_infop info = png_create_info_struct(png);
    if (!info || setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        return false;
    }
    png_init_io(png, write.file);
    png_set_compression_level(png, write.zlibLevel);
    // The Sub filter alone: nearly the size of libpng's adaptive choice on renders, at a
    // fraction of its time (docs/performance.md, "Image writing").
    png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_SUB);
    const QuantizedPixels& pixels = *write.pixels;
    png_set_IHDR(png, info, png_uint_32(pixels.width), png_uint_32(pixels.height),
                 pixels.bitsPerChannel,
                 pixels.channels == 4 ? PNG_COLOR_TYPE_RGB_ALPHA : PNG_COLOR_TYPE_RGB,
                 PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_BASE, PNG_FILTER_TYPE_BASE);
    png_set_sRGB_gAMA_and_cHRM(png, info, PNG_sRGB_INTENT_PERCEPTUAL);
    if (write.textCount > 0) png_set_text(png, info, write.texts, write.textCount);
    png_write_info(png, info);
    if (pixels.bitsPerChannel == 16) png_set_swap(png);  // PNG stores big-endian
    png_write_image(png, write.rows);
    png_write_end(png, info);
    png_destroy_write_struct(&png, &info);
    return true;
}

// Each chunk's length against the bytes left in the file. libpng allocates what a chunk
// claims before reading it (image_fuzzer: 738 MB for the tEXt chunk of a 229-byte file),
// so a length the file cannot hold is refused first. "" when every chunk fits; the file
// is left at its start.
std::string pngChunkProblem(std::FILE* file) {
    if (std::fseek(file, 0, SEEK_END) != 0) return "";
    const long long size = std::ftell(file);
    long long at = 8;  // past the signature
    unsigned char header[8];
    std::string problem;
    while (at + 8 <= size && std::fseek(file, long(at), SEEK_SET) == 0 &&
           std::fread(header, 1, 8, file) == 8) {
        const long long length =
            (long long)header[0] << 24 | header[1] << 16 | header[2] << 8 | header[3];
        const std::string name(reinterpret_cast<const char*>(header + 4), 4);
        const long long left = size - at - 12;  // after its length, name and CRC
        if (length > left) {
            problem = "chunk '" + name + "' claims " + std::to_string(length) +
                      " bytes, with " + std::to_string(std::max(left, 0LL)) +
                      " left in the file";
            break;
        }
        if (name == "IEND") break;
        at += 12 + length;
    }
    std::rewind(file);
    return problem;
}

struct PngRead {
    std::FILE* file;
    StoredImage* image;
    std::vector<png_bytep>* rows;
    std::vector<unsigned char>* bytes;
    int* bits;
};

// Reads any PNG as 8- or 16-bit RGB or RGBA (palettes and grey expanded).
bool readPngStream(const PngRead& read, char* message) {
    png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, message,
                                             keepErrorAndJump, ignoreWarning);
    if (!png) return false;
    png_infop info = png_create_info_struct(png);
    if (!info || setjmp(png_jmpbuf(png))) {
        png_destroy_read_struct(&png, &info, nullptr);
        return false;
    }
    png_init_io(png, read.file);
    png_read_info(png, info);
    png_set_expand(png);
    png_set_gray_to_rgb(png);
    if (png_get_bit_depth(png, info) == 16) png_set_swap(png);
    png_set_interlace_handling(png);
    png_read_update_info(png, info);
    int width = int(png_get_image_width(png, info));
    int height = int(png_get_image_height(png, info));
    int channels = png_get_channels(png, info);
    char sizeProblem[192] = "";  // png_error longjmps: no std::string may be alive
    std::snprintf(sizeProblem, sizeof sizeProblem, "%s",
                  imageSizeProblem(width, height, channels).c_str());
    if (*sizeProblem) png_error(png, sizeProblem);
    *read.bits = png_get_bit_depth(png, info);
    size_t rowBytes = png_get_rowbytes(png, info);
    read.bytes->resize(rowBytes * size_t(height));
    read.rows->resize(size_t(height));
    for (int y = 0; y < height; ++y)
        (*read.rows)[size_t(y)] = read.bytes->data() + rowBytes * size_t(y);
    png_read_image(png, read.rows->data());
    png_read_end(png, info);
    png_textp texts = nullptr;
    int textCount = png_get_text(png, info, &texts, nullptr);
    for (int i = 0; i < textCount; ++i) {
        read.image->metadata.emplace_back(
            texts[i].key, std::string(texts[i].text, texts[i].text_length));
    }
    read.image->width = width;
    read.image->height = height;
    read.image->channelNames = channels == 4
                                   ? std::vector<std::string>{"R", "G", "B", "A"}
                                   : std::vector<std::string>{"R", "G", "B"};
    png_destroy_read_struct(&png, &info, nullptr);
    return true;
}

}  // namespace

void writePng(const std::string& file, const QuantizedPixels& pixels,
              const ImageMetadata& metadata, int zlibLevel) {
    std::vector<std::string> keys, values;
    keys.push_back("Software");
    values.push_back("illum");
    for (const auto& [key, value] : metadata) {
        keys.push_back(key.substr(0, 79));  // PNG keywords are 1 to 79 bytes
        values.push_back(value);
    }
    std::vector<png_text> texts(keys.size());
    for (size_t i = 0; i < keys.size(); ++i) {
        texts[i].compression = PNG_TEXT_COMPRESSION_NONE;
        texts[i].key = keys[i].data();
        texts[i].text = values[i].data();
        texts[i].text_length = values[i].size();
    }
    size_t rowBytes = size_t(pixels.width) * size_t(pixels.channels) *
                      size_t(pixels.bitsPerChannel / 8);
    std::vector<png_bytep> rows(size_t(pixels.height));
    for (int y = 0; y < pixels.height; ++y) {
        rows[size_t(y)] =
            const_cast<png_bytep>(static_cast<const png_byte*>(pixels.codes)) +
            rowBytes * size_t(y);
    }
    FilePointer handle = openFile(file, "wb");
    char message[256] = "";
    if (!writePngStream({handle.get(), &pixels, texts.data(), int(texts.size()),
                         zlibLevel, rows.data()},
                        message)) {
        throw Error(file + ": " + (*message ? message : "libpng failed"));
    }
    closeWritten(std::move(handle), file);
}

StoredImage readPng(const std::string& file) {
    FilePointer handle = openFile(file, "rb");
    if (std::string problem = pngChunkProblem(handle.get()); !problem.empty())
        throw Error(file + ": not a readable PNG: " + problem);
    StoredImage image;
    std::vector<png_bytep> rows;
    std::vector<unsigned char> bytes;
    int bits = 8;
    char message[256] = "";
    if (!readPngStream({handle.get(), &image, &rows, &bytes, &bits}, message)) {
        throw Error(file +
                    ": not a readable PNG: " + (*message ? message : "libpng failed"));
    }
    image.values.resize(size_t(image.width) * size_t(image.height) *
                        image.channelNames.size());
    if (bits == 16) {
        const auto* codes = reinterpret_cast<const uint16_t*>(bytes.data());
        for (size_t i = 0; i < image.values.size(); ++i)
            image.values[i] = float(codes[i]) / 65535.0f;
    } else {
        for (size_t i = 0; i < image.values.size(); ++i)
            image.values[i] = float(bytes[i]) / 255.0f;
    }
    return image;
}

}  // namespace illum
