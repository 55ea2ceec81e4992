#pragma once
// Scene pieces shared by the test suites.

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

}  // namespace illum::testing
