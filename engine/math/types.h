#pragma once
// Basic types shared by every stage: GLM aliases, so headers show only GLM and std.

#include <glm/glm.hpp>

namespace illum {

using Vec2 = glm::vec2;
using Vec3 = glm::vec3;
using Vec4 = glm::vec4;
using Mat3 = glm::mat3;
using Mat4 = glm::mat4;
using Color = glm::vec3;  // linear RGB intensity, unbounded above

inline constexpr float kPi = 3.14159265358979323846f;

inline float radians(float degrees) { return degrees * (kPi / 180.0f); }

}  // namespace illum
