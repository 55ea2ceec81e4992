#pragma once
// Image comparison for regression renders, after OIIO's testsuite rule: a test fails
// if more than `failFraction` of channel values differ by more than `failThreshold`,
// or any differs by more than `hardFail`, or the RMSE exceeds `maxRmse`.

#include "engine/image/image.h"

namespace illum {

struct CompareThresholds {
    float failThreshold = 0.004f;  // about one 8-bit step, in encoded [0, 1] values
    float failFraction = 0.02f;
    float hardFail = 0.012f;
    float maxRmse = 0.002f;
};

struct CompareResult {
    double rmse = 0.0;
    double maxError = 0.0;
    double psnr = 0.0;  // dB, for values in [0, 1]; infinite if identical
    double fractionOverThreshold = 0.0;
    bool sameSize = true;
    bool passed = false;
};

// Compares two images channel by channel (values as stored: encoded for PNG).
CompareResult compareImages(const Image& actual, const Image& expected,
                            const CompareThresholds& thresholds = {});

// |actual - expected| scaled by `gain`, for looking at where two images differ.
Image differenceImage(const Image& actual, const Image& expected, float gain = 10.0f);

}  // namespace illum
