#include "engine/math/fast_pow.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace illum {
namespace {

TEST(FastPow, MatchesDoublePrecisionAcrossTheShadingRange) {
    std::mt19937 random(7);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    double worst = 0.0;
    for (int i = 0; i < 200000; ++i) {
        float x = unit(random);
        float y = std::pow(10.0f, 6.0f * unit(random));  // n_s from 1 to 10^6
        double reference = std::pow(double(x), double(y));
        if (reference < 1e-37) {
            EXPECT_LT(powUnit(x, y), 1e-36f);
            continue;
        }
        double scaled = std::abs(powUnit(x, y) - reference) / reference /
                        (1.0 + std::abs(double(y) * std::log2(double(x))));
        worst = std::max(worst, scaled);
    }
    EXPECT_LT(worst, 5e-7);  // the bound fast_pow.h states, with margin
}

TEST(FastPow, ExactAtTheEnds) {
    EXPECT_EQ(powUnit(1.0f, 1.0f), 1.0f);
    EXPECT_EQ(powUnit(1.0f, 1e6f), 1.0f);  // N.H = 1 exactly: the highlight's peak
    EXPECT_EQ(powUnit(0.0f, 2.0f), 0.0f);
    EXPECT_EQ(powUnit(0.5f, 1.0f), 0.5f);
    EXPECT_EQ(powUnit(0.5f, 0.0f), 1.0f);
    EXPECT_EQ(powUnit(1e-20f, 100.0f), 0.0f);  // underflow to 0, never NaN
}

}  // namespace
}  // namespace illum
