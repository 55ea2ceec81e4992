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
#include <exception>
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
