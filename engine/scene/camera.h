#pragma once
// A pinhole camera shared by both rendering paths. Pixel (0, 0) is the top-left corner;
// a pixel's centre is at (x + 0.5, y + 0.5).

#include "engine/math/ray.h"
#include "engine/math/types.h"

namespace illum {

struct CameraSettings {
    Vec3 eye{0.0f, 0.0f, 5.0f};
    Vec3 lookAt{0.0f};
    Vec3 up{0.0f, 1.0f, 0.0f};
    float fovYDegrees = 45.0f;  // vertical field of view, in (0, 180)
    int width = 640;
    int height = 480;
};

class Camera {
  public:
    Camera(const CameraSettings& settings, int width, int height);

    // Unit-direction ray through film position (filmX, filmY) in pixels.
    Ray primaryRay(float filmX, float filmY) const {
        return Ray{eye_, primaryDirection(filmX, filmY)};
    }
    // Its unit direction alone (the origin is always the eye).
    Vec3 primaryDirection(float filmX, float filmY) const {
        return glm::normalize(topLeft_ + filmX * pixelRight_ + filmY * pixelDown_);
    }

    const Vec3& eye() const { return eye_; }
    // Direction through film position (x, y) before normalizing:
    // filmOrigin() + x * filmRight() + y * filmDown().
    const Vec3& filmOrigin() const { return topLeft_; }
    const Vec3& filmRight() const { return pixelRight_; }
    const Vec3& filmDown() const { return pixelDown_; }
    int width() const { return width_; }
    int height() const { return height_; }

  private:
    Vec3 eye_;
    Vec3 topLeft_;     // direction through film position (0, 0), unnormalized
    Vec3 pixelRight_;  // change of direction per pixel to the right
    Vec3 pixelDown_;   // change of direction per pixel downwards
    int width_, height_;
};

}  // namespace illum
