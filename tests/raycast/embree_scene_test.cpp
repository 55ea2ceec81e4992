// EmbreeScene's memory accounting and BVH layouts.

#include "engine/raycast/embree_scene.h"

#include <gtest/gtest.h>

#include <cstring>

#include "engine/raycast/render_raycast.h"
#include "engine/scene/scene_file.h"
#include "tests/test_support.h"

namespace illum {
namespace {

Scene bunnyScene(BvhLayout layout) {
    Scene scene = parseSceneFile(testing::sourcePath("scenes/bunny.json"));
    scene.camera.width = 96;
    scene.camera.height = 72;
    scene.settings.samplesPerPixel = 1;
    scene.settings.bvh = layout;
    return scene;
}

TEST(EmbreeScene, CountsWhatEmbreeAndTheRecordsHold) {
    Scene scene = bunnyScene(BvhLayout::Fast);
    EmbreeScene embree(scene);
    size_t triangles = scene.triangleCount();
    EXPECT_EQ(embree.recordBytes(),
              triangles * (sizeof(TriangleRecord) + sizeof(TriangleEdges)));
    // At least the vertex buffer Embree was given and a node per 4 triangles; at most
    // what docs/performance.md would call absurd.
    size_t vertices = 0;
    for (const TriangleMesh& mesh : scene.meshes) vertices += mesh.positions.size();
    EXPECT_GT(embree.embreeBytes(), vertices * 12 + triangles / 4 * 64);
    EXPECT_LT(embree.embreeBytes(), triangles * 400);
    EXPECT_GE(embree.peakEmbreeBytes(), embree.embreeBytes());
}

// The compact layout holds less and finds the same hits: the same bytes.
TEST(EmbreeScene, CompactLayoutIsSmallerAndRendersTheSameImage) {
    Scene fast = bunnyScene(BvhLayout::Fast), compact = bunnyScene(BvhLayout::Compact);
    EmbreeScene fastBvh(fast), compactBvh(compact);
    EXPECT_LT(compactBvh.embreeBytes(), fastBvh.embreeBytes());
    Image a = renderRaycast(fast, fastBvh).image,
          b = renderRaycast(compact, compactBvh).image;
    ASSERT_EQ(a.pixels().size(), b.pixels().size());
    EXPECT_EQ(std::memcmp(a.pixels().data(), b.pixels().data(),
                          a.pixels().size() * sizeof(Color)),
              0);
}

}  // namespace
}  // namespace illum
