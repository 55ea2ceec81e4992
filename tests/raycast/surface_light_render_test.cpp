// Quad, disc and sphere lights in the ray-cast path: camera rays see the emitting side
// with the radiance that matches the light (pi I for a Lambertian emitter) and the back
// black; the visible surface occludes no light; the samples cast soft shadows; renders
// are the same bytes at any thread count and light order; the raster path refuses
// them, naming the light.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <iterator>
#include <string>

#include "engine/core/error.h"
#include "engine/raster/render_raster.h"
#include "engine/raycast/render_raycast.h"
#include "engine/scene/scene_file.h"
#include "tests/raycast/floor_under_light.h"
#include "tests/test_support.h"

namespace illum {
namespace {

using testing::sameBytes;

Scene sceneFrom(const std::string& text) { return parseSceneText(text, "quad.json"); }

// A 1 x 1 quad facing the camera (edge1 x edge2 = +z), 5 away; nothing else.
Scene quadFacing(const std::string& extra) {
    return sceneFrom(R"({
        "camera": {"eye": [0, 0, 5], "lookAt": [0, 0, 0], "fovY": 30, "width": 41, "height": 41},
        "lights": [{"type": "quad", "corner": [-0.5, -0.5, 0], "edge1": [1, 0, 0],
                    "edge2": [0, 1, 0], "intensity": [0.5, 1, 2])" +
                     extra + "}]}");
}

TEST(SurfaceLightRender, CameraRaysSeePiTimesTheIntensityOnTheEmittingSide) {
    Image front = renderRaycast(quadFacing("")).image;
    Color centre = front.at(20, 20);
    constexpr float kPi = 3.14159265358979f;
    EXPECT_FLOAT_EQ(centre.r, kPi * 0.5f);
    EXPECT_FLOAT_EQ(centre.g, kPi * 1.0f);
    EXPECT_FLOAT_EQ(centre.b, kPi * 2.0f);
    EXPECT_EQ(front.at(0, 0), Color(0.0f));  // the background beside it

    // Seen from behind: black, unless two-sided.
    Scene behind = quadFacing("");
    std::get<QuadLight>(behind.lights[0]).edge2 *= -1.0f;  // now emitting along -z
    std::get<QuadLight>(behind.lights[0]).corner.y += 1.0f;
    EXPECT_EQ(renderRaycast(behind).image.at(20, 20), Color(0.0f));
    std::get<QuadLight>(behind.lights[0]).twoSided = true;
    EXPECT_FLOAT_EQ(renderRaycast(behind).image.at(20, 20).g, kPi);

    // a_e != 1: the radiance pi I (N_e . w)^(a_e - 1), 1 head-on.
    Image lobed = renderRaycast(quadFacing(R"(, "exponent": 4)")).image;
    EXPECT_NEAR(lobed.at(20, 20).g, kPi, 1e-5f);
    EXPECT_LT(lobed.at(14, 20).g, lobed.at(20, 20).g);  // off-axis: w leans away
}

TEST(SurfaceLightRender, CameraRaysSeeADiscLightAsTheyDoAQuad) {
    Scene scene = sceneFrom(R"({
        "camera": {"eye": [0, 0, 5], "lookAt": [0, 0, 0], "fovY": 30, "width": 41, "height": 41},
        "lights": [{"type": "disc", "center": [0, 0, 0], "normal": [0, 0, 1], "radius": 0.5,
                    "intensity": [0.5, 1, 2]}]})");
    Image front = renderRaycast(scene).image;
    constexpr float kPi = 3.14159265358979f;
    EXPECT_FLOAT_EQ(front.at(20, 20).g, kPi);
    EXPECT_EQ(front.at(0, 0), Color(0.0f));
    // Beyond its rim (0.83 from the centre), the background.
    EXPECT_EQ(front.at(20 + 9, 20 + 9), Color(0.0f));
    std::get<DiscLight>(scene.lights[0]).normal = Vec3(0, 0, -1);
    EXPECT_EQ(renderRaycast(scene).image.at(20, 20), Color(0.0f));  // the back: black
}

// A sphere light of radius 0.5 at the origin, seen from `eye`.
Scene sphereSeenFrom(const std::string& eye) {
    return sceneFrom(R"({
        "camera": {"eye": )" +
                     eye +
                     R"(, "lookAt": [0, 0, -1], "fovY": 30, "width": 41, "height": 41},
        "lights": [{"type": "sphere", "center": [0, 0, 0], "radius": 0.5,
                    "intensity": [0.5, 1, 2]}]})");
}

TEST(SurfaceLightRender, CameraRaysSeeASphereLightAsTheyDoAQuad) {
    Scene scene = sphereSeenFrom("[0, 0, 5]");
    Image seen = renderRaycast(scene).image;
    constexpr float kPi = 3.14159265358979f;
    EXPECT_FLOAT_EQ(seen.at(20, 20).g, kPi);
    EXPECT_FLOAT_EQ(seen.at(23, 18).b, 2.0f * kPi);   // a Lambertian emitter: uniform
    EXPECT_EQ(seen.at(20 + 9, 20 + 9), Color(0.0f));  // beyond its rim
    std::get<SphereLight>(scene.lights[0]).exponent = 4.0f;  // darker towards the rim
    Image lobed = renderRaycast(scene).image;
    EXPECT_NEAR(lobed.at(20, 20).g, kPi, 1e-3f);
    EXPECT_LT(lobed.at(24, 20).g, 0.9f * lobed.at(20, 20).g);
    // From inside, the back of the far side: black.
    EXPECT_EQ(renderRaycast(sphereSeenFrom("[0, 0, 0.2]")).image.at(20, 20), Color(0.0f));
}

using testing::floorUnder;
using testing::kShapedLights;

TEST(SurfaceLightRender, TheVisibleSurfaceShadowsNoLight) {
    // The strip's tube, the quad's face, the sphere's ball, lie between the point light
    // and the floor, and the tube around its own samples:
    // with nothing else in the scene, shadows on change no byte.
    for (const char* light : kShapedLights) {
        Image lit = renderRaycast(floorUnder(light, false, false)).image;
        RenderResult shadowed = renderRaycast(floorUnder(light, true, false));
        EXPECT_GT(shadowed.stats.shadowRays, 0u);
        EXPECT_GT(shadowed.stats.lightSamples, 0u);
        EXPECT_TRUE(sameBytes(lit, shadowed.image)) << light;
    }
}

TEST(SurfaceLightRender, ItsSamplesCastSoftShadows) {
    for (const char* light : kShapedLights) {
        Scene open = floorUnder(light, false, true),
              shadowed = floorUnder(light, true, true);
        open.lights.pop_back();  // the light with a shape alone
        shadowed.lights.pop_back();
        testing::ShadowRegions regions = testing::shadowRegions(
            renderRaycast(shadowed).image, renderRaycast(open).image);
        // The occluder, smaller than the strip and the quad, as large as the sphere:
        // wide penumbrae.
        EXPECT_GT(regions.penumbra, 50) << light;
        EXPECT_GT(regions.penumbra, regions.umbra) << light;
    }
}

TEST(SurfaceLightRender, TheSameBytesAtAnyThreadCountAndWhereverItStands) {
    for (const char* light : kShapedLights) {
        Scene scene = floorUnder(light, true, true);
        setShapeSampling(scene.lights[0], 0, std::nullopt);  // auto: counts vary by point
        RenderOptions one, two;
        one.threads = 1;
        two.threads = 2;
        Image a = renderRaycast(scene, one).image;
        EXPECT_TRUE(sameBytes(a, renderRaycast(scene, two).image)) << light;
        std::swap(scene.lights[0], scene.lights[1]);  // the point light first in the file
        EXPECT_TRUE(sameBytes(a, renderRaycast(scene, two).image)) << light;
    }
}

TEST(SurfaceLightRender, TheRasterPathRefusesThemNamingTheLight) {
    const char* const kinds[] = {"strip", "quad", "sphere"};  // kShapedLights' kinds
    for (size_t k = 0; k < std::size(kShapedLights); ++k) {
        try {
            renderRaster(floorUnder(kShapedLights[k], false, false));
            ADD_FAILURE() << kinds[k] << " rendered";
        } catch (const Error& e) {
            std::string expected = "lights[0] is a " + std::string(kinds[k]) + " light";
            EXPECT_NE(std::string(e.what()).find(expected), std::string::npos)
                << e.what();
        }
    }
}

}  // namespace
}  // namespace illum
