#include "engine/scene/camera_path.h"

#include <gtest/gtest.h>

#include "engine/core/error.h"

namespace illum {
namespace {

const CameraPose kScene{{0, 0, 9}, {0, 0, 0}, {0, 1, 0}, 45.0};

CameraPath threeKeys(int frames) {
    return parseCameraPath(R"({"frames": )" + std::to_string(frames) + R"(, "keys": [
        {"eye": [0, 1, 5], "lookAt": [0, 0, 0], "fovY": 30},
        {"eye": [4, 3, -5], "lookAt": [1, 0.25, 0], "up": [1, 1, 0]},
        {"eye": [0.1, 0.2, 0.3], "lookAt": [7, 7, 7], "up": [0, 0, 2], "fovY": 90}]})",
                           "path.json");
}

TEST(CameraPath, KeysAreHitExactly) {
    CameraPath path = threeKeys(7);  // keys at frames 1, 4 and 7
    CameraPose first = cameraPose(path, 1, kScene);
    EXPECT_EQ(first.eye, glm::dvec3(0, 1, 5));
    EXPECT_EQ(first.lookAt, glm::dvec3(0, 0, 0));
    EXPECT_EQ(first.up, kScene.up);  // the key has none: the scene's
    EXPECT_EQ(first.fovYDegrees, 30.0);
    CameraPose middle = cameraPose(path, 4, kScene);
    EXPECT_EQ(middle.eye, glm::dvec3(4, 3, -5));
    EXPECT_EQ(middle.lookAt, glm::dvec3(1, 0.25, 0));
    EXPECT_EQ(middle.up, glm::normalize(glm::dvec3(1, 1, 0)));
    EXPECT_EQ(middle.fovYDegrees, kScene.fovYDegrees);
    CameraPose last = cameraPose(path, 7, kScene);
    EXPECT_EQ(last.eye, glm::dvec3(0.1, 0.2, 0.3));
    EXPECT_EQ(last.lookAt, glm::dvec3(7, 7, 7));
    EXPECT_EQ(last.up, glm::dvec3(0, 0, 1));
    EXPECT_EQ(last.fovYDegrees, 90.0);
}

TEST(CameraPath, MidpointIsTheAverage) {
    CameraPath path = threeKeys(5);  // keys at frames 1, 3 and 5
    CameraPose a = cameraPose(path, 1, kScene), b = cameraPose(path, 3, kScene);
    CameraPose mid = cameraPose(path, 2, kScene);
    EXPECT_EQ(mid.eye, (a.eye + b.eye) / 2.0);
    EXPECT_EQ(mid.lookAt, (a.lookAt + b.lookAt) / 2.0);
    EXPECT_EQ(mid.fovYDegrees, (a.fovYDegrees + b.fovYDegrees) / 2.0);
    glm::dvec3 up = glm::normalize(a.up + b.up);  // renormalized
    EXPECT_NEAR(glm::length(mid.up - up), 0.0, 1e-15);
    EXPECT_NEAR(glm::length(mid.up), 1.0, 1e-15);
}

TEST(CameraPath, FramesBetweenKeysAreSpacedEvenly) {
    CameraPath path = parseCameraPath(R"({"frames": 5, "keys": [
        {"eye": [0, 0, 0], "lookAt": [0, 0, -1]}, {"eye": [8, 0, 0], "lookAt": [0, 0, -1]}]})",
                                      "path.json");
    for (int frame = 1; frame <= 5; ++frame)
        EXPECT_EQ(cameraPose(path, frame, kScene).eye.x, 2.0 * (frame - 1));
}

TEST(CameraPath, OneFrameIsTheFirstKey) {
    CameraPath path = threeKeys(1);
    EXPECT_EQ(cameraPose(path, 1, kScene).eye, glm::dvec3(0, 1, 5));
    EXPECT_THROW(cameraPose(path, 2, kScene), Error);
}

TEST(CameraPath, OneKeyHoldsStill) {
    CameraPath path = parseCameraPath(
        R"({"frames": 3, "keys": [{"eye": [1, 2, 3], "lookAt": [0, 0, 0]}]})", "p.json");
    for (int frame = 1; frame <= 3; ++frame)
        EXPECT_EQ(cameraPose(path, frame, kScene).eye, glm::dvec3(1, 2, 3));
}

TEST(CameraPath, BadFieldsNameTheFileAndField) {
    auto message = [](const std::string& text) {
        try {
            parseCameraPath(text, "path.json");
        } catch (const SceneError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    const std::string key = R"({"eye": [0, 0, 1], "lookAt": [0, 0, 0]})";
    EXPECT_EQ(message(R"({"frames": 2, "keys": [)" + key + "," + key +
                      R"(, {"eye": [1, 2], "lookAt": [0, 0, 0]}]})"),
              "path.json: keys[2].eye: expected [x, y, z] of finite numbers, got [1,2]");
    EXPECT_EQ(message(R"({"frames": 0, "keys": [)" + key + "]}"),
              "path.json: frames: expected an integer in 1..100000, got 0");
    EXPECT_EQ(message(R"({"frames": 2, "keys": []})"),
              "path.json: keys: expected at least one key camera, got []");
    EXPECT_EQ(message(R"({"keys": [)" + key + "]}"),
              "path.json: frames: missing required field");
    EXPECT_EQ(
        message(
            R"({"frames": 2, "keys": [{"eye": [0, 0, 1], "lookAt": [0, 0, 0], "fovY": 180}]})"),
        "path.json: keys[0].fovY: expected a number in (0, 180), got 180");
    EXPECT_EQ(
        message(
            R"({"frames": 2, "keys": [{"eye": [0, 0, 1], "lookAt": [0, 0, 0], "up": [0, 0, 0]}]})"),
        "path.json: keys[0].up: expected a non-zero direction [x, y, z], got [0,0,0]");
    EXPECT_EQ(
        message(R"({"frames": 2, "keys": [{"eye": [0, 0, 1], "lookAt": [0, 0, 1]}]})"),
        "path.json: keys[0].lookAt: must differ from eye, got [0,0,1]");
    EXPECT_EQ(
        message(R"({"frames": 2, "keys": [{"eye": [0, 0, 1], "lookat": [0, 0, 0]}]})"),
        "path.json: keys[0].lookat: unknown key 'lookat'; expected one of: eye, lookAt, "
        "up, fovY, comment; did you mean 'lookAt'?");
}

TEST(CameraPath, SceneTextKeepsAllButTheCamerasPose) {
    const std::string scene =
        R"({"camera": {"eye": [0, 1, 5], "lookAt": [0, 0, 0], "width": 96, "height": 54},)"
        R"( "ambient": 0.3, "objects": []})";
    CameraPose camera = sceneCamera(scene, "s.json");
    EXPECT_EQ(camera.eye, glm::dvec3(0, 1, 5));
    EXPECT_EQ(camera.up, glm::dvec3(0, 1, 0));  // the format's defaults
    EXPECT_EQ(camera.fovYDegrees, 45.0);
    CameraPose pose{{1, 1, 5}, {0, 0.5, 0}, {0, 1, 0}, 52.5};
    EXPECT_EQ(sceneTextWithCamera(scene, "s.json", pose),
              R"({"camera":{"eye":[1.0,1.0,5.0],"lookAt":[0.0,0.5,0.0],"width":96,)"
              R"("height":54,"up":[0.0,1.0,0.0],"fovY":52.5},"ambient":0.3,"objects":[]})"
              "\n");
    EXPECT_THROW(sceneTextWithCamera(R"({"camera": 1})", "s.json", pose), SceneError);
}

}  // namespace
}  // namespace illum
