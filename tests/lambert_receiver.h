#pragma once
// What the tests of lights with a shape share: a Lambert receiver (k_d = 1, nothing
// else), whose shaded red channel is the irradiance a light gives it, and that value
// from one light alone through the scalar core.

#include <vector>

#include "engine/shading/phong.h"

namespace illum::testing {

inline Material lambertOnly() {
    Material m;
    m.ambient = Color(0.0f);
    m.diffuse = Color(1.0f);
    m.specular = Color(0.0f);
    return m;
}

// The irradiance `light` alone gives a Lambert receiver at `position` facing `normal`.
inline double irradianceFrom(const Light& light, const Vec3& position,
                             const Vec3& normal) {
    Material material = lambertOnly();
    std::vector<Light> lights{light};
    LightingEnvironment environment{lights};
    ShadingPoint point{position, normal, normal, &material};
    return shade(point, environment).r;
}

}  // namespace illum::testing
