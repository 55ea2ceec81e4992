#include "engine/scene/camera_path.h"

#include "engine/core/error.h"
#include "engine/scene/camera.h"
#include "engine/scene/detail/json_value.h"

namespace illum {
namespace {

using detail::Json;
using detail::Value;

// As the scene file's camera.fovY.
const detail::Interval kFovY{0.0, 180.0, true, true};

glm::dvec3 readUnit(const Value& value) {
    glm::dvec3 direction = detail::readDVec3(value);
    double length = glm::length(direction);
    if (!(length > 0.0)) {
        value.fail("expected a non-zero direction [x, y, z], got " +
                   detail::shortText(value.json()));
    }
    return direction / length;
}

double readFovY(const Value& value) {
    detail::readNumber(value, kFovY);
    return value.json().get<double>();  // as written: the frame's text repeats it
}

CameraKey readKey(const Value& value) {
    detail::ObjectReader object(value, {"eye", "lookAt", "up", "fovY"});
    CameraKey key;
    key.eye = detail::readDVec3(object.require("eye"));
    key.lookAt = detail::readDVec3(object.require("lookAt"));
    if (key.lookAt == key.eye) {
        Value lookAt = object.require("lookAt");
        lookAt.fail("must differ from eye, got " + detail::shortText(lookAt.json()));
    }
    if (auto up = object.find("up")) key.up = readUnit(*up);
    if (auto fovY = object.find("fovY")) key.fovYDegrees = readFovY(*fovY);
    return key;
}

// The scene's camera object, or a SceneError: the text was read as a scene before, so
// this is for a text that was not.
Value cameraOf(const Json& json, const std::string& scenePath) {
    if (!json.is_object() || !json.contains("camera"))
        throw SceneError(scenePath, "camera", "missing required field");
    Value camera = Value(json, "", scenePath).member("camera");
    if (!camera.json().is_object()) detail::failType(camera, "an object");
    return camera;
}

Json vectorJson(const glm::dvec3& v) { return Json::array({v.x, v.y, v.z}); }

}  // namespace

CameraPath parseCameraPath(const std::string& text, const std::string& file) {
    Json json = detail::parseJson(text, file);
    try {
        detail::ObjectReader top(Value(json, "", file), {"frames", "keys"});
        CameraPath path;
        path.frames = detail::readInteger(top.require("frames"), 1, kMaxFrames);
        Value keys = top.require("keys");
        if (!keys.json().is_array()) detail::failType(keys, "an array of key cameras");
        if (keys.json().empty()) keys.fail("expected at least one key camera, got []");
        for (size_t i = 0; i < keys.json().size(); ++i)
            path.keys.push_back(readKey(keys.element(i)));
        return path;
    } catch (const Json::exception& error) {
        throw SceneError(file, "", std::string("unexpected JSON error: ") + error.what());
    }
}

CameraPose cameraPose(const CameraPath& path, int frame, const CameraPose& scene) {
    if (path.keys.empty() || frame < 1 || frame > path.frames)
        throw Error("camera path: no frame " + std::to_string(frame));
    auto keyPose = [&](size_t k) {
        const CameraKey& key = path.keys[k];
        return CameraPose{key.eye, key.lookAt, key.up.value_or(scene.up),
                          key.fovYDegrees.value_or(scene.fovYDegrees)};
    };
    long long segments = (long long)path.keys.size() - 1, steps = path.frames - 1;
    if (segments == 0 || steps == 0) return keyPose(0);
    // t * segments = (frame - 1) * segments / steps: key `k`, and `rest` / steps of the
    // way to the next; a whole number on a key.
    long long along = (long long)(frame - 1) * segments;
    size_t k = size_t(along / steps);
    long long rest = along % steps;
    if (rest == 0) return keyPose(k);
    double u = double(rest) / double(steps);
    CameraPose a = keyPose(k), b = keyPose(k + 1);
    auto mix = [u](const auto& x, const auto& y) { return (1.0 - u) * x + u * y; };
    CameraPose pose{mix(a.eye, b.eye), mix(a.lookAt, b.lookAt), mix(a.up, b.up),
                    mix(a.fovYDegrees, b.fovYDegrees)};
    if (double length = glm::length(pose.up); length > 0.0) pose.up /= length;
    return pose;
}

CameraPose sceneCamera(const std::string& sceneText, const std::string& scenePath) {
    Json json = detail::parseJson(sceneText, scenePath);
    try {
        Value camera = cameraOf(json, scenePath);
        auto required = [&](const char* key) {
            if (!camera.json().contains(key))
                throw SceneError(scenePath, childPath("camera", key),
                                 "missing required field");
            return detail::readDVec3(camera.member(key));
        };
        CameraSettings defaults;
        CameraPose pose{required("eye"), required("lookAt"), glm::dvec3(defaults.up),
                        double(defaults.fovYDegrees)};
        if (camera.json().contains("up")) pose.up = readUnit(camera.member("up"));
        if (camera.json().contains("fovY"))
            pose.fovYDegrees = readFovY(camera.member("fovY"));
        return pose;
    } catch (const Json::exception& error) {
        throw SceneError(scenePath, "",
                         std::string("unexpected JSON error: ") + error.what());
    }
}

std::string sceneTextWithCamera(const std::string& sceneText,
                                const std::string& scenePath, const CameraPose& pose) {
    Json json = detail::parseJson(sceneText, scenePath);
    cameraOf(json, scenePath);
    try {
        Json& camera = json["camera"];
        camera["eye"] = vectorJson(pose.eye);
        camera["lookAt"] = vectorJson(pose.lookAt);
        camera["up"] = vectorJson(pose.up);
        camera["fovY"] = pose.fovYDegrees;
        return json.dump() + "\n";
    } catch (const Json::exception& error) {
        throw SceneError(scenePath, "",
                         std::string("unexpected JSON error: ") + error.what());
    }
}

}  // namespace illum
