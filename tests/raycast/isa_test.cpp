// Renders under each instruction set this CPU has (core/isa.h): Embree's device follows
// activeIsa(), 16-ray packets work on devices without native 16-wide kernels, and the
// vectorized ray and shading-point loops give the same bits in every variant.

#include "engine/core/isa.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "engine/raycast/detail/embree_scene_impl.h"
#include "engine/raycast/detail/packet_surface.h"
#include "engine/raycast/embree_scene.h"
#include "engine/raycast/render_raycast.h"
#include "engine/scene/camera.h"
#include "engine/scene/scene_file.h"
#include "tests/test_support.h"

namespace illum {
namespace {

Scene smallScene(const char* name, int width) {
    Scene scene = parseSceneFile(testing::sourcePath(std::string("scenes/") + name));
    scene.camera.height = std::max(1, scene.camera.height * width / scene.camera.width);
    scene.camera.width = width;
    return scene;
}

bool finite(const Image& image) {
    for (int y = 0; y < image.height(); ++y) {
        for (int x = 0; x < image.width(); ++x) {
            Color c = image.at(x, y);
            if (!std::isfinite(c.r) || !std::isfinite(c.g) || !std::isfinite(c.b))
                return false;
        }
    }
    return true;
}

TEST(IsaRender, EveryInstructionSetRendersFiniteImages) {
    testing::ActiveIsa restore;
    for (Isa isa : testing::supportedIsas()) {
        setIsa(isa);
        for (const char* file : {"default.json", "glass-sphere-fog.json",
                                 "default-shadows.json", "strip-soft-shadow.json"}) {
            Scene scene = smallScene(file, 61);  // edge tiles: lanes outside the image
            EmbreeScene embree(scene);
            EXPECT_EQ(embree.isa(), isa);
            RenderResult result = renderRaycast(scene, embree);
            EXPECT_EQ(result.stats.nonFinitePixels, 0u) << file << " " << name(isa);
            EXPECT_TRUE(finite(result.image)) << file << " " << name(isa);
            EXPECT_GT(result.stats.primaryRays, 0u);
        }
    }
}

// A device without native 16-wide packets (avx2, sse4.2) traces rtcIntersect16 through
// Embree's ray streams, which ignore `valid`: invalid lanes must still come back
// untouched, with no hit.
TEST(IsaRender, InvalidLanesOfAPacketAreNotTracedOnAnyDevice) {
    testing::ActiveIsa restore;
    Scene scene = smallScene("default.json", 64);
    Camera camera(scene.camera, scene.camera.width, scene.camera.height);
    for (Isa isa : testing::supportedIsas()) {
        setIsa(isa);
        EmbreeScene embree(scene);
        // The block at the image's centre, every ray a hit, half the lanes invalid.
        PrimaryPacket packet;
        alignas(64) int valid[16];
        int cx = scene.camera.width / 2, cy = scene.camera.height / 2;
        setPrimaryRays(camera, cx, cy, cx + 4, cy + 4, 0, SampleGrid{}, packet, valid);
        for (int lane = 0; lane < 16; lane += 2) valid[lane] = 0;
        intersectPacket(embree.impl().seen(), valid, packet);
        for (int lane = 0; lane < 16; ++lane) {
            if (valid[lane]) {
                EXPECT_NE(packet.hits.geometryId[lane], kNoGeometry) << lane;
            } else {
                EXPECT_EQ(packet.hits.geometryId[lane], kNoGeometry)
                    << name(isa) << " lane " << lane << " was traced";
            }
        }
    }
}

// Embree decides what a ray hits; its t, u, v and Ng are recomputed by illum's own
// arithmetic (trace.h's recomputeHit) and must agree with Embree's to rounding: t and
// the barycentrics to 1e-4, Ng the same direction (its sign says entering or leaving).
TEST(IsaRender, RecomputedHitsAgreeWithEmbreesOwn) {
    Scene scene = smallScene("default.json", 160);  // triangles and a sphere
    EmbreeScene embree(scene);
    Camera camera(scene.camera, scene.camera.width, scene.camera.height);
    SeenScenes embreeOnly{embree.impl().scene, nullptr, nullptr};
    int triangles = 0, spheres = 0;
    for (int y = 0; y < scene.camera.height; y += 3) {
        for (int x = 0; x < scene.camera.width; x += 3) {
            Ray ray = camera.primaryRay(float(x) + 0.5f, float(y) + 0.5f);
            std::optional<SurfaceHit> theirs = closestHit(embreeOnly, ray);
            std::optional<SurfaceHit> ours = closestHit(embree.impl().surfaces(), ray);
            ASSERT_EQ(theirs.has_value(), ours.has_value());
            if (!ours) continue;
            ASSERT_EQ(ours->geometryId, theirs->geometryId);
            ASSERT_EQ(ours->primitiveId, theirs->primitiveId);
            EXPECT_NEAR(ours->t, theirs->t, 1e-4f * theirs->t) << x << ", " << y;
            Vec3 a = glm::normalize(ours->geometricNormal),
                 b = glm::normalize(theirs->geometricNormal);
            EXPECT_GT(glm::dot(a, b), 0.9999f) << x << ", " << y;
            if (ours->geometryId == embree.sphereGeometryId()) {
                ++spheres;
                continue;
            }
            ++triangles;
            EXPECT_NEAR(ours->u, theirs->u, 1e-4f) << x << ", " << y;
            EXPECT_NEAR(ours->v, theirs->v, 1e-4f) << x << ", " << y;
        }
    }
    EXPECT_GT(triangles, 100);
    EXPECT_GT(spheres, 10);
}

// With the hits recomputed, what remains of Embree's per-ISA arithmetic is which
// primitive a ray meets (and shadow rays' verdicts): scenes without strip lights' tubes
// come out the same floats under every ISA (docs/stability.md, "Across instruction
// sets"), lights with a shape among them (quads, a mesh light, a sky), whose samples
// are shaded in a vectorized loop. A difference here means an edge or silhouette went
// another way.
TEST(IsaRender, ImagesAreTheSameFloatsOnEveryInstructionSet) {
    testing::ActiveIsa restore;
    for (const char* file :
         {"default-shadows.json", "glass-sphere-fog.json", "cornell-sphere.json",
          "water-tank.json", "cornell-lamp.json", "product-shot.json", "sky-room.json"}) {
        Scene scene = smallScene(file, 120);
        std::vector<Image> images;
        for (Isa isa : testing::supportedIsas()) {
            setIsa(isa);
            images.push_back(renderRaycast(scene).image);
        }
        for (size_t i = 1; i < images.size(); ++i) {
            int differing = 0;
            for (int y = 0; y < scene.camera.height; ++y) {
                for (int x = 0; x < scene.camera.width; ++x) {
                    differing += images[i].at(x, y) != images[0].at(x, y);
                }
            }
            EXPECT_EQ(differing, 0) << file << ": " << name(testing::supportedIsas()[i])
                                    << " against " << name(testing::supportedIsas()[0]);
        }
    }
}

// The ray and shading-point loops (raycast/packet_surface.cpp) in every variant on the
// same packet: the same bits.
TEST(IsaRender, PrimaryRaysAndShadingPointsAreTheSameBitsOnEveryInstructionSet) {
    testing::ActiveIsa restore;
    Scene scene = smallScene("default.json", 64);
    Camera camera(scene.camera, scene.camera.width, scene.camera.height);
    std::mt19937 random(5);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    PrimaryPacket hits;
    alignas(64) int hitValid[16];
    setPrimaryRays(camera, 30, 17, 64, 36, 0, SampleGrid{}, hits, hitValid);
    PacketCorners corners;
    for (int lane = 0; lane < 16; ++lane) {
        hits.hits.t[lane] = 1.0f + 10.0f * unit(random);
        hits.hits.geometricNormalX[lane] = unit(random) - 0.5f;
        hits.hits.geometricNormalY[lane] = unit(random) - 0.5f;
        hits.hits.geometricNormalZ[lane] = unit(random) - 0.5f;
        hits.hits.geometryId[lane] = 0;
        hits.hits.primitiveId[lane] = 0;
        corners.active[lane] = lane % 5 != 0;
        corners.u[lane] = unit(random) * 0.5f;
        corners.v[lane] = unit(random) * 0.5f;
        for (float* normal : corners.normal) normal[lane] = unit(random) - 0.5f;
    }
    std::vector<ShadingLanes> points;
    std::vector<RayLanes> rays;
    for (Isa isa : testing::supportedIsas()) {
        setIsa(isa);
        PrimaryPacket packet;
        alignas(64) int valid[16];
        setPrimaryRays(camera, 60, 32, 64, 36, 3, SampleGrid{3, 3}, packet, valid);
        rays.push_back(packet.rays);
        ShadingLanes lanes{};
        setShadingPoints(hits, corners, lanes);
        points.push_back(lanes);
    }
    for (size_t i = 1; i < points.size(); ++i) {
        Isa isa = testing::supportedIsas()[i];
        EXPECT_EQ(std::memcmp(&rays[i], &rays[0], sizeof(RayLanes)), 0) << name(isa);
        EXPECT_EQ(std::memcmp(&points[i], &points[0], sizeof(ShadingLanes)), 0)
            << name(isa);
    }
}

}  // namespace
}  // namespace illum
