// Textures of our own for a model whose MTL names images it does not ship (the shared
// models come without theirs): every map an MTL names, written as a procedural image of
// the name's format under OUT, with the OBJ and MTL linked beside them, so that the
// textured model renders as its authors laid it out.
//
//   illum_make_textures MODEL.obj OUT [--size N]
//
// Colour maps (map_Kd, map_Ka, map_Ks, map_Ke) are bricks whose hue comes from the map's
// name; height maps (bump, map_Bump, map_bump, disp) the same bricks' mortar as grey; the
// others mid grey. The same arguments give the same bytes.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "bench/figure_support.h"
#include "engine/core/error.h"
#include "engine/image/image.h"
#include "engine/image/image_io.h"

namespace illum {
namespace {

namespace fs = std::filesystem;

enum class MapKind { Colour, Height, Data };

uint32_t hashOf(const std::string& text) {
    uint32_t hash = 2166136261u;  // FNV-1a
    for (unsigned char c : text) hash = (hash ^ c) * 16777619u;
    return hash;
}

// A well-mixed unit number from `bits` (the murmur3 finalizer).
float unitOf(uint32_t bits) {
    bits ^= bits >> 16;
    bits *= 0x85ebca6bu;
    bits ^= bits >> 13;
    bits *= 0xc2b2ae35u;
    bits ^= bits >> 16;
    return float(bits & 0xffffu) / 65535.0f;
}

// Bricks of 8 x 16 per image side, rows offset by half a brick; mortar 1/16 of a brick.
Image brickImage(const std::string& name, MapKind kind, int size) {
    Image image(size, size);
    uint32_t hash = hashOf(name);
    Color base(0.25f + 0.5f * unitOf(hash), 0.25f + 0.5f * unitOf(hash >> 8),
               0.25f + 0.5f * unitOf(hash >> 16));
    const float rows = 16.0f, columns = 8.0f;
    for (int y = 0; y < size; ++y) {
        for (int x = 0; x < size; ++x) {
            float v = (float(y) + 0.5f) / float(size) * rows;
            int row = int(v);
            float u = (float(x) + 0.5f) / float(size) * columns + 0.5f * float(row % 2);
            int column = int(u);
            float fu = u - float(column), fv = v - float(row);
            bool mortar = fu < 0.0625f || fv < 0.125f;
            float variation = unitOf(hash ^ uint32_t(row * 7919 + column * 104729));
            // Grain, one texel wide: what a filter has to average away at a distance.
            float grain = unitOf(hash + uint32_t(y * size + x)) - 0.5f;
            Color value;
            if (kind == MapKind::Height) {
                value = Color(mortar ? 0.0f : 0.6f + 0.3f * variation + 0.1f * grain);
            } else if (kind == MapKind::Colour) {
                value = mortar ? Color(0.55f + 0.1f * grain)
                               : base * (0.4f + 0.9f * variation + 0.3f * grain);
            } else {
                value = Color(0.5f);
            }
            image.at(x, y) = value;
        }
    }
    return image;
}

MapKind kindOf(const std::string& key) {
    if (key == "map_Kd" || key == "map_Ka" || key == "map_Ks" || key == "map_Ke")
        return MapKind::Colour;
    if (key == "bump" || key == "map_Bump" || key == "map_bump" || key == "disp")
        return MapKind::Height;
    return MapKind::Data;
}

// The maps an MTL names, by file name (the last word of the line: options come first).
std::map<std::string, MapKind> mapsOf(const fs::path& mtl) {
    std::ifstream in(mtl);
    if (!in) throw Error(mtl.string() + ": cannot be read");
    std::map<std::string, MapKind> maps;
    std::string line;
    while (std::getline(in, line)) {
        std::istringstream words(line);
        std::string key, word, last;
        words >> key;
        if (!(key.starts_with("map_") || key == "bump" || key == "disp" || key == "norm"))
            continue;
        while (words >> word) last = word;
        if (last.empty()) continue;
        std::replace(last.begin(), last.end(), '\\', '/');
        maps.emplace(last, kindOf(key));
    }
    return maps;
}

// The MTL files an OBJ names with mtllib.
std::vector<fs::path> mtlsOf(const fs::path& obj) {
    std::ifstream in(obj);
    if (!in) throw Error(obj.string() + ": cannot be read");
    std::vector<fs::path> mtls;
    std::string line;
    while (std::getline(in, line)) {
        if (!line.starts_with("mtllib")) continue;
        std::istringstream words(line.substr(6));
        std::string name;
        while (words >> name) mtls.push_back(obj.parent_path() / name);
    }
    return mtls;
}

void link(const fs::path& target, const fs::path& at) {
    std::error_code ignored;
    fs::remove(at, ignored);
    fs::create_symlink(fs::absolute(target), at);
}

int run(int argc, char** argv) {
    if (argc < 3) {
        std::fprintf(stderr, "usage: illum_make_textures MODEL.obj OUT [--size N]\n");
        return 1;
    }
    fs::path obj = argv[1], out = argv[2];
    int size = 512;
    for (int i = 3; i + 1 < argc; ++i)
        if (std::strcmp(argv[i], "--size") == 0)
            size = std::clamp(std::atoi(argv[i + 1]), 8, 8192);
    fs::create_directories(out);
    link(obj, out / obj.filename());
    int written = 0;
    for (const fs::path& mtl : mtlsOf(obj)) {
        link(mtl, out / mtl.filename());
        for (const auto& [name, kind] : mapsOf(mtl)) {
            fs::path path = out / name;
            std::string extension = path.extension().string();
            std::transform(extension.begin(), extension.end(), extension.begin(),
                           [](unsigned char c) { return char(std::tolower(c)); });
            // The writers pick the format by a lower-case extension; the MTL's name
            // stays.
            fs::path writtenAs = path;
            writtenAs.replace_extension(extension);
            fs::create_directories(path.parent_path());
            WriteOptions options;
            writeImage(writtenAs.string(), brickImage(name, kind, size), options);
            if (writtenAs != path) fs::rename(writtenAs, path);
            ++written;
        }
    }
    std::printf("%d textures of %d x %d in %s\n", written, size, size, out.c_str());
    return 0;
}

}  // namespace
}  // namespace illum

int main(int argc, char** argv) {
    return illum::bench::runMain("illum_make_textures", illum::run, argc, argv);
}
