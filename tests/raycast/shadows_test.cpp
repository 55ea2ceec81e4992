// Shadows (render.shadows, a light's castShadows): closed forms for the shadow of a
// sphere and for light filtered by transparent occluders, the switch's invariants, and
// the raster path's refusal.

#include "engine/raycast/detail/shadows.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "engine/core/error.h"
#include "engine/raster/render_raster.h"
#include "engine/raycast/detail/embree_scene_impl.h"
#include "engine/raycast/embree_scene.h"
#include "engine/raycast/render_raycast.h"
#include "engine/scene/scene_file.h"

namespace illum {
namespace {

Material matte(Color diffuse) {
    Material m;
    m.ambient = Color(0.0f);
    m.diffuse = diffuse;
    m.specular = Color(0.0f);
    return m;
}

TriangleMesh lifted(TriangleMesh mesh, float height) {
    for (Vec3& p : mesh.positions) p.y += height;
    return mesh;
}

// A floor (y = 0, k_d = 1, no ambient) lit straight down by a directional light of
// intensity 1, under a sphere of radius 1 centred 3 above the origin, seen obliquely.
Scene sphereOverFloor(bool shadows) {
    Scene scene;
    scene.camera =
        CameraSettings{Vec3(0, 9, 9), Vec3(0, 0, 0), Vec3(0, 1, 0), 40.0f, 160, 120};
    scene.materials = {matte(Color(1.0f))};
    scene.meshes.push_back(makeQuad(Vec2(40.0f), 0));
    AnalyticSphere sphere;
    sphere.center = Vec3(0, 3, 0);
    sphere.radius = 1.0f;
    scene.spheres.push_back(sphere);
    scene.lights.push_back(DirectionalLight{Color(1.0f), Vec3(0, -1, 0)});
    scene.settings.shadows = shadows;
    return scene;
}

// Phong and fast Phong test the light at the hit (flat and Gouraud where they evaluate
// the lights: the centroid, the vertices).
class ShadowDisc : public testing::TestWithParam<ShadingMode> {};

TEST_P(ShadowDisc, ASphereUnderAVerticalLightCastsADiscOfItsRadius) {
    Scene scene = sphereOverFloor(true);
    scene.settings.shading = GetParam();
    RenderOptions options;
    options.ids = true;
    RenderResult result = renderRaycast(scene, options);
    Camera camera(scene.camera, scene.camera.width, scene.camera.height);
    uint32_t floorTriangles = uint32_t(scene.meshes[0].triangleCount());
    int inside = 0, outside = 0;
    for (int y = 0; y < scene.camera.height; ++y) {
        for (int x = 0; x < scene.camera.width; ++x) {
            size_t pixel = size_t(y) * size_t(scene.camera.width) + size_t(x);
            if (result.primitiveIds[pixel] >= floorTriangles) continue;  // sphere, sky
            Ray ray = camera.primaryRay(x + 0.5f, y + 0.5f);
            Vec3 onFloor = ray.at(-ray.origin.y / ray.direction.y);
            float fromAxis = std::hypot(onFloor.x, onFloor.z);
            Color seen = result.image.at(x, y);
            if (fromAxis < 0.98f) {  // the disc, away from its edge's pixel
                EXPECT_EQ(seen, Color(0.0f)) << x << ", " << y;
                ++inside;
            } else if (fromAxis > 1.02f) {
                EXPECT_NEAR(seen.g, 1.0f, 1e-5f) << x << ", " << y;
                ++outside;
            }
        }
    }
    EXPECT_GT(inside, 50);
    EXPECT_GT(outside, 1000);
    EXPECT_GT(result.stats.shadowRays, 0u);
}

INSTANTIATE_TEST_SUITE_P(Shadows, ShadowDisc,
                         testing::Values(ShadingMode::Phong, ShadingMode::FastPhong));

TEST(Shadows, OffIsTheChaptersModelAndALightsCastShadowsOverridesIt) {
    Scene off = sphereOverFloor(false);
    RenderResult plain = renderRaycast(off);
    EXPECT_EQ(plain.stats.shadowRays, 0u);
    Scene overridden = sphereOverFloor(true);
    std::get<DirectionalLight>(overridden.lights[0]).castShadows = false;
    RenderResult same = renderRaycast(overridden);
    EXPECT_EQ(same.stats.shadowRays, 0u);
    EXPECT_EQ(plain.image.pixels(), same.image.pixels());
    Scene onlyThisLight = sphereOverFloor(false);
    std::get<DirectionalLight>(onlyThisLight.lights[0]).castShadows = true;
    RenderResult shadowed = renderRaycast(onlyThisLight);
    EXPECT_EQ(shadowed.image.pixels(),
              renderRaycast(sphereOverFloor(true)).image.pixels());
    EXPECT_NE(shadowed.image.pixels(), plain.image.pixels());
}

TEST(Shadows, TheSameBytesAtAnyThreadCount) {
    Scene scene = sphereOverFloor(true);
    scene.lights.push_back(PointLight{Color(0.5f), Vec3(2, 6, 1), Attenuation{}});
    RenderOptions one, two;
    one.threads = 1;
    two.threads = 2;
    EXPECT_EQ(renderRaycast(scene, one).image.pixels(),
              renderRaycast(scene, two).image.pixels());
}

// What reaches the origin of the floor from a light straight above, through `sheets`
// horizontal quads (K_t = kt, Tf = filter) at heights 1, 2, ...
Color lightThroughSheets(int sheets, float kt, Color filter) {
    Scene scene;
    Material floor = matte(Color(1.0f));
    Material sheet = matte(Color(1.0f));
    sheet.transparency = kt;
    sheet.transmissionFilter = filter;
    scene.materials = {floor, sheet};
    scene.meshes.push_back(makeQuad(Vec2(10.0f), 0));
    for (int i = 0; i < sheets; ++i)
        scene.meshes.push_back(lifted(makeQuad(Vec2(4.0f), 1), float(i + 1)));
    scene.lights.push_back(PointLight{Color(1.0f), Vec3(0.1f, 10, 0.2f), Attenuation{}});
    scene.settings.shadows = true;
    EmbreeScene embree(scene);
    ShadowContext context(scene, scene.lights, embree.impl().scene,
                          embree.shadingMeshes().data(), embree.sphereGeometryId());
    std::vector<Color> seen;
    PathCounters counters;
    lightVisibility(context, Vec3(0.0f), Vec3(0, 1, 0), Vec3(0, 1, 0), Vec3(0, 5, 5),
                    seen, counters);
    EXPECT_EQ(counters.shadowRays, 1u);  // one ray, however many crossings
    EXPECT_EQ(seen.size(), 1u);          // one light, one sample
    return seen[0];
}

TEST(Shadows, TransparentOccludersFilterByKtAndTfAtEachCrossing) {
    EXPECT_EQ(lightThroughSheets(0, 0.5f, Color(1.0f)), Color(1.0f));
    EXPECT_EQ(lightThroughSheets(1, 0.5f, Color(1.0f)), Color(0.5f));
    EXPECT_EQ(lightThroughSheets(2, 0.5f, Color(1.0f)), Color(0.25f));
    EXPECT_EQ(lightThroughSheets(1, 0.5f, Color(1.0f, 0.5f, 0.0f)),
              Color(0.5f, 0.25f, 0.0f));
    EXPECT_EQ(lightThroughSheets(1, 0.0f, Color(1.0f)), Color(0.0f));  // opaque
}

TEST(Shadows, ALightBehindTheSurfaceCastsNoRay) {
    Scene scene = sphereOverFloor(true);
    scene.spheres.clear();  // the floor alone, seen from above
    scene.lights[0] = DirectionalLight{Color(1.0f), Vec3(0, 1, 0)};  // from below
    RenderResult result = renderRaycast(scene);
    EXPECT_EQ(result.stats.shadowRays, 0u);
    scene.lights[0] = DirectionalLight{Color(1.0f), Vec3(0, -1, 0)};  // from above
    EXPECT_GT(renderRaycast(scene).stats.shadowRays, 0u);
}

TEST(Shadows, TheRasterPathRefusesThemByName) {
    Scene scene = sphereOverFloor(true);
    try {
        renderRaster(scene, RasterOptions{});
        FAIL() << "no error";
    } catch (const Error& error) {
        EXPECT_NE(std::string(error.what()).find("lights[0] casts shadows"),
                  std::string::npos)
            << error.what();
    }
    EXPECT_NO_THROW(renderRaster(sphereOverFloor(false), RasterOptions{}));
}

TEST(Shadows, SceneFilesSpellThemAsRenderShadowsAndCastShadows) {
    Scene scene = parseSceneText(R"({
        "camera": {"eye": [0, 0, 5], "lookAt": [0, 0, 0]},
        "render": {"shadows": true},
        "lights": [{"type": "point", "position": [0, 3, 0], "castShadows": false},
                   {"type": "directional", "direction": [0, -1, 0]}]})",
                                 "shadows.json");
    EXPECT_TRUE(scene.settings.shadows);
    EXPECT_EQ(std::get<PointLight>(scene.lights[0]).castShadows, false);
    EXPECT_FALSE(std::get<DirectionalLight>(scene.lights[1]).castShadows.has_value());
    try {
        parseSceneText(R"({"camera": {"eye": [0, 0, 5], "lookAt": [0, 0, 0]},
            "lights": [{"type": "spot", "position": [0, 3, 0], "axis": [0, -1, 0],
                        "cutoff": 30, "castShadows": "yes"}]})",
                       "bad.json");
        FAIL() << "no error";
    } catch (const SceneError& error) {
        EXPECT_NE(std::string(error.what()).find("lights[0].castShadows"),
                  std::string::npos)
            << error.what();
        EXPECT_NE(std::string(error.what()).find("expected a boolean"), std::string::npos)
            << error.what();
    }
}

}  // namespace
}  // namespace illum
