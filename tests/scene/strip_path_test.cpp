// A strip light's path (scene/strip_path.h): lengths and points by arc length on a
// polyline, the Catmull-Rom curve against quadrature of |C'(t)|, and the extremes.

#include "engine/scene/strip_path.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "tests/strip_reference.h"

namespace illum {
namespace {

const Color kWhite(1.0f);

TEST(StripPath, APolylineIsMeasuredAndSampledByArcLength) {
    std::vector<Vec3> points = {{0, 0, 0}, {3, 0, 0}, {3, 4, 0}};
    StripPath path(points, StripCurve::Polyline, std::span(&kWhite, 1));
    EXPECT_DOUBLE_EQ(path.length(), 7.0);
    EXPECT_EQ(path.chordCount(), 2u);
    EXPECT_EQ(path.at(3.0).position, Vec3(3, 0, 0));
    EXPECT_EQ(path.at(5.0).position, Vec3(3, 2, 0));
    EXPECT_EQ(path.at(-1.0).position, Vec3(0, 0, 0));  // clamped
    EXPECT_EQ(path.at(100.0).position, Vec3(3, 4, 0));
}

TEST(StripPath, IntensityGoesLinearlyBetweenThePoints) {
    std::vector<Vec3> points = {{0, 0, 0}, {2, 0, 0}, {2, 2, 0}};
    std::vector<Color> colours = {Color(1, 0, 0), Color(0, 1, 0), Color(0, 0, 1)};
    StripPath path(points, StripCurve::Polyline, colours);
    Color quarter = path.at(1.0).intensity, threeQuarters = path.at(3.0).intensity;
    EXPECT_NEAR(quarter.r, 0.5f, 1e-6f);
    EXPECT_NEAR(quarter.g, 0.5f, 1e-6f);
    EXPECT_NEAR(threeQuarters.g, 0.5f, 1e-6f);
    EXPECT_NEAR(threeQuarters.b, 0.5f, 1e-6f);
}

TEST(StripPath, EvenlySpacedCollinearPointsMakeAStraightSmoothCurve) {
    std::vector<Vec3> points = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}};
    StripPath path(points, StripCurve::Smooth, std::span(&kWhite, 1));
    EXPECT_NEAR(path.length(), 3.0, 1e-12);
    for (double s : {0.25, 1.5, 2.9}) EXPECT_NEAR(path.at(s).position.x, s, 1e-6);
}

// Eight points on a circle, closed: the curve's length against adaptive quadrature of
// |C'(t)| over each span.
TEST(StripPath, TheSmoothCurvesLengthMatchesQuadrature) {
    const double radius = 2.0;
    std::vector<Vec3> points;
    for (int i = 0; i <= 8; ++i) {
        double angle = 2.0 * kPi * i / 8.0;
        points.push_back(
            Vec3(float(radius * std::cos(angle)), float(radius * std::sin(angle)), 0.0f));
    }
    StripPath path(points, StripCurve::Smooth, std::span(&kWhite, 1));
    std::vector<glm::dvec3> p(points.begin(), points.end());
    double reference = 0.0;
    for (size_t i = 0; i + 1 < p.size(); ++i) {
        glm::dvec3 before = i > 0 ? p[i - 1] : reflectedNeighbour(p[0], p[1]);
        glm::dvec3 after =
            i + 2 < p.size() ? p[i + 2] : reflectedNeighbour(p[i + 1], p[i]);
        // C'(t) = 1/2 [b + 2 c t + 3 d t^2], with catmullRom()'s coefficients.
        glm::dvec3 b = p[i + 1] - before,
                   c = 2.0 * before - 5.0 * p[i] + 4.0 * p[i + 1] - after,
                   d = 3.0 * p[i] - before - 3.0 * p[i + 1] + after;
        auto speed = [&](double t) {
            return glm::length(0.5 * (b + t * (2.0 * c + t * 3.0 * d)));
        };
        reference += references::adaptiveSimpson(speed, 0.0, 1.0, 1e-11);
    }
    EXPECT_NEAR(path.length() / reference, 1.0, 3e-6);
    EXPECT_GT(path.chordCount(), 8u);
    // The curve goes through its points.
    EXPECT_NEAR(glm::length(path.at(0.0).position - points[0]), 0.0f, 1e-6f);
    EXPECT_NEAR(glm::length(path.at(path.length()).position - points.back()), 0.0f,
                1e-6f);
}

TEST(StripPath, ExtremeLengthsAndSegmentCountsStayFinite) {
    std::vector<Vec3> many;
    for (int i = 0; i <= 100000; ++i) many.push_back(Vec3(float(i) * 1e-3f, 0.0f, 0.0f));
    StripPath longPath(many, StripCurve::Polyline, std::span(&kWhite, 1));
    EXPECT_NEAR(longPath.length(), 100.0, 1e-3);
    EXPECT_NEAR(longPath.at(50.0).position.x, 50.0f, 1e-3f);
    std::vector<Vec3> tiny = {{1, 1, 1}, {1.000001f, 1, 1}};
    for (StripCurve curve : {StripCurve::Polyline, StripCurve::Smooth}) {
        StripPath path(tiny, curve, std::span(&kWhite, 1));
        EXPECT_GT(path.length(), 0.0);
        EXPECT_TRUE(std::isfinite(path.at(0.5 * path.length()).position.x));
    }
}

// at()'s bucketed search finds the chord a bisection finds: the last vertex at or before
// s, on chords of very uneven length (a polyline whose points bunch and spread).
TEST(StripPath, TheBucketedSearchFindsTheBisectedChord) {
    std::mt19937 random(11);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    std::vector<Vec3> points{Vec3(0.0f)};
    for (int i = 0; i < 2000; ++i) {
        float step = unit(random) < 0.1f ? 1.0f : 1e-4f * unit(random) + 1e-6f;
        points.push_back(points.back() + Vec3(step, 0.0f, 0.0f));
    }
    StripPath path(points, StripCurve::Polyline, std::span(&kWhite, 1));
    std::vector<double> starts{0.0};
    for (size_t i = 1; i < points.size(); ++i)
        starts.push_back(starts.back() + double(points[i].x) - double(points[i - 1].x));
    for (int trial = 0; trial < 20000; ++trial) {
        double s = trial < 2000 ? starts[size_t(trial)] : path.length() * unit(random);
        size_t k =
            size_t(std::upper_bound(starts.begin(), starts.end(), s) - starts.begin());
        k = std::clamp<size_t>(k, 1, points.size() - 1) - 1;
        double f = (s - starts[k]) / (starts[k + 1] - starts[k]);
        float expected = float(double(points[k].x) +
                               f * (double(points[k + 1].x) - double(points[k].x)));
        ASSERT_NEAR(path.at(s).position.x, expected, 1e-6f * (1.0f + expected)) << s;
    }
}

// The closed form (tests/strip_reference.h) against quadrature of its integrand, for a
// point beside the segment, one below its end and one far away.
TEST(StripReference, TheClosedFormMatchesQuadrature) {
    glm::dvec3 a(0, 1, 0), b(2, 1, 0), up(0, 1, 0);
    for (glm::dvec3 point :
         {glm::dvec3(1, 0, 0), glm::dvec3(2, 0, 0.5), glm::dvec3(-3, -0.5, 1)}) {
        glm::dvec3 t = glm::normalize(b - a);
        auto integrand = [&](double s) {
            glm::dvec3 r = a + s * t - point;
            double d = glm::length(r);
            return glm::dot(up, r / d) / (d * d);
        };
        double quadrature = references::adaptiveSimpson(integrand, 0.0, 2.0, 1e-13);
        EXPECT_NEAR(
            references::straightStripIrradiance(a, b, point, up, 1.0) / quadrature, 1.0,
            1e-9);
    }
}

}  // namespace
}  // namespace illum
