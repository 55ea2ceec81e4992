// The quick look's probe (scene/quick_look.h): a closed box seen from inside is an
// interior and one with outward faces an object; the interior's camera stands inside at
// eye height looking along the longer axis; an object with a backdrop is framed from its
// open side; --azimuth, --elevation and --distance move the orbit camera by the closed
// form; --eye, --look-at and --fov (settings-table entries) override a scene file's
// camera and the quick look's, and bad values are refused naming the flag.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "engine/core/error.h"
#include "engine/raycast/face_probe.h"
#include "engine/scene/quick_look.h"
#include "engine/scene/scene_file.h"
#include "engine/scene/settings.h"

namespace illum {
namespace {

namespace fs = std::filesystem;

// A box with the given corners; `inward` turns its faces to its inside (a room).
Scene boxRoom(const glm::dvec3& lower, const glm::dvec3& upper, bool inward) {
    Scene scene;
    scene.materials.push_back(Material{"default"});
    TriangleMesh box = makeBox(Vec3(1.0f), 0);
    for (Vec3& p : box.positions)
        p = Vec3(lower + (glm::dvec3(p) + 0.5) * (upper - lower));
    if (inward) {
        for (glm::uvec3& t : box.triangles) std::swap(t.y, t.z);
    }
    scene.meshes.push_back(box);
    return scene;
}

glm::dvec3 toward(double azimuth, double elevation) {
    const double a = glm::radians(azimuth), e = glm::radians(elevation);
    return {std::sin(a) * std::cos(e), std::sin(e), std::cos(a) * std::cos(e)};
}

TEST(QuickLookProbe, FrontAndBackFacesByWinding) {
    Scene outward = boxRoom({-1, -1, -1}, {1, 1, 1}, false);
    FaceProbe probe(outward);
    auto from = probe.firstHit(Ray{Vec3(0, 0, 5), Vec3(0, 0, -1)});
    ASSERT_TRUE(from);
    EXPECT_TRUE(from->front);
    EXPECT_NEAR(from->t, 4.0f, 1e-5f);
    auto inside = probe.firstHit(Ray{Vec3(0.0f), Vec3(0, 0, -2)});  // made unit
    ASSERT_TRUE(inside);
    EXPECT_FALSE(inside->front);
    EXPECT_NEAR(inside->t, 1.0f, 1e-5f);
    EXPECT_FALSE(probe.firstHit(Ray{Vec3(0, 0, 5), Vec3(0, 0, 1)}));
}

TEST(QuickLookInterior, ClosedRoomFromInsideOutwardBoxFromOutside) {
    const glm::dvec3 lower(-5, 0, -3), upper(5, 3, 3);  // 10 x 3 x 6 metres
    for (bool inward : {true, false}) {
        Scene scene = boxRoom(lower, upper, inward);
        const Bounds bounds = worldBounds(scene);
        FaceProbe probe(scene);
        QuickLookFraming framing = chooseFraming(probe, scene, bounds, 640, 480, 45.0);
        EXPECT_EQ(framing.interior, inward);
        if (inward) {  // every ray from the centre meets a wall's front, none outside
            EXPECT_EQ(framing.inside.front, kQuickLookInsideRays);
            EXPECT_EQ(framing.insideSeenOutside, 0);
        } else {
            EXPECT_EQ(framing.inside.front, 0);
        }
    }
}

TEST(QuickLookInterior, CameraStandsInsideAtEyeHeightAlongTheLongerAxis) {
    const glm::dvec3 lower(-5, 0, -3), upper(5, 3, 3);
    Scene scene = boxRoom(lower, upper, true);
    const Bounds bounds = worldBounds(scene);
    FaceProbe probe(scene);
    InteriorView view = interiorView(probe, scene, bounds);
    EXPECT_NEAR(view.floorY, 0.0, 1e-5);
    EXPECT_NEAR(view.roomHeight, 3.0, 1e-5);  // in 2.2..100: metres
    const glm::dvec3 eye = view.camera.eye, forward = view.camera.lookAt - eye;
    EXPECT_NEAR(eye.y, kQuickLookEyeHeight, 1e-5);
    EXPECT_GT(eye.x, lower.x);
    EXPECT_LT(eye.x, upper.x);
    EXPECT_NEAR(eye.z, 0.0, 1e-9);
    // Level, along x (10 m against 6), standing back by half the free space behind.
    EXPECT_NEAR(forward.y, 0.0, 1e-9);
    EXPECT_NEAR(forward.z, 0.0, 1e-9);
    EXPECT_NEAR(std::abs(eye.x), kQuickLookStandBack * 5.0, 1e-4);
    EXPECT_LT(eye.x * forward.x, 0.0);  // looking away from the wall it stands near

    // A room 300 units high (centimetres?) gets kQuickLookEyeFraction of its height.
    Scene tall = boxRoom({-500, 0, -300}, {500, 300, 300}, true);
    FaceProbe tallProbe(tall);
    InteriorView tallView = interiorView(tallProbe, tall, worldBounds(tall));
    EXPECT_NEAR(tallView.camera.eye.y, kQuickLookEyeFraction * 300.0, 1e-3);
}

TEST(QuickLookInterior, LoadedRoomGetsTheInteriorRigAndNoFloor) {
    const fs::path obj =
        fs::temp_directory_path() / ("illum-room-" + std::to_string(::getpid()) + ".obj");
    {
        std::ofstream out(obj);
        // The box (-5, 0, -3)..(5, 3, 3) with every face wound towards its inside.
        out << "v -5 0 -3\nv 5 0 -3\nv 5 3 -3\nv -5 3 -3\n"
               "v -5 0 3\nv 5 0 3\nv 5 3 3\nv -5 3 3\n"
               "f 1 2 3\nf 1 3 4\nf 5 8 7\nf 5 7 6\nf 1 4 8\nf 1 8 5\n"
               "f 2 6 7\nf 2 7 3\nf 1 5 6\nf 1 6 2\nf 4 3 7\nf 4 7 8\n";
    }
    QuickLookContents contents;
    Scene scene = loadQuickLook(obj.string(), SceneFiles(), {}, &contents);
    fs::remove(obj);
    EXPECT_TRUE(contents.interior);
    EXPECT_EQ(scene.meshes.size(), 1u);  // no floor
    ASSERT_EQ(scene.lights.size(), 2u);  // the lamp and the headlight
    EXPECT_TRUE(std::holds_alternative<PointLight>(scene.lights[0]));
    EXPECT_EQ(scene.camera.fovYDegrees, kQuickLookInteriorFovY);
    EXPECT_NEAR(scene.worldOrigin.y, kQuickLookEyeHeight, 1e-5);
}

// A small box in front of a backdrop that faces -z, its back to +z (where the default
// azimuth looks from): the chosen azimuth looks from the open side, -z.
TEST(QuickLookAzimuth, FacesTheBackdropsOpenSide) {
    Scene scene = boxRoom({-0.5, 0, -0.5}, {0.5, 1, 0.5}, false);
    TriangleMesh wall;
    wall.positions = {Vec3(-4, 0, 1), Vec3(4, 0, 1), Vec3(4, 4, 1), Vec3(-4, 4, 1)};
    wall.triangles = {glm::uvec3(0, 2, 1), glm::uvec3(0, 3, 2)};  // normal -z
    wall.normals.assign(4, Vec3(0, 0, -1));
    wall.materialIds = {0, 0};
    scene.meshes.push_back(wall);
    FaceProbe probe(scene);
    QuickLookFraming framing =
        chooseFraming(probe, scene, worldBounds(scene), 640, 480, 45.0);
    EXPECT_FALSE(framing.interior);
    EXPECT_LT(std::cos(glm::radians(framing.azimuth)), 0.0) << framing.azimuth;
    // Its probe saw at least as many front faces as any other azimuth's, within the tie.
    const int k = int(std::lround((framing.azimuth - kQuickLookAzimuth) / 45.0));
    for (const FaceCounts& counts : framing.azimuths)
        EXPECT_GE(framing.azimuths[k].front, kQuickLookAzimuthTie * counts.front);
    // The open box without the wall: alike from everywhere, the default azimuth.
    Scene alone = boxRoom({-0.5, 0, -0.5}, {0.5, 1, 0.5}, false);
    FaceProbe aloneProbe(alone);
    EXPECT_EQ(
        chooseFraming(aloneProbe, alone, worldBounds(alone), 640, 480, 45.0).azimuth,
        kQuickLookAzimuth);
}

class QuickLookCameraFlags : public ::testing::Test {
  protected:
    void SetUp() override {
        obj_ = (fs::temp_directory_path() /
                ("illum-flags-" + std::to_string(::getpid()) + ".obj"))
                   .string();
        std::ofstream(obj_) << "v 1 0 0\nv 3 0 0\nv 2 2 0\nf 1 2 3\n";
    }
    void TearDown() override { fs::remove(obj_); }
    std::string obj_;
};

TEST_F(QuickLookCameraFlags, AzimuthElevationDistanceByTheClosedForm) {
    QuickLookOptions options;
    options.width = 320;
    options.height = 180;
    options.azimuth = 100.0;
    options.elevation = -10.0;
    options.distance = 2.5;
    Scene scene = loadQuickLook(obj_, SceneFiles(), options);
    Scene plain = loadQuickLook(obj_, SceneFiles(), {});
    Bounds bounds;  // the triangle's: (1, 0, 0)..(3, 2, 0)
    bounds.lower = {1, 0, 0};
    bounds.upper = {3, 2, 0};
    const double d = framingDistance(bounds, 320, 180, 45.0);
    EXPECT_NEAR(d,
                kQuickLookMargin * std::sqrt(2.0) /
                    std::sin(std::min(glm::radians(22.5),
                                      std::atan(std::tan(glm::radians(22.5)) * 16 / 9))),
                1e-12);
    const glm::dvec3 expected = bounds.center() + 2.5 * d * toward(100.0, -10.0);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(scene.worldOrigin[i], expected[i], 1e-9);
    const glm::dvec3 lookAt = scene.worldOrigin + glm::dvec3(scene.camera.lookAt);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(lookAt[i], bounds.center()[i], 1e-5);
    EXPECT_NE(plain.worldOrigin, scene.worldOrigin);
}

TEST_F(QuickLookCameraFlags, EyeLookAtFovOverrideTheQuickLook) {
    QuickLookOptions options;
    options.eye = glm::dvec3(2, 1, 7);
    options.lookAt = glm::dvec3(2, 0.5, 0);
    options.fovYDegrees = 30.0;
    Scene scene = loadQuickLook(obj_, SceneFiles(), options);
    EXPECT_EQ(scene.worldOrigin, glm::dvec3(2, 1, 7));
    EXPECT_EQ(scene.camera.lookAt, Vec3(0, -0.5f, -7));
    EXPECT_EQ(scene.camera.fovYDegrees, 30.0f);
    // The settings table's entries set the same, over the framed camera.
    Scene framed = loadQuickLook(obj_);
    SettingOverrides overrides;
    std::string problem;
    overrides.set(*findSetting("eye"),
                  *parseSettingText(*findSetting("eye"), "2,1,7", problem));
    overrides.set(*findSetting("look-at"),
                  *parseSettingText(*findSetting("look-at"), "2,0.5,0", problem));
    overrides.set(*findSetting("fov"),
                  *parseSettingText(*findSetting("fov"), "30", problem));
    const glm::dvec3 vertex =
        framed.worldOrigin + glm::dvec3(framed.meshes[0].positions[2]);
    overrides.applyTo(framed);
    EXPECT_EQ(framed.worldOrigin, scene.worldOrigin);
    EXPECT_EQ(framed.camera.lookAt, scene.camera.lookAt);
    EXPECT_EQ(framed.camera.fovYDegrees, 30.0f);
    EXPECT_EQ(framed.camera.eye, Vec3(0.0f));
    // The model stays where it is in the world.
    const glm::dvec3 moved =
        framed.worldOrigin + glm::dvec3(framed.meshes[0].positions[2]);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(moved[i], vertex[i], 1e-5);
}

TEST(CameraFlags, OverrideAScenesCamera) {
    Scene scene = parseSceneText(
        R"({"camera": {"eye": [0, 2, 6], "lookAt": [0, 0.5, 0], "fovY": 40},
            "objects": [{"type": "sphere", "center": [1, 0, 0], "radius": 0.5}]})",
        "flags.json");
    EXPECT_EQ(settingText(*findSetting("eye")->current(scene)), "0,2,6");
    EXPECT_EQ(settingText(*findSetting("look-at")->current(scene)), "0,0.5,0");
    EXPECT_EQ(settingText(*findSetting("fov")->current(scene)), "40");
    SettingOverrides overrides;
    overrides.set(*findSetting("eye"), SettingValue(glm::dvec3(3, 4, 5)));
    overrides.set(*findSetting("fov"), SettingValue(70.0));
    overrides.applyTo(scene);
    EXPECT_EQ(scene.worldOrigin, glm::dvec3(3, 4, 5));
    EXPECT_EQ(scene.camera.eye, Vec3(0.0f));
    EXPECT_EQ(scene.camera.lookAt, Vec3(-3, -3.5f, -5));  // still at (0, 0.5, 0)
    EXPECT_EQ(scene.camera.fovYDegrees, 70.0f);
    EXPECT_EQ(scene.spheres[0].center, Vec3(-2, -4, -5));  // (1, 0, 0) in the world
    EXPECT_NE(settingsSummaryOf(scene).find("eye=3,4,5 lookAt=0,0.5,0 fovY=70"),
              std::string::npos)
        << settingsSummaryOf(scene);
}

TEST(CameraFlags, BadValuesNameTheFlag) {
    const SettingDefinition& eye = *findSetting("eye");
    std::string problem;
    for (const char* bad : {"1,2", "1,2,3,4", "1,,3", "a,b,c", "1,2,inf", "", " 1,2,3"}) {
        EXPECT_FALSE(parseSettingText(eye, bad, problem)) << bad;
        EXPECT_EQ(problem,
                  "expected three numbers X,Y,Z, got '" + std::string(bad) + "'");
    }
    ASSERT_TRUE(parseSettingText(eye, "-1.5,2e3,0", problem));
    EXPECT_EQ(*parseSettingText(eye, "-1.5,2e3,0", problem),
              SettingValue(glm::dvec3(-1.5, 2000, 0)));
    EXPECT_FALSE(parseSettingText(*findSetting("fov"), "180", problem));
    EXPECT_EQ(problem, "expected a number in (0, 180), got '180'");

    Scene scene;
    SettingOverrides same;
    same.set(eye, SettingValue(glm::dvec3(1, 2, 3)));
    same.set(*findSetting("look-at"), SettingValue(glm::dvec3(1, 2, 3)));
    try {
        same.applyTo(scene);
        FAIL() << "eye = lookAt accepted";
    } catch (const Error& e) {
        EXPECT_EQ(std::string(e.what()).rfind("--look-at: must differ from the eye", 0),
                  0u)
            << e.what();
    }
    Scene above;
    SettingOverrides straightDown;
    straightDown.set(eye, SettingValue(glm::dvec3(0, 10, 0)));  // over lookAt (0, 0, 0)
    EXPECT_THROW(straightDown.applyTo(above), Error);
}

}  // namespace
}  // namespace illum
