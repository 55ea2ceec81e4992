#pragma once
// Image comparison for regression renders, with idiff's thresholds (OpenImageIO): a
// comparison fails if more than `failPercent` percent of the channel values differ by
// more than `fail`, or any differs by more than `hardFail`, or the RMSE exceeds
// `failRmse`; it warns on the same tests with the warn levels. idiff counts pixels;
// these count channel values, as the project's regression renders always have.

#include <limits>
#include <string_view>
#include <vector>

#include "engine/image/image.h"

namespace illum {

enum class CompareVerdict { Pass, Warn, Fail };

struct CompareThresholds {
    static constexpr float kNone = std::numeric_limits<float>::infinity();
    float fail = 0.004f;  // about one 8-bit step, in encoded [0, 1] values
    float failPercent = 2.0f;
    float hardFail = kNone;
    float failRmse = 0.01f;
    float warn = 0.004f;
    float warnPercent = 0.0f;
    float hardWarn = kNone;
    float warnRmse = kNone;
};

struct CompareResult {
    double rmse = 0.0;
    double maxError = 0.0;
    int maxErrorX = 0, maxErrorY = 0;  // where maxError is
    double psnr = 0.0;                 // dB, for values in [0, 1]; infinite if identical
    double fractionOverFail = 0.0;  // of the channel values, differing by more than fail
    double fractionOverWarn = 0.0;
    bool sameSize = true;
    CompareVerdict verdict = CompareVerdict::Fail;

    bool passed() const { return verdict != CompareVerdict::Fail; }
};

// A limit a comparison went over: its name as the flags spell it ("failpercent",
// "hardfail", "failrmse", or the warn ones), what was measured, and the limit. For the
// percentages, the percentage of channel values over `fail` (or `warn`) against
// failPercent (warnPercent); for the hard limits the largest difference; else the RMSE.
struct ExceededLimit {
    std::string_view name;
    double measured = 0.0, limit = 0.0;
};

// The limits of `level` (Fail: the fail ones; Warn: the warn ones) that `result`
// exceeds, in the order percent, hard, RMSE; empty for Pass. The verdict is Fail when
// the fail list is not empty, else Warn when the warn list is not.
std::vector<ExceededLimit> exceededLimits(const CompareResult& result,
                                          const CompareThresholds& thresholds,
                                          CompareVerdict level);

// Compares two images channel by channel (values as stored: encoded for PNG). A size
// mismatch fails with sameSize false; a non-finite difference counts as the largest.
CompareResult compareImages(const Image& actual, const Image& expected,
                            const CompareThresholds& thresholds = {});

// |actual - expected| scaled by `gain`, for looking at where two images differ.
Image differenceImage(const Image& actual, const Image& expected, float gain = 10.0f);

}  // namespace illum
