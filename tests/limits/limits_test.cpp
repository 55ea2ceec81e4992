// The size limits of scene input (docs/scene-format.md, "Limits"): each request for an
// absurd amount of memory is refused with a SceneError naming the limit, before anything
// of that size is allocated or read. The 100 GB meshes are sparse files (no disk used).

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "engine/core/error.h"
#include "engine/math/types.h"
#include "engine/scene/material.h"
#include "engine/scene/scene.h"
#include "engine/scene/scene_file.h"

namespace illum {
namespace {

namespace fs = std::filesystem;

constexpr uintmax_t k100GB = uintmax_t(100) * 1000 * 1000 * 1000;

// A private directory under the system temporary directory, removed at the end.
class TempDir {
  public:
    TempDir() {
        std::string pattern =
            (fs::temp_directory_path() / "illum-limits-XXXXXX").string();
        if (!mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp failed");
        path_ = pattern;
    }
    ~TempDir() {
        std::error_code ignored;
        fs::remove_all(path_, ignored);
    }
    const fs::path& path() const { return path_; }

  private:
    fs::path path_;
};

// A file of `size` bytes that holds only `head` (the rest is a hole: no disk used).
fs::path sparseFile(const fs::path& path, const std::string& head, uintmax_t size) {
    { std::ofstream(path, std::ios::binary) << head; }
    fs::resize_file(path, size);
    return path;
}

SceneError sceneError(const std::string& text, const std::string& path = "limits.json") {
    try {
        parseSceneText(text, path);
    } catch (const SceneError& error) {
        return error;
    }
    ADD_FAILURE() << "no SceneError for: " << text;
    return SceneError("", "", "");
}

std::string withObject(const std::string& object) {
    return R"({"camera": {"eye": [0, 1, 5], "lookAt": [0, 0, 0]},
               "materials": {"a": {}, "b": {"diffuse": 0.1}},
               "objects": [)" +
           object + "]}";
}

TEST(Limits, AMillionByAMillionImageIsRefused) {
    SceneError error = sceneError(R"({"camera": {"eye": [0, 1, 5], "lookAt": [0, 0, 0],
                                      "width": 1000000, "height": 1000000}})");
    EXPECT_EQ(error.key(), "camera.width");
    EXPECT_EQ(error.message(), "expected an integer in 1..16384, got 1000000");
}

TEST(Limits, ImagesOverTheLimitInPixelsAreRefused) {
    SceneError error = sceneError(R"({"camera": {"eye": [0, 1, 5], "lookAt": [0, 0, 0],
                                      "width": 16384, "height": 4097}})");
    EXPECT_EQ(error.key(), "camera");
    EXPECT_NE(error.message().find("width * height must be at most 67108864"),
              std::string::npos)
        << error.message();
}

TEST(Limits, ABillionSegmentSphereIsRefused) {
    SceneError error =
        sceneError(withObject(R"({"type": "tessellatedSphere", "segments": 1e9})"));
    EXPECT_EQ(error.key(), "objects[0].segments");
    EXPECT_EQ(error.message().rfind("expected an integer in 3..4096", 0), 0u)
        << error.message();
}

TEST(Limits, HugeCheckerboardDivisionsAreRefused) {
    for (const char* divisions : {"[1e9, 1e9]", "[1025, 1]", "[1, 1e300]"}) {
        SceneError error = sceneError(withObject(
            std::string(
                R"({"type": "checkerboard", "materials": ["a", "b"], "divisions": )") +
            divisions + "}"));
        EXPECT_EQ(error.key(), "objects[0].divisions") << divisions;
        EXPECT_EQ(error.message().rfind("expected [nx, nz] of integers in 1..1024", 0),
                  0u)
            << error.message();
    }
}

TEST(Limits, TheLargestCheckerboardLoads) {
    Scene scene =
        parseSceneText(withObject(R"({"type": "checkerboard", "materials": ["a", "b"],
                       "divisions": [1024, 1024]})"),
                       "limits.json");
    EXPECT_EQ(scene.triangleCount(), 2u * 1024 * 1024);
}

// 16 checkerboards of 1024 x 1024 cells are 2^25 triangles, the scene's limit; one
// more object is refused before it is made. (One parse: it builds 2^25 triangles, slow
// under ASan.)
// The mesh file's size is checked before it is read: a 100 GB OBJ costs nothing.
TEST(Limits, A100GBMeshIsRefusedByItsFileSize) {
    TempDir dir;
    for (const char* name : {"huge.obj", "huge.obj.gz"}) {
        fs::path mesh = sparseFile(dir.path() / name, "v 0 0 0\n", k100GB);
        Scene scene;
        scene.materials.push_back(Material{"default"});
        try {
            loadObjMesh(mesh.string(), Mat4(1.0f), "objects[0]", scene);
            ADD_FAILURE() << name << " was loaded";
        } catch (const SceneError& error) {
            EXPECT_EQ(error.key(), "objects[0].file");
            EXPECT_EQ(error.message(),
                      "mesh file is 100000000000 bytes; the limit is 2 GiB");
        }
        EXPECT_TRUE(scene.meshes.empty());
    }
}

TEST(Limits, A100GBMeshNamedByASceneIsRefused) {
    TempDir dir;
    sparseFile(dir.path() / "huge.obj", "v 0 0 0\n", k100GB);
    SceneError error = sceneError(withObject(R"({"type": "mesh", "file": "huge.obj"})"),
                                  (dir.path() / "limits.json").string());
    EXPECT_EQ(error.key(), "objects[0].file");
    EXPECT_EQ(error.message(), "mesh file is 100000000000 bytes; the limit is 2 GiB");
}

TEST(Limits, AMeshOneByteOverTwoGiBIsRefused) {
    TempDir dir;
    fs::path mesh =
        sparseFile(dir.path() / "over.obj", "v 0 0 0\n", (uintmax_t(2) << 30) + 1);
    Scene scene;
    try {
        loadObjMesh(mesh.string(), Mat4(1.0f), "objects[0]", scene);
        ADD_FAILURE() << "a mesh of 2 GiB + 1 byte was loaded";
    } catch (const SceneError& error) {
        EXPECT_EQ(error.message(), "mesh file is 2147483649 bytes; the limit is 2 GiB");
    }
}

}  // namespace
}  // namespace illum
