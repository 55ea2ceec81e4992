#include "engine/scene/camera.h"

#include <cmath>

namespace illum {

Camera::Camera(const CameraSettings& settings, int width, int height)
    : eye_(settings.eye), width_(width), height_(height) {
    Vec3 forward = glm::normalize(settings.lookAt - settings.eye);
    Vec3 right = glm::normalize(glm::cross(forward, settings.up));
    Vec3 up = glm::cross(right, forward);
    float halfHeight = std::tan(radians(settings.fovYDegrees) * 0.5f);
    float halfWidth = halfHeight * float(width) / float(height);
    pixelRight_ = right * (2.0f * halfWidth / float(width));
    pixelDown_ = -up * (2.0f * halfHeight / float(height));
    topLeft_ = forward - halfWidth * right + halfHeight * up;
}

}  // namespace illum
