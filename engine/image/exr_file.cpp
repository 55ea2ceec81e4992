// OpenEXR scanline files through the OpenEXR library's C++ interface.

#include <Imath/half.h>
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfStringAttribute.h>
#include <OpenEXR/ImfThreading.h>

#include <algorithm>
#include <cstdint>
#include <exception>
#include <fstream>
#include <thread>

#include "engine/core/error.h"
#include "engine/image/image_files.h"

namespace illum {

namespace {

Imf::Compression exrCompression(ExrCompression compression) {
    switch (compression) {
        case ExrCompression::None:
            return Imf::NO_COMPRESSION;
        case ExrCompression::Rle:
            return Imf::RLE_COMPRESSION;
        case ExrCompression::Zips:
            return Imf::ZIPS_COMPRESSION;
        case ExrCompression::Zip:
            return Imf::ZIP_COMPRESSION;
        case ExrCompression::Piz:
            return Imf::PIZ_COMPRESSION;
        case ExrCompression::Dwaa:
            return Imf::DWAA_COMPRESSION;
        case ExrCompression::Dwab:
            return Imf::DWAB_COMPRESSION;
    }
    return Imf::NO_COMPRESSION;
}

// The process-wide pool OpenEXR compresses with; resized only when asked for another
// size, since making it starts threads.
void useExrThreads(int threads) {
    if (threads <= 0) threads = int(std::max(1u, std::thread::hardware_concurrency()));
    if (Imf::globalThreadCount() != threads) Imf::setGlobalThreadCount(threads);
}

// A finite half: magnitudes beyond half's largest (65504) become it, NaN becomes 0.
Imath::half toHalf(float value) {
    if (!(value == value)) return Imath::half(0.0f);
    return Imath::half(std::clamp(value, -65504.0f, 65504.0f));
}

// The header's attribute sizes against the file's own size. OpenEXR 3.1 allocates what
// an attribute says it holds before reading it, so a header that claims a 2 GB string
// in a file of 1 KB would otherwise cost 2 GB. Returns "" when each attribute fits.
std::string exrHeaderProblem(const std::string& file) {
    std::ifstream in(file, std::ios::binary | std::ios::ate);
    if (!in) return "cannot be opened";
    const long long fileSize = (long long)in.tellg();
    in.seekg(0);
    char start[8];
    if (!in.read(start, 8)) return "ends before its header";
    const uint32_t version =
        uint32_t(uint8_t(start[4])) | uint32_t(uint8_t(start[5])) << 8 |
        uint32_t(uint8_t(start[6])) << 16 | uint32_t(uint8_t(start[7])) << 24;
    const bool multipart = (version & 0x1000u) != 0;
    auto readName = [&](std::string& name) {
        name.clear();
        for (char c; in.get(c);) {
            if (c == '\0') return true;
            if (name.size() >= 255) return false;
            name.push_back(c);
        }
        return false;
    };
    for (int part = 0;; ++part) {
        int attributes = 0;
        for (std::string name, type;; ++attributes) {
            if (!readName(name))
                return "has a header attribute name past 255 bytes or the file's end";
            if (name.empty()) break;
            if (!readName(type))
                return "header attribute '" + name + "' has no type name";
            unsigned char size[4];
            if (!in.read(reinterpret_cast<char*>(size), 4))
                return "header attribute '" + name + "' has no size";
            const long long bytes =
                (long long)(int32_t(uint32_t(size[0]) | uint32_t(size[1]) << 8 |
                                    uint32_t(size[2]) << 16 | uint32_t(size[3]) << 24));
            const long long left = fileSize - (long long)in.tellg();
            if (bytes < 0 || bytes > left)
                return "header attribute '" + name + "' claims " + std::to_string(bytes) +
                       " bytes, with " + std::to_string(left) + " left in the file";
            in.seekg(bytes, std::ios::cur);
        }
        // A multi-part file's headers end with an empty one.
        if (!multipart || attributes == 0) return "";
    }
}

}  // namespace

void writeExr(const std::string& file, const FloatChannels& channels,
              const ImageMetadata& metadata, const ExrSettings& settings) {
    try {
        Imf::Header header(channels.width, channels.height);
        header.compression() = exrCompression(settings.compression);
        for (const auto& [key, value] : metadata)
            header.insert(key, Imf::StringAttribute(value));
        header.insert("software", Imf::StringAttribute("illum"));
        Imf::PixelType type = settings.half ? Imf::HALF : Imf::FLOAT;
        size_t count = channels.names.size();
        size_t values = size_t(channels.width) * size_t(channels.height) * count;
        std::vector<Imath::half> halves;
        if (settings.half) {
            halves.resize(values);
            for (size_t i = 0; i < values; ++i) halves[i] = toHalf(channels.values[i]);
        }
        Imf::FrameBuffer frame;
        size_t valueBytes = settings.half ? sizeof(Imath::half) : sizeof(float);
        char* base = settings.half
                         ? reinterpret_cast<char*>(halves.data())
                         : reinterpret_cast<char*>(const_cast<float*>(channels.values));
        for (size_t c = 0; c < count; ++c) {
            header.channels().insert(channels.names[c], Imf::Channel(type));
            frame.insert(channels.names[c],
                         Imf::Slice(type, base + c * valueBytes, count * valueBytes,
                                    count * valueBytes * size_t(channels.width)));
        }
        useExrThreads(settings.threads);
        Imf::OutputFile output(file.c_str(), header);
        output.setFrameBuffer(frame);
        output.writePixels(channels.height);
    } catch (const std::exception& e) {
        throw Error(file + ": " + e.what());
    }
}

StoredImage readExr(const std::string& file) {
    if (std::string problem = exrHeaderProblem(file); !problem.empty())
        throw Error(file + ": not a readable OpenEXR file: " + problem);
    try {
        Imf::InputFile input(file.c_str());
        const Imf::Header& header = input.header();
        Imath::Box2i window = header.dataWindow();
        StoredImage image;
        long long width = (long long)window.max.x - window.min.x + 1;
        long long height = (long long)window.max.y - window.min.y + 1;
        long long channels = 0;
        for (auto channel = header.channels().begin(); channel != header.channels().end();
             ++channel) {
            ++channels;
        }
        if (std::string problem = imageSizeProblem(width, height, channels);
            !problem.empty())
            throw Error(problem);
        image.width = int(width);
        image.height = int(height);
        for (auto channel = header.channels().begin(); channel != header.channels().end();
             ++channel) {
            image.channelNames.emplace_back(channel.name());
        }
        size_t count = image.channelNames.size();
        image.values.resize(size_t(image.width) * size_t(image.height) * count);
        Imf::FrameBuffer frame;
        size_t xStride = count * sizeof(float), yStride = xStride * size_t(image.width);
        // The slice's origin is pixel (0, 0), outside the buffer when the window is not.
        char* origin = reinterpret_cast<char*>(image.values.data()) -
                       ptrdiff_t(window.min.x) * ptrdiff_t(xStride) -
                       ptrdiff_t(window.min.y) * ptrdiff_t(yStride);
        for (size_t c = 0; c < count; ++c) {
            frame.insert(
                image.channelNames[c],
                Imf::Slice(Imf::FLOAT, origin + c * sizeof(float), xStride, yStride));
        }
        input.setFrameBuffer(frame);
        input.readPixels(window.min.y, window.max.y);
        for (auto attribute = header.begin(); attribute != header.end(); ++attribute) {
            if (const auto* text =
                    dynamic_cast<const Imf::StringAttribute*>(&attribute.attribute())) {
                image.metadata.emplace_back(attribute.name(), text->value());
            }
        }
        return image;
    } catch (const std::exception& e) {
        throw Error(file + ": not a readable OpenEXR file: " + e.what());
    }
}

}  // namespace illum
