#pragma once
// A camera path file (docs/scene-format.md, "Frames"): key cameras spaced evenly over a
// number of frames, and a scene file's text seen from one frame's camera. Positions are
// in world space, as the scene file writes them, and stay in double until the scene file
// reads the frame's text.

#include <optional>
#include <string>
#include <vector>

#include "engine/math/types.h"

namespace illum {

// The most frames a camera path (or `illum render --frames`) may ask for.
inline constexpr int kMaxFrames = 100000;

struct CameraKey {
    glm::dvec3 eye{0.0}, lookAt{0.0};
    std::optional<glm::dvec3> up;       // unit length; the scene's when absent
    std::optional<double> fovYDegrees;  // in (0, 180); the scene's when absent
};

struct CameraPath {
    int frames = 1;               // 1..kMaxFrames
    std::vector<CameraKey> keys;  // at least one
};

// One frame's camera, in the scene file's terms.
struct CameraPose {
    glm::dvec3 eye{0.0}, lookAt{0.0}, up{0.0};
    double fovYDegrees = 0.0;
};

// {"frames": N, "keys": [{"eye": [x, y, z], "lookAt": [x, y, z], "up": [x, y, z],
// "fovY": degrees}, ...]}, up and fovY optional. Throws SceneError naming `file` and the
// field: "path.json: keys[2].eye: expected [x, y, z] of finite numbers, got ...".
CameraPath parseCameraPath(const std::string& text, const std::string& file);

// Frame `frame` (1..path.frames) is at t = (frame - 1) / (frames - 1), or 0 for one
// frame; key k at t = k / (keys - 1). Between two keys eye, lookAt, up and fovY are
// interpolated linearly, and up renormalized (left zero if it cancels out); at a key they
// are the key's exactly. A key without up or fovY takes `scene`'s. Throws Error for a
// frame outside the path.
CameraPose cameraPose(const CameraPath& path, int frame, const CameraPose& scene);

// The camera a scene file's text writes: eye, lookAt, up (normalized) and fovY, with the
// format's defaults for up and fovY. Throws SceneError naming `scenePath` if the text is
// not JSON or its camera is malformed.
CameraPose sceneCamera(const std::string& sceneText, const std::string& scenePath);

// The scene file's text with its camera's eye, lookAt, up and fovY set to `pose`'s (as
// floating-point numbers), every other value as it was and in its place, written as
// nlohmann's compact JSON on one line ending in a newline: what the frame's image's
// illum:sceneHash is the hash of.
std::string sceneTextWithCamera(const std::string& sceneText,
                                const std::string& scenePath, const CameraPose& pose);

}  // namespace illum
