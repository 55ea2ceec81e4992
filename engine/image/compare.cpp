#include "engine/image/compare.h"

#include <cmath>
#include <limits>

namespace illum {

CompareResult compareImages(const Image& actual, const Image& expected,
                            const CompareThresholds& thresholds) {
    CompareResult result;
    if (actual.width() != expected.width() || actual.height() != expected.height()) {
        result.sameSize = false;
        return result;
    }
    double sumSquares = 0.0;
    size_t overThreshold = 0, count = 0;
    for (size_t i = 0; i < actual.pixels().size(); ++i) {
        for (int c = 0; c < 3; ++c) {
            double difference =
                std::abs(double(actual.pixels()[i][c]) - expected.pixels()[i][c]);
            if (!std::isfinite(difference))
                difference = std::numeric_limits<double>::max();
            sumSquares += difference * difference;
            result.maxError = std::max(result.maxError, difference);
            overThreshold += difference > thresholds.failThreshold;
            ++count;
        }
    }
    result.rmse = count ? std::sqrt(sumSquares / double(count)) : 0.0;
    result.psnr = result.rmse > 0.0 ? -20.0 * std::log10(result.rmse)
                                    : std::numeric_limits<double>::infinity();
    result.fractionOverThreshold = count ? double(overThreshold) / double(count) : 0.0;
    result.passed = result.fractionOverThreshold <= thresholds.failFraction &&
                    result.maxError <= thresholds.hardFail &&
                    result.rmse <= thresholds.maxRmse;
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
