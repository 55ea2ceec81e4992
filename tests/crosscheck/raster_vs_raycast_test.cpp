// The two rendering paths check each other (Lecture 07 §IX against the ray-cast path):
// on opaque scenes they must see the same triangle at nearly every pixel and, there,
// agree on its intensity for each surface rendering method.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "engine/math/transform.h"
#include "engine/raster/render_raster.h"
#include "engine/raycast/render_raycast.h"
#include "engine/scene/scene_file.h"
#include "tests/test_support.h"

namespace illum {
namespace {

Material plastic(Color diffuse) {
    Material m;
    m.ambient = 0.3f * diffuse;
    m.diffuse = diffuse;
    m.specular = Color(0.4f);
    m.shininess = 30.0f;
    return m;
}

Scene sphereScene() {
    Scene scene;
    scene.camera = CameraSettings{
        Vec3(0.5f, 1.0f, 4.0f), Vec3(0.0f), Vec3(0, 1, 0), 35.0f, 160, 120};
    scene.ambientIntensity = Color(0.2f);
    scene.materials = {plastic(Color(0.7f, 0.4f, 0.3f))};
    scene.lights = {
        PointLight{Color(0.9f), Vec3(3, 4, 5), Attenuation{1, 0.02f, 0.01f}},
        DirectionalLight{Color(0.3f, 0.3f, 0.4f), glm::normalize(Vec3(1, -1, -0.5f))}};
    scene.meshes = {tessellateSphere(Vec3(0.0f), 1.0f, 256, 0)};
    return scene;
}

Scene cornellScene() {
    Scene scene = parseSceneFile(testing::sourcePath("scenes/cornell-box.json"));
    scene.camera.width = scene.camera.height = 128;
    scene.settings.samplesPerPixel = 1;
    return scene;
}

Scene bunnyScene() {
    Scene scene;
    scene.materials = {plastic(Color(0.8f, 0.75f, 0.7f))};
    loadObjMesh(testing::sourcePath("scenes/meshes/bunny/stanford-bunny.obj.gz"),
                Mat4(1.0f), "bunny", scene);
    // The bunny spans about x -0.095..0.061, y 0.033..0.187 (metres).
    scene.camera = CameraSettings{Vec3(-0.02f, 0.12f, 0.32f),
                                  Vec3(-0.017f, 0.11f, 0.0f),
                                  Vec3(0, 1, 0),
                                  38.0f,
                                  160,
                                  160};
    scene.ambientIntensity = Color(0.2f);
    scene.lights = {PointLight{Color(0.8f), Vec3(0.3f, 0.5f, 0.5f), Attenuation{}},
                    PointLight{Color(0.3f), Vec3(-0.4f, 0.2f, 0.3f), Attenuation{}}};
    return scene;
}

struct Agreement {
    double samePrimitive = 0.0;  // fraction of covered pixels where both see one triangle
    double rmse = 0.0;           // linear values, over those pixels
    int covered = 0;
};

Agreement compare(const RenderResult& a, const RenderResult& b) {
    Agreement agreement;
    int same = 0;
    double sumSquares = 0.0;
    for (size_t i = 0; i < a.primitiveIds.size(); ++i) {
        if (a.primitiveIds[i] == kNoPrimitive && b.primitiveIds[i] == kNoPrimitive)
            continue;
        ++agreement.covered;
        if (a.primitiveIds[i] != b.primitiveIds[i]) continue;
        ++same;
        Vec3 d = a.image.pixels()[i] - b.image.pixels()[i];
        sumSquares += glm::dot(d, d) / 3.0;
    }
    agreement.samePrimitive = agreement.covered ? double(same) / agreement.covered : 1.0;
    agreement.rmse = same ? std::sqrt(sumSquares / same) : 0.0;
    return agreement;
}

RenderResult raycast(const Scene& scene) {
    RenderOptions options;
    options.ids = true;
    return renderRaycast(scene, options);
}

RenderResult raster(const Scene& scene, Interpolation interpolation) {
    RasterOptions options;
    options.render.ids = true;
    options.interpolation = interpolation;
    return renderRaster(scene, options);
}

struct CrossCase {
    const char* scene;
    ShadingMode shading;
    // Flat shades the same centroid in both paths: only float rounding differs. Gouraud,
    // fast Phong and Phong interpolate with Embree's barycentrics against the scanline's
    // perspective-correct ones (equal up to float rounding, a few 1e-6), and Phong's hit
    // position comes from t along the ray against an interpolated position; the
    // vectorized ray-cast powf adds at most 2e-7 * (1 + n_s |log2 x|). Measured here: at
    // most 7e-7 in linear intensity; 1e-5 leaves a margin of 15 for other CPUs and
    // compilers, and is still 1/400 of one 8-bit step.
    double maxRmse;
};

void PrintTo(const CrossCase& c, std::ostream* out) {
    *out << c.scene << "/" << int(c.shading);
}

Scene sceneNamed(const std::string& name) {
    if (name == "sphere") return sphereScene();
    if (name == "cornell") return cornellScene();
    return bunnyScene();
}

std::string crossCaseName(const ::testing::TestParamInfo<CrossCase>& info) {
    static const char* names[] = {"flat", "gouraud", "fastphong", "phong"};
    return std::string(info.param.scene) + "_" + names[int(info.param.shading)];
}

class CrossCheck : public ::testing::TestWithParam<CrossCase> {};

TEST_P(CrossCheck, SamePrimitivesAndIntensities) {
    const CrossCase& c = GetParam();
    Scene scene = sceneNamed(c.scene);
    scene.settings.shading = c.shading;
    RenderResult a = raycast(scene), b = raster(scene, Interpolation::Perspective);
    Agreement agreement = compare(a, b);
    RecordProperty("samePrimitive", std::to_string(agreement.samePrimitive));
    RecordProperty("rmse", std::to_string(agreement.rmse));
    std::printf("%s shading %d: %.4f%% same primitive, RMSE %.3g over %d pixels\n",
                c.scene, int(c.shading), 100.0 * agreement.samePrimitive, agreement.rmse,
                agreement.covered);
    ASSERT_GT(agreement.covered, 1000);
    EXPECT_GE(agreement.samePrimitive, 0.99);
    EXPECT_LE(agreement.rmse, c.maxRmse);
}

INSTANTIATE_TEST_SUITE_P(
    OpaqueScenes, CrossCheck,
    ::testing::Values(CrossCase{"sphere", ShadingMode::Flat, 1e-5},
                      CrossCase{"sphere", ShadingMode::Gouraud, 1e-5},
                      CrossCase{"sphere", ShadingMode::FastPhong, 1e-5},
                      CrossCase{"sphere", ShadingMode::Phong, 1e-5},
                      CrossCase{"cornell", ShadingMode::Flat, 1e-5},
                      CrossCase{"cornell", ShadingMode::Gouraud, 1e-5},
                      CrossCase{"cornell", ShadingMode::Phong, 1e-5},
                      CrossCase{"bunny", ShadingMode::Flat, 1e-5},
                      CrossCase{"bunny", ShadingMode::Gouraud, 1e-5},
                      CrossCase{"bunny", ShadingMode::FastPhong, 1e-5},
                      CrossCase{"bunny", ShadingMode::Phong, 1e-5}),
    crossCaseName);

// An analytic sphere: exact in the ray-cast path, tessellated (256 segments) by the
// rasterizer; both report it under one id after the mesh triangles.
TEST(CrossCheck, AnalyticSphereIsOnePrimitiveInBothPaths) {
    Scene scene = sphereScene();
    scene.meshes = {makeQuad(Vec2(6, 6), 0)};
    for (Vec3& p : scene.meshes[0].positions) p.y -= 1.0f;
    scene.spheres = {AnalyticSphere{"ball", Vec3(0.0f), 1.0f, 0}};
    RenderResult a = raycast(scene), b = raster(scene, Interpolation::Perspective);
    Agreement agreement = compare(a, b);
    EXPECT_GE(agreement.samePrimitive, 0.99);
    // Facets of 1.4 degrees against the exact normal: close, not equal.
    EXPECT_LE(agreement.rmse, 0.01);
    EXPECT_EQ(a.primitiveIds[size_t(60) * 160 + 80], 2u);
}

// Screen-space interpolation is the chapter's approximation: measured, not zero, and
// larger under stronger perspective (a wall seen obliquely from nearer, wider).
TEST(CrossCheck, ScreenSpaceInterpolationErrorGrowsWithPerspective) {
    // A floor from z = 0 to -8, brighter at its far end where the light is: Gouraud's
    // vertex intensities differ, and interpolating them linearly on the screen shifts
    // the gradient towards the camera.
    auto error = [](Vec3 eye, float fov) {
        Scene scene;
        scene.camera = CameraSettings{eye, Vec3(0, 0, -4), Vec3(0, 1, 0), fov, 128, 96};
        scene.ambientIntensity = Color(0.1f);
        scene.materials = {plastic(Color(0.8f))};
        scene.lights = {PointLight{Color(2.0f), Vec3(0, 1, -8), Attenuation{1, 0, 0.3f}}};
        TriangleMesh floor = makeQuad(Vec2(4, 8), 0);
        for (Vec3& p : floor.positions) p.z -= 4.0f;
        scene.meshes = {floor};
        scene.settings.shading = ShadingMode::Gouraud;
        return compare(raster(scene, Interpolation::Perspective),
                       raster(scene, Interpolation::Screen))
            .rmse;
    };
    double mild = error(Vec3(0, 12, 20), 15.0f),
           strong = error(Vec3(0, 0.6f, 1.0f), 70.0f);
    RecordProperty("screenRmseMild", std::to_string(mild));
    RecordProperty("screenRmseStrong", std::to_string(strong));
    std::printf("screen-space Gouraud error: RMSE %.3g (mild), %.3g (strong)\n", mild,
                strong);
    EXPECT_GT(mild, 0.0);
    EXPECT_GT(strong, 2.0 * mild);
}

// The basic K_t blend: back-to-front in the rasterizer, straight rays in the ray-cast
// path; the same for non-overlapping convex objects (each pixel meets the surfaces in
// the order of their centroids' distance).
TEST(CrossCheck, BlendAgreesOnNonOverlappingConvexObjects) {
    Scene scene = sphereScene();
    Material glass = plastic(Color(0.2f, 0.4f, 0.6f));
    glass.transparency = 0.6f;
    glass.transmissionFilter = Color(0.9f, 1.0f, 0.8f);
    scene.materials.push_back(glass);
    Material floor = plastic(Color(0.6f));
    floor.specular = Color(0.0f);
    scene.materials.push_back(floor);
    scene.meshes = {tessellateSphere(Vec3(-0.8f, 0, 0), 0.6f, 128, 1),
                    tessellateSphere(Vec3(0.9f, 0.1f, -0.3f), 0.5f, 128, 1),
                    makeQuad(Vec2(8, 8), 2)};
    for (Vec3& p : scene.meshes[2].positions) p.y -= 1.0f;
    scene.settings.transparency = TransparencyModel::Blend;
    RenderResult a = raycast(scene), b = raster(scene, Interpolation::Perspective);
    Agreement agreement = compare(a, b);
    std::printf("blend: %.4f%% same primitive, RMSE %.3g\n",
                100.0 * agreement.samePrimitive, agreement.rmse);
    EXPECT_GE(agreement.samePrimitive, 0.99);
    // Interpolated positions of the surfaces behind, as above, plus their own silhouettes
    // seen through the front surface: a little looser.
    EXPECT_LE(agreement.rmse, 1e-3);
}

}  // namespace
}  // namespace illum
