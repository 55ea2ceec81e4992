// Quad lights in the ray-cast path: camera rays see the emitting side with the radiance
// that matches the light (pi I for a Lambertian emitter) and the back black; the face
// occludes no light; its samples cast soft shadows; renders are the same bytes at any
// thread count; the raster path refuses it, naming the light.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>

#include "engine/core/error.h"
#include "engine/raster/render_raster.h"
#include "engine/raycast/render_raycast.h"
#include "engine/scene/scene_file.h"
#include "tests/test_support.h"

namespace illum {
namespace {

Scene sceneFrom(const std::string& text) { return parseSceneText(text, "quad.json"); }

bool sameBytes(const Image& a, const Image& b) {
    return a.width() == b.width() && a.height() == b.height() &&
           std::memcmp(a.pixels().data(), b.pixels().data(),
                       a.pixels().size() * sizeof(a.pixels()[0])) == 0;
}

// A 1 x 1 quad facing the camera (edge1 x edge2 = +z), 5 away; nothing else.
Scene quadFacing(const std::string& extra) {
    return sceneFrom(R"({
        "camera": {"eye": [0, 0, 5], "lookAt": [0, 0, 0], "fovY": 30, "width": 41, "height": 41},
        "lights": [{"type": "quad", "corner": [-0.5, -0.5, 0], "edge1": [1, 0, 0],
                    "edge2": [0, 1, 0], "intensity": [0.5, 1, 2])" +
                     extra + "}]}");
}

TEST(QuadRender, CameraRaysSeePiTimesTheIntensityOnTheEmittingSide) {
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

TEST(QuadRender, CameraRaysSeeADiscLightAsTheyDoAQuad) {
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

// A floor under a quad 2 up, emitting down, and a point light above both; a sphere
// between the quad and the floor when `occluder`.
Scene floorUnderQuad(bool shadows, bool occluder) {
    std::string text = R"({
        "camera": {"eye": [0, 6, 6], "lookAt": [0, 0, 0], "fovY": 45, "width": 96, "height": 72},
        "render": {"shadows": )" +
                       std::string(shadows ? "true" : "false") + R"(},
        "lights": [{"type": "quad", "corner": [-1, 2, -0.5], "edge1": [2, 0, 0],
                    "edge2": [0, 0, 1], "intensity": 1, "samples": 32},
                   {"type": "point", "position": [0, 4, 0], "intensity": 0.5}],
        "materials": {"matte": {"ambient": 0, "diffuse": 1}},
        "objects": [{"type": "quad", "size": [12, 12], "material": "matte"})";
    if (occluder)
        text +=
            R"(, {"type": "sphere", "center": [0.3, 1, 0.2], "radius": 0.35, "material": "matte"})";
    return sceneFrom(text + "]}");
}

TEST(QuadRender, TheFaceShadowsNoLight) {
    // The face lies between the point light and the floor: with nothing else in the
    // scene, shadows on change no byte.
    Image lit = renderRaycast(floorUnderQuad(false, false)).image;
    RenderResult shadowed = renderRaycast(floorUnderQuad(true, false));
    EXPECT_GT(shadowed.stats.shadowRays, 0u);
    EXPECT_GT(shadowed.stats.lightSamples, 0u);
    EXPECT_TRUE(sameBytes(lit, shadowed.image));
}

TEST(QuadRender, ItsSamplesCastSoftShadows) {
    Scene open = floorUnderQuad(false, true), shadowed = floorUnderQuad(true, true);
    open.lights.pop_back();  // the quad alone
    shadowed.lights.pop_back();
    Image without = renderRaycast(open).image, with = renderRaycast(shadowed).image;
    int penumbra = 0, umbra = 0;
    for (size_t i = 0; i < with.pixels().size(); ++i) {
        float a = with.pixels()[i].r, b = without.pixels()[i].r;
        EXPECT_LE(a, b * (1.0f + 1e-6f));
        if (!(b > 1e-3f)) continue;
        float ratio = a / b;
        penumbra += ratio > 0.1f && ratio < 0.9f;
        umbra += ratio < 0.1f;
    }
    EXPECT_GT(penumbra, 50);  // the sphere, smaller than the quad: a wide penumbra
    EXPECT_GT(penumbra, umbra);
}

TEST(QuadRender, TheSameBytesAtAnyThreadCountAndWhereverItStands) {
    Scene scene = floorUnderQuad(true, true);
    std::get<QuadLight>(scene.lights[0]).samples = 0;  // auto: counts vary by point
    RenderOptions one, two;
    one.threads = 1;
    two.threads = 2;
    Image a = renderRaycast(scene, one).image;
    EXPECT_TRUE(sameBytes(a, renderRaycast(scene, two).image));
    std::swap(scene.lights[0], scene.lights[1]);  // the point light first in the file
    EXPECT_TRUE(sameBytes(a, renderRaycast(scene, two).image));
}

TEST(QuadRender, TheRasterPathRefusesItNamingTheLight) {
    Scene scene = floorUnderQuad(false, false);
    try {
        renderRaster(scene);
        FAIL() << "rendered";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("lights[0] is a quad light"),
                  std::string::npos)
            << e.what();
    }
}

}  // namespace
}  // namespace illum
