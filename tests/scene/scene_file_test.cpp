#include "engine/scene/scene_file.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <glm/gtc/matrix_transform.hpp>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <variant>
#include <vector>

#include "engine/core/error.h"
#include "engine/math/transform.h"
#include "engine/scene/detail/json_value.h"
#include "engine/scene/nearest_name.h"

namespace illum {
namespace {

std::string sourcePath(const std::string& relative) {
    return std::string(ILLUM_SOURCE_DIR) + "/" + relative;
}

std::string dataPath(const std::string& name) {
    return sourcePath("tests/scene/data/" + name);
}

// Inline scenes are named as if they were in tests/scene/data, so meshes resolve there.
Scene parse(const std::string& text) {
    return parseSceneText(text, dataPath("inline.json"));
}

// withCamera's eye: the Scene stores positions relative to it (Scene::worldOrigin), so a
// world position p in these scenes is stored as p - kEye.
const Vec3 kEye(0, 0, 5);

std::string withCamera(const std::string& members) {
    std::string camera = R"("camera": {"eye": [0, 0, 5], "lookAt": [0, 0, 0]})";
    return "{" + camera + (members.empty() ? "" : ", " + members) + "}";
}

Scene parseWith(const std::string& members) { return parse(withCamera(members)); }

SceneError parseError(const std::string& text) {
    try {
        parse(text);
    } catch (const SceneError& error) {
        return error;
    }
    ADD_FAILURE() << "no SceneError for: " << text;
    return SceneError("", "", "");
}

void expectNear(Vec3 actual, Vec3 expected, float tolerance = 1e-5f) {
    EXPECT_NEAR(actual.x, expected.x, tolerance);
    EXPECT_NEAR(actual.y, expected.y, tolerance);
    EXPECT_NEAR(actual.z, expected.z, tolerance);
}

const Material& materialNamed(const Scene& scene, const std::string& name) {
    for (const Material& material : scene.materials) {
        if (material.name == name) return material;
    }
    ADD_FAILURE() << "no material " << name;
    return scene.materials.front();
}

bool hasWarningContaining(const Scene& scene, const std::string& text) {
    for (const std::string& warning : scene.warnings) {
        if (warning.find(text) != std::string::npos) return true;
    }
    return false;
}

// --- defaults and each documented field ---

TEST(SceneFile, OnlyACameraGivesTheDocumentedDefaults) {
    Scene scene = parse(withCamera(""));
    EXPECT_EQ(scene.worldOrigin, glm::dvec3(kEye));
    EXPECT_EQ(scene.camera.eye, Vec3(0.0f));
    EXPECT_EQ(scene.camera.lookAt, Vec3(0.0f) - kEye);
    EXPECT_EQ(scene.camera.up, Vec3(0, 1, 0));
    EXPECT_FLOAT_EQ(scene.camera.fovYDegrees, 45.0f);
    EXPECT_EQ(scene.camera.width, 640);
    EXPECT_EQ(scene.camera.height, 480);
    EXPECT_EQ(scene.ambientIntensity, Color(0.0f));
    EXPECT_EQ(scene.background, Color(0.0f));
    EXPECT_EQ(scene.settings.samplesPerPixel, 1);
    EXPECT_EQ(scene.settings.shading, ShadingMode::Phong);
    EXPECT_FALSE(scene.settings.overrideSpecular);
    EXPECT_EQ(scene.settings.transparency, TransparencyModel::Refract);
    EXPECT_EQ(scene.settings.maxDepth, 8);
    EXPECT_EQ(scene.settings.bvh, BvhLayout::Fast);
    EXPECT_TRUE(scene.lights.empty());
    EXPECT_TRUE(scene.meshes.empty());
    EXPECT_TRUE(scene.spheres.empty());
    EXPECT_FALSE(scene.fog.enabled());
    EXPECT_EQ(scene.fog.color, Color(0.5f));
    EXPECT_TRUE(scene.fog.background);
    ASSERT_EQ(scene.materials.size(), 1u);
    const Material& builtIn = scene.materials[0];
    EXPECT_EQ(builtIn.name, "default");
    EXPECT_EQ(builtIn.ambient, Color(0.1f));
    EXPECT_EQ(builtIn.diffuse, Color(0.8f));
    EXPECT_EQ(builtIn.specular, Color(0.0f));
    EXPECT_FLOAT_EQ(builtIn.shininess, 1.0f);
    EXPECT_EQ(builtIn.emission, Color(0.0f));
    EXPECT_EQ(builtIn.specularForm, SpecularForm::Phong);
    EXPECT_FLOAT_EQ(builtIn.transparency, 0.0f);
    EXPECT_FLOAT_EQ(builtIn.refractiveIndex, 1.0f);
    EXPECT_EQ(builtIn.transmissionFilter, Color(1.0f));
    EXPECT_TRUE(scene.warnings.empty());
}

TEST(SceneFile, Camera) {
    Scene scene =
        parse(R"({"camera": {"eye": [1, 2, 3], "lookAt": [4, 5, 6], "up": [0, 0, 1],
                                       "fovY": 60, "width": 320, "height": 200}})");
    EXPECT_EQ(scene.worldOrigin, glm::dvec3(1, 2, 3));  // the eye as written
    EXPECT_EQ(scene.camera.eye, Vec3(0.0f));
    EXPECT_EQ(scene.camera.lookAt, Vec3(4, 5, 6) - Vec3(1, 2, 3));
    EXPECT_EQ(scene.camera.up, Vec3(0, 0, 1));
    EXPECT_FLOAT_EQ(scene.camera.fovYDegrees, 60.0f);
    EXPECT_EQ(scene.camera.width, 320);
    EXPECT_EQ(scene.camera.height, 200);
}

TEST(SceneFile, LargestImageIsAccepted) {
    Scene scene = parse(R"({"camera": {"eye": [0, 0, 5], "lookAt": [0, 0, 0],
                                       "width": 16384, "height": 4096}})");
    EXPECT_EQ(scene.camera.width * scene.camera.height, 67108864);
}

TEST(SceneFile, AmbientAndBackgroundColours) {
    Scene grey = parseWith(R"("ambient": 0.25, "background": 2)");
    EXPECT_EQ(grey.ambientIntensity, Color(0.25f));
    EXPECT_EQ(grey.background, Color(2.0f));
    Scene rgb = parseWith(R"("ambient": [0.1, 0.2, 0.3], "background": [1, 0.5, 0])");
    EXPECT_EQ(rgb.ambientIntensity, Color(0.1f, 0.2f, 0.3f));
    EXPECT_EQ(rgb.background, Color(1.0f, 0.5f, 0.0f));
}

TEST(SceneFile, RenderSettings) {
    Scene scene =
        parseWith(R"("render": {"spp": 16, "shading": "gouraud", "specular": "halfway",
                                          "transparency": "blend", "maxDepth": 0,
                                          "bvh": "compact"})");
    EXPECT_EQ(scene.settings.samplesPerPixel, 16);
    EXPECT_EQ(scene.settings.shading, ShadingMode::Gouraud);
    EXPECT_TRUE(scene.settings.overrideSpecular);
    EXPECT_EQ(scene.settings.specular, SpecularForm::Halfway);
    EXPECT_EQ(scene.settings.transparency, TransparencyModel::Blend);
    EXPECT_EQ(scene.settings.maxDepth, 0);
    EXPECT_EQ(scene.settings.bvh, BvhLayout::Compact);

    Scene flat =
        parseWith(R"("render": {"shading": "flat", "specular": "phong", "spp": 1024})");
    EXPECT_EQ(flat.settings.shading, ShadingMode::Flat);
    EXPECT_TRUE(flat.settings.overrideSpecular);
    EXPECT_EQ(flat.settings.specular, SpecularForm::Phong);
    EXPECT_EQ(flat.settings.samplesPerPixel, 1024);
}

TEST(SceneFile, PointLight) {
    Scene scene = parseWith(R"("lights": [
        {"type": "point", "position": [1, 2, 3]},
        {"type": "point", "position": [0, 0, 0], "intensity": [1, 0.5, 0.25],
         "attenuation": [0, 0.5, 2]}])");
    ASSERT_EQ(scene.lights.size(), 2u);
    const auto& plain = std::get<PointLight>(scene.lights[0]);
    EXPECT_EQ(plain.position, Vec3(1, 2, 3) - kEye);
    EXPECT_EQ(plain.intensity, Color(1.0f));
    EXPECT_TRUE(plain.attenuation.isNone());
    const auto& attenuated = std::get<PointLight>(scene.lights[1]);
    EXPECT_EQ(attenuated.intensity, Color(1.0f, 0.5f, 0.25f));
    EXPECT_FLOAT_EQ(attenuated.attenuation.a0, 0.0f);
    EXPECT_FLOAT_EQ(attenuated.attenuation.a1, 0.5f);
    EXPECT_FLOAT_EQ(attenuated.attenuation.a2, 2.0f);
}

// Beyond the chapter: strip lights, among the other lights in the file's order.
TEST(SceneFile, StripLight) {
    Scene scene = parseWith(R"("lights": [
        {"type": "point", "position": [1, 2, 3]},
        {"type": "strip", "points": [[0, 1, 0], [1, 1, 0], [1, 2, 0]], "curve": "smooth",
         "radius": 0.02, "intensity": [[1, 0, 0], [0, 1, 0], 0.5],
         "attenuation": [0, 0, 1], "samples": 32, "castShadows": true},
        {"type": "strip", "points": [[0, 0, 0], [0, 0, 1]], "samples": "auto",
         "errorTarget": 0.001}])");
    ASSERT_EQ(scene.lights.size(), 3u);
    EXPECT_TRUE(std::holds_alternative<PointLight>(scene.lights[0]));
    ASSERT_EQ(stripLightsOf(scene.lights).size(), 2u);
    const StripLight& sign = std::get<StripLight>(scene.lights[1]);
    ASSERT_EQ(sign.points.size(), 3u);
    EXPECT_EQ(sign.points[2], Vec3(1, 2, 0) - kEye);
    EXPECT_EQ(sign.curve, StripCurve::Smooth);
    EXPECT_FLOAT_EQ(sign.radius, 0.02f);
    ASSERT_EQ(sign.intensity.size(), 3u);
    EXPECT_EQ(sign.intensity[2], Color(0.5f));
    EXPECT_FLOAT_EQ(sign.attenuation.a2, 1.0f);
    EXPECT_EQ(sign.samples, 32);
    EXPECT_EQ(sign.castShadows, std::optional<bool>(true));
    const StripLight& plain = std::get<StripLight>(scene.lights[2]);
    EXPECT_EQ(plain.curve, StripCurve::Polyline);
    EXPECT_EQ(plain.intensity, std::vector<Color>{Color(1.0f)});
    EXPECT_EQ(plain.samples, 0);  // auto
    EXPECT_FLOAT_EQ(plain.errorTarget, 0.001f);
}

TEST(SceneFile, DirectionalLightIsNormalized) {
    Scene scene = parseWith(R"("lights": [{"type": "directional", "direction": [0, -3, 4],
                                           "intensity": 0.5}])");
    const auto& light = std::get<DirectionalLight>(scene.lights.at(0));
    expectNear(light.direction, Vec3(0, -0.6f, 0.8f));
    EXPECT_EQ(light.intensity, Color(0.5f));
}

TEST(SceneFile, SpotLightStoresCosCutoff) {
    Scene scene = parseWith(R"("lights": [{"type": "spot", "position": [0, 4, 0],
        "axis": [0, -2, 0], "cutoff": 60, "exponent": 8, "attenuation": [1, 0, 0.1],
        "intensity": 3}])");
    const auto& spot = std::get<SpotLight>(scene.lights.at(0));
    EXPECT_EQ(spot.position, Vec3(0, 4, 0) - kEye);
    expectNear(spot.axis, Vec3(0, -1, 0));
    EXPECT_NEAR(spot.cosCutoff, 0.5f, 1e-6f);
    EXPECT_FLOAT_EQ(spot.angularExponent, 8.0f);
    EXPECT_FLOAT_EQ(spot.attenuation.a2, 0.1f);
    EXPECT_EQ(spot.intensity, Color(3.0f));

    Scene defaults = parseWith(R"("lights": [{"type": "spot", "position": [0, 4, 0],
        "axis": [0, -1, 0], "cutoff": 180}])");
    const auto& wide = std::get<SpotLight>(defaults.lights.at(0));
    EXPECT_NEAR(wide.cosCutoff, -1.0f, 1e-6f);
    EXPECT_FLOAT_EQ(wide.angularExponent, 0.0f);
    EXPECT_TRUE(wide.attenuation.isNone());
}

TEST(SceneFile, MaterialFieldsInFileOrder) {
    Scene scene = parseWith(R"("materials": {
        "zinc": {"ambient": 0.2, "diffuse": [0.1, 0.2, 0.3], "specular": [2, 2, 2],
                 "shininess": 80, "emission": [0, 0, 1], "specularForm": "halfway",
                 "transparency": 0.75, "refractiveIndex": 1.5,
                 "transmissionFilter": [1, 0.5, 0]},
        "apple": {}})");
    ASSERT_EQ(scene.materials.size(), 3u);
    EXPECT_EQ(scene.materials[0].name, "default");
    EXPECT_EQ(scene.materials[1].name, "zinc");  // file order, not alphabetical
    EXPECT_EQ(scene.materials[2].name, "apple");
    const Material& zinc = scene.materials[1];
    EXPECT_EQ(zinc.ambient, Color(0.2f));
    EXPECT_EQ(zinc.diffuse, Color(0.1f, 0.2f, 0.3f));
    EXPECT_EQ(zinc.specular, Color(2.0f));  // above 1 is allowed
    EXPECT_FLOAT_EQ(zinc.shininess, 80.0f);
    EXPECT_EQ(zinc.emission, Color(0, 0, 1));
    EXPECT_EQ(zinc.specularForm, SpecularForm::Halfway);
    EXPECT_FLOAT_EQ(zinc.transparency, 0.75f);
    EXPECT_FLOAT_EQ(zinc.refractiveIndex, 1.5f);
    EXPECT_EQ(zinc.transmissionFilter, Color(1.0f, 0.5f, 0.0f));
    const Material& apple = scene.materials[2];
    EXPECT_EQ(apple.diffuse, Color(0.8f));
    EXPECT_FLOAT_EQ(apple.shininess, 1.0f);
}

TEST(SceneFile, DefaultMaterialCanBeReplaced) {
    Scene scene = parseWith(R"("materials": {"red": {"diffuse": [1, 0, 0]},
                                              "default": {"diffuse": 0.5}},
                               "objects": [{"type": "sphere"}])");
    ASSERT_EQ(scene.materials.size(), 2u);
    EXPECT_EQ(scene.materials[0].name, "default");
    EXPECT_EQ(scene.materials[0].diffuse, Color(0.5f));
    EXPECT_EQ(scene.materials[0].ambient, Color(0.1f));
    EXPECT_EQ(scene.materials[1].name, "red");
    EXPECT_EQ(scene.spheres.at(0).materialId, 0u);
}

TEST(SceneFile, AnalyticSphereWithTransform) {
    Scene scene = parseWith(R"("materials": {"red": {}, "blue": {}}, "objects": [
        {"type": "sphere", "name": "ball", "material": "blue", "center": [1, 0, 0],
         "radius": 0.5, "transform": {"translate": [0, 0, -2], "rotate": [0, 0, 90],
                                      "scale": 2}},
        {"type": "sphere", "transform": {"scale": [-3, 3, 3]}}])");
    ASSERT_EQ(scene.spheres.size(), 2u);
    const AnalyticSphere& ball = scene.spheres[0];
    EXPECT_EQ(ball.name, "ball");
    EXPECT_EQ(ball.materialId, 2u);
    // scaled, rotated about z, then moved
    expectNear(ball.center, Vec3(0, 2, -2) - kEye);
    EXPECT_FLOAT_EQ(ball.radius, 1.0f);
    EXPECT_EQ(scene.spheres[1].center, Vec3(0.0f) - kEye);
    EXPECT_FLOAT_EQ(scene.spheres[1].radius, 3.0f);
    EXPECT_EQ(scene.spheres[1].materialId, 0u);
    EXPECT_TRUE(scene.meshes.empty());
}

TEST(SceneFile, TessellatedSphere) {
    Scene scene =
        parseWith(R"("objects": [{"type": "tessellatedSphere", "center": [0, 1, 0],
        "radius": 2, "segments": 8, "transform": {"translate": [5, 0, 0]}}])");
    ASSERT_EQ(scene.meshes.size(), 1u);
    const TriangleMesh& mesh = scene.meshes[0];
    EXPECT_EQ(mesh.triangleCount(), size_t(2 * 8 * 3));
    for (size_t i = 0; i < mesh.positions.size(); ++i) {
        Vec3 offset = mesh.positions[i] - (Vec3(5, 1, 0) - kEye);
        EXPECT_NEAR(glm::length(offset), 2.0f, 1e-5f);
        expectNear(mesh.normals[i], offset / 2.0f);
    }
    EXPECT_TRUE(scene.spheres.empty());
}

TEST(SceneFile, NonUniformScaleTransformsNormalsByTheInverseTranspose) {
    Scene scene = parseWith(R"("objects": [{"type": "tessellatedSphere", "segments": 16,
        "transform": {"scale": [2, 1, 0.5]}}])");
    const TriangleMesh& mesh = scene.meshes.at(0);
    const Vec3 axes(2, 1, 0.5f);
    for (size_t i = 0; i < mesh.positions.size(); ++i) {
        // The ellipsoid's normal is the gradient of sum (p_k / axes_k)^2.
        Vec3 fromCenter = mesh.positions[i] - (Vec3(0.0f) - kEye);
        Vec3 gradient = glm::normalize(fromCenter / (axes * axes));
        expectNear(mesh.normals[i], gradient, 1e-5f);
    }
}

TEST(SceneFile, QuadAndPlane) {
    Scene scene = parseWith(R"("objects": [
        {"type": "quad", "size": [2, 4], "transform": {"translate": [0, -1, 0]}},
        {"type": "plane", "transform": {"rotate": [90, 0, 0]}}])");
    ASSERT_EQ(scene.meshes.size(), 2u);
    for (const Vec3& stored : scene.meshes[0].positions) {
        Vec3 p = stored + kEye;  // exact: small integers
        EXPECT_FLOAT_EQ(p.y, -1.0f);
        EXPECT_FLOAT_EQ(std::abs(p.x), 1.0f);
        EXPECT_FLOAT_EQ(std::abs(p.z), 2.0f);
    }
    for (const Vec3& n : scene.meshes[0].normals) expectNear(n, Vec3(0, 1, 0));
    for (const Vec3& n : scene.meshes[1].normals)
        expectNear(n, Vec3(0, 0, 1));  // +y about x
}

TEST(SceneFile, ThinOnMaterialsAndObjects) {
    Scene scene = parseWith(R"("materials": {"pane": {"transparency": 0.5, "thin": true},
                                             "slab": {"transparency": 0.5, "thin": false},
                                             "glass": {"transparency": 0.5}},
        "objects": [{"type": "quad", "material": "glass", "thin": false},
                    {"type": "box", "material": "glass", "thin": true},
                    {"type": "sphere", "material": "glass", "thin": true},
                    {"type": "quad", "material": "pane"},
                    {"type": "mesh", "file": "tetra.obj", "thin": true}])");
    EXPECT_EQ(materialNamed(scene, "pane").thin, std::optional<bool>(true));
    EXPECT_EQ(materialNamed(scene, "slab").thin, std::optional<bool>(false));
    EXPECT_EQ(materialNamed(scene, "glass").thin, std::nullopt);  // decided by the shape
    ASSERT_EQ(scene.meshes.size(), 4u);
    EXPECT_EQ(scene.meshes[0].thin, std::optional<bool>(false));
    EXPECT_EQ(scene.meshes[1].thin, std::optional<bool>(true));
    EXPECT_EQ(scene.meshes[2].thin, std::nullopt);
    EXPECT_EQ(scene.meshes[3].thin, std::optional<bool>(true));  // an OBJ file
    ASSERT_EQ(scene.spheres.size(), 1u);
    EXPECT_EQ(scene.spheres[0].thin, std::optional<bool>(true));
}

TEST(SceneFile, BoxSizeAndMirroredBoxStaysOutward) {
    Scene scene = parseWith(R"("materials": {"red": {}}, "objects": [
        {"type": "box", "size": [1, 2, 3], "material": "red"},
        {"type": "box", "transform": {"scale": [-1, 1, 1]}}])");
    ASSERT_EQ(scene.meshes.size(), 2u);
    for (const Vec3& p : scene.meshes[0].positions)
        EXPECT_EQ(glm::abs(p + kEye), Vec3(0.5f, 1, 1.5f));
    for (uint32_t id : scene.meshes[0].materialIds) EXPECT_EQ(id, 1u);
    for (const TriangleMesh& mesh : scene.meshes) {
        for (const glm::uvec3& t : mesh.triangles) {
            Vec3 a = mesh.positions[t.x], b = mesh.positions[t.y],
                 c = mesh.positions[t.z];
            Vec3 faceNormal = glm::cross(b - a, c - a);
            Vec3 boxCenter = Vec3(0.0f) - kEye;
            EXPECT_GT(glm::dot(faceNormal, (a + b + c) / 3.0f - boxCenter), 0.0f);
            EXPECT_GT(glm::dot(faceNormal, mesh.normals[t.x]), 0.0f);
        }
    }
}

TEST(SceneFile, Checkerboard) {
    Scene scene = parseWith(R"("materials": {"red": {}, "black": {}}, "objects": [
        {"type": "checkerboard", "materials": ["red", "black"]},
        {"type": "checkerboard", "name": "floor", "size": [6, 2], "divisions": [3, 1],
         "materials": ["black", "red"], "transform": {"translate": [0, -1, 0]},
         "comment": "A is black"}])");
    ASSERT_EQ(scene.meshes.size(), 2u);
    const TriangleMesh& byDefault = scene.meshes[0];
    EXPECT_EQ(byDefault.name, "checkerboard objects[0]");
    EXPECT_EQ(byDefault.triangleCount(), size_t(2 * 8 * 8));  // divisions [8, 8]
    EXPECT_EQ(byDefault.materialIds[0], 1u);                  // cell (0, 0): red
    EXPECT_EQ(byDefault.materialIds[2], 2u);                  // cell (1, 0): black
    EXPECT_EQ(byDefault.materialIds[2 * 8], 2u);              // cell (0, 1): black
    for (const Vec3& stored : byDefault.positions) {
        Vec3 p = stored + kEye;  // size [1, 1]
        EXPECT_FLOAT_EQ(p.y, 0.0f);
        EXPECT_LE(std::abs(p.x), 0.5f);
        EXPECT_LE(std::abs(p.z), 0.5f);
    }
    const TriangleMesh& floor = scene.meshes[1];
    EXPECT_EQ(floor.name, "floor");
    EXPECT_EQ(floor.materialIds, (std::vector<uint32_t>{2, 2, 1, 1, 2, 2}));
    EXPECT_EQ(floor.positions.front() + kEye, Vec3(-3, -1, -1));  // the -x, -z corner
    for (const Vec3& n : floor.normals) expectNear(n, Vec3(0, 1, 0));
}

TEST(SceneFile, Fog) {
    Scene scene = parseWith(R"("fog": {"density": 0.5, "color": [0.1, 0.2, 0.3],
                                       "background": false})");
    EXPECT_FLOAT_EQ(scene.fog.density, 0.5f);
    EXPECT_TRUE(scene.fog.enabled());
    EXPECT_EQ(scene.fog.color, Color(0.1f, 0.2f, 0.3f));
    EXPECT_FALSE(scene.fog.background);
}

TEST(SceneFile, CommentsAreAllowedInEveryObject) {
    Scene scene = parse(R"({"comment": "top",
        "camera": {"comment": "c", "eye": [0, 0, 5], "lookAt": [0, 0, 0]},
        "render": {"comment": "r"}, "fog": {"comment": "f"},
        "lights": [{"comment": "l", "type": "point", "position": [0, 1, 0]}],
        "materials": {"comment": "not a material", "m": {"comment": "m"}},
        "objects": [{"comment": "o", "type": "box", "material": "m",
                     "transform": {"comment": "t"}}]})");
    EXPECT_EQ(scene.materials.size(), 2u);
    EXPECT_EQ(scene.meshes.size(), 1u);
}

TEST(SceneFile, SourcePathAndHash) {
    const std::string text = R"({"camera": {"eye": [0, 0, 5], "lookAt": [0, 0, 0]}})";
    Scene scene = parseSceneText(text, "some/where.json");
    EXPECT_EQ(scene.sourcePath, "some/where.json");
    EXPECT_EQ(scene.sourceHash, "fnv1a64:85d75322cb9725f2");  // computed independently
    EXPECT_EQ(parseSceneText(text, "other.json").sourceHash, scene.sourceHash);
    Scene changed = parseSceneText(text + " ", "some/where.json");
    EXPECT_NE(changed.sourceHash, scene.sourceHash);
    EXPECT_TRUE(std::regex_match(changed.sourceHash, std::regex("fnv1a64:[0-9a-f]{16}")));
}

std::string readText(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    EXPECT_TRUE(in) << path;
    std::stringstream bytes;
    bytes << in.rdbuf();
    return bytes.str();
}

TEST(SceneFile, ParseSceneFileHashesTheFileBytes) {
    const std::string file = dataPath("example.json");
    Scene fromFile = parseSceneFile(file);
    EXPECT_EQ(fromFile.sourcePath, file);
    EXPECT_EQ(fromFile.sourceHash, parseSceneText(readText(file), file).sourceHash);
}

// The first ```json block of docs/scene-format.md is tests/scene/data/example.json.
TEST(SceneFile, TheDocumentedExampleIsTheExampleFile) {
    const std::string doc = readText(sourcePath("docs/scene-format.md"));
    size_t start = doc.find("```json\n");
    ASSERT_NE(start, std::string::npos);
    start += 8;
    size_t end = doc.find("```", start);
    EXPECT_EQ(doc.substr(start, end - start), readText(dataPath("example.json")));
    Scene scene = parseSceneFile(dataPath("example.json"));
    EXPECT_EQ(scene.lights.size(), 3u);
    EXPECT_EQ(scene.materials.size(), 4u);
    EXPECT_EQ(scene.meshes.size(), 3u);
    EXPECT_EQ(scene.spheres.size(), 1u);
    EXPECT_TRUE(scene.warnings.empty());
}

// --- camera-relative coordinates (Scene::worldOrigin) ---

// Every stored position of two scenes of the same layout: the eye, lookAt, light
// positions, sphere centres and mesh vertices, in one list.
std::vector<Vec3> storedPositions(const Scene& scene) {
    std::vector<Vec3> positions = {scene.camera.eye, scene.camera.lookAt};
    for (const Light& light : scene.lights) {
        if (auto* point = std::get_if<PointLight>(&light))
            positions.push_back(point->position);
        if (auto* spot = std::get_if<SpotLight>(&light))
            positions.push_back(spot->position);
    }
    for (const AnalyticSphere& sphere : scene.spheres) positions.push_back(sphere.center);
    for (const TriangleMesh& mesh : scene.meshes) {
        positions.insert(positions.end(), mesh.positions.begin(), mesh.positions.end());
    }
    return positions;
}

double boundingDiagonal(const std::vector<Vec3>& positions) {
    glm::dvec3 lowest(1e300), highest(-1e300);
    for (const Vec3& p : positions) {
        lowest = glm::min(lowest, glm::dvec3(p));
        highest = glm::max(highest, glm::dvec3(p));
    }
    return glm::length(highest - lowest);
}

// `moved` is `near` with the whole world moved: what is stored must be the same, up to
// 1e-6 of the scene's size; directions, normals and topology must match too.
void expectSameStoredScene(const Scene& near, const Scene& moved) {
    std::vector<Vec3> a = storedPositions(near), b = storedPositions(moved);
    ASSERT_EQ(a.size(), b.size());
    const double size = boundingDiagonal(a);
    ASSERT_GT(size, 1.0);
    double largest = 0.0;
    for (size_t i = 0; i < a.size(); ++i)
        largest = std::max(largest, glm::distance(glm::dvec3(a[i]), glm::dvec3(b[i])));
    EXPECT_LT(largest, 1e-6 * size) << "scene size " << size;
    EXPECT_EQ(moved.camera.eye, Vec3(0.0f));
    EXPECT_EQ(moved.camera.up, near.camera.up);
    ASSERT_EQ(near.spheres.size(), moved.spheres.size());
    for (size_t i = 0; i < near.spheres.size(); ++i)
        EXPECT_NEAR(moved.spheres[i].radius, near.spheres[i].radius, 1e-6f);
    ASSERT_EQ(near.lights.size(), moved.lights.size());
    for (size_t i = 0; i < near.lights.size(); ++i) {
        if (auto* d = std::get_if<DirectionalLight>(&near.lights[i])) {
            EXPECT_EQ(std::get<DirectionalLight>(moved.lights[i]).direction,
                      d->direction);
        }
        if (auto* spot = std::get_if<SpotLight>(&near.lights[i])) {
            EXPECT_EQ(std::get<SpotLight>(moved.lights[i]).axis, spot->axis);
        }
    }
    ASSERT_EQ(near.meshes.size(), moved.meshes.size());
    for (size_t m = 0; m < near.meshes.size(); ++m) {
        const TriangleMesh &x = near.meshes[m], &y = moved.meshes[m];
        EXPECT_EQ(x.triangles, y.triangles);
        EXPECT_EQ(x.materialIds, y.materialIds);
        ASSERT_EQ(x.normals.size(), y.normals.size());
        for (size_t i = 0; i < x.normals.size(); ++i)
            expectNear(y.normals[i], x.normals[i], 1e-6f);
    }
}

TEST(WorldOrigin, MovingTheExampleFarAwayCancelsAgainstTheEye) {
    // example_far.json is example.json moved by (1e5, -2e5, 3e5), where a float has a
    // step of 0.0078 to 0.031: transformed in float and then shifted, the box's rotated
    // corners would be off by up to 0.0056, 4e-4 of the scene's size.
    Scene near = parseSceneFile(dataPath("example.json"));
    Scene moved = parseSceneFile(dataPath("example_far.json"));
    EXPECT_EQ(near.worldOrigin, glm::dvec3(0, 2, 6));
    EXPECT_EQ(moved.worldOrigin - near.worldOrigin, glm::dvec3(1e5, -2e5, 3e5));  // exact
    expectSameStoredScene(near, moved);
    EXPECT_TRUE(moved.warnings.empty());
}

// Every object type, with every position, centre and translation moved by `shift`
// (rotations, scales, sizes and directions are not). Numbers are written so that they
// read back as the same doubles.
std::string everyObjectMovedBy(glm::dvec3 shift) {
    auto at = [&](double x, double y, double z) {
        char text[128];
        std::snprintf(text, sizeof text, "[%.17g, %.17g, %.17g]", x + shift.x,
                      y + shift.y, z + shift.z);
        return std::string(text);
    };
    return R"({"camera": {"eye": )" + at(0.3, 1.7, 6.1) + R"(, "lookAt": )" +
           at(0, 0.5, 0) + R"(},
      "materials": {"red": {}, "black": {}},
      "lights": [{"type": "point", "position": )" +
           at(2, 4, 3) + R"(},
                 {"type": "spot", "position": )" +
           at(-1, 5, 0.5) + R"(,
                  "axis": [0.2, -1, 0], "cutoff": 30},
                 {"type": "directional", "direction": [1, -2, 0.5]}],
      "objects": [
        {"type": "quad", "size": [10, 10], "transform": {"translate": )" +
           at(0, 0, 0) + R"(}},
        {"type": "checkerboard", "size": [4, 3], "divisions": [5, 4],
         "materials": ["red", "black"],
         "transform": {"translate": )" +
           at(0, 0.01, 0) + R"(, "rotate": [0, 20, 0]}},
        {"type": "sphere", "center": )" +
           at(0.5, 1, 0) + R"(, "radius": 0.75},
        {"type": "sphere", "center": [0.25, 0, 0], "radius": 0.5,
         "transform": {"translate": )" +
           at(-1, 1, 1) + R"(, "rotate": [0, 0, 45], "scale": 2}},
        {"type": "tessellatedSphere", "center": )" +
           at(1.5, 0.8, -0.5) + R"(,
         "radius": 0.6, "segments": 12},
        {"type": "tessellatedSphere", "center": [0.1, 0.2, 0.3], "segments": 8,
         "transform": {"translate": )" +
           at(-2, 1, -1) + R"(, "scale": [1, 2, 0.5]}},
        {"type": "box", "size": [1, 2, 0.5],
         "transform": {"translate": )" +
           at(-2, 0.5, 0) + R"(, "rotate": [10, 30, -5]}},
        {"type": "mesh", "file": "tetra.obj",
         "transform": {"translate": )" +
           at(2, 0, 0) + R"(, "rotate": [0, 45, 0], "scale": 1.5}},
        {"type": "mesh", "file": "normals.obj", "material": "red",
         "transform": {"translate": )" +
           at(0, 2, -2) + R"(, "rotate": [90, 0, 0],
                       "scale": [2, 2, -1]}}]})";
}

TEST(WorldOrigin, EveryObjectTypeMovedFarAwayCancelsAgainstTheEye) {
    Scene near = parse(everyObjectMovedBy(glm::dvec3(0.0)));
    EXPECT_EQ(near.meshes.size(), 7u);
    EXPECT_EQ(near.spheres.size(), 2u);
    for (glm::dvec3 shift : {glm::dvec3(1e5, -2e5, 3e5), glm::dvec3(-3e6, 1.5e6, 7e5)}) {
        SCOPED_TRACE(::testing::Message()
                     << "shift " << shift.x << " " << shift.y << " " << shift.z);
        Scene moved = parse(everyObjectMovedBy(shift));
        EXPECT_EQ(moved.worldOrigin, glm::dvec3(0.3, 1.7, 6.1) + shift);  // as written
        expectSameStoredScene(near, moved);
    }
}

TEST(WorldOrigin, ATinySphereFarFromTheOriginKeepsItsShape) {
    // Radius 0.01 at 1e5, where a float's step is 0.0078: only a double transform keeps
    // the vertices on the sphere.
    Scene scene = parse(R"({"camera": {"eye": [100000, 100000, 100005],
                                       "lookAt": [100000, 100000, 100000]},
        "objects": [{"type": "tessellatedSphere", "center": [100000, 100000, 100000],
                     "radius": 0.01, "segments": 16}]})");
    EXPECT_EQ(scene.worldOrigin, glm::dvec3(1e5, 1e5, 1e5 + 5));
    const TriangleMesh& mesh = scene.meshes.at(0);
    const glm::dvec3 center(0, 0, -5);  // stored: relative to the eye
    for (size_t i = 0; i < mesh.positions.size(); ++i) {
        glm::dvec3 offset = glm::dvec3(mesh.positions[i]) - center;
        EXPECT_NEAR(glm::length(offset), 0.01, 1e-6);
        expectNear(mesh.normals[i], Vec3(offset / 0.01), 1e-3f);
    }
}

TEST(LoadObjMesh, OnAParsedSceneTakesWorldSpaceAndStoresItRelativeToTheEye) {
    Scene scene =
        parse(R"({"camera": {"eye": [100000, 0, 5], "lookAt": [100000, 0, 0]}})");
    loadObjMesh(dataPath("negative_index.obj"),
                glm::translate(Mat4(1.0f), Vec3(100000, 0, 0)), "objects[0]", scene);
    const TriangleMesh& mesh = scene.meshes.at(0);
    EXPECT_EQ(mesh.positions[mesh.triangles[1].z], Vec3(0, 0, 1) - Vec3(0, 0, 5));
    EXPECT_EQ(mesh.positions[mesh.triangles[1].x], Vec3(0, 0, 0) - Vec3(0, 0, 5));
}

// --- meshes from OBJ files ---

TEST(ObjMesh, WithoutNormalsComputesOutwardVertexNormals) {
    Scene scene = parseWith(R"("objects": [{"type": "mesh", "file": "tetra.obj"}])");
    ASSERT_EQ(scene.meshes.size(), 1u);
    const TriangleMesh& mesh = scene.meshes[0];
    EXPECT_EQ(mesh.name, "tetra.obj");
    EXPECT_EQ(mesh.positions.size(), 4u);
    EXPECT_EQ(mesh.triangleCount(), 4u);
    ASSERT_EQ(mesh.normals.size(), 4u);
    for (uint32_t id : mesh.materialIds) EXPECT_EQ(id, 0u);
    const Vec3 centroid = Vec3(0.25f) - kEye;
    for (size_t i = 0; i < 4; ++i) {
        EXPECT_NEAR(glm::length(mesh.normals[i]), 1.0f, 1e-5f);
        EXPECT_GT(glm::dot(mesh.normals[i], mesh.positions[i] - centroid), 0.0f);
    }
    expectNear(mesh.normals[0], -glm::normalize(Vec3(1.0f)));  // the corner at the origin
    EXPECT_TRUE(scene.warnings.empty());
}

TEST(ObjMesh, GzipMatchesThePlainFile) {
    Scene plain = parseWith(R"("objects": [{"type": "mesh", "file": "tetra.obj"}])");
    Scene gz = parseWith(R"("objects": [{"type": "mesh", "file": "tetra.obj.gz"}])");
    ASSERT_EQ(gz.meshes.size(), 1u);
    EXPECT_EQ(gz.meshes[0].name, "tetra.obj.gz");
    EXPECT_EQ(gz.meshes[0].positions, plain.meshes[0].positions);
    EXPECT_EQ(gz.meshes[0].triangles, plain.meshes[0].triangles);
    EXPECT_EQ(gz.meshes[0].normals, plain.meshes[0].normals);
}

TEST(ObjMesh, WithNormalsMergesEqualCornersAndNormalizes) {
    Scene scene = parseWith(R"("objects": [{"type": "mesh", "file": "normals.obj",
                                           "name": "square"}])");
    const TriangleMesh& mesh = scene.meshes.at(0);
    EXPECT_EQ(mesh.name, "square");
    EXPECT_EQ(mesh.triangleCount(), 3u);   // the quad is split in two
    EXPECT_EQ(mesh.positions.size(), 7u);  // 4 with normal 1, 3 more with normal 2
    for (size_t i = 0; i < 4; ++i) expectNear(mesh.normals[i], Vec3(0, 0, 1));
    for (size_t i = 4; i < 7; ++i) expectNear(mesh.normals[i], Vec3(0, 1, 0));
}

TEST(ObjMesh, TransformAppliesToPositionsAndNormals) {
    Scene scene = parseWith(R"("objects": [{"type": "mesh", "file": "normals.obj",
        "transform": {"translate": [1, 2, 3], "rotate": [90, 0, 0],
                      "scale": [2, 2, 1]}}])");
    const TriangleMesh& mesh = scene.meshes.at(0);
    // Scaled by (2, 2, 1), rotated 90 degrees about x (y -> z), moved by (1, 2, 3).
    const std::vector<Vec3> corners = {Vec3(1, 2, 3) - kEye, Vec3(3, 2, 3) - kEye,
                                       Vec3(3, 2, 5) - kEye, Vec3(1, 2, 5) - kEye};
    for (const Vec3& p : mesh.positions) {
        bool found = false;
        for (const Vec3& corner : corners)
            found = found || glm::distance(p, corner) < 1e-5f;
        EXPECT_TRUE(found) << p.x << " " << p.y << " " << p.z;
    }
    expectNear(mesh.positions[0], Vec3(1, 2, 3) - kEye);
    expectNear(mesh.normals[0], Vec3(0, -1, 0));  // +z about x by 90 degrees
    expectNear(mesh.normals[4], Vec3(0, 0, 1));   // +y about x by 90 degrees
}

TEST(ObjMesh, NegativeIndicesAreRelative) {
    Scene scene =
        parseWith(R"("objects": [{"type": "mesh", "file": "negative_index.obj"}])");
    const TriangleMesh& mesh = scene.meshes.at(0);
    ASSERT_EQ(mesh.triangleCount(), 2u);
    EXPECT_EQ(mesh.positions[mesh.triangles[1].z], Vec3(0, 0, 1) - kEye);
    EXPECT_EQ(mesh.positions[mesh.triangles[1].x], Vec3(0, 0, 0) - kEye);
}

TEST(ObjMesh, ZeroOrMissingNormalsAreComputedWithAWarning) {
    Scene zero =
        parseWith(R"("objects": [{"type": "mesh", "file": "zero_normals.obj"}])");
    EXPECT_TRUE(hasWarningContaining(zero, "zero_normals.obj: some normals are zero"));
    for (const Vec3& n : zero.meshes.at(0).normals) expectNear(n, Vec3(0, 0, 1));
    Scene partial =
        parseWith(R"("objects": [{"type": "mesh", "file": "partial_normals.obj"}])");
    EXPECT_TRUE(
        hasWarningContaining(partial, "partial_normals.obj: some faces have no normals"));
    for (const Vec3& n : partial.meshes.at(0).normals) expectNear(n, Vec3(0, 0, 1));
}

// Material of the triangle after the `usemtl` of the given number in materials.obj.
const Material& faceMaterial(const Scene& scene, size_t face) {
    return scene.materials.at(scene.meshes.at(0).materialIds.at(face));
}

TEST(ObjMesh, MtlMaterialsMapToTheLectureCoefficients) {
    Scene scene = parseWith(R"("objects": [{"type": "mesh", "file": "materials.obj"}])");
    ASSERT_EQ(scene.meshes.size(), 1u);
    ASSERT_EQ(scene.materials.size(), 14u);  // default + 13 from the MTL
    EXPECT_EQ(scene.materials[1].name, "materials.obj:unlit");
    EXPECT_EQ(faceMaterial(scene, 0).name, "default");  // before any usemtl
    EXPECT_EQ(faceMaterial(scene, 1).name, "materials.obj:unlit");
    EXPECT_EQ(faceMaterial(scene, 13).name, "materials.obj:clamped");
    EXPECT_EQ(faceMaterial(scene, 14).name, "default");  // usemtl not in the MTL

    const Material& unlit = materialNamed(scene, "materials.obj:unlit");  // illum 0
    expectNear(unlit.emission, Color(0.2f, 0.4f, 0.6f) + Color(0.1f));
    expectNear(unlit.ambient, Color(0.0f));
    expectNear(unlit.diffuse, Color(0.0f));
    expectNear(unlit.specular, Color(0.0f));

    const Material& matte = materialNamed(scene, "materials.obj:matte");  // illum 1
    expectNear(matte.ambient, Color(0.1f, 0.2f, 0.3f));
    expectNear(matte.diffuse, Color(0.4f, 0.5f, 0.6f));
    expectNear(matte.specular, Color(0.0f));

    const Material& phong = materialNamed(scene, "materials.obj:phong");  // illum 2
    expectNear(phong.ambient, Color(0.1f));
    expectNear(phong.diffuse, Color(0.5f, 0.25f, 0.125f));
    expectNear(phong.specular, Color(0.5f));
    EXPECT_FLOAT_EQ(phong.shininess, 1.0f);  // Ns 0 is raised to 1
    expectNear(phong.emission, Color(1, 2, 3));
    EXPECT_FLOAT_EQ(phong.transparency, 0.0f);
    EXPECT_FLOAT_EQ(phong.refractiveIndex, 1.0f);  // opaque: Ni not used

    const Material& shiny = materialNamed(scene, "materials.obj:shiny");  // illum 3
    expectNear(shiny.diffuse, Color(0.25f));                              // ".25" parses
    expectNear(shiny.specular, Color(0.8f));
    EXPECT_FLOAT_EQ(shiny.shininess, 64.0f);
    expectNear(shiny.ambient, Color(0.0f));      // tinyobj's Ka default
    expectNear(shiny.reflectance, Color(0.8f));  // illum 3 mirrors with k_r = Ks
    EXPECT_EQ(shiny.fresnel, FresnelMode::Off);
    expectNear(phong.reflectance, Color(0.0f));  // illum 2 does not
    const Material& glass7 = materialNamed(scene, "materials.obj:glass7");
    EXPECT_EQ(glass7.fresnel, FresnelMode::Schlick);  // illum 7: Fresnel
    expectNear(glass7.reflectance, Color(0.0f));
}

TEST(ObjMesh, MtlTransparencyModels) {
    Scene scene = parseWith(R"("objects": [{"type": "mesh", "file": "materials.obj"}])");
    const Material& glass4 = materialNamed(scene, "materials.obj:glass4");  // d 0.25, Tf
    EXPECT_FLOAT_EQ(glass4.transparency, 0.75f);
    expectNear(glass4.transmissionFilter, Color(0.5f, 1.0f, 0.5f));
    EXPECT_FLOAT_EQ(glass4.refractiveIndex, 1.5f);

    const Material& glass6 = materialNamed(scene, "materials.obj:glass6");  // Tf only
    EXPECT_NEAR(glass6.transparency, 0.6f, 1e-6f);  // 1 - mean(Tf)
    expectNear(glass6.transmissionFilter, Color(1.0f / 3.0f, 2.0f / 3.0f, 1.0f));
    EXPECT_FLOAT_EQ(glass6.refractiveIndex, 1.33f);

    const Material& glass7 =
        materialNamed(scene, "materials.obj:glass7");  // Tr 0.75, Ni 0
    EXPECT_FLOAT_EQ(glass7.transparency, 0.75f);
    expectNear(glass7.transmissionFilter, Color(1.0f));
    EXPECT_FLOAT_EQ(glass7.refractiveIndex, 1.0f);

    const Material& glass9 =
        materialNamed(scene, "materials.obj:glass9");  // no refraction
    EXPECT_FLOAT_EQ(glass9.transparency, 0.5f);
    EXPECT_FLOAT_EQ(glass9.refractiveIndex, 1.0f);

    const Material& opaque =
        materialNamed(scene, "materials.obj:opaque_d");  // d, illum 2
    EXPECT_FLOAT_EQ(opaque.transparency, 0.0f);
    EXPECT_TRUE(hasWarningContaining(scene, "'opaque_d' has d 0.5 but illum 2"));

    const Material& clamped = materialNamed(scene, "materials.obj:clamped");
    expectNear(clamped.ambient, Color(0.0f, 0.5f, 2.0f));  // negative to 0, above 1 kept
    EXPECT_FLOAT_EQ(clamped.shininess, 1.0f);
    EXPECT_FLOAT_EQ(clamped.transparency, 0.5f);
    expectNear(clamped.transmissionFilter, Color(1.0f));  // Tf 2 clamped
    EXPECT_FLOAT_EQ(clamped.refractiveIndex, 100.0f);
}

TEST(ObjMesh, MtlMissingIllumTexturesAndUndefinedNames) {
    Scene scene = parseWith(R"("objects": [{"type": "mesh", "file": "materials.obj"}])");
    const Material& noIllum =
        materialNamed(scene, "materials.obj:noillum");  // as illum 2
    expectNear(noIllum.diffuse, Color(1.0f));
    expectNear(noIllum.emission, Color(0.0f));
    const Material& textured = materialNamed(scene, "materials.obj:textured");
    // tinyobj rc10 gives 0.6 for map_Kd without Kd only in an MTL where no earlier
    // material had a Kd (its flag is not reset by newmtl); here earlier ones do.
    expectNear(textured.diffuse, Color(0.0f));
    const Material& badIllum = materialNamed(scene, "materials.obj:bad_illum");
    expectNear(badIllum.diffuse, Color(0.3f));
    EXPECT_TRUE(hasWarningContaining(scene, "'bad_illum' has illum 12"));
    // Its maps' files are missing: warned of, one each, the constants kept.
    EXPECT_TRUE(hasWarningContaining(scene,
                                     "materials.mtl:60: map_Kd: cannot open "
                                     "texture file"));
    EXPECT_TRUE(hasWarningContaining(scene,
                                     "materials.mtl:61: map_bump: cannot open "
                                     "texture file"));
    EXPECT_FALSE(textured.textured());
    EXPECT_TRUE(hasWarningContaining(scene, "usemtl 'not_in_the_mtl' is not defined"));
    // Ka 2 at K_t 0.5 returns at most 1: not above 1 once weighted by 1 - K_t.
    EXPECT_FALSE(hasWarningContaining(scene, "'clamped': Ka"));
    EXPECT_EQ(scene.warnings.size(), 5u);
}

TEST(ObjMesh, MaterialOverrideReplacesTheMtl) {
    Scene scene = parseWith(R"("materials": {"red": {"diffuse": [1, 0, 0]}},
        "objects": [{"type": "mesh", "file": "materials.obj", "material": "red"}])");
    EXPECT_EQ(scene.materials.size(), 2u);
    for (uint32_t id : scene.meshes.at(0).materialIds) EXPECT_EQ(id, 1u);
    EXPECT_TRUE(scene.warnings.empty());
}

TEST(ObjMesh, MissingMtlIsAWarning) {
    Scene scene =
        parseWith(R"("objects": [{"type": "mesh", "file": "missing_mtl.obj"}])");
    EXPECT_EQ(scene.materials.size(), 1u);
    EXPECT_EQ(scene.meshes.at(0).materialIds, std::vector<uint32_t>{0});
    EXPECT_TRUE(hasWarningContaining(scene, "cannot open MTL file 'does_not_exist.mtl'"));
}

TEST(ObjMesh, CrlfLineEndings) {
    Scene scene = parseWith(R"("objects": [{"type": "mesh", "file": "crlf.obj"}])");
    EXPECT_EQ(faceMaterial(scene, 0).name, "crlf.obj:red");
    EXPECT_EQ(faceMaterial(scene, 1).name, "crlf.obj:white");
    EXPECT_EQ(faceMaterial(scene, 1).diffuse, Color(1.0f));
    EXPECT_TRUE(scene.warnings.empty());
}

TEST(ObjMesh, TwoObjectsFromOneFileKeepSeparateMaterialIds) {
    Scene scene = parseWith(R"("objects": [{"type": "mesh", "file": "crlf.obj"},
                                           {"type": "mesh", "file": "crlf.obj"}])");
    ASSERT_EQ(scene.meshes.size(), 2u);
    EXPECT_EQ(scene.materials.size(), 5u);
    EXPECT_EQ(scene.materials.at(scene.meshes[1].materialIds[0]).name, "crlf.obj:red");
}

TEST(LoadObjMesh, AppendsToTheSceneAndNamesTheKeyInErrors) {
    Scene scene;
    scene.materials.push_back(Material{"default"});
    loadObjMesh(dataPath("crlf.obj"), Mat4(1.0f), "objects[4]", scene);
    EXPECT_EQ(scene.meshes.size(), 1u);
    EXPECT_EQ(scene.materials.size(), 3u);
    EXPECT_EQ(scene.meshes[0].materialIds, (std::vector<uint32_t>{1, 2}));
    try {
        loadObjMesh(dataPath("bad_index.obj"), Mat4(1.0f), "objects[4]", scene);
        FAIL() << "no error";
    } catch (const SceneError& error) {
        EXPECT_EQ(error.file(), dataPath("bad_index.obj"));
        EXPECT_EQ(error.key(), "objects[4].file");
        EXPECT_EQ(error.message(),
                  "face 3 refers to vertex 99 but the file has 4 vertices");
    }
    EXPECT_EQ(scene.meshes.size(), 1u);  // nothing added by the failed load
}

// Optional: the shared models next to the repository, when present.
TEST(ObjMesh, SharedCornellBoxIfPresent) {
    const std::string path =
        sourcePath("../shared/models/cornell-box-embree/cornell_box.obj");
    if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " is not present";
    Scene scene;
    scene.materials.push_back(Material{"default"});
    loadObjMesh(path, Mat4(1.0f), "objects[0]", scene);
    EXPECT_EQ(scene.triangleCount(), 34u);
    EXPECT_EQ(materialNamed(scene, "cornell_box.obj:light").ambient, Color(20.0f));
}

// --- bad input ---

TEST(SceneFile, ErrorsAreAllOrNothingAndNameTheFile) {
    const std::string objects =
        R"("objects": [{"type": "box"}, {"type": "box", "size": 0}])";
    SceneError error = parseError(withCamera(objects));
    EXPECT_EQ(error.file(), dataPath("inline.json"));
    EXPECT_EQ(error.key(), "objects[1].size");
    EXPECT_EQ(std::string(error.what()),
              dataPath("inline.json") + ": objects[1].size: " + error.message());
}

TEST(SceneFile, MissingSceneFile) {
    try {
        parseSceneFile(dataPath("no_such_scene.json"));
        FAIL() << "no error";
    } catch (const SceneError& error) {
        EXPECT_EQ(error.key(), "");
        EXPECT_NE(error.message().find("cannot open the scene file"), std::string::npos);
    }
}

// ILLUM_MAX_WIDTH caps a scene file's image, keeping its aspect; unset, the file's size
// stands; a bad value names the variable.
TEST(SceneFile, MaxWidthFromTheEnvironment) {
    const std::string text = R"({"camera": {"eye": [0, 0, 5], "lookAt": [0, 0, 0],
                                             "width": 960, "height": 540}})";
    ASSERT_EQ(std::getenv("ILLUM_MAX_WIDTH"), nullptr) << "the suite runs without it";
    EXPECT_EQ(parse(text).camera.width, 960);
    ::setenv("ILLUM_MAX_WIDTH", "100", 1);
    Scene capped = parse(text);
    Scene narrow = parse(R"({"camera": {"eye": [0, 0, 5], "lookAt": [0, 0, 0],
                                        "width": 80, "height": 600}})");
    ::setenv("ILLUM_MAX_WIDTH", "", 1);
    Scene empty = parse(text);
    ::setenv("ILLUM_MAX_WIDTH", "wide", 1);
    std::string problem;
    try {
        parse(text);
    } catch (const Error& error) {
        problem = error.what();
    }
    ::unsetenv("ILLUM_MAX_WIDTH");
    EXPECT_EQ(capped.camera.width, 100);
    EXPECT_EQ(capped.camera.height, 56);  // 540 * 100 / 960 = 56.25, rounded down
    EXPECT_EQ(narrow.camera.width, 80);   // narrower already: as written
    EXPECT_EQ(narrow.camera.height, 600);
    EXPECT_EQ(empty.camera.width, 960);
    EXPECT_EQ(problem, "ILLUM_MAX_WIDTH: expected an integer in 1..16384, got 'wide'");
}

// A reflection coefficient written 0-255 renders near white: any component of k_a, k_d
// or k_s above 1 (Lecture 07: "in [0, 1]") gets one warning naming the key, however many
// of its components are. Lights and the ambient intensity may be any size.
TEST(Materials, ReflectanceAboveOneIsOneWarningPerKey) {
    Scene scene = parseWith(R"("materials": {"red": {"diffuse": [178, 25, 25]},
                                             "dim": {"ambient": 2, "specular": 1.5},
                                             "white": {"diffuse": 1, "specular": 1}})");
    ASSERT_EQ(scene.warnings.size(), 3u);
    EXPECT_EQ(scene.warnings[0],
              dataPath("inline.json") +
                  ": materials.red.diffuse: a component above 1 (178); reflectances are "
                  "0..1, not 0..255");
    EXPECT_TRUE(
        hasWarningContaining(scene, "materials.dim.ambient: a component above 1 (2)"));
    EXPECT_TRUE(
        hasWarningContaining(scene, "materials.dim.specular: a component above 1 (1.5)"));

    Scene meant = parseWith(R"("ambient": 3,
        "lights": [{"type": "point", "position": [0, 2, 0], "intensity": [4, 4, 4]}],
        "materials": {"glass": {"ambient": 1, "diffuse": [1, 0, 1], "specular": 6,
                                "transparency": 0.9}})");
    EXPECT_TRUE(meant.warnings.empty()) << meant.warnings.front();

    // A transparent surface's own terms are weighted by 1 - K_t (§V.B-vi): k_s 6 at
    // K_t 0.9 returns 0.6, while a 0..255 colour still returns more than 1.
    Scene glass = parseWith(R"("materials": {"glass": {"specular": 255,
                                                        "transparency": 0.75}})");
    ASSERT_EQ(glass.warnings.size(), 1u);
    EXPECT_TRUE(hasWarningContaining(
        glass,
        "materials.glass.specular: a component above 1 once weighted by 1 - K_t "
        "(255 x 0.25 = 63.75)"))
        << glass.warnings.front();
}

// The MTL's Ka, Kd and Ks as written: one warning per key above 1, naming the OBJ, the
// material and the key.
TEST(ObjMesh, MtlReflectanceAboveOneIsOneWarningPerKey) {
    Scene scene =
        parseWith(R"("objects": [{"type": "mesh", "file": "byte_colors.obj"}])");
    ASSERT_EQ(scene.warnings.size(), 2u);
    EXPECT_EQ(scene.warnings[0],
              "byte_colors.obj: material 'red': Kd: a component above 1 (178); "
              "reflectances are 0..1, not 0..255");
    EXPECT_EQ(scene.warnings[1],
              "byte_colors.obj: material 'red': Ks: a component above 1 (255); "
              "reflectances are 0..1, not 0..255");
}

// A file that is not JSON at all (a PLY, an image) is told what illum reads; a JSON
// file with a syntax error keeps the plain parse error.
TEST(SceneFile, NotJsonSaysWhatIllumReads) {
    const std::string reads =
        "; illum reads a scene file (JSON, docs/scene-format.md) or a model file (.obj, "
        ".obj.gz, .gltf, .glb)";
    for (const std::string& text :
         {std::string("ply\nformat ascii 1.0\nelement vertex 3\n"),
          std::string("\x89PNG\r\n\x1a\n\0\0\0\rIHDR", 16)}) {
        SceneError error = parseError(text);
        EXPECT_EQ(error.message().rfind("not a scene file (JSON): ", 0), 0u)
            << error.message();
        EXPECT_NE(error.message().find("parse error at line 1, column 1"),
                  std::string::npos)
            << error.message();
        EXPECT_TRUE(error.message().ends_with(reads)) << error.message();
    }
    try {
        parseSceneFile(dataPath("not_obj.ply"));
        ADD_FAILURE() << "no error for a .ply scene";
    } catch (const SceneError& error) {
        EXPECT_TRUE(error.message().ends_with(reads)) << error.message();
    }
    SceneError syntax = parseError(R"({"camera": [0, 1,]})");
    EXPECT_EQ(syntax.message().find("not a scene file"), std::string::npos);
    EXPECT_EQ(parseError(" \n\t").message().find("not a scene file"), std::string::npos);
}

// Levenshtein's distance against cases worked by hand.
TEST(SceneFile, EditDistance) {
    EXPECT_EQ(editDistance("kitten", "sitting"),
              3u);  // 2 substitutions, 1 insertion
    EXPECT_EQ(editDistance("", "abc"), 3u);
    EXPECT_EQ(editDistance("abc", ""), 3u);
    EXPECT_EQ(editDistance("fov", "fovY"), 1u);
    EXPECT_EQ(editDistance("materails", "materials"), 2u);  // a swap is 2 edits
    EXPECT_EQ(editDistance("same", "same"), 0u);
}

// A misspelt key is asked about its nearest allowed key, only when close.
TEST(SceneFile, UnknownKeySuggestsTheNearest) {
    EXPECT_TRUE(parseError(withCamera(R"("materails": {})"))
                    .message()
                    .ends_with("; did you mean 'materials'?"));
    EXPECT_TRUE(parseError(R"({"camera": {"eye": [0, 0, 5], "lookat": [0, 0, 0]}})")
                    .message()
                    .ends_with("; did you mean 'lookAt'?"));  // case does not count
    EXPECT_TRUE(
        parseError(withCamera(R"("lights": [{"type": "point", "positon": [0, 1, 0]}])"))
            .message()
            .ends_with("; did you mean 'position'?"));
    for (const char* far : {R"("xyzzy": 1)", R"("qqq": 1)"}) {
        std::string message = parseError(withCamera(far)).message();
        EXPECT_EQ(message.find("did you mean"), std::string::npos) << message;
    }
    // Short keys take one edit only: "fox" is one from "fog", "fxx" two.
    EXPECT_TRUE(parseError(withCamera(R"("fox": 1)"))
                    .message()
                    .ends_with("; did you mean 'fog'?"));
    EXPECT_EQ(parseError(withCamera(R"("fxx": 1)")).message().find("did you mean"),
              std::string::npos);
}

struct BadScene {
    const char* name;     // tests/bad_scenes/<name>.json
    const char* file;     // the file the error names, relative to tests/
    const char* key;      // the JSON path
    const char* message;  // a substring of the message
};

std::ostream& operator<<(std::ostream& out, const BadScene& bad) {
    return out << bad.name;
}

const BadScene kBadScenes[] = {
    {"missing_camera", "", "camera", "missing required field"},
    {"missing_eye", "", "camera.eye", "missing required field"},
    {"mistyped_fovy", "", "camera.fovY", "expected a number, got a string"},
    {"fovy_out_of_range", "", "camera.fovY", "expected a number in (0, 180), got 180"},
    {"width_huge", "", "camera.width", "expected an integer in 1..16384, got 1e+30"},
    {"width_fraction", "", "camera.width", "expected an integer in 1..16384, got 640.5"},
    {"too_many_pixels", "", "camera", "width * height must be at most 67108864"},
    {"eye_equals_lookat", "", "camera.lookAt", "must differ from eye"},
    {"up_parallel", "", "camera.up", "not parallel to lookAt - eye"},
    {"eye_too_large", "", "camera.eye", "expected [x, y, z] of finite numbers"},
    {"eye_two_numbers", "", "camera.eye",
     "expected [x, y, z] of finite numbers, got [1,2]"},
    {"unknown_top_key", "", "foo", "unknown key 'foo'; expected one of: camera, ambient"},
    {"unknown_camera_key", "", "camera.fov",
     "unknown key 'fov'; expected one of: eye, lookAt, up, fovY, width, height, "
     "comment; did you mean 'fovY'?"},
    {"comment_not_string", "", "camera.comment", "expected a string, got a number"},
    {"negative_ambient", "", "ambient", "each >= 0; got [-1,0,0]"},
    {"background_two_numbers", "", "background",
     "expected a colour: [r, g, b] or one number"},
    {"spp_out_of_range", "", "render.spp", "expected an integer in 1..1024, got 1025"},
    {"unknown_shading", "", "render.shading",
     "unknown shading mode 'smooth'; expected one of: flat, gouraud, fast-phong, phong"},
    {"unknown_bvh", "", "render.bvh",
     "unknown BVH layout 'small'; expected one of: fast, compact"},
    {"max_depth_out_of_range", "", "render.maxDepth",
     "expected an integer in 0..100, got 101"},
    {"lights_not_array", "", "lights", "expected an array of lights, got an object"},
    {"unknown_light_type", "", "lights[0].type",
     "unknown light type 'area'; expected one of: point, directional, spot, strip, quad, "
     "disc, sphere, environment"},
    {"light_missing_type", "", "lights[0].type", "missing required field"},
    {"point_missing_position", "", "lights[0].position", "missing required field"},
    {"strip_one_point", "", "lights[0].points",
     "expected an array of at least 2 points [x, y, z], got [[0,1,0]]"},
    {"strip_zero_length", "", "lights[0].points", "the strip has zero length"},
    {"quad_zero_area", "", "lights[0].edge2", "the quad has no area: edge1 x edge2 is 0"},
    {"quad_missing_corner", "", "lights[0].corner", "missing required field"},
    {"disc_zero_normal", "", "lights[0].normal", "expected a non-zero direction"},
    {"disc_zero_radius", "", "lights[0].radius", "expected a number > 0, got 0"},
    {"sphere_zero_radius", "", "lights[0].radius", "expected a number > 0, got 0"},
    {"sphere_two_sided", "", "lights[0].twoSided",
     "unknown key 'twoSided'; expected one of: type, center, radius"},
    {"environment_position", "", "lights[0].position",
     "unknown key 'position'; expected one of: type, intensity, samples, errorTarget, "
     "castShadows, resolution"},
    {"environment_image_missing", "", "lights[0].intensity.texture",
     "cannot open texture file"},
    {"environment_resolution_without_image", "", "lights[0].resolution",
     "a resolution is for an environment image only"},
    {"mesh_light_no_emission", "", "materials.lamp.emitsLight",
     "a mesh light with no emitting triangles: emitsLight needs an emission above 0"},
    {"quad_zero_samples", "", "lights[0].samples",
     "expected an integer in 1..4096, got 0"},
    {"strip_negative_radius", "", "lights[0].radius", "expected a number > 0, got -0.1"},
    {"strip_zero_samples", "", "lights[0].samples",
     "expected an integer in 1..4096, got 0"},
    {"strip_intensity_count", "", "lights[0].intensity",
     "expected one colour, or one per point (3), got 2 colours"},
    {"strip_obj_not_a_chain", "scene/data/strip_curves.obj", "lights[1].points.object",
     "the l on line 13 starts at vertex 2 and the one before (line 12) ends at vertex 3"},
    {"strip_obj_unknown_object", "scene/data/strip_curves.obj", "lights[0].points.object",
     "got 'letter-x'; objects with line elements (l): letter-i, branch"},
    {"directional_with_position", "", "lights[0].position",
     "unknown key 'position'; expected one of: type, intensity, direction, castShadows, "
     "comment"},
    {"zero_direction", "", "lights[0].direction", "expected a non-zero direction"},
    {"zero_attenuation", "", "lights[2].attenuation", "a0 = a1 = a2 = 0"},
    {"negative_attenuation", "", "lights[0].attenuation",
     "expected [a0, a1, a2] with a0, a1, a2 >= 0, not all zero; got [1,-1,0]"},
    {"cutoff_out_of_range", "", "lights[0].cutoff",
     "expected a number in [0, 180], got 200"},
    {"spot_missing_cutoff", "", "lights[0].cutoff", "missing required field"},
    {"negative_exponent", "", "lights[0].exponent", "expected a number >= 0, got -1"},
    {"negative_shininess", "", "materials.glass.shininess",
     "expected a number >= 1, got -5"},
    {"shininess_below_one", "", "materials.glass.shininess",
     "expected a number >= 1, got 0.5"},
    {"unknown_material_key", "", "materials.glass.color", "unknown key 'color'"},
    {"transparency_out_of_range", "", "materials.glass.transparency",
     "expected a number in [0, 1], got 1.5"},
    {"refractive_index_zero", "", "materials.glass.refractiveIndex",
     "expected a number in (0, 100], got 0"},
    {"filter_above_one", "", "materials.glass.transmissionFilter", "each in [0, 1]"},
    {"unknown_specular_form", "", "materials.glass.specularForm",
     "unknown specular form 'blinn'; expected one of: phong, halfway"},
    {"empty_material_name", "", "materials", "a material name must not be empty"},
    {"unknown_material_name", "", "objects[0].material",
     "unknown material 'glas'; known materials: default, glass"},
    {"unknown_object_type", "", "objects[0].type", "unknown object type 'cone'"},
    {"object_missing_type", "", "objects[0].type", "missing required field"},
    {"sphere_nonuniform_scale", "", "objects[0].transform.scale", "uniform scale"},
    {"zero_scale", "", "objects[0].transform.scale", "expected a non-zero number"},
    {"zero_radius", "", "objects[0].radius", "expected a number > 0, got 0"},
    {"segments_huge", "", "objects[0].segments", "expected an integer in 3..4096"},
    {"quad_negative_size", "", "objects[0].size",
     "expected [width, depth] of numbers > 0"},
    {"box_unknown_key", "", "objects[0].radius", "unknown key 'radius'"},
    {"box_transform_overflow", "", "objects[0]",
     "a transformed vertex position does not fit in a float"},
    {"light_far_from_eye", "", "lights[0].position",
     "expected a position within about 3.4e38 of the camera eye, got [3e+38,0,0]"},
    {"checkerboard_zero_divisions", "", "objects[0].divisions",
     "expected [nx, nz] of integers in 1..1024, got [0,8]"},
    {"checkerboard_huge_divisions", "", "objects[0].divisions",
     "expected [nx, nz] of integers in 1..1024, got [8,2000]"},
    {"checkerboard_fraction_divisions", "", "objects[0].divisions",
     "expected [nx, nz] of integers in 1..1024, got [8.5,8]"},
    {"checkerboard_one_material", "", "objects[0].materials",
     "expected [nameA, nameB]: two material names, got [\"red\"]"},
    {"checkerboard_material_key", "", "objects[0].material",
     "a checkerboard has two materials: use \"materials\": [nameA, nameB]"},
    {"checkerboard_unknown_material", "", "objects[0].materials[1]",
     "unknown material 'blak'; known materials: black, default, red"},
    {"checkerboard_missing_materials", "", "objects[0].materials",
     "missing required field"},
    {"fog_negative_density", "", "fog.density", "expected a number >= 0, got -0.1"},
    {"fog_background_not_bool", "", "fog.background", "expected a boolean, got a string"},
    {"thin_not_bool", "", "materials.pane.thin", "expected a boolean, got a string"},
    {"object_thin_not_bool", "", "objects[1].thin", "expected a boolean, got a number"},
    {"missing_obj", "", "objects[0].file", "cannot open mesh file"},
    {"obj_wrong_extension", "", "objects[0].file", "expected a .obj or .obj.gz file"},
    {"mesh_is_gltf", "", "objects[0].file",
     "a \"mesh\" reads a .obj or .obj.gz file; '../../scenes/model.glb' is glTF, an "
     "object of its own: {\"type\": \"gltf\", \"file\": \"../../scenes/model.glb\"}"},
    {"obj_missing_file_key", "", "objects[0].file", "missing required field"},
    {"obj_bad_index", "scene/data/bad_index.obj", "objects[1].file",
     "face 3 refers to vertex 99 but the file has 4 vertices"},
    {"obj_bad_quad_index", "scene/data/bad_quad_index.obj", "objects[0].file",
     "a face refers to a vertex the file does not have; it has 4 vertices"},
    {"obj_bad_polygon_index", "scene/data/bad_polygon_index.obj", "objects[0].file",
     "refers to vertex 1000000 but the file has 5 vertices"},
    {"obj_bad_relative_index", "scene/data/bad_relative_index.obj", "objects[0].file",
     "face 1 refers to a vertex before the first one"},
    {"obj_bad_normal_index", "scene/data/bad_normal_index.obj", "objects[0].file",
     "face 1 refers to normal 5 but the file has 1 normals"},
    {"obj_zero_index", "scene/data/zero_index.obj", "objects[0].file",
     "cannot parse the OBJ"},
    {"obj_no_faces", "scene/data/no_faces.obj", "objects[0].file",
     "the OBJ has no triangles"},
    {"obj_infinite_vertex", "scene/data/infinite_vertex.obj", "objects[0].file",
     "not a finite number"},
    {"obj_truncated_gzip", "scene/data/truncated.obj.gz", "objects[0].file",
     "cannot decompress mesh file"},
    {"crystal_missing_axis", "", "materials.calcite.opticAxis",
     "a birefringent material needs ordinaryIndex, extraordinaryIndex and opticAxis"},
    {"crystal_with_refractive_index", "", "materials.calcite.refractiveIndex",
     "a birefringent material's index is its ordinaryIndex; give one, not both"},
    {"crystal_zero_axis", "", "materials.calcite.opticAxis",
     "expected a non-zero direction [x, y, z], got [0,0,0]"},
    {"texture_missing_file", "", "materials.floor.diffuse.texture",
     "no_such_wood.png': no such file"},
    {"texture_unknown_wrap", "", "materials.floor.diffuse.wrap",
     "unknown wrap mode 'tile'; expected one of: repeat, clamp, mirror, black"},
    {"texture_normal_map_scale", "", "materials.floor.normalMap.scale",
     "expected [u, v] of two finite numbers, got 2"},
    {"texture_bump_multiplier_without_map", "", "materials.floor.bumpMultiplier",
     "given without a bumpMap"},
    {"json_syntax_error", "", "", "parse error at line 3, column 38"},
    {"duplicate_key", "", "camera.fovY", "duplicate key 'fovY'"},
    {"duplicate_key_in_array", "", "objects[1].radius", "duplicate key 'radius'"},
    {"number_overflow", "", "",
     "parse error at line 3, column 61: [json.exception.out_of_range.406] number "
     "overflow parsing '1e400'"},
    {"empty_file", "", "", "unexpected end of input"},
    {"top_level_array", "", "", "expected an object, got an array"},
};

class BadSceneTest : public ::testing::TestWithParam<BadScene> {};

TEST_P(BadSceneTest, GivesItsDocumentedError) {
    const BadScene& bad = GetParam();
    const std::string scenePath =
        sourcePath(std::string("tests/bad_scenes/") + bad.name + ".json");
    try {
        parseSceneFile(scenePath);
        FAIL() << "no error for " << scenePath;
    } catch (const SceneError& error) {
        std::string file = *bad.file ? std::string(bad.file) : "";
        if (file.empty()) {
            EXPECT_EQ(error.file(), scenePath);
        } else {
            EXPECT_EQ(
                std::filesystem::weakly_canonical(error.file()).string(),
                std::filesystem::weakly_canonical(sourcePath("tests/" + file)).string());
        }
        EXPECT_EQ(error.key(), bad.key);
        EXPECT_NE(error.message().find(bad.message), std::string::npos)
            << "message: " << error.message();
    }
}

INSTANTIATE_TEST_SUITE_P(BadScenes, BadSceneTest, ::testing::ValuesIn(kBadScenes),
                         [](const ::testing::TestParamInfo<BadScene>& info) {
                             return std::string(info.param.name);
                         });

TEST(BadScenes, EveryFileHasAnExpectation) {
    std::set<std::string> expected;
    for (const BadScene& bad : kBadScenes) expected.insert(bad.name);
    for (const auto& entry :
         std::filesystem::directory_iterator(sourcePath("tests/bad_scenes"))) {
        if (entry.path().extension() != ".json") continue;
        EXPECT_TRUE(expected.count(entry.path().stem().string())) << entry.path();
    }
}

}  // namespace
}  // namespace illum
