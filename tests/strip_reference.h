#pragma once
// References for strip lights, for the tests and bench/bench_strips.cpp: adaptive
// Simpson quadrature in double, and the closed form of a straight uniform strip's
// irradiance. Header-only and beside the tests' other support headers: an oracle that
// only checks the engine, never part of it or of the command (the benchmarks include it
// from here, as they include the engine from the source root).

#include <cmath>

#include "engine/math/types.h"

namespace illum::references {

// The integral of f over [a, b] to about `tolerance`, by adaptive Simpson's rule.
template <typename F>
double adaptiveSimpson(const F& f, double a, double b, double tolerance, int depth = 40) {
    auto simpson = [](double fa, double fm, double fb, double h) {
        return h / 6.0 * (fa + 4.0 * fm + fb);
    };
    struct Recurse {
        const F& f;
        double operator()(double a, double b, double fa, double fm, double fb,
                          double whole, double tolerance, int depth) const {
            double m = 0.5 * (a + b), lm = 0.5 * (a + m), rm = 0.5 * (m + b);
            double flm = f(lm), frm = f(rm);
            double left = (m - a) / 6.0 * (fa + 4.0 * flm + fm);
            double right = (b - m) / 6.0 * (fm + 4.0 * frm + fb);
            double error = left + right - whole;
            if (depth <= 0 || std::abs(error) <= 15.0 * tolerance)
                return left + right + error / 15.0;
            return (*this)(a, m, fa, flm, fm, left, 0.5 * tolerance, depth - 1) +
                   (*this)(m, b, fm, frm, fb, right, 0.5 * tolerance, depth - 1);
        }
    };
    double fa = f(a), fm = f(0.5 * (a + b)), fb = f(b);
    return Recurse{f}(a, b, fa, fm, fb, simpson(fa, fm, fb, b - a), tolerance, depth);
}

// The irradiance E = integral over the segment [A, B] of I (N.L) / d^2 ds at a point P
// with unit normal N, for a uniform intensity I per unit length and f_rad = 1/d^2
// (attenuation [0, 0, 1]); valid where the whole segment is above P's horizon (N.L > 0
// along it). With t the unit direction of the segment, r(s) = (A - P) + s t, N.r(s) =
// a + b s, |r(s)|^2 = (s + c)^2 + h^2 for a = N.(A - P), b = N.t, c = t.(A - P) and h^2
// = |A - P|^2 - c^2 (the squared distance from P to the line). Then, with u = s + c,
//   E / I = integral of (a - b c + b u) / (u^2 + h^2)^(3/2) du
//         = [(a - b c) u / (h^2 sqrt(u^2 + h^2)) - b / sqrt(u^2 + h^2)] from c to c + l,
// from the antiderivatives of (u^2 + h^2)^(-3/2) and u (u^2 + h^2)^(-3/2) (any table of
// integrals, e.g. Gradshteyn and Ryzhik 2.271). P must be off the line (h > 0).
inline double straightStripIrradiance(const glm::dvec3& a, const glm::dvec3& b,
                                      const glm::dvec3& point, const glm::dvec3& normal,
                                      double intensity) {
    glm::dvec3 offset = a - point;
    double length = glm::length(b - a);
    glm::dvec3 t = (b - a) / length;
    double na = glm::dot(normal, offset), nt = glm::dot(normal, t);
    double c = glm::dot(t, offset);
    double h2 = glm::dot(offset, offset) - c * c;
    auto antiderivative = [&](double u) {
        double root = std::sqrt(u * u + h2);
        return (na - nt * c) * u / (h2 * root) - nt / root;
    };
    return intensity * (antiderivative(c + length) - antiderivative(c));
}

}  // namespace illum::references
