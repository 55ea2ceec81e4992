// Environment lights in the ray-cast path: rays that miss see the sky; with shadows, a
// Lambert surface reflects k_d L times the share of its hemisphere open to the sky: all
// of it at a ball's top, half at its equator over a ground plane; the same bytes at any
// thread count; the raster path refuses it.

#include <gtest/gtest.h>

#include <cstring>
#include <string>

#include "engine/core/error.h"
#include "engine/raster/render_raster.h"
#include "engine/raycast/render_raycast.h"
#include "engine/scene/scene_file.h"
#include "tests/test_support.h"

namespace illum {
namespace {

// A ball of radius 1 on a 2000-wide ground, under a sky of radiance 0.5, k_d 0.8, no
// ambient; seen from `eye` towards `lookAt`, 33 x 33 pixels, 1024 light samples.
Scene ballUnderSky(const std::string& eye, const std::string& lookAt, bool shadows) {
    return parseSceneText(R"({
        "camera": {"eye": )" + eye +
                              R"(, "lookAt": )" + lookAt +
                              R"(, "fovY": 10, "width": 33, "height": 33},
        "render": {"shadows": )" +
                              (shadows ? "true" : "false") + R"(},
        "lights": [{"type": "environment", "intensity": 0.5, "samples": 1024}],
        "materials": {"matte": {"ambient": 0, "diffuse": 0.8}},
        "objects": [{"type": "quad", "size": [2000, 2000], "material": "matte"},
                    {"type": "sphere", "center": [0, 1, 0], "radius": 1, "material": "matte"}]})",
                          "sky.json");
}

TEST(EnvironmentLightRender, RaysThatMissSeeTheSky) {
    Scene scene = ballUnderSky("[0, 1, 8]", "[0, 30, -20]", false);
    EXPECT_EQ(renderRaycast(scene).image.at(16, 16), Color(0.5f));
}

TEST(EnvironmentLightRender, ASurfaceReflectsTheShareOfTheSkyItSees) {
    // The ball's top, seen from above: the whole hemisphere open.
    Image top = renderRaycast(ballUnderSky("[0, 10, 0.001]", "[0, 0, 0]", true)).image;
    EXPECT_NEAR(top.at(16, 16).r, 0.8f * 0.5f, 0.01f * 0.4f);
    // Its equator, seen from the side: the upper half open, the lower half the ground.
    Image side = renderRaycast(ballUnderSky("[0, 1, 10]", "[0, 1, 0]", true)).image;
    EXPECT_NEAR(side.at(16, 16).r, 0.5f * 0.8f * 0.5f, 0.01f * 0.2f);
    // Without shadows, the ground does not block it: the whole hemisphere again.
    Image open = renderRaycast(ballUnderSky("[0, 1, 10]", "[0, 1, 0]", false)).image;
    EXPECT_NEAR(open.at(16, 16).r, 0.8f * 0.5f, 0.01f * 0.4f);
}

TEST(EnvironmentLightRender, TheSameBytesAtAnyThreadCount) {
    Scene scene = ballUnderSky("[3, 4, 6]", "[0, 1, 0]", true);
    RenderOptions one, two;
    one.threads = 1;
    two.threads = 2;
    EXPECT_TRUE(testing::sameBytes(renderRaycast(scene, one).image,
                                   renderRaycast(scene, two).image));
}

TEST(EnvironmentLightRender, TheRasterPathRefusesIt) {
    try {
        renderRaster(ballUnderSky("[3, 4, 6]", "[0, 1, 0]", false));
        ADD_FAILURE() << "rendered";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("lights[0] is an environment light"),
                  std::string::npos)
            << e.what();
    }
}

}  // namespace
}  // namespace illum
