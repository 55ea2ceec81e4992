// Extremes of scene input: coordinates at 1e-4 and 1e6 scale or offset by 1e6 (PSNR
// against the unit-scale render), degenerate geometry (zero-area triangles, zero or NaN
// normals in an OBJ and in code, duplicate coplanar faces), a camera inside a glass
// object, a light inside an object, a 1x1 image.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "engine/image/compare.h"
#include "engine/image/image_io.h"
#include "engine/image/srgb.h"
#include "tests/extremes/extremes_support.h"
#include "tests/test_support.h"

namespace illum::extremes {
namespace {

// ---- scale and offset
// ---------------------------------------------------------------------

struct Placement {
    double scale, offset;
};

// The invariance test's scene (glass sphere and slab over a checkerboard, in fog), 80
// x 60.
std::string placedScene(const Placement& at) {
    auto point = [&](double x, double y, double z) {
        char text[160];
        std::snprintf(text, sizeof text, "[%.17g, %.17g, %.17g]",
                      x * at.scale + at.offset, y * at.scale + at.offset,
                      z * at.scale - at.offset);
        return std::string(text);
    };
    auto length = [&](double v) {
        char text[64];
        std::snprintf(text, sizeof text, "%.17g", v * at.scale);
        return std::string(text);
    };
    return R"({
      "camera": {"eye": )" +
           point(0, 2, 7) + R"(, "lookAt": )" + point(0, 0.7, 0) + R"(,
                 "fovY": 40, "width": 80, "height": 60},
      "ambient": 0.25, "background": [0.2, 0.3, 0.5],
      "lights": [{"type": "point", "intensity": 0.9, "position": )" +
           point(3, 6, 4) + R"(}],
      "materials": {
        "dark": {"ambient": 0.1, "diffuse": 0.15},
        "light": {"ambient": 0.9, "diffuse": 0.8, "specular": 0.3, "shininess": 30},
        "glass": {"ambient": 0, "diffuse": 0.05, "specular": 0.8, "shininess": 120,
                  "transparency": 0.9, "refractiveIndex": 1.5}
      },
      "objects": [
        {"type": "checkerboard", "size": [)" +
           length(12) + ", " + length(12) + R"(], "divisions": [12, 12],
         "materials": ["dark", "light"], "transform": {"translate": )" +
           point(0, 0, 0) + R"(}},
        {"type": "sphere", "center": )" +
           point(-1, 1, 0) + R"(, "radius": )" + length(1) + R"(,
         "material": "glass"},
        {"type": "box", "size": [)" +
           length(1.2) + ", " + length(1.8) + ", " + length(0.5) + R"(],
         "material": "glass",
         "transform": {"rotate": [0, 35, 0], "translate": )" +
           point(1.4, 0.9, 0.4) + R"(}}
      ],
      "fog": {"density": )" +
           length(0.04 / (at.scale * at.scale)) + R"(, "color": 0.7}
    })";
}

class ExtremePlacement : public ::testing::TestWithParam<Placement> {};

// Threshold: PSNR >= 40 dB on sRGB display values against the unit-scale render, for the
// ray-cast path (as tests/raycast/invariance_test.cpp for 1e-3..1e3 and 1e5), and >= 35
// dB for the raster path (its near plane and z-buffer depend on the scene's radius).
TEST_P(ExtremePlacement, RendersTheUnitScalePicture) {
    Scene unit = parseSceneText(placedScene(Placement{1.0, 0.0}), "unit.json");
    Scene placed = parseSceneText(placedScene(GetParam()), "placed.json");
    RenderResult a = raycastChecked(unit), b = raycastChecked(placed);
    EXPECT_GT(b.stats.secondaryRays, 0u);
    CompareResult ray = compareImages(encodeSrgb(b.image), encodeSrgb(a.image));
    RenderResult c = rasterChecked(unit, 64), d = rasterChecked(placed, 64);
    CompareResult raster = compareImages(encodeSrgb(d.image), encodeSrgb(c.image));
    std::printf("scale %g offset %g: ray-cast PSNR %.1f dB, raster PSNR %.1f dB\n",
                GetParam().scale, GetParam().offset, ray.psnr, raster.psnr);
    EXPECT_GE(ray.psnr, 40.0);
    EXPECT_GE(raster.psnr, 35.0);
}

INSTANTIATE_TEST_SUITE_P(ExtremeScale, ExtremePlacement,
                         ::testing::Values(Placement{1e-4, 0.0}, Placement{1e6, 0.0},
                                           Placement{1.0, 1e6}, Placement{1e-4, 1e6}));

// ---- degenerate input
// -------------------------------------------------------------------

std::string writeFile(const std::string& name, const std::string& text) {
    std::filesystem::create_directories(illum::testing::outputPath("extremes"));
    std::string path = illum::testing::outputPath("extremes/" + name);
    std::ofstream(path) << text;
    return path;
}

std::string meshScene(const std::string& objPath, const std::string& shading) {
    return R"({"camera": {"eye": [0.5, 0.5, 3], "lookAt": [0.5, 0.5, 0], "width": 24, "height": 24},
               "ambient": 0.2,
               "render": {"shading": ")" +
           shading + R"("},
               "lights": [{"type": "point", "position": [1, 2, 3]}],
               "materials": {"m": {"diffuse": 0.8, "specular": 0.5, "shininess": 40}},
               "objects": [{"type": "mesh", "file": ")" +
           objPath + R"(", "material": "m"}]})";
}

TEST(ExtremeDegenerate, ObjWithZeroAreaTrianglesAndZeroOrNanNormals) {
    std::string path =
        writeFile("degenerate.obj",
                  "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 2 0 0\nv 1 1 0\n"
                  "vn 0 0 0\nvn nan nan nan\nvn 0 0 1\n"
                  "f 1//3 2//3 3//3\n"  // a good triangle
                  "f 1//1 2//1 4//1\n"  // zero area (collinear), zero normal
                  "f 2//2 2//2 2//2\n"  // a point, NaN (or unreadable) normal
                  "f 2//3 5//3 3//3\n");
    for (const char* shading : {"flat", "gouraud", "fast-phong", "phong"}) {
        Scene scene = parseSceneText(meshScene(path, shading), "degenerate.json");
        ASSERT_EQ(scene.meshes.size(), 1u);
        EXPECT_EQ(scene.meshes[0].triangleCount(), 4u);
        // A zero or non-finite normal makes the loader recompute all normals, with a
        // warning.
        bool warned = false;
        for (const std::string& w : scene.warnings)
            warned |= w.find("normal") != std::string::npos;
        EXPECT_TRUE(warned) << shading;
        for (const Vec3& n : scene.meshes[0].normals) {
            EXPECT_TRUE(std::isfinite(n.x) && std::isfinite(n.y) && std::isfinite(n.z));
            EXPECT_NEAR(glm::length(n), 1.0f, 1e-5f);
        }
        RenderResult result = raycastChecked(scene);
        EXPECT_GT(maxChannel(result.image), 0.3)
            << shading;  // the good triangles are lit
        rasterChecked(scene);
    }
}

TEST(ExtremeDegenerate, MeshBuiltInCodeWithZeroAndNanNormalsAndZeroAreaTriangles) {
    // The API does not check normals: the surface code falls back to the face normal
    // where the interpolated one has no usable length (normalizeOr).
    Scene scene = floorScene(PointLight{Color(1.0f), Vec3(0, 2, 0), Attenuation{}},
                             plainMaterial(Color(0.8f), Color(0.5f), 30.0f));
    TriangleMesh& mesh = scene.meshes[0];
    mesh.normals[0] = Vec3(0.0f);
    mesh.normals[1] = Vec3(NAN);
    mesh.positions.push_back(Vec3(0.5f, 0.1f, 0.5f));
    mesh.normals.push_back(Vec3(0.0f));
    uint32_t last = uint32_t(mesh.positions.size() - 1);
    mesh.triangles.push_back(glm::uvec3(last, last, last));  // a point
    mesh.triangles.push_back(glm::uvec3(0, 0, 1));           // a segment
    mesh.materialIds.push_back(0);
    mesh.materialIds.push_back(0);
    for (ShadingMode mode : {ShadingMode::Flat, ShadingMode::Gouraud,
                             ShadingMode::FastPhong, ShadingMode::Phong}) {
        scene.settings.shading = mode;
        SCOPED_TRACE("mode " + std::to_string(int(mode)) + " ray-cast");
        raycastChecked(scene);
        SCOPED_TRACE("raster");
        rasterChecked(scene);
    }
    TriangleMesh onlyDegenerate;
    onlyDegenerate.positions = {Vec3(0.0f), Vec3(1, 0, 0), Vec3(2, 0, 0)};
    onlyDegenerate.triangles = {glm::uvec3(0, 1, 2)};
    onlyDegenerate.materialIds = {0};
    computeVertexNormals(onlyDegenerate);
    for (const Vec3& n : onlyDegenerate.normals) EXPECT_EQ(n, Vec3(0, 0, 1));
}

TEST(ExtremeDegenerate, DuplicateCoplanarFacesAreDeterministicZFighting) {
    // Two identical floors, red then green. Which one a pixel shows is z-fighting, not a
    // defined answer; what is checked: finite, one of the two colours, the same bytes at
    // any thread count, and the raster path's stated tie rule (equal depths: lower id).
    Scene scene = floorScene(DirectionalLight{Color(1.0f), Vec3(0, -1, 0)});
    scene.materials = {plainMaterial(Color(1, 0, 0)), plainMaterial(Color(0, 1, 0))};
    scene.ambientIntensity = Color(0.0f);
    TriangleMesh second = scene.meshes[0];
    for (uint32_t& id : second.materialIds) id = 1;
    scene.meshes.push_back(second);
    RenderResult all = raycastChecked(scene);
    RenderOptions oneThread;
    oneThread.threads = 1;
    RenderResult one = raycastChecked(scene, oneThread);
    EXPECT_EQ(all.image.pixels(), one.image.pixels());
    int floorPixels = 0;
    for (const Color& c : all.image.pixels()) {
        if (c == scene.background) continue;
        ++floorPixels;
        EXPECT_TRUE((c.r > 0.5f && c.g == 0.0f) || (c.g > 0.5f && c.r == 0.0f));
    }
    EXPECT_GT(floorPixels, 100);
    RenderResult raster = rasterChecked(scene);
    for (const Color& c : raster.image.pixels()) {
        if (c != scene.background) {
            EXPECT_EQ(c.g, 0.0f) << "raster ties go to the first mesh";
        }
    }
}

// ---- camera inside a glass object, light inside an object
// --------------------------------

Scene floorBehindSphere(bool withSphere, float fogDensity) {
    Scene scene;
    scene.camera =
        CameraSettings{Vec3(0, 0, 0), Vec3(0, -0.5f, -1), Vec3(0, 1, 0), 60.0f, 32, 24};
    scene.ambientIntensity = Color(0.2f);
    scene.background = Color(0.1f, 0.2f, 0.3f);
    Material glass;
    glass.ambient = Color(0.0f);
    glass.diffuse = Color(0.0f);
    glass.transparency = 1.0f;
    glass.refractiveIndex = 1.5f;
    scene.materials = {plainMaterial(Color(0.8f)), glass};
    scene.lights = {PointLight{Color(1.0f), Vec3(0, 3, 0), Attenuation{}}};
    TriangleMesh floor = makeCheckerboard(Vec2(20, 20), glm::ivec2(10, 10), 0, 0);
    for (Vec3& p : floor.positions) p.y -= 2.0f;
    scene.meshes.push_back(floor);
    if (withSphere) scene.spheres = {AnalyticSphere{"glass", Vec3(0.0f), 1.0f, 1}};
    scene.fog = Fog{fogDensity, Color(0.6f), true};
    return scene;
}

TEST(ExtremeInside, CameraAtTheCentreOfAGlassSphere) {
    // The medium stack starts with the objects around the eye (mediaAroundEye), so the
    // sphere's surface is crossed leaving glass for air, and the stretch inside the glass
    // is not fogged. From the centre every ray crosses at normal incidence and goes
    // straight on, so with K_t = 1 the picture is the one without the sphere, except
    // that fog acts over d - R instead of d: I - I_atmo = e^(rho R) (I_without - I_atmo).
    for (float rho : {0.0f, 0.1f}) {
        RenderResult inside = raycastChecked(floorBehindSphere(true, rho));
        RenderResult without = raycastChecked(floorBehindSphere(false, rho));
        EXPECT_GT(inside.stats.secondaryRays, 0u);
        const Color atmo(0.6f);
        float gain = std::exp(rho * 1.0f);  // R = 1
        double worst = 0.0;
        for (size_t i = 0; i < inside.image.pixels().size(); ++i) {
            Vec3 d = (inside.image.pixels()[i] - atmo) -
                     gain * (without.image.pixels()[i] - atmo);
            worst = std::max({worst, double(std::abs(d.x)), double(std::abs(d.y)),
                              double(std::abs(d.z))});
        }
        EXPECT_LT(worst, 1e-4) << "rho " << rho;
        rasterChecked(floorBehindSphere(true, rho));
    }
    // Off centre (refraction bends, TIR possible) it stays finite.
    Scene offCentre = floorBehindSphere(true, 0.05f);
    offCentre.spheres[0].center = Vec3(0.4f, 0.3f, -0.2f);
    offCentre.settings.maxDepth = 100;
    raycastChecked(offCentre);
    rasterChecked(offCentre);
}

TEST(ExtremeInside, LightInsideAnOpaqueSphere) {
    // No shadows (the chapter leaves them out): the floor is lit through the sphere, and
    // the sphere's outside faces away from the light inside it (N.L < 0), so it shows
    // k_a I_a only.
    Scene scene =
        floorScene(PointLight{Color(1.0f), Vec3(0, 1, 0), Attenuation{0, 0, 1}});
    scene.camera.width = scene.camera.height = 33;  // pixel (16, 16) on the axis
    scene.camera.lookAt = Vec3(0, 1, 0);
    scene.spheres = {AnalyticSphere{"shell", Vec3(0, 1, 0), 0.5f, 0}};
    for (ShadingMode mode : {ShadingMode::Phong, ShadingMode::Gouraud}) {
        scene.settings.shading = mode;
        RenderResult result = raycastChecked(scene);
        EXPECT_NEAR(result.image.at(16, 16).r, 0.1f * 0.2f, 1e-7f);
        rasterChecked(scene);
    }
}

// ---- a 1x1 image
// --------------------------------------------------------------------------

TEST(ExtremeImage, OneByOnePixel) {
    Scene scene = floorScene(PointLight{Color(1.0f), Vec3(0, 2, 0), Attenuation{}});
    scene.camera.width = scene.camera.height = 1;
    for (int spp : {1, 4}) {
        scene.settings.samplesPerPixel = spp;
        RenderResult ray = raycastChecked(scene, diagnosticOptions(true));
        RenderResult raster = rasterChecked(scene);
        ASSERT_EQ(ray.image.width(), 1);
        ASSERT_EQ(ray.image.height(), 1);
        ASSERT_EQ(raster.image.width(), 1);
        EXPECT_GT(ray.image.at(0, 0).r, 0.1f);
        ASSERT_EQ(ray.primitiveIds.size(), 1u);
        EXPECT_NE(ray.primitiveIds[0], kNoPrimitive);
        if (spp == 1) {
            EXPECT_NEAR(ray.image.at(0, 0).r, raster.image.at(0, 0).r, 1e-4f);
        }
    }
}

}  // namespace
}  // namespace illum::extremes
