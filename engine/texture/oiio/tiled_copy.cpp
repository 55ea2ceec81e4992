#include "engine/texture/oiio/tiled_copy.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <filesystem>
#include <memory>
#include <vector>

#include "engine/texture/oiio/memory_input.h"

namespace illum {

std::string writeTiledCopy(const std::string& bytes, const std::string& name, bool srgb,
                           float (*srgbToLinear)(float), const std::string& stem,
                           int tile, std::string& path) {
    OIIO::Filesystem::IOMemReader proxy(const_cast<char*>(bytes.data()), bytes.size());
    OIIO::ImageSpec config = memoryInputConfig(&proxy, srgb, srgbToLinear);
    std::unique_ptr<OIIO::ImageInput> in(createMemoryInput());
    OIIO::ImageSpec spec;
    if (!in->open(name, spec, config)) return in->geterror();
    const OIIO::TypeDesc type = spec.format;  // as read: codes, or decoded halves
    const bool integer = !type.is_floating_point();
    auto out = OIIO::ImageOutput::create(integer ? "tiff" : "openexr");
    if (!out) return "no " + std::string(integer ? "TIFF" : "OpenEXR") + " writer";
    path = stem + (integer ? ".tif" : ".exr");
    OIIO::ImageSpec tiled(spec.width, spec.height, spec.nchannels, type);
    tiled.channelnames = spec.channelnames;
    tiled.alpha_channel = spec.alpha_channel;
    tiled.tile_width = tiled.tile_height = tile;
    tiled.attribute("compression", "zip");
    std::string problem;
    if (!out->open(path, tiled)) {
        problem = out->geterror() + " ";  // never empty: the file may be part written
    } else {
        const size_t row = size_t(spec.width) * size_t(spec.nchannels) * type.size();
        std::vector<unsigned char> band(row * size_t(tile));
        for (int y = 0; y < spec.height && problem.empty(); y += tile) {
            const int end = std::min(y + tile, spec.height);
            if (!in->read_scanlines(0, 0, y, end, 0, 0, spec.nchannels, type,
                                    band.data())) {
                problem = in->geterror() + " ";
            } else if (!out->write_tiles(0, spec.width, y, end, 0, 1, type,
                                         band.data())) {
                problem = out->geterror() + " ";
            }
        }
        if (!out->close() && problem.empty()) problem = out->geterror() + " ";
    }
    in->close();
    if (!problem.empty()) {
        std::error_code ignored;
        std::filesystem::remove(path, ignored);
    }
    return problem;
}

}  // namespace illum
