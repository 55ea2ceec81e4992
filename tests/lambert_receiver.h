#pragma once
// What the tests of lights with a shape share: a Lambert receiver (k_d = 1, nothing
// else), whose shaded red channel is the irradiance a light gives it, and that value
// from one light alone through the scalar core; and the lane core against the scalar
// core over a packet of points.

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "engine/shading/phong.h"
#include "engine/shading/phong_lanes.h"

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

// A place for expectLanesMatchScalar: a point in [-2, 2] x [-1, 1] x [-2, 2] facing up,
// tilted at random.
inline std::pair<Vec3, Vec3> facingUpSomewhere(int, std::mt19937& random) {
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    Vec3 position(4 * unit(random) - 2, 2 * unit(random) - 1, 4 * unit(random) - 2);
    return {position,
            glm::normalize(Vec3(unit(random) - 0.5f, 1.0f, unit(random) - 0.5f))};
}

// A packet of kShadingLanes points from `place` (lane, random) -> {position, normal},
// each with a random diffuse, specular and shininess: the lane core's every lane must
// equal the scalar core's, to the bit. Returns the lanes, for their sample counts.
template <typename Place>
ShadingLanes expectLanesMatchScalar(const LightingEnvironment& environment, Place place,
                                    unsigned seed) {
    std::mt19937 random(seed);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    std::vector<Material> materials(kShadingLanes);
    std::vector<ShadingPoint> points(kShadingLanes);
    ShadingLanes lanes;
    for (int lane = 0; lane < kShadingLanes; ++lane) {
        Material& m = materials[lane];
        m.diffuse = Color(unit(random), unit(random), unit(random));
        m.specular = Color(unit(random));
        m.shininess = 1.0f + 50.0f * unit(random);
        auto [position, normal] = place(lane, random);
        points[lane] = ShadingPoint{position, normal, normal, &m};
        lanes.set(lane, points[lane], environment);
    }
    ColorLanes intensity;
    shadeLanes(lanes, environment, intensity);
    for (int lane = 0; lane < kShadingLanes; ++lane) {
        Color actual(intensity.r[lane], intensity.g[lane], intensity.b[lane]);
        EXPECT_EQ(actual, shade(points[lane], environment)) << "lane " << lane;
    }
    return lanes;
}

}  // namespace illum::testing
