#pragma once
// Lecture 07 §VI: exponential fog over a ray segment of length d through air.

#include <cmath>

#include "engine/math/types.h"

namespace illum {

// f_atmo(d) = e^(-rho d); a larger density rho is denser fog. d may be infinite (0).
inline float fogFactor(float density, float distance) {
    return std::exp(-density * distance);
}

// I = f I_obj + (1 - f) I_atmo.
inline Color applyFog(const Color& seen, float fog, const Color& fogColor) {
    return fog * seen + (1.0f - fog) * fogColor;
}

}  // namespace illum
