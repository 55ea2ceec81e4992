// JPEG through libjpeg. Its errors longjmp to the setjmp in the function that called
// it, so those functions hold only trivially destructible locals (as in png_file.cpp).

// jpeglib.h needs size_t and FILE declared before it.
#include <cstddef>
#include <cstdio>
// clang-format off
#include <jpeglib.h>
// clang-format on

#include <cerrno>
#include <csetjmp>
#include <cstring>
#include <memory>

#include "engine/core/error.h"
#include "engine/image/image_files.h"

namespace illum {

namespace {

struct JpegErrors {
    jpeg_error_mgr manager;  // first, so that libjpeg's pointer to it is one to this
    std::jmp_buf jump;
    char message[JMSG_LENGTH_MAX];
};

void keepJpegErrorAndJump(j_common_ptr info) {
    auto* errors = reinterpret_cast<JpegErrors*>(info->err);
    errors->manager.format_message(info, errors->message);
    std::longjmp(errors->jump, 1);
}

// libjpeg only warns about corrupt data (a truncated file is filled with grey): keep
// the first warning, which fails the read.
void keepJpegWarning(j_common_ptr info, int level) {
    auto* errors = reinterpret_cast<JpegErrors*>(info->err);
    if (level < 0 && errors->manager.num_warnings++ == 0)
        errors->manager.format_message(info, errors->message);
}

bool writeJpegStream(std::FILE* file, const QuantizedPixels& pixels, const char* comment,
                     int quality, JpegErrors& errors) {
    jpeg_compress_struct info;
    info.err = jpeg_std_error(&errors.manager);
    errors.manager.error_exit = keepJpegErrorAndJump;
    if (setjmp(errors.jump)) {
        jpeg_destroy_compress(&info);
        return false;
    }
    jpeg_create_compress(&info);
    jpeg_stdio_dest(&info, file);
    info.image_width = JDIMENSION(pixels.width);
    info.image_height = JDIMENSION(pixels.height);
    info.input_components = 3;
    info.in_color_space = JCS_RGB;
    jpeg_set_defaults(&info);
    jpeg_set_quality(&info, quality, TRUE);
    jpeg_start_compress(&info, TRUE);
    if (*comment) {
        jpeg_write_marker(&info, JPEG_COM, reinterpret_cast<const JOCTET*>(comment),
                          unsigned(std::strlen(comment)));
    }
    const auto* codes = static_cast<const JSAMPLE*>(pixels.codes);
    while (info.next_scanline < info.image_height) {
        JSAMPROW row = const_cast<JSAMPROW>(codes + size_t(info.next_scanline) *
                                                        size_t(pixels.width) * 3);
        jpeg_write_scanlines(&info, &row, 1);
    }
    jpeg_finish_compress(&info);
    jpeg_destroy_compress(&info);
    return true;
}

struct JpegRead {
    std::FILE* file;
    std::vector<unsigned char>* codes;
    std::vector<char>* comment;
    int* width;
    int* height;
};

bool readJpegStream(const JpegRead& read, JpegErrors& errors) {
    jpeg_decompress_struct info;
    info.err = jpeg_std_error(&errors.manager);
    errors.manager.error_exit = keepJpegErrorAndJump;
    errors.manager.emit_message = keepJpegWarning;
    if (setjmp(errors.jump)) {
        jpeg_destroy_decompress(&info);
        return false;
    }
    jpeg_create_decompress(&info);
    jpeg_stdio_src(&info, read.file);
    jpeg_save_markers(&info, JPEG_COM, 0xFFFF);
    jpeg_read_header(&info, TRUE);
    if (std::string problem = imageSizeProblem(info.image_width, info.image_height, 3);
        !problem.empty()) {
        std::snprintf(errors.message, sizeof errors.message, "%s", problem.c_str());
        jpeg_destroy_decompress(&info);
        return false;
    }
    info.out_color_space = JCS_RGB;
    jpeg_start_decompress(&info);
    *read.width = int(info.output_width);
    *read.height = int(info.output_height);
    read.codes->resize(size_t(info.output_width) * info.output_height * 3);
    while (info.output_scanline < info.output_height) {
        JSAMPROW row =
            read.codes->data() + size_t(info.output_scanline) * info.output_width * 3;
        jpeg_read_scanlines(&info, &row, 1);
    }
    for (jpeg_saved_marker_ptr marker = info.marker_list; marker; marker = marker->next) {
        if (marker->marker == JPEG_COM) {
            read.comment->assign(marker->data, marker->data + marker->data_length);
        }
    }
    jpeg_finish_decompress(&info);
    jpeg_destroy_decompress(&info);
    return errors.manager.num_warnings == 0;
}

}  // namespace

void writeJpeg(const std::string& file, const QuantizedPixels& pixels,
               const ImageMetadata& metadata, int quality) {
    std::string comment = describeMetadata(metadata);
    FilePointer handle = openFile(file, "wb");
    JpegErrors errors{};
    if (!writeJpegStream(handle.get(), pixels, comment.c_str(), quality, errors))
        throw Error(file + ": " + errors.message);
    closeWritten(std::move(handle), file);
}

StoredImage readJpeg(const std::string& file) {
    FilePointer handle = openFile(file, "rb");
    std::vector<unsigned char> codes;
    std::vector<char> comment;
    StoredImage image;
    JpegErrors errors{};
    if (!readJpegStream({handle.get(), &codes, &comment, &image.width, &image.height},
                        errors)) {
        throw Error(file + ": not a readable JPEG: " + errors.message);
    }
    image.channelNames = {"R", "G", "B"};
    image.values.resize(codes.size());
    for (size_t i = 0; i < codes.size(); ++i) image.values[i] = float(codes[i]) / 255.0f;
    if (!comment.empty())
        image.metadata.emplace_back("ImageDescription",
                                    std::string(comment.begin(), comment.end()));
    return image;
}

}  // namespace illum
