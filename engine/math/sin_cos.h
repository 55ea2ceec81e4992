#pragma once
// Sine and cosine by polynomials of illum's own, in double: only additions and
// multiplications (no FMA contraction, engine/CMakeLists.txt), so the same bits on every
// CPU and ISA. libm's sincos picks an FMA variant on CPUs that have one (glibc's
// __sincos_fma), which may round differently from the plain one: a light sample placed
// by it could move by an ulp between machines. Also several times cheaper per call.

#include <cmath>
#include <cstdint>

namespace illum {

struct SinCos {
    double sin, cos;
};

// sin x and cos x for |x| <= pi/4: their Taylor series to x^11 and x^12, whose first
// left-out terms are below 8e-12 there (far below the float the callers keep), in
// powers of x^2, x^4 and x^8 (Estrin's scheme: a shorter chain of dependent operations
// than Horner's, which a light sample waits on).
inline SinCos sinCosSmall(double x) {
    double x2 = x * x, x4 = x2 * x2, x8 = x4 * x4;
    double sine = x * ((1.0 - x2 * (1.0 / 6.0)) +
                       x4 * ((1.0 / 120.0 - x2 * (1.0 / 5040.0)) +
                             x4 * (1.0 / 362880.0 - x2 * (1.0 / 39916800.0))));
    double cosine =
        (1.0 - x2 * 0.5) +
        x4 * ((1.0 / 24.0 - x2 * (1.0 / 720.0)) +
              x4 * (1.0 / 40320.0 - x2 * (1.0 / 3628800.0)) + x8 * (1.0 / 479001600.0));
    return {sine, cosine};
}

// sin and cos of the angle 2 pi `turns`, for any finite `turns`: the nearest quarter
// turn q taken out (turns - q / 4 is in [-1/8, 1/8]), then sinCosSmall of the rest,
// turned by q quarters.
inline SinCos sinCosOfTurns(double turns) {
    constexpr double kTwoPi = 6.283185307179586477;
    double quarters = std::floor(turns * 4.0 + 0.5);
    SinCos rest = sinCosSmall((turns - quarters * 0.25) * kTwoPi);
    // Branch-free: the quarter is as good as random from sample to sample.
    int64_t q = int64_t(quarters) & 3;  // two's complement: also for negative turns
    bool odd = (q & 1) != 0;
    double sine = odd ? rest.cos : rest.sin, cosine = odd ? rest.sin : rest.cos;
    return {(q & 2) != 0 ? -sine : sine, ((q + 1) & 2) != 0 ? -cosine : cosine};
}

}  // namespace illum
