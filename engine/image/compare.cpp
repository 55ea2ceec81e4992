#include "engine/image/compare.h"

#include <cmath>
#include <limits>

namespace illum {

std::vector<ExceededLimit> exceededLimits(const CompareResult& result,
                                          const CompareThresholds& thresholds,
                                          CompareVerdict level) {
    std::vector<ExceededLimit> exceeded;
    if (level == CompareVerdict::Pass) return exceeded;
    bool fail = level == CompareVerdict::Fail;
    auto test = [&](std::string_view name, double measured, float limit) {
        if (measured > limit) exceeded.push_back({name, measured, double(limit)});
    };
    test(fail ? "failpercent" : "warnpercent",
         100.0 * (fail ? result.fractionOverFail : result.fractionOverWarn),
         fail ? thresholds.failPercent : thresholds.warnPercent);
    test(fail ? "hardfail" : "hardwarn", result.maxError,
         fail ? thresholds.hardFail : thresholds.hardWarn);
    test(fail ? "failrmse" : "warnrmse", result.rmse,
         fail ? thresholds.failRmse : thresholds.warnRmse);
    return exceeded;
}

CompareResult compareImages(const Image& actual, const Image& expected,
                            const CompareThresholds& thresholds) {
    CompareResult result;
    if (actual.width() != expected.width() || actual.height() != expected.height()) {
        result.sameSize = false;
        return result;
    }
    double sumSquares = 0.0;
    size_t overFail = 0, overWarn = 0, count = 0;
    for (int y = 0; y < actual.height(); ++y) {
        for (int x = 0; x < actual.width(); ++x) {
            for (int c = 0; c < 3; ++c) {
                double difference =
                    std::abs(double(actual.at(x, y)[c]) - expected.at(x, y)[c]);
                if (!std::isfinite(difference))
                    difference = std::numeric_limits<double>::max();
                sumSquares += difference * difference;
                if (difference > result.maxError) {
                    result.maxError = difference;
                    result.maxErrorX = x;
                    result.maxErrorY = y;
                }
                overFail += difference > thresholds.fail;
                overWarn += difference > thresholds.warn;
                ++count;
            }
        }
    }
    result.rmse = count ? std::sqrt(sumSquares / double(count)) : 0.0;
    result.psnr = result.rmse > 0.0 ? -20.0 * std::log10(result.rmse)
                                    : std::numeric_limits<double>::infinity();
    result.fractionOverFail = count ? double(overFail) / double(count) : 0.0;
    result.fractionOverWarn = count ? double(overWarn) / double(count) : 0.0;
    if (!exceededLimits(result, thresholds, CompareVerdict::Fail).empty())
        result.verdict = CompareVerdict::Fail;
    else if (!exceededLimits(result, thresholds, CompareVerdict::Warn).empty())
        result.verdict = CompareVerdict::Warn;
    else
        result.verdict = CompareVerdict::Pass;
    return result;
}

Image differenceImage(const Image& actual, const Image& expected, float gain) {
    Image difference(actual.width(), actual.height());
    if (actual.width() != expected.width() || actual.height() != expected.height())
        return difference;
    for (int y = 0; y < actual.height(); ++y) {
        for (int x = 0; x < actual.width(); ++x) {
            difference.at(x, y) = gain * glm::abs(actual.at(x, y) - expected.at(x, y));
        }
    }
    return difference;
}

}  // namespace illum
