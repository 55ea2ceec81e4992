// Strip lights in the ray-cast path: the tube is seen in the strip's colour, fogged and
// in mirrors, and occludes no light; shadows from its samples are soft; renders are
// the same bytes at any thread count.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

#include "engine/raycast/render_raycast.h"
#include "engine/scene/scene_file.h"
#include "tests/test_support.h"

namespace illum {
namespace {

Scene sceneFrom(const std::string& text) { return parseSceneText(text, "strip.json"); }

bool sameBytes(const Image& a, const Image& b) {
    return a.width() == b.width() && a.height() == b.height() &&
           std::memcmp(a.pixels().data(), b.pixels().data(),
                       a.pixels().size() * sizeof(a.pixels()[0])) == 0;
}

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

// A floor under a strip along x, 2 up, and a point light above both; a sphere between
// the strip and the floor when `occluder`.
Scene floorUnderStrip(bool shadows, bool occluder) {
    std::string text = R"({
        "camera": {"eye": [0, 6, 6], "lookAt": [0, 0, 0], "fovY": 45, "width": 96, "height": 72},
        "render": {"shadows": )" +
                       std::string(shadows ? "true" : "false") + R"(},
        "lights": [{"type": "strip", "points": [[-2, 2, 0], [2, 2, 0]], "radius": 0.3,
                    "intensity": 1, "attenuation": [0, 0, 1], "samples": 32},
                   {"type": "point", "position": [0, 4, 0], "intensity": 0.5}],
        "materials": {"matte": {"ambient": 0, "diffuse": 1}},
        "objects": [{"type": "quad", "size": [12, 12], "material": "matte"})";
    if (occluder)
        text +=
            R"(, {"type": "sphere", "center": [0.3, 1, 0.2], "radius": 0.35, "material": "matte"})";
    return sceneFrom(text + "]}");
}

TEST(StripRender, TheTubeShadowsNoLight) {
    // A thick tube between the point light and the floor, and around its own samples:
    // with nothing else in the scene, shadows on change no byte.
    Image lit = renderRaycast(floorUnderStrip(false, false)).image;
    RenderResult shadowed = renderRaycast(floorUnderStrip(true, false));
    EXPECT_GT(shadowed.stats.shadowRays, 0u);
    EXPECT_TRUE(sameBytes(lit, shadowed.image));
}

TEST(StripRender, ItsSamplesCastSoftShadows) {
    Scene open = floorUnderStrip(false, true), shadowed = floorUnderStrip(true, true);
    open.lights.pop_back();  // the strip alone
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
    // The sphere, smaller than the strip is long, leaves a wide penumbra on the floor.
    EXPECT_GT(penumbra, 100);
    EXPECT_GT(penumbra, umbra);
}

TEST(StripRender, TheSameBytesAtAnyThreadCount) {
    Scene scene = floorUnderStrip(true, true);
    std::get<StripLight>(scene.lights[0]).samples = 0;  // auto: counts vary by point
    RenderOptions one, two;
    one.threads = 1;
    two.threads = 2;
    EXPECT_TRUE(
        sameBytes(renderRaycast(scene, one).image, renderRaycast(scene, two).image));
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
