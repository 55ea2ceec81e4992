// parseGltfScene over the small files tests/tools/make_gltf.py writes into
// tests/data/gltf (one feature each, checked in closed form) and tests/data/gltf/bad (one
// defect each; bad/manifest.json names the glTF JSON path each error must name).

#include "engine/scene/gltf_file.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <variant>
#include <vector>

#include "engine/core/error.h"
#include "engine/raycast/render_raycast.h"
#include "engine/scene/gltf_mapping.h"
#include "engine/scene/scene_file.h"
#include "tests/test_support.h"

namespace illum {
namespace {

std::string gltfPath(const std::string& name) {
    return testing::sourcePath("tests/data/gltf/" + name);
}

Scene load(const std::string& name, const GltfSceneOptions& options = {},
           GltfContents* contents = nullptr) {
    return parseGltfScene(gltfPath(name), SceneFiles(), options, contents);
}

Scene loadWithCamera(const std::string& name, const std::string& camera) {
    GltfSceneOptions options;
    options.camera = camera;
    return load(name, options);
}

constexpr float kTolerance = 1e-5f;

void expectNear(Vec3 actual, Vec3 expected, float tolerance = kTolerance) {
    EXPECT_NEAR(actual.x, expected.x, tolerance) << "x";
    EXPECT_NEAR(actual.y, expected.y, tolerance) << "y";
    EXPECT_NEAR(actual.z, expected.z, tolerance) << "z";
}

Vec3 world(const Scene& scene, Vec3 scenePosition) {
    return Vec3(scene.worldOrigin + glm::dvec3(scenePosition));
}

// Every triangle's three corners in world space, in the order the mesh lists them.
std::vector<std::array<Vec3, 3>> worldTriangles(const Scene& scene) {
    std::vector<std::array<Vec3, 3>> triangles;
    for (const TriangleMesh& mesh : scene.meshes) {
        for (const glm::uvec3& t : mesh.triangles) {
            triangles.push_back({world(scene, mesh.positions[t.x]),
                                 world(scene, mesh.positions[t.y]),
                                 world(scene, mesh.positions[t.z])});
        }
    }
    return triangles;
}

Vec3 faceNormal(const std::array<Vec3, 3>& t) {
    return glm::normalize(glm::cross(t[1] - t[0], t[2] - t[0]));
}

bool near(Vec3 a, Vec3 b, float tolerance = kTolerance) {
    return glm::all(glm::lessThanEqual(glm::abs(a - b), Vec3(tolerance)));
}

// Every vertex of the scene, in world space.
std::vector<Vec3> worldVertices(const Scene& scene) {
    std::vector<Vec3> vertices;
    for (const TriangleMesh& mesh : scene.meshes)
        for (Vec3 p : mesh.positions) vertices.push_back(world(scene, p));
    return vertices;
}

// Whether some vertex of `vertices` is at `p`.
bool hasVertex(const std::vector<Vec3>& vertices, Vec3 p) {
    return std::any_of(vertices.begin(), vertices.end(),
                       [&](Vec3 v) { return near(v, p); });
}

void expectUnitNormals(const Scene& scene) {
    for (const TriangleMesh& mesh : scene.meshes) {
        ASSERT_EQ(mesh.normals.size(), mesh.positions.size()) << mesh.name;
        for (Vec3 n : mesh.normals) EXPECT_NEAR(glm::length(n), 1.0f, 1e-5f) << mesh.name;
        ASSERT_EQ(mesh.materialIds.size(), mesh.triangles.size()) << mesh.name;
        for (uint32_t id : mesh.materialIds) EXPECT_LT(id, scene.materials.size());
    }
}

size_t countWarnings(const Scene& scene, const std::string& word) {
    return size_t(std::count_if(
        scene.warnings.begin(), scene.warnings.end(),
        [&](const std::string& w) { return w.find(word) != std::string::npos; }));
}

std::string allWarnings(const Scene& scene) {
    std::string text;
    for (const std::string& w : scene.warnings) text += "\n  " + w;
    return text;
}

template <typename Kind>
std::vector<Kind> lightsOf(const Scene& scene) {
    std::vector<Kind> lights;
    for (const Light& light : scene.lights)
        if (const Kind* kind = std::get_if<Kind>(&light)) lights.push_back(*kind);
    return lights;
}

void expectAttenuation(const Attenuation& actual, const Attenuation& expected) {
    EXPECT_FLOAT_EQ(actual.a0, expected.a0);
    EXPECT_FLOAT_EQ(actual.a1, expected.a1);
    EXPECT_FLOAT_EQ(actual.a2, expected.a2);
}

Vec3 viewDirection(const CameraSettings& camera) {
    return glm::normalize(camera.lookAt - camera.eye);
}

const Material& firstMaterial(const Scene& scene) {
    return scene.materials.at(scene.meshes.at(0).materialIds.at(0));
}

TEST(GltfFile, IsGltfPathByExtension) {
    EXPECT_TRUE(isGltfPath("a/b/model.gltf"));
    EXPECT_TRUE(isGltfPath("model.GLB"));
    EXPECT_TRUE(isGltfPath("x.GlTf"));
    EXPECT_FALSE(isGltfPath("model.obj"));
    EXPECT_FALSE(isGltfPath("gltf"));
    EXPECT_FALSE(isGltfPath("model.gltf.json"));
}

// quad.gltf with a separate .bin, the same with a data URI, and as a .glb: the unit quad
// facing a camera 2 units away on +z, lit by a point light beside the camera.
class GltfQuad : public ::testing::TestWithParam<const char*> {};

TEST_P(GltfQuad, QuadCameraAndLight) {
    GltfContents contents;
    Scene scene = load(GetParam(), {}, &contents);
    EXPECT_TRUE(contents.camera);
    EXPECT_EQ(contents.lights, 1u);
    EXPECT_TRUE(scene.warnings.empty()) << allWarnings(scene);

    ASSERT_EQ(scene.triangleCount(), 2u);
    std::vector<Vec3> vertices = worldVertices(scene);
    for (Vec3 corner : {Vec3(-0.5f, -0.5f, 0), Vec3(0.5f, -0.5f, 0), Vec3(0.5f, 0.5f, 0),
                        Vec3(-0.5f, 0.5f, 0)}) {
        EXPECT_TRUE(hasVertex(vertices, corner)) << corner.x << " " << corner.y;
    }
    for (const auto& triangle : worldTriangles(scene))
        expectNear(faceNormal(triangle), Vec3(0, 0, 1));
    expectUnitNormals(scene);
    for (Vec3 n : scene.meshes[0].normals) expectNear(n, Vec3(0, 0, 1));

    // The camera: at (0, 0, 2) looking down -z, yfov 0.8 rad, aspect 1.6.
    expectNear(world(scene, scene.camera.eye), Vec3(0, 0, 2));
    expectNear(viewDirection(scene.camera), Vec3(0, 0, -1));
    EXPECT_GT(glm::dot(glm::normalize(scene.camera.up), Vec3(0, 1, 0)), 0.999f);
    EXPECT_NEAR(scene.camera.fovYDegrees, glm::degrees(0.8f), 1e-4f);
    EXPECT_EQ(scene.camera.width, 640);
    EXPECT_EQ(scene.camera.height, 400);
    expectNear(scene.ambientIntensity, Vec3(0));
    expectNear(scene.background, Vec3(0));

    // The light: white x 3 at (0.5, 0.5, 2), inverse square.
    auto points = lightsOf<PointLight>(scene);
    ASSERT_EQ(points.size(), 1u);
    expectNear(points[0].intensity, Color(3.0f));
    expectNear(world(scene, points[0].position), Vec3(0.5f, 0.5f, 2));
    expectAttenuation(points[0].attenuation, attenuationForRange(std::nullopt));

    // The material "red": base (0.8, 0.1, 0.1), dielectric, roughness 0.6.
    const Material& red = firstMaterial(scene);
    GltfSurface surface =
        surfaceFromMetallicRoughness(Color(0.8f, 0.1f, 0.1f), 0.0f, 1.5f, 1.0f, Color(1));
    expectNear(red.diffuse, surface.diffuse);
    expectNear(red.specular, surface.specular);
    EXPECT_FLOAT_EQ(red.shininess, shininessFromRoughness(0.6f));
    EXPECT_EQ(red.transparency, 0.0f);
    expectNear(red.emission, Color(0));
}

INSTANTIATE_TEST_SUITE_P(Forms, GltfQuad,
                         ::testing::Values("quad.gltf", "quad_embedded.gltf",
                                           "quad_glb.glb"));

TEST(GltfFile, ReadsThroughGivenFiles) {
    // Every byte through the SceneFiles: the .gltf and its .bin given by path alone.
    auto bytesOf = [](const std::string& path) {
        std::ifstream in(path, std::ios::binary);
        std::ostringstream text;
        text << in.rdbuf();
        return text.str();
    };
    std::map<std::string, std::string> files;
    for (const char* name : {"quad.gltf", "quad.bin"}) {
        files[std::string("given/") + name] = bytesOf(gltfPath(name));
    }
    Scene scene = parseGltfScene("given/quad.gltf", SceneFiles(files));
    EXPECT_EQ(scene.triangleCount(), 2u);
    EXPECT_THROW(
        parseGltfScene("given/quad.gltf",
                       SceneFiles({{"given/quad.gltf", files["given/quad.gltf"]}})),
        SceneError);
}

TEST(GltfFile, CubeWithNormals) {
    Scene scene = load("cube_normals.gltf");
    ASSERT_EQ(scene.meshes.size(), 1u);
    const TriangleMesh& mesh = scene.meshes[0];
    EXPECT_EQ(mesh.positions.size(), 24u);
    EXPECT_EQ(mesh.triangles.size(), 12u);
    expectUnitNormals(scene);
    // The file's normals, one axis each, outward; each triangle wound to agree.
    for (size_t i = 0; i < mesh.positions.size(); ++i) {
        Vec3 n = mesh.normals[i], p = world(scene, mesh.positions[i]);
        EXPECT_NEAR(glm::dot(n, p), 0.5f, kTolerance);
        EXPECT_NEAR(std::abs(n.x) + std::abs(n.y) + std::abs(n.z), 1.0f, kTolerance);
    }
    for (const glm::uvec3& t : mesh.triangles) {
        Vec3 face = glm::cross(mesh.positions[t.y] - mesh.positions[t.x],
                               mesh.positions[t.z] - mesh.positions[t.x]);
        expectNear(glm::normalize(face), mesh.normals[t.x]);
    }
}

TEST(GltfFile, CubeWithoutNormalsGetsFlatOnes) {
    // glTF: without NORMAL, flat normals; every triangle's corners get its own.
    Scene scene = load("cube_no_normals.gltf");
    ASSERT_EQ(scene.meshes.size(), 1u);
    const TriangleMesh& mesh = scene.meshes[0];
    EXPECT_EQ(mesh.triangles.size(), 12u);
    expectUnitNormals(scene);
    for (const glm::uvec3& t : mesh.triangles) {
        Vec3 face = glm::normalize(glm::cross(mesh.positions[t.y] - mesh.positions[t.x],
                                              mesh.positions[t.z] - mesh.positions[t.x]));
        // Outward (the file winds every face so), along one axis.
        Vec3 centre = world(
            scene,
            (mesh.positions[t.x] + mesh.positions[t.y] + mesh.positions[t.z]) / 3.0f);
        EXPECT_GT(glm::dot(face, centre), 0.0f);
        EXPECT_NEAR(std::abs(face.x) + std::abs(face.y) + std::abs(face.z), 1.0f,
                    kTolerance);
        for (int corner = 0; corner < 3; ++corner)
            expectNear(mesh.normals[t[corner]], face);
    }
}

// The triangle (1,0,0), (0,1,0), (0,0,1) under a chain three deep: translate (1, 2, 3),
// turn 90 degrees about z, then translate (0.5, 0, 0) and scale (2, 3, 4).
class GltfHierarchy : public ::testing::TestWithParam<const char*> {};

TEST_P(GltfHierarchy, ParentChainThreeDeep) {
    Scene scene = load(GetParam());
    auto triangles = worldTriangles(scene);
    ASSERT_EQ(triangles.size(), 1u);
    // Scale: (2.5,0,0), (0.5,3,0), (0.5,0,4); turn (x,y) -> (-y,x); then + (1, 2, 3).
    expectNear(triangles[0][0], Vec3(1, 4.5f, 3));
    expectNear(triangles[0][1], Vec3(-2, 2.5f, 3));
    expectNear(triangles[0][2], Vec3(1, 2.5f, 7));
    // No NORMAL: computed, the flat triangle's own, (-8, 12, 6) / sqrt(244).
    expectUnitNormals(scene);
    Vec3 expected = glm::normalize(Vec3(-8, 12, 6));
    for (Vec3 n : scene.meshes[0].normals) expectNear(n, expected);
}

INSTANTIATE_TEST_SUITE_P(TrsAndMatrix, GltfHierarchy,
                         ::testing::Values("hierarchy_trs.gltf",
                                           "hierarchy_matrix.gltf"));

TEST(GltfFile, MeshUsedByTwoNodesIsInstancedTwice) {
    Scene scene = load("instancing.gltf");
    EXPECT_EQ(scene.triangleCount(), 4u);
    std::vector<Vec3> vertices = worldVertices(scene);
    for (float x : {-2.5f, -1.5f, 1.5f, 2.5f}) {
        for (float y : {-0.5f, 0.5f}) EXPECT_TRUE(hasVertex(vertices, Vec3(x, y, 0)));
    }
    size_t left = size_t(
        std::count_if(vertices.begin(), vertices.end(), [](Vec3 v) { return v.x < 0; }));
    EXPECT_EQ(left * 2, vertices.size());
}

TEST(GltfFile, NoScenesDrawsTheRootNodes) {
    Scene scene = load("no_scenes.gltf");
    EXPECT_EQ(scene.triangleCount(), 4u);
    std::vector<Vec3> vertices = worldVertices(scene);
    EXPECT_TRUE(hasVertex(vertices, Vec3(3.5f, 0.5f, 0)));
    EXPECT_TRUE(hasVertex(vertices, Vec3(3.5f, 0.5f, 1)));
}

TEST(GltfFile, FirstPerspectiveCameraByDefault) {
    // cameras[0] is orthographic: skipped with a warning; "wide" is the first
    // perspective.
    GltfContents contents;
    Scene scene = load("cameras.gltf", {}, &contents);
    EXPECT_TRUE(contents.camera);
    EXPECT_EQ(countWarnings(scene, "cameras[0] is not a perspective"), 1u)
        << allWarnings(scene);
    expectNear(world(scene, scene.camera.eye), Vec3(0, 1, 5));
    expectNear(viewDirection(scene.camera), Vec3(0, 0, -1));
    EXPECT_NEAR(scene.camera.fovYDegrees, glm::degrees(1.2f), 1e-4f);
    EXPECT_EQ(scene.camera.width, 640);
    EXPECT_EQ(scene.camera.height, 320);
}

TEST(GltfFile, CameraByNameOrIndex) {
    for (const char* which : {"close", "2"}) {
        SCOPED_TRACE(which);
        // "close": at (3, 0, 0) turned 90 degrees about y, looking down -x; no
        // aspectRatio: 640 x 480.
        Scene scene = loadWithCamera("cameras.gltf", which);
        expectNear(world(scene, scene.camera.eye), Vec3(3, 0, 0));
        expectNear(viewDirection(scene.camera), Vec3(-1, 0, 0));
        EXPECT_GT(glm::dot(glm::normalize(scene.camera.up), Vec3(0, 1, 0)), 0.999f);
        EXPECT_NEAR(scene.camera.fovYDegrees, glm::degrees(0.4f), 1e-4f);
        EXPECT_EQ(scene.camera.width, 640);
        EXPECT_EQ(scene.camera.height, 480);
        // The quad at the origin, seen from the camera's eye.
        expectNear(world(scene, scene.meshes.at(0).positions.at(0)),
                   Vec3(-0.5f, -0.5f, 0));
    }
    Scene wide = loadWithCamera("cameras.gltf", "1");
    EXPECT_EQ(wide.camera.height, 320);
    Scene named = loadWithCamera("cameras.gltf", "wide");
    EXPECT_EQ(named.camera.height, 320);
    for (const char* missing : {"nope", "3", "ortho", "0", "-1"}) {
        SCOPED_TRACE(missing);
        EXPECT_THROW(loadWithCamera("cameras.gltf", missing), SceneError);
    }
}

TEST(GltfFile, OnlyAnOrthographicCameraIsNoCamera) {
    GltfContents contents;
    contents.camera = true;
    Scene scene = load("camera_orthographic_only.gltf", {}, &contents);
    EXPECT_FALSE(contents.camera);
    EXPECT_EQ(countWarnings(scene, "cameras[0] is not a perspective"), 1u)
        << allWarnings(scene);
    // The default camera, world origin 0.
    EXPECT_EQ(scene.worldOrigin, glm::dvec3(0.0));
    CameraSettings defaults;
    expectNear(scene.camera.eye, defaults.eye);
    expectNear(scene.camera.lookAt, defaults.lookAt);
}

TEST(GltfFile, PointLightsWithAndWithoutRange) {
    GltfContents contents;
    Scene scene = load("lights_point.gltf", {}, &contents);
    EXPECT_FALSE(contents.camera);
    EXPECT_EQ(contents.lights, 2u);
    auto points = lightsOf<PointLight>(scene);
    ASSERT_EQ(points.size(), 2u);
    // Colour x intensity; the file's order.
    expectNear(points[0].intensity, Color(4.0f, 2.0f, 1.0f));
    expectNear(world(scene, points[0].position), Vec3(1, 2, 3));
    expectAttenuation(points[0].attenuation, attenuationForRange(10.0));
    EXPECT_GT(points[0].attenuation.a1, 0.0f);
    expectNear(points[1].intensity, Color(2.0f));
    expectNear(world(scene, points[1].position), Vec3(-1, 0, 0));
    expectAttenuation(points[1].attenuation, Attenuation{0.0f, 0.0f, 1.0f});
}

TEST(GltfFile, SpotLightCone) {
    GltfContents contents;
    Scene scene = load("light_spot.gltf", {}, &contents);
    EXPECT_EQ(contents.lights, 1u);
    auto spots = lightsOf<SpotLight>(scene);
    ASSERT_EQ(spots.size(), 1u);
    const SpotLight& spot = spots[0];
    expectNear(spot.intensity, Color(5.0f, 10.0f, 5.0f));
    expectNear(world(scene, spot.position), Vec3(0, 4, 0));
    expectNear(spot.axis, Vec3(0, -1, 0));
    SpotConeFit fit = fitSpotCone(0.2, 0.6);
    EXPECT_FLOAT_EQ(spot.cosCutoff, fit.cosCutoff);
    // theta_e between the inner and the outer angle.
    EXPECT_GE(spot.cosCutoff, std::cos(0.6f));
    EXPECT_LE(spot.cosCutoff, std::cos(0.2f));
    EXPECT_FLOAT_EQ(spot.angularExponent, fit.angularExponent);
    expectAttenuation(spot.attenuation, attenuationForRange(20.0));
}

// Blender writes a spot of blend 0 with innerConeAngle equal to outerConeAngle (the spec
// asks for less): read as a hard edge at the outer angle, the chapter's cone with a_e
// near 0; an inner angle beyond the outer is still refused, naming the key.
TEST(GltfFile, SpotOfBlendZeroIsAHardEdge) {
    std::ifstream in(gltfPath("light_spot.gltf"));
    std::stringstream text;
    text << in.rdbuf();
    auto withInner = [&](const std::string& inner) {
        std::string edited = text.str();
        size_t at = edited.find("\"innerConeAngle\": 0.2");
        EXPECT_NE(at, std::string::npos);
        edited.replace(at, std::string("\"innerConeAngle\": 0.2").size(),
                       "\"innerConeAngle\": " + inner);
        // Beside a copy of its buffer, light_spot.bin.
        std::filesystem::path folder =
            std::filesystem::path(::testing::TempDir()) / ("spot_inner_" + inner);
        std::filesystem::create_directories(folder);
        std::filesystem::copy_file(gltfPath("light_spot.bin"), folder / "light_spot.bin",
                                   std::filesystem::copy_options::overwrite_existing);
        std::filesystem::path path = folder / "light_spot.gltf";
        std::ofstream(path) << edited;
        return path.string();
    };
    Scene scene = parseGltfScene(withInner("0.6"), SceneFiles(), {});
    auto spots = lightsOf<SpotLight>(scene);
    ASSERT_EQ(spots.size(), 1u);
    EXPECT_FLOAT_EQ(spots[0].cosCutoff, std::cos(0.6f));
    EXPECT_LT(spots[0].angularExponent, 1.0f);
    SpotConeFit fit = fitSpotCone(0.6, 0.6);
    EXPECT_LT(fit.largestDifference,
              1.0f);  // only the spec's 1e-3 ramp in cos at the edge

    try {
        parseGltfScene(withInner("0.7"), SceneFiles(), {});
        ADD_FAILURE() << "no error for innerConeAngle > outerConeAngle";
    } catch (const SceneError& error) {
        EXPECT_EQ(error.key(),
                  "extensions.KHR_lights_punctual.lights[0].spot.innerConeAngle");
        EXPECT_EQ(error.message(), "expected an angle in [0, outerConeAngle]");
    }
}

TEST(GltfFile, DirectionalLightTurnedByItsNodes) {
    Scene scene = load("light_directional.gltf");
    auto suns = lightsOf<DirectionalLight>(scene);
    ASSERT_EQ(suns.size(), 1u);
    expectNear(suns[0].intensity, Color(3.0f, 3.0f, 2.4f));
    expectNear(suns[0].direction, glm::normalize(Vec3(-1, -1, 0)));
}

struct MaterialCase {
    const char* file;
    Color base;
    float metallic, roughness;
};

class GltfOpaqueMaterial : public ::testing::TestWithParam<MaterialCase> {};

TEST_P(GltfOpaqueMaterial, MetallicRoughnessAsTheMappingSays) {
    const MaterialCase& c = GetParam();
    Scene scene = load(c.file);
    const Material& m = firstMaterial(scene);
    GltfSurface surface =
        surfaceFromMetallicRoughness(c.base, c.metallic, 1.5f, 1.0f, Color(1.0f));
    expectNear(m.diffuse, surface.diffuse);
    expectNear(m.specular, surface.specular);
    EXPECT_FLOAT_EQ(m.shininess, shininessFromRoughness(c.roughness));
    EXPECT_EQ(m.transparency, 0.0f);
    expectNear(m.emission, Color(0.0f));
    EXPECT_TRUE(scene.warnings.empty()) << allWarnings(scene);
}

INSTANTIATE_TEST_SUITE_P(
    Files, GltfOpaqueMaterial,
    ::testing::Values(
        MaterialCase{"material_metallic.gltf", {0.9f, 0.6f, 0.2f}, 1.0f, 0.3f},
        MaterialCase{"material_rough.gltf", {0.2f, 0.5f, 0.8f}, 0.0f, 1.0f},
        MaterialCase{"material_smooth.gltf", {0.5f, 0.5f, 0.5f}, 0.0f, 0.05f}));

TEST(GltfFile, MetallicAndRoughExtremes) {
    // Metal: no diffuse, its specular the base colour; roughness 1: n_s = 1.
    const Material metal = firstMaterial(load("material_metallic.gltf"));
    expectNear(metal.diffuse, Color(0.0f));
    expectNear(metal.specular, Color(0.9f, 0.6f, 0.2f));
    const Material rough = firstMaterial(load("material_rough.gltf"));
    expectNear(rough.diffuse, Color(0.2f, 0.5f, 0.8f));
    expectNear(rough.specular, Color(0.04f));
    EXPECT_FLOAT_EQ(rough.shininess, 1.0f);
    const Material smooth = firstMaterial(load("material_smooth.gltf"));
    EXPECT_GT(smooth.shininess, 100.0f);
}

TEST(GltfFile, EmissiveStrength) {
    const Material m = firstMaterial(load("material_emissive.gltf"));
    expectNear(m.emission, Color(5.0f, 2.5f, 1.0f));
}

TEST(GltfFile, SpecularExtension) {
    const Material m = firstMaterial(load("material_specular.gltf"));
    GltfSurface surface = surfaceFromMetallicRoughness(Color(0.6f), 0.0f, 1.5f, 0.5f,
                                                       Color(1.0f, 0.5f, 0.25f));
    expectNear(m.diffuse, surface.diffuse);
    expectNear(m.specular, surface.specular);
    expectNear(m.specular, Color(0.02f, 0.01f, 0.005f));
    EXPECT_FLOAT_EQ(m.shininess, shininessFromRoughness(0.4f));
}

TEST(GltfFile, GlassWithVolumeIsAMedium) {
    Scene scene = load("material_glass.gltf");
    EXPECT_TRUE(scene.warnings.empty()) << allWarnings(scene);
    const Material m = firstMaterial(scene);
    EXPECT_FLOAT_EQ(m.transparency, 1.0f);
    EXPECT_FLOAT_EQ(m.refractiveIndex, 1.5f);
    ASSERT_TRUE(m.thin.has_value());
    EXPECT_FALSE(*m.thin);
    for (int i = 0; i < 3; ++i) {
        EXPECT_GT(m.transmissionFilter[i], 0.0f);
        EXPECT_LE(m.transmissionFilter[i], 1.0f);
    }
    // Tinted by the attenuation colour (0.9, 0.8, 0.7), what white light becomes over
    // attenuationDistance 2: the thickness 1 is crossed at two surfaces, each filtering
    // with half of it, (0.9, 0.8, 0.7)^(1 / 4) (the base colour is white).
    expectNear(m.transmissionFilter, glm::pow(Color(0.9f, 0.8f, 0.7f), Color(0.25f)));
}

TEST(GltfFile, TransmissionWithoutVolumeIsThin) {
    const Material m = firstMaterial(load("material_thin.gltf"));
    EXPECT_FLOAT_EQ(m.transparency, 0.8f);
    EXPECT_FLOAT_EQ(m.refractiveIndex, 1.4f);
    ASSERT_TRUE(m.thin.has_value());
    EXPECT_TRUE(*m.thin);
    // A thin wall tints by its base colour.
    expectNear(m.transmissionFilter, Color(0.9f, 0.9f, 1.0f));
}

// A baseColorTexture whose image is a PNG in a data URI or in a .glb's buffer: bound,
// its bytes carried by the TextureImage, the material's constants its factors as before
// (a uri that does not exist is bad/missing_texture.gltf).
class GltfTexture : public ::testing::TestWithParam<const char*> {};

TEST_P(GltfTexture, EmbeddedImagesCarryTheirBytes) {
    Scene scene = load(GetParam());
    // The quad has no TEXCOORD_0: warned of once.
    EXPECT_EQ(scene.warnings.size(), 1u) << allWarnings(scene);
    EXPECT_EQ(countWarnings(scene, "no TEXCOORD"), 1u) << allWarnings(scene);
    EXPECT_EQ(scene.triangleCount(), 2u);
    const Material m = firstMaterial(scene);
    GltfSurface surface =
        surfaceFromMetallicRoughness(Color(0.7f), 0.0f, 1.5f, 1.0f, Color(1.0f));
    expectNear(m.diffuse, surface.diffuse);
    ASSERT_TRUE(m.textured());
    const MaterialTextures& t = scene.materialTextures.at(m.textures);
    ASSERT_TRUE(t.baseColor.has_value());
    ASSERT_EQ(scene.textures.size(), 1u);
    const TextureImage& image = scene.textures[t.baseColor->image];
    ASSERT_TRUE(image.bytes);
    ASSERT_GE(image.bytes->size(), 8u);
    EXPECT_EQ(std::string(image.bytes->begin(), image.bytes->begin() + 4), "\x89PNG");
    EXPECT_NE(image.path.find("#images[0]"), std::string::npos);
    EXPECT_EQ(image.colorSpace, TextureColorSpace::Srgb);
}

INSTANTIATE_TEST_SUITE_P(Images, GltfTexture,
                         ::testing::Values("material_texture_data_uri.gltf",
                                           "material_texture_glb.glb"));

// A textured material's model constants are its own (Blender's export: metallic 0,
// KHR_materials_ior 1.45, KHR_materials_specular colour 0), as its untextured mapping
// reads them; not MaterialTextures' defaults, which made a textured floor a metal.
TEST(GltfFile, TexturedMaterialsKeepTheirMetallicAndSpecular) {
    Scene scene = parseGltfScene(
        testing::sourcePath("tests/data/blender/textured/scene.glb"), SceneFiles(), {});
    const Material* floor = nullptr;
    for (const Material& m : scene.materials)
        if (m.name.find(":floor") != std::string::npos) floor = &m;
    ASSERT_TRUE(floor && floor->textured());
    const MaterialTextures& t = scene.materialTextures.at(floor->textures);
    ASSERT_TRUE(t.baseColor);
    EXPECT_FALSE(t.metallicRoughness);
    EXPECT_EQ(t.metallicFactor, 0.0f);
    EXPECT_NEAR(t.ior, 1.45f, 1e-6f);
    expectNear(t.specularColor, Color(0.0f));
    EXPECT_NEAR(t.ior, floor->refractiveIndex, 1e-6f);
}

// Strips, fans and unindexed lists: every triangle wound counter-clockwise seen from +z.
struct PrimitiveCase {
    const char* file;
    size_t triangles;
};

class GltfPrimitive : public ::testing::TestWithParam<PrimitiveCase> {};

TEST_P(GltfPrimitive, TrianglesFacePlusZ) {
    Scene scene = load(GetParam().file);
    auto triangles = worldTriangles(scene);
    ASSERT_EQ(triangles.size(), GetParam().triangles);
    for (const auto& triangle : triangles)
        expectNear(faceNormal(triangle), Vec3(0, 0, 1));
    expectUnitNormals(scene);
    for (const TriangleMesh& mesh : scene.meshes)
        for (Vec3 n : mesh.normals) expectNear(n, Vec3(0, 0, 1));
}

INSTANTIATE_TEST_SUITE_P(Modes, GltfPrimitive,
                         ::testing::Values(PrimitiveCase{"strip.gltf", 3},
                                           PrimitiveCase{"fan.gltf", 4},
                                           PrimitiveCase{"triangles_unindexed.gltf", 2},
                                           PrimitiveCase{"indices_u8.gltf", 2},
                                           PrimitiveCase{"indices_u16.gltf", 2},
                                           PrimitiveCase{"indices_u32.gltf", 2}));

TEST(GltfFile, PointsAreNotDrawn) {
    // A primitive of points (mode 0) is skipped with a warning: here the only one, so
    // the scene has no triangles.
    Scene scene = load("points_only.gltf");
    EXPECT_EQ(scene.triangleCount(), 0u);
    EXPECT_EQ(countWarnings(scene, "meshes[0].primitives[0]: points are not drawn"), 1u)
        << allWarnings(scene);
}

TEST(GltfFile, StripAndFanCorners) {
    // The strip's 3 triangles cover the unit squares [0,1]^2 and half of [1,2]x[0,1].
    auto strip = worldTriangles(load("strip.gltf"));
    ASSERT_EQ(strip.size(), 3u);
    float area = 0.0f;
    for (const auto& t : strip) area += glm::length(glm::cross(t[1] - t[0], t[2] - t[0]));
    EXPECT_NEAR(area / 2.0f, 1.5f, kTolerance);
    // The fan: each triangle holds the centre (0, 0, 0); their rims are consecutive.
    auto fan = worldTriangles(load("fan.gltf"));
    ASSERT_EQ(fan.size(), 4u);
    for (size_t i = 0; i < fan.size(); ++i) {
        const auto& t = fan[i];
        EXPECT_TRUE(near(t[0], Vec3(0)) || near(t[1], Vec3(0)) || near(t[2], Vec3(0)));
        float rimAngle = glm::radians(45.0f * float(i));
        Vec3 rim(std::cos(rimAngle), std::sin(rimAngle), 0);
        EXPECT_TRUE(near(t[0], rim) || near(t[1], rim) || near(t[2], rim)) << i;
    }
}

TEST(GltfFile, InterleavedPositionsAndNormals) {
    // One bufferView of stride 24: position, then normal (0, 0, -1); wound to face -z.
    Scene scene = load("interleaved.gltf");
    auto triangles = worldTriangles(scene);
    ASSERT_EQ(triangles.size(), 2u);
    for (const auto& triangle : triangles)
        expectNear(faceNormal(triangle), Vec3(0, 0, -1));
    std::vector<Vec3> vertices = worldVertices(scene);
    EXPECT_TRUE(hasVertex(vertices, Vec3(0.5f, -0.5f, 0)));
    EXPECT_TRUE(hasVertex(vertices, Vec3(-0.5f, 0.5f, 0)));
    for (Vec3 n : scene.meshes.at(0).normals) expectNear(n, Vec3(0, 0, -1));
}

TEST(GltfFile, IndexTypesGiveTheSameTriangles) {
    auto u16 = worldTriangles(load("indices_u16.gltf"));
    for (const char* other : {"indices_u8.gltf", "indices_u32.gltf"}) {
        auto triangles = worldTriangles(load(other));
        ASSERT_EQ(triangles.size(), u16.size()) << other;
        for (size_t i = 0; i < u16.size(); ++i)
            for (int k = 0; k < 3; ++k) expectNear(triangles[i][k], u16[i][k]);
    }
}

// Every good file renders (small) to finite pixels.
TEST(GltfFile, QuadRendersFinite) {
    Scene scene = load("quad.gltf");
    scene.camera.width = 32;
    scene.camera.height = 20;
    RenderResult result = renderRaycast(scene);
    ASSERT_EQ(result.image.width(), 32);
    ASSERT_EQ(result.image.height(), 20);
    EXPECT_EQ(result.stats.nonFinitePixels, 0u);
    for (const Color& c : result.image.pixels())
        EXPECT_TRUE(std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b));
    // The red quad fills the middle of the view, lit from beside the camera.
    Color centre = result.image.at(16, 10);
    EXPECT_GT(centre.r, 0.05f);
    EXPECT_GT(centre.r, 2.0f * centre.g);
    // The corner sees past the quad: the black background.
    expectNear(result.image.at(0, 0), Color(0.0f));
}

TEST(GltfFile, GlassAndLightsRenderFinite) {
    for (const char* name :
         {"material_glass.gltf", "material_thin.gltf", "lights_point.gltf",
          "cube_no_normals.gltf", "material_emissive.gltf"}) {
        SCOPED_TRACE(name);
        GltfContents contents;
        Scene scene = load(name, {}, &contents);
        // No camera in these: the default one, at (0, 0, 5) looking at the origin.
        EXPECT_FALSE(contents.camera);
        scene.camera.width = 24;
        scene.camera.height = 16;
        if (scene.lights.empty())
            scene.lights.push_back(PointLight{Color(20.0f), Vec3(1, 2, 4)});
        RenderResult result = renderRaycast(scene);
        EXPECT_EQ(result.stats.nonFinitePixels, 0u);
        float sum = 0.0f;
        for (const Color& c : result.image.pixels()) {
            ASSERT_TRUE(std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b));
            sum += c.r + c.g + c.b;
        }
        // The glass cube (K_t 1) shows only the black background through itself.
        if (firstMaterial(scene).transparency < 1.0f) {
            EXPECT_GT(sum, 0.0f);
        } else {
            EXPECT_GT(result.stats.secondaryRays, 0u);
        }
    }
}

// The bad files: each a SceneError naming the file and the manifest's glTF JSON path.
// (make_gltf.py can mark an entry "known_bug": what the importer does not yet refuse as
// it should. There are none; such an entry fails here.)
struct BadFile {
    std::string file, path, defect, knownBug;
};

std::vector<BadFile> badFiles() {
    std::ifstream in(gltfPath("bad/manifest.json"));
    nlohmann::json manifest = nlohmann::json::parse(in);
    std::vector<BadFile> files;
    for (const auto& [file, entry] : manifest.items()) {
        files.push_back({file, entry.at("path").get<std::string>(),
                         entry.at("defect").get<std::string>(),
                         entry.value("known_bug", std::string())});
    }
    return files;
}

void expectRefused(const BadFile& bad) {
    SCOPED_TRACE(bad.file + " (" + bad.defect + ")");
    const std::string path = gltfPath("bad/" + bad.file);
    try {
        Scene scene = parseGltfScene(path);
        ADD_FAILURE() << "no SceneError; " << scene.triangleCount() << " triangles";
    } catch (const SceneError& error) {
        EXPECT_EQ(error.file(), path);
        EXPECT_NE(std::string(error.what()).find(path), std::string::npos)
            << error.what();
        EXPECT_NE(std::string(error.what()).find(bad.path), std::string::npos)
            << "expected '" << bad.path << "' in: " << error.what();
        EXPECT_FALSE(error.message().empty());
    } catch (const std::exception& error) {
        ADD_FAILURE() << "not a SceneError: " << error.what();
    }
}

TEST(GltfFile, ManifestListsEveryBadFile) {
    std::set<std::string> listed;
    for (const BadFile& bad : badFiles()) listed.insert(bad.file);
    EXPECT_GE(listed.size(), 20u);
    for (const auto& entry : std::filesystem::directory_iterator(gltfPath("bad"))) {
        std::string name = entry.path().filename().string();
        if (isGltfPath(name)) {
            EXPECT_TRUE(listed.count(name)) << name;
        }
    }
}

TEST(GltfFile, BadFilesAreRefusedNamingTheirPath) {
    for (const BadFile& bad : badFiles()) {
        EXPECT_TRUE(bad.knownBug.empty()) << bad.file << ": known bug: " << bad.knownBug;
        expectRefused(bad);
    }
}

// {"type": "gltf"} in a scene file: the quad placed by the object's transform, with its
// own materials or the scene's, and its lights only when asked.
Scene sceneWithGltfObject(const std::string& object) {
    std::string text = R"({"camera": {"eye": [0, 0, 5], "lookAt": [0, 0, 0]},
        "materials": {"blue": {"diffuse": [0, 0, 1]}},
        "lights": [{"type": "directional", "direction": [0, 0, -1]}],
        "objects": [)" +
                       object + "]}";
    return parseSceneText(text, gltfPath("scene.json"));
}

TEST(GltfObject, PlacedByItsTransform) {
    Scene scene = sceneWithGltfObject(
        R"({"type": "gltf", "file": "quad.gltf", "name": "sign",
            "transform": {"translate": [1, 2, 3], "scale": 2, "rotate": [0, 0, 90]}})");
    ASSERT_EQ(scene.meshes.size(), 1u);
    EXPECT_EQ(scene.meshes[0].name, "sign");
    std::vector<Vec3> vertices = worldVertices(scene);
    // (x, y) -> (-y, x), doubled, then moved by (1, 2, 3).
    for (Vec3 corner : {Vec3(-0.5f, -0.5f, 0), Vec3(0.5f, 0.5f, 0)}) {
        Vec3 placed = Vec3(-corner.y, corner.x, 0.0f) * 2.0f + Vec3(1, 2, 3);
        EXPECT_TRUE(hasVertex(vertices, placed)) << placed.x << " " << placed.y;
    }
    EXPECT_EQ(scene.lights.size(), 1u);  // the scene's; the file's only when asked
    EXPECT_EQ(scene.camera.fovYDegrees, 45.0f);  // the scene's camera, not the file's
    const Material& red = scene.materials[scene.meshes[0].materialIds[0]];
    EXPECT_EQ(red.name, "quad.gltf:red");
}

TEST(GltfObject, MaterialOverrideLightsAndThin) {
    Scene scene = sceneWithGltfObject(
        R"({"type": "gltf", "file": "quad_glb.glb", "material": "blue", "lights": true,
            "thin": true})");
    ASSERT_EQ(scene.meshes.size(), 1u);
    for (uint32_t id : scene.meshes[0].materialIds)
        EXPECT_EQ(scene.materials[id].name, "blue");
    EXPECT_EQ(scene.materials.size(), 2u);  // default, blue: the file's are not added
    EXPECT_EQ(scene.meshes[0].thin, std::optional<bool>(true));
    ASSERT_EQ(scene.lights.size(), 2u);
    auto points = lightsOf<PointLight>(scene);
    ASSERT_EQ(points.size(), 1u);
    expectNear(world(scene, points[0].position), Vec3(0.5f, 0.5f, 2));
}

TEST(GltfObject, BadFileNamedAtItsKey) {
    auto message = [](const std::string& object) {
        try {
            sceneWithGltfObject(object);
        } catch (const SceneError& error) {
            return std::string(error.what());
        }
        return std::string("no error");
    };
    EXPECT_NE(message(R"({"type": "gltf", "file": "quad.obj"})").find("objects[0].file"),
              std::string::npos);
    EXPECT_NE(
        message(R"({"type": "gltf", "file": "none.glb"})").find("cannot open glTF file"),
        std::string::npos);
    EXPECT_NE(message(R"({"type": "gltf", "file": "quad.gltf", "lights": 1})")
                  .find("objects[0].lights"),
              std::string::npos);
    // An error inside the glTF names the glTF file and its path.
    std::string inside =
        message(R"({"type": "gltf", "file": "bad/mesh_index_out_of_range.gltf"})");
    EXPECT_NE(inside.find("mesh_index_out_of_range.gltf: nodes[0].mesh"),
              std::string::npos)
        << inside;
}

}  // namespace
}  // namespace illum
