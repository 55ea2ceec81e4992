// libFuzzer target: bytes as scene text for illum::parseSceneText.
//
// Expected: a Scene, or an illum::SceneError / illum::Error. Anything else (another
// exception, a crash, UB, a leak, a hang, a huge allocation) is a finding.
//
// The scene is named <tmp>/scene.json inside a private temporary directory holding a
// few small meshes (tetra.obj, materials.obj + materials.mtl, tetra.obj.gz), so that
// relative "file" names resolve there. Inputs with a "file" string that contains a path
// separator ('/' or '\', after JSON unescaping) are skipped, so that no input reaches a
// file outside that directory; and so are scenes with very large spheres and
// checkerboards (see skipInput).

#include <zlib.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/core/error.h"
#include "engine/scene/scene_file.h"
#include "fuzz_support.h"

namespace {

// Inputs not run: any "file" member (the only key read as a path) anywhere in the JSON
// that is a string with a path separator; and scenes whose tessellated spheres and
// checkerboards would add up to more than kMaxFuzzTriangles (each run must stay well
// under -timeout; the large sizes themselves are tested in tests/limits/). Iterative,
// so that deeply nested input cannot overflow the fuzzer's own stack.
constexpr double kMaxFuzzTriangles = 1 << 20;

bool skipInput(const nlohmann::json& root) {
    double triangles = 0;
    // A size over the parser's limit is refused before anything is made: it costs
    // nothing.
    auto size = [](const nlohmann::json& json, double limit) {
        double x = json.is_number() ? std::abs(json.get<double>()) : 0.0;
        return x <= limit ? x : 0.0;
    };
    std::vector<const nlohmann::json*> stack{&root};
    while (!stack.empty()) {
        const nlohmann::json* json = stack.back();
        stack.pop_back();
        if (json->is_object()) {
            for (const auto& [key, value] : json->items()) {
                if (key == "file" && value.is_string() &&
                    value.get_ref<const std::string&>().find_first_of("/\\") !=
                        std::string::npos) {
                    return true;
                }
                if (key == "segments") triangles += size(value, 4096) * size(value, 4096);
                if (key == "divisions" && value.is_array() && value.size() == 2)
                    triangles += 2 * size(value[0], 1024) * size(value[1], 1024);
                stack.push_back(&value);
            }
        } else if (json->is_array()) {
            for (const auto& element : *json) stack.push_back(&element);
        }
    }
    return !(triangles <= kMaxFuzzTriangles);  // NaN-safe
}

// Small, fixed meshes the fuzzed scenes may name.
constexpr const char* kTetra =
    "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
constexpr const char* kMaterialsObj =
    "mtllib materials.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\n"
    "usemtl red\nf 1//1 2//1 3//1\nusemtl glass\nf 1 3 2\nusemtl nope\nf 1 2 3\n";
constexpr const char* kMaterialsMtl =
    "newmtl red\nKa 0.1 0 0\nKd 0.8 0 0\nKs 0.5 0.5 0.5\nNs 32\nillum 2\n"
    "newmtl glass\nKd 0 0 0\nKs 1 1 1\nNi 1.5\nd 0.2\nTf 0.9 0.9 0.9\nillum 4\n";
std::string scenePath;

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    const auto& dir = illum::fuzz::tempDir();
    illum::fuzz::writeFile(dir / "tetra.obj", kTetra);
    illum::fuzz::writeFile(dir / "materials.obj", kMaterialsObj);
    illum::fuzz::writeFile(dir / "materials.mtl", kMaterialsMtl);
    gzFile gz = gzopen((dir / "tetra.obj.gz").c_str(), "wb");
    if (!gz || gzputs(gz, kTetra) < 0 || gzclose(gz) != Z_OK) std::abort();
    scenePath = (dir / "scene.json").string();
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    std::string text(reinterpret_cast<const char*>(data), size);
    // Text that is not JSON fails in parseSceneText's own parse before any file is
    // named; JSON that names a path with a separator is not run.
    nlohmann::json json =
        nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
    if (!json.is_discarded() && skipInput(json)) return -1;  // not added to corpus
    try {
        illum::Scene scene = illum::parseSceneText(text, scenePath);
        (void)scene;
    } catch (const illum::Error&) {
        // SceneError (bad input) or Error: the documented outcome.
    }
    return 0;
}
