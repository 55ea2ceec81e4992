#include "engine/scene/camera.h"

#include <gtest/gtest.h>

#include <cmath>

namespace illum {
namespace {

TEST(Camera, CentreRayLooksAtTheTarget) {
    CameraSettings settings{Vec3(1, 2, 3), Vec3(4, 6, 3), Vec3(0, 0, 1), 60.0f, 101, 51};
    Camera camera(settings, 101, 51);
    Ray ray = camera.primaryRay(50.5f, 25.5f);
    Vec3 expected = glm::normalize(settings.lookAt - settings.eye);
    EXPECT_NEAR(glm::length(ray.direction - expected), 0.0f, 1e-6f);
    EXPECT_EQ(ray.origin, settings.eye);
}

TEST(Camera, EdgesSpanTheVerticalFieldOfView) {
    CameraSettings settings{Vec3(0.0f), Vec3(0, 0, -1), Vec3(0, 1, 0), 90.0f, 200, 100};
    Camera camera(settings, 200, 100);
    Ray top = camera.primaryRay(100.0f, 0.0f);
    Ray left = camera.primaryRay(0.0f, 50.0f);
    EXPECT_NEAR(std::acos(-top.direction.z), radians(45.0f), 1e-6f);  // half of fovY
    EXPECT_GT(top.direction.y, 0.0f);                                 // row 0 is the top
    EXPECT_NEAR(-left.direction.x / -left.direction.z, 2.0f, 1e-5f);  // aspect 2
    EXPECT_LT(left.direction.x, 0.0f);
}

}  // namespace
}  // namespace illum
