// The one place secondary-ray origins move (math/robust.h): clear of the surface by
// epsilon along the normal on the new ray's side, and on the new ray's own line unless
// the ray grazes.

#include "engine/math/robust.h"

#include <gtest/gtest.h>

#include <random>

#include "tests/test_scenes.h"

namespace illum {
namespace {

TEST(OffsetRayOrigin, ClearsTheSurfaceByEpsilonOnTheRaysSide) {
    std::mt19937 random(7);
    const float epsilon = 1e-3f;
    for (int i = 0; i < 10000; ++i) {
        Vec3 point = 10.0f * testing::randomUnit(random);
        Vec3 normal = testing::randomUnit(random),
             direction = testing::randomUnit(random);
        Vec3 origin = offsetRayOrigin(point, normal, direction, epsilon);
        float clearance = glm::dot(origin - point, normal);
        float side = glm::dot(direction, normal) >= 0.0f ? 1.0f : -1.0f;
        EXPECT_NEAR(clearance * side, epsilon, 1e-6f) << "case " << i;
        // Never far: at most epsilon / kGrazingCosine along the ray, epsilon across.
        EXPECT_LE(glm::length(origin - point), epsilon / kGrazingCosine + epsilon);
    }
}

TEST(OffsetRayOrigin, StaysOnTheNewRaysLineUnlessItGrazes) {
    std::mt19937 random(11);
    for (int i = 0; i < 10000; ++i) {
        Vec3 point = testing::randomUnit(random);
        Vec3 normal = testing::randomUnit(random),
             direction = testing::randomUnit(random);
        if (std::abs(glm::dot(normal, direction)) < kGrazingCosine) continue;
        Vec3 moved = offsetRayOrigin(point, normal, direction, 1e-3f) - point;
        // On the line through `point` along `direction`: nothing across it but the
        // rounding of coordinates near 1.
        EXPECT_LT(glm::length(glm::cross(moved, direction)), 3e-7f) << "case " << i;
        EXPECT_GT(glm::dot(moved, direction), 0.0f);
    }
}

}  // namespace
}  // namespace illum
