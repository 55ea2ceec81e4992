// Blender's glass (KHR_materials_transmission without KHR_materials_volume), shadows in
// glTF scenes and glTF colours above 1, over the files tests/tools/make_gltf.py writes
// into tests/data/gltf (docs/scene-format.md, glTF).

#include <gtest/gtest.h>

#include <algorithm>
#include <optional>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "engine/core/error.h"
#include "engine/raycast/render_raycast.h"
#include "engine/scene/gltf_file.h"
#include "engine/scene/mesh.h"
#include "engine/scene/scene_file.h"
#include "engine/scene/settings.h"
#include "tests/test_support.h"
#include "tools/scene_features.h"

namespace illum {
namespace {

std::string gltfPath(const std::string& name) {
    return testing::sourcePath("tests/data/gltf/" + name);
}

Scene load(const std::string& name, GltfVolume volume = GltfVolume::Spec) {
    GltfSceneOptions options;
    options.volume = volume;
    return parseGltfScene(gltfPath(name), SceneFiles(), options);
}

std::string allWarnings(const Scene& scene) {
    std::string text;
    for (const std::string& w : scene.warnings) text += "\n  " + w;
    return text;
}

size_t countOf(const std::vector<uint8_t>& flags, uint8_t value) {
    return size_t(std::count(flags.begin(), flags.end(), value));
}

// A scene file with the camera on +z looking at the origin and `objects`.
Scene sceneWith(const std::string& objects, const std::string& more = "") {
    std::string text =
        R"({"camera": {"eye": [0, 0, 5], "lookAt": [0, 0, 0], "width": 64, "height": 64},
            "materials": {"red": {"ambient": 0, "diffuse": 0, "emission": [1, 0, 0]},
                          "green": {"ambient": 0, "diffuse": 0, "emission": [0, 1, 0]}},
            )" +
        more + R"("objects": [)" + objects + "]}";
    return parseSceneText(text, gltfPath("scene.json"));
}

std::string ballObject(const std::string& volume) {
    return R"({"type": "gltf", "file": "glass_ball.gltf")" +
           (volume.empty() ? std::string() : R"(, "volume": ")" + volume + "\"") + "}";
}

// The ball's file repeats its seam and poles (as Blender's exporter does): only welding
// by position closes it.
TEST(GltfGlass, TheBallIsClosedOnlyWhenWeldedByPosition) {
    Scene scene = load("glass_ball.gltf");
    ASSERT_EQ(scene.meshes.size(), 1u);
    const TriangleMesh& ball = scene.meshes[0];
    std::set<std::tuple<float, float, float>> distinct;
    for (Vec3 p : ball.positions) distinct.insert({p.x, p.y, p.z});
    EXPECT_LT(distinct.size(), ball.positions.size());  // seams: repeated positions
    EXPECT_EQ(countOf(closedSurfaces(ball), 1), ball.triangleCount());
}

// glTF's rule: transmission without a volume is a thin wall, so the closed ball is a
// thin sheet; one warning names the option that reads it as a medium.
TEST(GltfGlass, ClosedTransmissiveMeshIsThinByDefaultWithOneWarning) {
    Scene scene = load("glass_ball.gltf");
    const Material& glass = scene.materials.at(scene.meshes[0].materialIds[0]);
    EXPECT_FLOAT_EQ(glass.transparency, 1.0f);
    EXPECT_FLOAT_EQ(glass.refractiveIndex, 1.45f);
    EXPECT_EQ(glass.thin, std::optional<bool>(true));
    const TriangleMesh& ball = scene.meshes[0];
    EXPECT_EQ(countOf(thinSheetTriangles(ball, scene.materials), 1),
              ball.triangleCount());
    ASSERT_EQ(scene.warnings.size(), 1u) << allWarnings(scene);
    EXPECT_EQ(scene.warnings[0],
              "glass_ball.gltf: nodes[0]: closed, with KHR_materials_transmission but no "
              "KHR_materials_volume, so a thin sheet as glTF says (it bends nothing); "
              "--gltf-volume closed reads closed meshes as media of their ior, as Cycles "
              "renders Blender's glass");
    SceneFeatures features = sceneFeatures(scene);
    EXPECT_TRUE(features.refractingMaterials.empty());
    EXPECT_EQ(features.thinMaterials, std::vector<std::string>{"glass_ball.gltf:glass"});
}

TEST(GltfGlass, VolumeClosedMakesTheClosedBallAMediumOfItsIor) {
    Scene scene = load("glass_ball.gltf", GltfVolume::Closed);
    EXPECT_TRUE(scene.warnings.empty()) << allWarnings(scene);
    const Material& glass = scene.materials.at(scene.meshes[0].materialIds[0]);
    EXPECT_FALSE(glass.thin.has_value());  // the shape decides
    EXPECT_FLOAT_EQ(glass.refractiveIndex, 1.45f);
    EXPECT_EQ(countOf(thinSheetTriangles(scene.meshes[0], scene.materials), 1), 0u);
    SceneFeatures features = sceneFeatures(scene);
    EXPECT_EQ(features.refractingMaterials,
              std::vector<std::string>{"glass_ball.gltf:glass"});
    EXPECT_TRUE(features.thinMaterials.empty());
    EXPECT_EQ(features.thinSheetTriangles, 0u);
}

// An open transmissive mesh (a quad) has no inside: thin under either rule, never warned.
TEST(GltfGlass, OpenTransmissiveMeshStaysThinAndIsNotWarnedOf) {
    for (GltfVolume volume : {GltfVolume::Spec, GltfVolume::Closed}) {
        SCOPED_TRACE(std::string(name(volume)));
        Scene scene = load("material_thin.gltf", volume);
        EXPECT_TRUE(scene.warnings.empty()) << allWarnings(scene);
        const TriangleMesh& quad = scene.meshes.at(0);
        EXPECT_EQ(countOf(thinSheetTriangles(quad, scene.materials), 1),
                  quad.triangleCount());
        SceneFeatures features = sceneFeatures(scene);
        EXPECT_TRUE(features.refractingMaterials.empty());
        EXPECT_EQ(features.thinMaterials.size(), 1u);
    }
}

// The ball (radius 1) before a backdrop, red at x < 0 and green at x > 0, 6 units behind
// it. A thin sheet bends nothing: left of the centre the backdrop's left half shows
// through. A medium of n 1.45 is a ball lens (focal length n D / (4 (n - 1)) = 1.61 from
// its centre): the backdrop far behind it is seen upside down, its right half on the
// left.
TEST(GltfGlass, ThroughTheMediumTheBackdropIsSeenInverted) {
    const std::string backdrop =
        R"({"type": "quad", "material": "red", "size": [10, 10],
            "transform": {"rotate": [90, 0, 0], "translate": [-5, 0, -6]}},
           {"type": "quad", "material": "green", "size": [10, 10],
            "transform": {"rotate": [90, 0, 0], "translate": [5, 0, -6]}})";
    // The ball's radius is about 15.7 pixels (tan(asin(1/5)) / tan(22.5 deg) * 32).
    const int x = 32 - 7, y = 32;
    Image thin = renderRaycast(sceneWith(ballObject("") + ", " + backdrop)).image;
    Image spec = renderRaycast(sceneWith(ballObject("spec") + ", " + backdrop)).image;
    Image medium = renderRaycast(sceneWith(ballObject("closed") + ", " + backdrop)).image;
    EXPECT_GT(thin.at(x, y).r, 0.5f);
    EXPECT_LT(thin.at(x, y).g, 0.1f);
    EXPECT_GT(medium.at(x, y).g, 0.5f);
    EXPECT_LT(medium.at(x, y).r, 0.1f);
    EXPECT_EQ(thin.pixels(), spec.pixels());  // "spec" is the default
    // Away from the ball both agree.
    EXPECT_EQ(thin.at(2, 2), medium.at(2, 2));
}

TEST(GltfGlass, ObjectVolumeKeyIsNamedByTheWarningAndChecked) {
    Scene spec = sceneWith(ballObject(""));
    ASSERT_EQ(spec.warnings.size(), 1u) << allWarnings(spec);
    EXPECT_NE(spec.warnings[0].find(R"("volume": "closed" on objects[0] reads closed )"),
              std::string::npos)
        << spec.warnings[0];
    EXPECT_TRUE(sceneWith(ballObject("closed")).warnings.empty());
    try {
        sceneWith(ballObject("solid"));
        ADD_FAILURE() << "no error for volume solid";
    } catch (const SceneError& error) {
        EXPECT_EQ(error.key(), "objects[0].volume");
        EXPECT_NE(std::string(error.what())
                      .find("unknown glTF volume rule 'solid'; expected one of: spec, "
                            "closed"),
                  std::string::npos)
            << error.what();
    }
}

// A whole-scene glTF renders with shadows, as glTF's lights cast them in every other
// viewer; the command line's --shadows off (applied after) wins. A glTF object keeps its
// scene file's render.shadows.
TEST(GltfShadows, WholeSceneOnObjectAsTheSceneSays) {
    Scene whole = load("quad.gltf");
    EXPECT_TRUE(whole.settings.shadows);
    SettingOverrides off;
    off.set(*findSetting("shadows"), false);
    off.applyTo(whole);
    EXPECT_FALSE(whole.settings.shadows);

    const std::string object = R"({"type": "gltf", "file": "quad.gltf", "lights": true})";
    EXPECT_FALSE(sceneWith(object).settings.shadows);
    EXPECT_TRUE(sceneWith(object, R"("render": {"shadows": true},)").settings.shadows);
}

// Colours above 1: a baseColorFactor (clamped, as every glTF value outside its range)
// and illum's own material in extras.illum, one warning per key.
TEST(GltfColors, ComponentsAboveOneAreOneWarningPerKey) {
    Scene scene = load("material_byte_colors.gltf");
    const std::string problem = "reflectances are 0..1, not 0..255";
    std::vector<std::string> expected = {
        "material_byte_colors.gltf: materials[0].pbrMetallicRoughness.baseColorFactor: a "
        "component above 1 (178); " +
            problem + "; such components are read as 1",
        "material_byte_colors.gltf: materials[1].extras.illum.diffuse: a component above "
        "1 (178); " +
            problem,
        "material_byte_colors.gltf: materials[1].extras.illum.specular: a component "
        "above 1 (255); " +
            problem};
    EXPECT_EQ(scene.warnings, expected);
}

}  // namespace
}  // namespace illum
