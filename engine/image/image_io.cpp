#include "engine/image/image_io.h"

#include <OpenImageIO/imageio.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <system_error>

#include "engine/core/error.h"

namespace illum {

namespace {

enum class FileKind { Quantized, QuantizedEightBitOnly, LinearFloat };

FileKind fileKind(const std::string& path) {
    std::string extension = std::filesystem::path(path).extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(), ::tolower);
    if (extension == ".png" || extension == ".tif" || extension == ".tiff")
        return FileKind::Quantized;
    if (extension == ".jpg" || extension == ".jpeg")
        return FileKind::QuantizedEightBitOnly;
    if (extension == ".exr") return FileKind::LinearFloat;
    throw Error(path + ": unknown output format '" + extension +
                "'; expected .png, .tif, .tiff, .jpg, .jpeg or .exr");
}

// A sibling of `path` with the same extension, so OIIO picks the same format.
std::filesystem::path temporarySibling(const std::string& path) {
    std::filesystem::path target(path);
    std::string name = ".";  // appended piecewise: GCC 12 warns falsely on "." + string
    name += target.stem().string();
    name += ".partial-" + std::to_string(::getpid());
    name += target.extension().string();
    return target.parent_path() / name;
}

// An OIIO message with the temporary's name replaced by the path the user gave.
std::string withShownPath(std::string message, const std::string& temporary,
                          const std::string& shownPath) {
    for (size_t at = message.find(temporary); at != std::string::npos;
         at = message.find(temporary, at + shownPath.size())) {
        message.replace(at, temporary.size(), shownPath);
    }
    return message.empty() ? "the image writer failed" : message;
}

// The finished temporary becomes `path`; a failure names `path`.
void renameInto(const std::filesystem::path& temporary, const std::string& path) {
    std::error_code error;
    std::filesystem::rename(temporary, path, error);
    if (error) throw Error("cannot rename into place: " + error.message());
}

template <typename T>
std::vector<T> quantize(const Image& image, float maxCode) {
    std::vector<T> codes;
    codes.reserve(image.pixels().size() * 3);
    for (const Color& pixel : image.pixels()) {
        for (int c = 0; c < 3; ++c) {
            codes.push_back(T(std::lround(linearToSrgb(pixel[c]) * maxCode)));
        }
    }
    return codes;
}

// Writes `image` to `path` (a temporary); errors name `shownPath`, the user's.
void writeFile(const std::filesystem::path& path, const std::string& shownPath,
               const Image& image, const WriteOptions& options, FileKind kind) {
    using OIIO::TypeDesc;
    TypeDesc type = kind == FileKind::LinearFloat  ? TypeDesc::FLOAT
                    : options.bitsPerChannel == 16 ? TypeDesc::UINT16
                                                   : TypeDesc::UINT8;
    OIIO::ImageSpec spec(image.width(), image.height(), 3, type);
    spec.attribute("oiio:ColorSpace", kind == FileKind::LinearFloat ? "Linear" : "sRGB");
    spec.attribute("Software", "illum");
    // Named attributes, and the same in ImageDescription for formats (TIFF) that keep
    // only the standard tags.
    std::string description;
    for (const auto& [key, value] : options.metadata) {
        spec.attribute(key, value);
        description += (description.empty() ? "" : "; ") + key + "=" + value;
    }
    if (!description.empty()) spec.attribute("ImageDescription", description);

    std::string name = path.string();
    auto output = OIIO::ImageOutput::create(name);
    if (!output) throw Error(withShownPath(OIIO::geterror(), name, shownPath));
    if (!output->open(name, spec))
        throw Error(withShownPath(output->geterror(), name, shownPath));
    bool written;
    if (type == TypeDesc::FLOAT) {
        written = output->write_image(TypeDesc::FLOAT, image.pixels().data());
    } else if (type == TypeDesc::UINT16) {
        written = output->write_image(type, quantize<uint16_t>(image, 65535.0f).data());
    } else {
        written = output->write_image(type, quantize<uint8_t>(image, 255.0f).data());
    }
    if (!written || !output->close()) {
        throw Error(withShownPath(output->geterror(), name, shownPath));
    }
}

}  // namespace

float linearToSrgb(float linear) {
    float v = std::clamp(linear, 0.0f, 1.0f);
    if (!(v == v)) v = 0.0f;  // NaN never reaches a file
    return v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f;
}

float srgbToLinear(float encoded) {
    float v = std::clamp(encoded, 0.0f, 1.0f);
    return v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f);
}

namespace {

template <typename Transfer>
Image mapChannels(const Image& image, Transfer transfer) {
    Image out(image.width(), image.height());
    for (int y = 0; y < image.height(); ++y) {
        for (int x = 0; x < image.width(); ++x) {
            const Color& c = image.at(x, y);
            out.at(x, y) = Color(transfer(c.r), transfer(c.g), transfer(c.b));
        }
    }
    return out;
}

}  // namespace

Image encodeSrgb(const Image& linear) { return mapChannels(linear, linearToSrgb); }
Image decodeSrgb(const Image& encoded) { return mapChannels(encoded, srgbToLinear); }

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
    if (bitsPerChannel != 8 && bitsPerChannel != 16)
        throw Error("--bit-depth: expected 8 or 16, got " +
                    std::to_string(bitsPerChannel));
    if (kind == FileKind::QuantizedEightBitOnly && bitsPerChannel != 8)
        throw Error(path + ": JPEG stores 8 bits per channel only");
}

void checkNamedChannelsPath(const std::string& path) {
    checkWritableFolder(path);
    if (fileKind(path) != FileKind::LinearFloat) {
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

void writeImage(const std::string& path, const Image& image,
                const WriteOptions& options) {
    checkOutputPath(path, options.bitsPerChannel);
    FileKind kind = fileKind(path);
    std::filesystem::path temporary = temporarySibling(path);
    try {
        writeFile(temporary, path, image, options, kind);
        renameInto(temporary, path);
    } catch (const std::exception& e) {
        std::error_code ignored;
        std::filesystem::remove(temporary, ignored);
        throw Error(std::string("writing ") + path + " failed: " + e.what());
    }
}

void writeNamedChannels(const std::string& path, int width, int height,
                        const std::vector<std::string>& names,
                        const std::vector<float>& values, const ImageMetadata& metadata) {
    checkNamedChannelsPath(path);
    std::filesystem::path temporary = temporarySibling(path);
    try {
        OIIO::ImageSpec spec(width, height, int(names.size()), OIIO::TypeDesc::FLOAT);
        spec.channelnames = names;
        for (const auto& [key, value] : metadata) spec.attribute(key, value);
        std::string name = temporary.string();
        auto output = OIIO::ImageOutput::create(name);
        if (!output || !output->open(name, spec) ||
            !output->write_image(OIIO::TypeDesc::FLOAT, values.data()) ||
            !output->close()) {
            throw Error(withShownPath(output ? output->geterror() : OIIO::geterror(),
                                      name, path));
        }
        renameInto(temporary, path);
    } catch (const std::exception& e) {
        std::error_code ignored;
        std::filesystem::remove(temporary, ignored);
        throw Error(std::string("writing ") + path + " failed: " + e.what());
    }
}

Image readImage(const std::string& path) {
    auto input = OIIO::ImageInput::open(path);
    if (!input) throw Error(path + ": cannot read image: " + OIIO::geterror());
    const OIIO::ImageSpec& spec = input->spec();
    std::vector<float> values(size_t(spec.width) * spec.height * spec.nchannels);
    if (!input->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, values.data()))
        throw Error(path + ": " + input->geterror());
    Image image(spec.width, spec.height);
    for (int y = 0; y < spec.height; ++y) {
        for (int x = 0; x < spec.width; ++x) {
            const float* p = &values[(size_t(y) * spec.width + x) * spec.nchannels];
            for (int c = 0; c < 3; ++c)
                image.at(x, y)[c] = p[std::min(c, spec.nchannels - 1)];
        }
    }
    return image;
}

std::vector<std::string> readChannelNames(const std::string& path) {
    auto input = OIIO::ImageInput::open(path);
    if (!input) throw Error(path + ": cannot read image: " + OIIO::geterror());
    return input->spec().channelnames;
}

ImageMetadata readImageMetadata(const std::string& path) {
    auto input = OIIO::ImageInput::open(path);
    if (!input) throw Error(path + ": cannot read image: " + OIIO::geterror());
    ImageMetadata metadata;
    for (const OIIO::ParamValue& param : input->spec().extra_attribs) {
        metadata.emplace_back(param.name().string(), param.get_string());
    }
    return metadata;
}

}  // namespace illum
