// Mesh lights in the ray-cast path: which materials make them (emitsLight,
// render.emissiveLights and its override); a floor under an emitting panel is lit as by
// a two-sided quad light of the same shape and I = emission / pi; the panel's own
// surface shadows none of its light; an occluder casts a soft shadow; the same bytes at
// any thread count; the raster path refuses them, naming the object.

#include <gtest/gtest.h>

#include <cstring>
#include <string>

#include "engine/core/error.h"
#include "engine/raster/render_raster.h"
#include "engine/raycast/render_raycast.h"
#include "engine/scene/mesh_lights.h"
#include "engine/scene/scene_file.h"
#include "engine/scene/settings.h"
#include "tests/raycast/floor_under_light.h"
#include "tests/test_support.h"

namespace illum {
namespace {

using testing::sameBytes;

// A matte floor under a 2 x 1 panel 2 up of emission [3, 2, 1] (material "lamp", with
// `lamp` its extra keys), `render` the render section's keys, an occluding sphere when
// `occluder`.
Scene floorUnderPanel(const std::string& lamp, const std::string& render, bool occluder) {
    std::string text = R"({
        "camera": {"eye": [0, 6, 6], "lookAt": [0, 0, 0], "fovY": 45, "width": 96, "height": 72},
        "render": {)" + render +
                       R"(},
        "materials": {"matte": {"ambient": 0, "diffuse": 1},
                      "lamp": {"ambient": 0, "diffuse": 0, "emission": [3, 2, 1])" +
                       lamp + R"(}},
        "objects": [{"type": "quad", "size": [12, 12], "material": "matte"},
                    {"type": "quad", "size": [2, 1], "material": "lamp",
                     "transform": {"translate": [0, 2, 0]}})";
    if (occluder)
        text +=
            R"(, {"type": "sphere", "center": [0.3, 1, 0.2], "radius": 0.35, "material": "matte"})";
    return parseSceneText(text + "]}", "panel.json");
}

size_t meshLights(const Scene& scene) {
    size_t count = 0;
    for (const Light& light : scene.lights)
        count += std::holds_alternative<MeshLight>(light);
    return count;
}

TEST(MeshLightRender, EmittingMaterialsLightTheSceneOnlyWhenAsked) {
    EXPECT_EQ(meshLights(floorUnderPanel("", "", false)), 0u);  // the default: glow only
    EXPECT_EQ(meshLights(floorUnderPanel("", R"("emissiveLights": true)", false)), 1u);
    EXPECT_EQ(meshLights(floorUnderPanel(R"(, "emitsLight": true)", "", false)), 1u);
    EXPECT_EQ(meshLights(floorUnderPanel(R"(, "emitsLight": false)",
                                         R"("emissiveLights": true)", false)),
              0u);
    // The command line's override adds them, and takes them away.
    Scene scene = floorUnderPanel("", "", false);
    SettingOverrides on;
    on.set(*findSetting("emissive-lights"), true);
    on.applyTo(scene);
    ASSERT_EQ(meshLights(scene), 1u);
    EXPECT_EQ(std::get<MeshLight>(scene.lights.back()).triangles->triangles.size(), 2u);
    SettingOverrides off;
    off.set(*findSetting("emissive-lights"), false);
    off.applyTo(scene);
    EXPECT_EQ(meshLights(scene), 0u);
}

TEST(MeshLightRender, LightsTheFloorAsATwoSidedQuadLightOfItsShape) {
    Scene mesh = floorUnderPanel(R"(, "emitsLight": true)", "", false);
    setShapeSampling(mesh.lights[0], 1024, std::nullopt);
    // The same panel as a quad light, I = emission / pi, seen by no camera ray here.
    Scene quad = floorUnderPanel("", "", false);
    QuadLight light;
    light.corner = Vec3(-1.0f, 2.0f, -0.5f) - Vec3(0.0f, 6.0f, 6.0f);  // camera-relative
    light.edge1 = Vec3(2.0f, 0.0f, 0.0f);
    light.edge2 = Vec3(0.0f, 0.0f, 1.0f);
    light.intensity = Color(3.0f, 2.0f, 1.0f) / 3.14159265358979f;
    light.twoSided = true;
    light.samples = 1024;
    quad.lights.push_back(light);
    Image a = renderRaycast(mesh).image, b = renderRaycast(quad).image;
    double sumA = 0.0, sumB = 0.0;
    int compared = 0;
    for (int y = 40; y < 72; ++y) {  // the floor below the panel and around it
        for (int x = 0; x < 96; ++x) {
            sumA += a.at(x, y).r + a.at(x, y).b;
            sumB += b.at(x, y).r + b.at(x, y).b;
            compared += b.at(x, y).r > 0.0f;
        }
    }
    EXPECT_GT(compared, 96 * 30);
    EXPECT_NEAR(sumA / sumB, 1.0, 2e-3);
}

TEST(MeshLightRender, ThePanelShadowsNoneOfItsOwnLight) {
    Scene lit = floorUnderPanel(R"(, "emitsLight": true)", R"("shadows": false)", false);
    RenderResult shadowed = renderRaycast(
        floorUnderPanel(R"(, "emitsLight": true)", R"("shadows": true)", false));
    EXPECT_GT(shadowed.stats.shadowRays, 0u);
    EXPECT_TRUE(sameBytes(renderRaycast(lit).image, shadowed.image));
}

TEST(MeshLightRender, AnOccluderCastsASoftShadow) {
    Image without = renderRaycast(floorUnderPanel(R"(, "emitsLight": true)",
                                                  R"("shadows": false)", true))
                        .image;
    Image with = renderRaycast(floorUnderPanel(R"(, "emitsLight": true)",
                                               R"("shadows": true)", true))
                     .image;
    testing::ShadowRegions regions = testing::shadowRegions(with, without);
    EXPECT_GT(regions.penumbra, 50);
    EXPECT_GT(regions.penumbra, regions.umbra);
}

TEST(MeshLightRender, TheSameBytesAtAnyThreadCount) {
    Scene scene = floorUnderPanel(R"(, "emitsLight": true)", R"("shadows": true)", true);
    setShapeSampling(scene.lights[0], 0, std::nullopt);  // auto: counts vary by point
    RenderOptions one, two;
    one.threads = 1;
    two.threads = 2;
    EXPECT_TRUE(
        sameBytes(renderRaycast(scene, one).image, renderRaycast(scene, two).image));
}

TEST(MeshLightRender, TheRasterPathRefusesItNamingTheObject) {
    try {
        renderRaster(floorUnderPanel(R"(, "emitsLight": true)", "", false));
        ADD_FAILURE() << "rendered";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("object 'quad objects[1]' emits light"),
                  std::string::npos)
            << e.what();
    }
}

}  // namespace
}  // namespace illum
