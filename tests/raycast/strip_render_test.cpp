// Strip lights in the ray-cast path: the tube is seen in the strip's colour, fogged and
// in mirrors; where a strip stands among the lights changes no byte; fast Phong adds
// strips at the hit; extreme strips leave every pixel finite. What every light with a
// shape shares (no shadow from the tube, soft shadows, the same bytes at any thread
// count) is in surface_light_render_test.cpp.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

#include "engine/raycast/render_raycast.h"
#include "engine/scene/scene_file.h"
#include "tests/raycast/floor_under_light.h"
#include "tests/test_support.h"

namespace illum {
namespace {

using testing::sameBytes;

Scene sceneFrom(const std::string& text) { return parseSceneText(text, "strip.json"); }

// A horizontal tube across the view, red at its left end and blue at its right, seen
// head-on from 5 away; nothing else.
const char* kTubeAlone = R"({
    "camera": {"eye": [0, 0, 5], "lookAt": [0, 0, 0], "fovY": 40, "width": 81, "height": 41},
    "lights": [{"type": "strip", "points": [[-1, 0, 0], [1, 0, 0]], "radius": 0.1,
                "intensity": [[2, 0, 0], [0, 0, 4]]}]%s})";

std::string withTail(const char* format, const std::string& tail) {
    char text[2048];
    std::snprintf(text, sizeof text, format, tail.c_str());
    return text;
}

TEST(StripRender, TheTubeIsSeenInItsColour) {
    Scene scene = sceneFrom(withTail(kTubeAlone, ""));
    Image image = renderRaycast(scene).image;
    // The centre pixel looks at the tube's middle: (1, 0, 2) / 4, the colour there over
    // the strip's largest component.
    Color centre = image.at(40, 20);
    EXPECT_NEAR(centre.r, 0.25f, 0.01f);
    EXPECT_NEAR(centre.g, 0.0f, 1e-6f);
    EXPECT_NEAR(centre.b, 0.5f, 0.01f);
    EXPECT_EQ(image.at(40, 2), Color(0.0f));  // above the tube: the background
}

TEST(StripRender, TheTubeIsFoggedLikeAnySurface) {
    Scene clear = sceneFrom(withTail(kTubeAlone, ""));
    Scene foggy =
        sceneFrom(withTail(kTubeAlone, R"(, "fog": {"density": 0.2, "color": 0.5})"));
    Color seen = renderRaycast(clear).image.at(40, 20);
    Color fogged = renderRaycast(foggy).image.at(40, 20);
    float f = std::exp(-0.2f * 4.9f);  // Lecture 07 §VI, over the 4.9 to the tube's front
    EXPECT_NEAR(fogged.r, f * seen.r + (1.0f - f) * 0.5f, 1e-3f);
    EXPECT_NEAR(fogged.g, f * seen.g + (1.0f - f) * 0.5f, 1e-3f);
    EXPECT_NEAR(fogged.b, f * seen.b + (1.0f - f) * 0.5f, 1e-3f);
}

TEST(StripRender, AMirrorShowsTheTube) {
    // The tube is behind the camera; a perfect mirror in front shows it.
    Scene scene = sceneFrom(R"({
        "camera": {"eye": [0, 0, 5], "lookAt": [0, 0, 0], "fovY": 40, "width": 81, "height": 41},
        "lights": [{"type": "strip", "points": [[-1, 0, 8], [1, 0, 8]], "radius": 0.1,
                    "intensity": [0.5, 1, 0]}],
        "materials": {"mirror": {"ambient": 0, "diffuse": 0, "reflectance": 1}},
        "objects": [{"type": "quad", "size": [20, 20], "material": "mirror",
                     "transform": {"rotate": [90, 0, 0]}}]})");
    Image image = renderRaycast(scene).image;
    float brightest = 0.0f;
    for (const Color& c : image.pixels()) brightest = std::max(brightest, c.g);
    EXPECT_NEAR(brightest, 1.0f, 1e-4f);
}

// The floor tests every light with a shape shares (the tube shadows no light, soft
// shadows, the same bytes at any thread count and light order) are in
// surface_light_render_test.cpp.
Scene floorUnderStrip(bool shadows, bool occluder) {
    return testing::floorUnder(testing::kStripOverFloor, shadows, occluder);
}

// Strips are lights like the others, in the file's order in Scene::lights; the cores
// sum them in one order (lightsInEvaluationOrder), so where a strip stands in the file
// changes no byte, with shadows, in every surface method, through both cores.
TEST(StripRender, WhereAStripStandsAmongTheLightsChangesNoByte) {
    for (ShadingMode mode : {ShadingMode::Phong, ShadingMode::FastPhong,
                             ShadingMode::Gouraud, ShadingMode::Flat}) {
        Scene after = floorUnderStrip(true, true);  // the strip, then a point light
        after.settings.shading = mode;
        after.lights.push_back(after.lights[0]);  // a second strip, last
        Scene first = after;
        std::rotate(first.lights.begin(), first.lights.begin() + 1, first.lights.end());
        ASSERT_TRUE(std::holds_alternative<PointLight>(first.lights[0]));
        RenderResult a = renderRaycast(after), b = renderRaycast(first);
        EXPECT_TRUE(sameBytes(a.image, b.image)) << int(mode);
        EXPECT_EQ(a.stats.shadowRays, b.stats.shadowRays) << int(mode);
        EXPECT_EQ(a.stats.lightSamples, b.stats.lightSamples) << int(mode);
    }
}

TEST(StripRender, FastPhongAddsStripsAtTheHitAsPhongDoes) {
    // A flat floor lit by the strip alone: fast Phong's interpolated N is the face's, and
    // strips are evaluated at the hit in both, so the two agree (only the lights'
    // interpolated vectors set them apart).
    Scene phong = floorUnderStrip(false, false);
    phong.lights.pop_back();  // the strip alone
    Scene fast = phong;
    phong.settings.shading = ShadingMode::Phong;
    fast.settings.shading = ShadingMode::FastPhong;
    Image a = renderRaycast(phong).image, b = renderRaycast(fast).image;
    float largest = 0.0f, brightest = 0.0f;
    for (size_t i = 0; i < a.pixels().size(); ++i) {
        largest = std::max(largest, std::abs(a.pixels()[i].r - b.pixels()[i].r));
        brightest = std::max(brightest, a.pixels()[i].r);
    }
    EXPECT_GT(brightest, 0.1f);
    EXPECT_LT(largest, 1e-5f * brightest);
}

// Extremes in a render: a strip of 10^5 segments running through the floor and one
// 10^-6 long on it, auto counts, shadows, glass: every pixel finite.
TEST(StripRender, ExtremeStripsLeaveEveryPixelFinite) {
    std::string points;
    for (int i = 0; i <= 100000; ++i) {
        char p[64];
        std::snprintf(p, sizeof p, "%s[%g, %g, 0]", i ? ", " : "", -2.0 + 4e-5 * i,
                      0.3 * std::sin(i * 1e-3));
        points += p;
    }
    Scene scene = sceneFrom(R"({
        "camera": {"eye": [0, 4, 5], "lookAt": [0, 0, 0], "width": 64, "height": 48},
        "render": {"shadows": true},
        "lights": [{"type": "strip", "points": [)" +
                            points + R"(], "samples": "auto",
                    "attenuation": [0, 0, 1]},
                   {"type": "strip", "points": [[0.5, 0, 0.5], [0.500001, 0, 0.5]],
                    "samples": "auto", "attenuation": [0, 0, 1], "radius": 1e-7}],
        "materials": {"matte": {"ambient": 0.1, "diffuse": 1, "specular": 0.5,
                                "shininess": 40},
                      "glass": {"transparency": 0.9, "refractiveIndex": 1.5}},
        "objects": [{"type": "quad", "size": [12, 12], "material": "matte"},
                    {"type": "sphere", "center": [1, 0.5, 0], "radius": 0.5,
                     "material": "glass"}]})");
    EXPECT_EQ(std::get<StripLight>(scene.lights[0]).path->chordCount(), 100000u);
    RenderResult result = renderRaycast(scene);
    EXPECT_EQ(result.stats.nonFinitePixels, 0u);
    EXPECT_TRUE(testing::allFinite(result.image));
    EXPECT_GT(result.stats.lightSamples, 0u);
}

}  // namespace
}  // namespace illum
