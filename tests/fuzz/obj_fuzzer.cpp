// libFuzzer target: bytes as a Wavefront OBJ (and MTL) for illum::loadObjMesh.
//
// The input is split at the first line "#--mtl--": what comes before is written to
// <tmp>/fuzz.obj (or <tmp>/fuzz.obj.gz when it starts with the gzip magic 1f 8b), what
// comes after to <tmp>/fuzz.mtl, which the OBJ names with "mtllib fuzz.mtl". <tmp> is a
// private temporary directory. Inputs whose mtllib lines contain a path separator are
// skipped, so that no input reads a file outside that directory.
//
// Expected: a mesh, or an illum::SceneError / illum::Error. Anything else (another
// exception, a crash, UB, a leak, a hang, a huge allocation) is a finding.

#include <zlib.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "engine/core/error.h"
#include "engine/scene/material.h"
#include "engine/scene/scene.h"
#include "engine/scene/scene_file.h"
#include "fuzz_support.h"

namespace {

constexpr std::string_view kSeparator = "#--mtl--\n";

// True if a line of `text` starting with "mtllib" names a path with a separator.
bool mtllibLeavesTheDirectory(std::string_view text) {
    size_t start = 0;
    while (start < text.size()) {
        size_t end = text.find_first_of("\r\n", start);
        if (end == std::string_view::npos) end = text.size();
        std::string_view line = text.substr(start, end - start);
        size_t first = line.find_first_not_of(" \t");
        if (first != std::string_view::npos && line.substr(first).starts_with("mtllib") &&
            line.find_first_of("/\\") != std::string_view::npos) {
            return true;
        }
        start = end + 1;
    }
    return false;
}

// The decompressed text of a .gz file, up to about `limit` bytes (as far as it can be
// read when it is damaged).
std::string gunzipPrefix(const std::string& path, size_t limit) {
    std::string text;
    gzFile file = gzopen(path.c_str(), "rb");
    if (!file) return text;
    char chunk[4096];
    int count;
    while (text.size() < limit && (count = gzread(file, chunk, sizeof chunk)) > 0)
        text.append(chunk, size_t(count));
    gzclose(file);
    return text;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    std::string_view bytes(reinterpret_cast<const char*>(data), size);
    std::string_view obj = bytes, mtl;
    if (size_t at = bytes.find(kSeparator); at != std::string_view::npos) {
        obj = bytes.substr(0, at);
        mtl = bytes.substr(at + kSeparator.size());
    }
    const auto& dir = illum::fuzz::tempDir();
    const bool gzip = obj.size() >= 2 && obj[0] == '\x1f' && obj[1] == '\x8b';
    const std::string objPath = (dir / (gzip ? "fuzz.obj.gz" : "fuzz.obj")).string();
    illum::fuzz::writeFile(objPath, obj);
    illum::fuzz::writeFile(dir / "fuzz.mtl", mtl);
    if (gzip) {
        // Stop after 64 MiB of output: the loader reads it all (its limit is 2 GiB), and
        // a check cut short there skips the input rather than let it through unchecked.
        const size_t limit = size_t(64) << 20;
        std::string text = gunzipPrefix(objPath, limit);
        if (text.size() >= limit || mtllibLeavesTheDirectory(text)) return -1;
    } else if (mtllibLeavesTheDirectory(obj)) {
        return -1;
    }

    illum::Scene scene;
    scene.materials.push_back(illum::Material{"default"});
    try {
        illum::loadObjMesh(objPath, illum::Mat4(1.0f), "objects[0]", scene);
    } catch (const illum::Error&) {
        // SceneError (bad input) or Error: the documented outcome.
    }
    return 0;
}
