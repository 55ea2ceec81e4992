#pragma once
// The heat map of `illum check`'s HTML report (writeHtmlReport,
// tools/check/regression_check.h): each pixel's largest channel difference |render -
// reference|, over R, G and B, drawn through one colour map on a scale from 0 to
// heatMapScaleTop. Declared here for the tests; the report is its only user.

#include "engine/math/types.h"

namespace illum {

// The colour map, sRGB-encoded values in [0, 1] for `fraction` of the scale (clamped to
// [0, 1]; NaN as 1): black, purple (60, 14, 110), magenta (170, 40, 120), orange
// (232, 90, 50), amber (250, 170, 30), yellow (252, 235, 120), white, as 8-bit codes,
// interpolated in encoded values. Each stop sits at the fraction equal to its CIE L* /
// 100, so lightness rises monotonically and about evenly (within 3 L* of 100 fraction).
Color heatMapColor(double fraction);

// The scale's top: max(2 fail, maxError), each where finite; 1 when both are 0. The
// worst pixel is always the brightest, and fail sits at most halfway along the scale.
double heatMapScaleTop(double fail, double maxError);

}  // namespace illum
