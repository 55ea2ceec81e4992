#pragma once
// Scene pieces and geometry shared by the test suites.

#include <random>

#include "engine/math/ray.h"
#include "engine/scene/material.h"

namespace illum::testing {

// Clear glass: little of its own colour, a sharp highlight, K_t and n as given.
inline Material glassMaterial(float kt, float index) {
    Material m;
    m.ambient = Color(0.0f);
    m.diffuse = Color(0.05f);
    m.specular = Color(0.8f);
    m.shininess = 100.0f;
    m.transparency = kt;
    m.refractiveIndex = index;
    return m;
}

// A direction drawn uniformly on the unit sphere.
inline Vec3 randomUnit(std::mt19937& random) {
    std::normal_distribution<float> normal;
    return glm::normalize(Vec3(normal(random), normal(random), normal(random)));
}

// Moller-Trumbore: where `ray` meets the plane of p0 p1 p2, as ray.at(t) and the
// barycentrics (1 - u - v, u, v). Inside the triangle when u, v >= 0 and u + v <= 1;
// the caller decides how close to the edges, and in front of the origin, it accepts.
struct TriangleCrossing {
    float t, u, v;
};

inline TriangleCrossing crossTriangle(const Ray& ray, const Vec3& p0, const Vec3& p1,
                                      const Vec3& p2) {
    Vec3 e1 = p1 - p0, e2 = p2 - p0;
    Vec3 q = glm::cross(ray.direction, e2);
    float det = glm::dot(e1, q);
    Vec3 s = ray.origin - p0;
    Vec3 r = glm::cross(s, e1);
    return {glm::dot(e2, r) / det, glm::dot(s, q) / det,
            glm::dot(ray.direction, r) / det};
}

}  // namespace illum::testing
