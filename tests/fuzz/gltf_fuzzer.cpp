// libFuzzer target: bytes as a glTF 2.0 file for illum::parseGltfScene.
//
// Input that starts with the GLB magic "glTF" is read as model.glb, any other as
// model.gltf; beside it, a fixed model.bin (kModelBin: a quad's positions, normals and
// uint16 indices, as tests/tools/make_gltf.py's MODEL_BIN) that a .gltf may name. Both
// are given through a SceneFiles built from a map (scene_files.h), so no input reads the
// file system: any other file is "no such file". The seed corpus (tests/fuzz/corpus/gltf)
// is make_gltf.py's good and bad test files, with their buffers as data URIs.
//
// Expected: a Scene, or an illum::SceneError / illum::Error. Anything else (another
// exception, a crash, UB, a leak, a hang, a huge allocation) is a finding.

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <map>
#include <string>

#include "engine/core/error.h"
#include "engine/scene/gltf_file.h"
#include "engine/scene/scene_files.h"

namespace {

// The bytes of little-endian float32s and uint16s, appended.
void appendFloats(std::string& bytes, std::initializer_list<float> values) {
    for (float value : values) {
        uint32_t bits;
        std::memcpy(&bits, &value, sizeof bits);
        for (int i = 0; i < 4; ++i) bytes.push_back(char((bits >> (8 * i)) & 0xff));
    }
}

void appendUint16s(std::string& bytes, std::initializer_list<uint16_t> values) {
    for (uint16_t value : values) {
        bytes.push_back(char(value & 0xff));
        bytes.push_back(char(value >> 8));
    }
}

// The unit quad facing +z: 4 positions (bytes 0..47), 4 normals (48..95), 6 indices
// (96..107).
std::string modelBin() {
    std::string bytes;
    appendFloats(bytes, {-0.5f, -0.5f, 0, 0.5f, -0.5f, 0, 0.5f, 0.5f, 0, -0.5f, 0.5f, 0});
    appendFloats(bytes, {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1});
    appendUint16s(bytes, {0, 1, 2, 0, 2, 3});
    return bytes;
}

const std::string kModelBin = modelBin();

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    std::string bytes(reinterpret_cast<const char*>(data), size);
    const bool glb = bytes.compare(0, 4, "glTF") == 0;
    const std::string path = glb ? "model.glb" : "model.gltf";
    std::map<std::string, std::string> files{{path, bytes}, {"model.bin", kModelBin}};
    try {
        illum::Scene scene = illum::parseGltfScene(path, illum::SceneFiles(files));
        (void)scene;
    } catch (const illum::Error&) {
        // SceneError (bad input) or Error: the documented outcome.
    }
    return 0;
}
