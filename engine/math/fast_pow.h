#pragma once
// Branch-free powf for the vectorized shading loop (std::pow does not vectorize):
// x^y = 2^(y log2 x) for x in [0, 1] and y >= 0. log2 by the atanh series of the
// mantissa, exp2 by a degree-6 Taylor polynomial on [-1/2, 1/2]; relative error below
// about 2e-7 * (1 + |y log2 x|), measured against double precision in fast_pow_test.

#include <bit>
#include <cmath>
#include <cstdint>

namespace illum {

[[gnu::always_inline]] inline float log2Unit(float x) {  // x > 0, finite
    int32_t bits = std::bit_cast<int32_t>(x);
    int32_t exponent = ((bits >> 23) & 0xff) - 127;
    float mantissa = std::bit_cast<float>((bits & 0x007fffff) | 0x3f800000);  // [1, 2)
    bool high = mantissa > 1.41421356f;
    mantissa = high ? 0.5f * mantissa : mantissa;  // [sqrt(1/2), sqrt(2)]
    float e = float(exponent) + (high ? 1.0f : 0.0f);
    float t = (mantissa - 1.0f) / (mantissa + 1.0f);  // |t| <= 0.1716
    float t2 = t * t;
    // ln(m) = 2 atanh(t) = 2 (t + t^3/3 + t^5/5 + t^7/7 + t^9/9)
    float series =
        t * (2.0f +
             t2 * (2.0f / 3.0f + t2 * (0.4f + t2 * (2.0f / 7.0f + t2 * (2.0f / 9.0f)))));
    return e + series * 1.44269504f;  // / ln 2
}

[[gnu::always_inline]] inline float exp2NonPositive(float y) {  // y <= 0; 0 below 2^-126
    float clamped = y < -126.0f ? -126.0f : y;
    float whole = std::floor(clamped + 0.5f);
    float f = clamped - whole;   // [-0.5, 0.5]
    float g = f * 0.693147181f;  // 2^f = e^g
    float p =
        1.0f +
        g * (1.0f + g * (0.5f + g * (1.0f / 6.0f +
                                     g * (1.0f / 24.0f +
                                          g * (1.0f / 120.0f + g * (1.0f / 720.0f))))));
    float scale = std::bit_cast<float>((int32_t(whole) + 127) << 23);
    return y < -126.0f ? 0.0f : p * scale;
}

// x^y for x in [0, 1], y >= 1 (n_s) or y > 0 (a_e); 0^y = 0.
[[gnu::always_inline]] inline float powUnit(float x, float y) {
    float safe = x > 1.17549435e-38f ? x : 1.0f;
    float result = exp2NonPositive(y * log2Unit(safe));
    return x > 1.17549435e-38f ? result : 0.0f;
}

}  // namespace illum
