#include "engine/math/sin_cos.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace illum {
namespace {

// sinCosSmall within the bound its header states, against libm in double.
TEST(SinCos, SmallAnglesMatchLibm) {
    constexpr double kQuarterPi = 0.78539816339744831;
    double worst = 0.0;
    for (int i = -100000; i <= 100000; ++i) {
        double x = kQuarterPi * i / 100000.0;
        SinCos r = sinCosSmall(x);
        worst = std::max(
            {worst, std::abs(r.sin - std::sin(x)), std::abs(r.cos - std::cos(x))});
    }
    EXPECT_LT(worst, 1e-11);
}

// Any number of turns, either sign: every quarter's sign and swap, and the reduction.
TEST(SinCos, TurnsMatchLibmInEveryQuarter) {
    std::mt19937 random(11);
    std::uniform_real_distribution<double> turns(-3.0, 3.0);
    double worst = 0.0;
    for (int i = 0; i < 200000; ++i) {
        double t = turns(random);
        SinCos r = sinCosOfTurns(t);
        double angle = 6.283185307179586477 * t;
        worst = std::max({worst, std::abs(r.sin - std::sin(angle)),
                          std::abs(r.cos - std::cos(angle))});
    }
    EXPECT_LT(worst, 1e-10);
}

// Whole quarters come out exact: no rest is left to round.
TEST(SinCos, QuarterTurnsAreExact) {
    const double expected[4][2] = {{0.0, 1.0}, {1.0, 0.0}, {0.0, -1.0}, {-1.0, 0.0}};
    for (int q = -8; q <= 8; ++q) {
        SinCos r = sinCosOfTurns(0.25 * q);
        int quarter = ((q % 4) + 4) % 4;
        EXPECT_EQ(std::abs(r.sin), std::abs(expected[quarter][0])) << q;
        EXPECT_EQ(r.cos == 0.0 ? 0.0 : r.cos, expected[quarter][1]) << q;
        if (expected[quarter][0] != 0.0) {
            EXPECT_EQ(r.sin, expected[quarter][0]) << q;
        }
    }
}

// sin^2 + cos^2 = 1 within twice the series' bound over the whole turn.
TEST(SinCos, StaysOnTheUnitCircle) {
    for (int i = 0; i < 4096; ++i) {
        SinCos r = sinCosOfTurns(i / 4096.0);
        EXPECT_NEAR(r.sin * r.sin + r.cos * r.cos, 1.0, 2e-11) << i;
    }
}

}  // namespace
}  // namespace illum
