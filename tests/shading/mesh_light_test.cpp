// Mesh lights (lights.h, scene/mesh_lights.h): the power distribution gives each triangle
// its share; a Lambert receiver under an emitting mesh converges to the sum of
// Lambert's formula over its triangles, for two triangles and for 10,000 of unequal
// emission; auto meets its target; both sides emit; the lane core agrees with the
// scalar core; shadow rays end short of the sampled triangle.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "engine/scene/mesh_lights.h"
#include "engine/shading/phong.h"
#include "engine/shading/phong_lanes.h"
#include "tests/lambert_receiver.h"
#include "tests/surface_light_reference.h"

namespace illum {
namespace {

using testing::irradianceFrom;

constexpr float kPi = 3.14159265358979f;

// The 1 x 0.6 rectangle at height 1 that quad_light_test.cpp's quad covers, cut into
// columns x rows cells of two triangles each; cell (i, k)'s emission is `even` where
// i + k is even, else `odd` (I = emission / pi).
struct Panel {
    int columns = 1, rows = 1;
    float even = kPi, odd = kPi;

    Vec3 corner(int i, int k) const {
        return Vec3(-0.5f + float(i) / float(columns), 1.0f,
                    -0.3f + 0.6f * float(k) / float(rows));
    }
    float emission(int i, int k) const { return (i + k) % 2 == 0 ? even : odd; }

    MeshLight light(int samples) const {
        std::vector<EmittingTriangle> triangles;
        for (int i = 0; i < columns; ++i) {
            for (int k = 0; k < rows; ++k) {
                Vec3 a = corner(i, k), b = corner(i + 1, k), c = corner(i + 1, k + 1),
                     d = corner(i, k + 1);
                Color intensity(emission(i, k) / kPi);
                triangles.push_back({a, b - a, c - a, intensity});
                triangles.push_back({a, c - a, d - a, intensity});
            }
        }
        MeshLight mesh;
        mesh.samples = samples;
        mesh.triangles = std::make_shared<const EmittingTriangles>(
            emittingTriangles(std::move(triangles)));
        return mesh;
    }

    // The sum of Lambert's formula over the cells.
    double irradiance(const Vec3& position, const Vec3& normal) const {
        double sum = 0.0;
        for (int i = 0; i < columns; ++i) {
            for (int k = 0; k < rows; ++k) {
                std::vector<glm::dvec3> cell{corner(i, k), corner(i + 1, k),
                                             corner(i + 1, k + 1), corner(i, k + 1)};
                sum += references::polygonIrradiance(
                    cell, glm::dvec3(position), glm::dvec3(normal), emission(i, k) / kPi);
            }
        }
        return sum;
    }
};

struct Receiver {
    Vec3 position, normal;
};

// Points below the panel, near and far, under it and beside it, facing up and tilted
// (the whole panel above their horizon).
std::vector<Receiver> receivers() {
    std::vector<Receiver> out;
    for (float below : {0.05f, 0.2f, 0.6f, 2.0f, 8.0f}) {
        for (float x : {-1.5f, -0.2f, 0.0f, 0.4f, 2.0f}) {
            Vec3 position(x, 1.0f - below, 0.1f);
            out.push_back({position, Vec3(0, 1, 0)});
            Vec3 tilted = glm::normalize(Vec3(-0.3f * x, 1.0f, 0.2f));
            bool aboveHorizon = true;
            Panel panel;
            for (Vec3 c : {panel.corner(0, 0), panel.corner(1, 0), panel.corner(1, 1),
                           panel.corner(0, 1)})
                aboveHorizon &= glm::dot(tilted, c - position) > 0.0f;
            if (aboveHorizon) out.push_back({position, tilted});
        }
    }
    return out;
}

double worstError(const Panel& panel, const MeshLight& light) {
    double worst = 0.0;
    for (const Receiver& r : receivers()) {
        double exact = panel.irradiance(r.position, r.normal);
        worst = std::max(
            worst, std::abs(irradianceFrom(light, r.position, r.normal) / exact - 1.0));
    }
    return worst;
}

TEST(MeshLight, TheDistributionPicksEachTriangleByItsPower) {
    std::mt19937 random(7);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    std::vector<EmittingTriangle> triangles;
    for (int t = 0; t < 1000; ++t) {
        Vec3 corner(unit(random), unit(random), unit(random));
        triangles.push_back({corner, Vec3(unit(random), 0, 0) * float(1 + t % 7),
                             Vec3(0, unit(random), unit(random)),
                             Color(unit(random), unit(random), 4.0f * unit(random))});
    }
    triangles.push_back({Vec3(0), Vec3(1, 0, 0), Vec3(2, 0, 0), Color(1)});  // no area
    triangles.push_back({Vec3(0), Vec3(1, 0, 0), Vec3(0, 1, 0), Color(0)});  // no light
    EmittingTriangles set = emittingTriangles(triangles);
    ASSERT_EQ(set.triangles.size(), 1000u);
    double total = 0.0;
    std::vector<double> power(1000);
    for (size_t i = 0; i < 1000; ++i) {
        const EmittingTriangle& t = triangles[i];
        double area =
            0.5 * glm::length(glm::cross(glm::dvec3(t.edge1), glm::dvec3(t.edge2)));
        power[i] = area * (double(t.intensity.r) + t.intensity.g + t.intensity.b) / 3.0;
        total += power[i];
    }
    // Each triangle's share of the distribution is its share of the power, and u picks
    // the triangle whose share holds it.
    std::vector<bool> seen(1000, false);
    for (uint32_t i = 0; i < 1000; ++i) {
        const EmittingTriangle& t = set.triangles[i];
        auto same = [&](const EmittingTriangle& original) {
            return original.corner == t.corner && original.edge1 == t.edge1 &&
                   original.edge2 == t.edge2;
        };
        size_t original =
            std::find_if(triangles.begin(), triangles.end(), same) - triangles.begin();
        ASSERT_LT(original, 1000u);
        seen[original] = true;
        EXPECT_NEAR(set.chance(i), power[original] / total, 1e-9) << "triangle " << i;
        for (double at : {0.0, 0.3, 0.999}) {
            double u = set.cumulative[i] + at * set.chance(i);
            float within;
            EXPECT_EQ(set.pick(u, within), i);
            EXPECT_NEAR(within, at, 1e-5);
        }
    }
    EXPECT_EQ(std::count(seen.begin(), seen.end(), true), 1000);
}

TEST(MeshLight, TwoTrianglesConvergeToLambertsFormula) {
    Panel panel;
    double previous = 1e30;
    for (int samples : {16, 64, 256, 1024, 4096}) {
        double worst = worstError(panel, panel.light(samples));
        SCOPED_TRACE(::testing::Message() << samples << " samples: worst " << worst);
        EXPECT_LT(worst, previous);
        previous = worst;
    }
    EXPECT_LT(previous, 2e-3);
}

// 10,000 triangles, of one emission and of 2 pi and pi / 2 in a checkerboard. The pick
// keeps u's strata along the Morton curve (1D), not the lattice's 2D strata within a
// triangle, so the receivers 0.05 under the panel, whose light comes from the few cells
// above them, converge slower than for two triangles; from 0.2 away they match them.
TEST(MeshLight, TenThousandTrianglesConvergeToTheSumOverThem) {
    for (Panel panel : {Panel{100, 50}, Panel{100, 50, 2.0f * kPi, 0.5f * kPi}}) {
        double previousNear = 1e30, previousFar = 1e30;
        for (int samples : {16, 256, 4096}) {
            MeshLight light = panel.light(samples);
            double nearest = 0.0, farther = 0.0;
            for (const Receiver& r : receivers()) {
                double exact = panel.irradiance(r.position, r.normal);
                double error =
                    std::abs(irradianceFrom(light, r.position, r.normal) / exact - 1.0);
                double& worst = r.position.y > 0.9f ? nearest : farther;
                worst = std::max(worst, error);
            }
            std::printf("%s, %d samples: worst error %.2e at 0.05, %.2e from 0.2\n",
                        panel.even == panel.odd ? "one emission" : "checkerboard",
                        samples, nearest, farther);
            EXPECT_LT(nearest, previousNear);
            EXPECT_LT(farther, previousFar);
            previousNear = nearest;
            previousFar = farther;
        }
        EXPECT_LT(previousNear, 0.05);  // 0.027 and 0.014 measured
        EXPECT_LT(previousFar, 4e-3);
    }
}

TEST(MeshLight, AutoMeetsItsErrorTarget) {
    Panel panel;
    MeshLight light = panel.light(0);
    for (float target : {0.1f, 0.03f, 0.01f}) {
        light.errorTarget = target;
        double worst = 0.0;
        for (const Receiver& r : receivers()) {
            if (meshSampleCount(light, r.position) >= kMaxStripSamples)
                continue;  // capped
            double exact = panel.irradiance(r.position, r.normal);
            worst = std::max(
                worst,
                std::abs(irradianceFrom(light, r.position, r.normal) / exact - 1.0));
        }
        EXPECT_LT(worst, target) << "target " << target;
    }
    EXPECT_GT(meshSampleCount(light, Vec3(0.0f, 0.8f, 0.0f)),
              meshSampleCount(light, Vec3(0.0f, -5.0f, 0.0f)));
}

TEST(MeshLight, BothSidesEmitAlike) {
    Panel panel;
    MeshLight light = panel.light(4096);
    Vec3 below(0.1f, 0.4f, 0.05f), above(0.1f, 1.6f, 0.05f);
    for (auto [at, normal] : {std::pair{below, Vec3(0, 1, 0)}, {above, Vec3(0, -1, 0)}}) {
        double exact = panel.irradiance(at, normal);
        EXPECT_NEAR(irradianceFrom(light, at, normal), exact, 2e-3 * exact);
    }
    light.twoSided = false;  // one-sided: only where edge1 x edge2 points (down)
    EXPECT_GT(irradianceFrom(light, below, Vec3(0, 1, 0)), 0.0);
    EXPECT_EQ(irradianceFrom(light, above, Vec3(0, -1, 0)), 0.0);
}

TEST(MeshLight, TheShadowRayEndsShortOfTheSampledTriangle) {
    Panel panel{4, 4};
    MeshLight light = panel.light(64);
    std::vector<Light> lights{light};
    Vec3 point(0.2f, 0.3f, -0.1f);
    for (int k = 0; k < 64; ++k) {
        IncidentLight incident = incidentLight(lights[0], k, 64, point);
        ASSERT_TRUE(incident.end.has_value());
        EXPECT_LT(incident.end->y, 1.0f) << "sample " << k;  // below the panel's plane
        EXPECT_GT(incident.end->y, 1.0f - 1e-4f) << "sample " << k;  // but just
    }
}

TEST(MeshLight, TheLaneCoreAgreesWithTheScalarCore) {
    Panel panel{3, 2, kPi, 0.3f * kPi};
    std::vector<Light> lights{panel.light(24), PointLight{Color(0.5f), Vec3(0, 3, 0)}};
    testing::expectLanesMatchScalar(LightingEnvironment{lights, Color(0.1f)},
                                    testing::facingUpSomewhere, 17);
}

}  // namespace
}  // namespace illum
