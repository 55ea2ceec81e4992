#include "engine/image/tone_map.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "engine/core/threads.h"

namespace illum {

namespace {

// Runs body(y) for every row on at most `threads` threads (0: all).
template <typename Body>
void forEachRow(int height, int threads, Body body) {
    auto run = [&] {
        tbb::parallel_for(tbb::blocked_range<int>(0, height, 16),
                          [&](const tbb::blocked_range<int>& rows) {
                              for (int y = rows.begin(); y < rows.end(); ++y) body(y);
                          });
    };
    if (threads <= 0) {
        run();
    } else {
        tbb::task_arena arena(arenaThreads(threads));
        arena.execute(run);
    }
}

}  // namespace

float luminance(const Color& c) { return 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b; }

// Reinhard et al. 2002, eq. 4: L_d = L (1 + L / L_w^2) / (1 + L).
float reinhardLuminance(float luminance, float whitePoint) {
    return luminance * (1.0f + luminance / (whitePoint * whitePoint)) /
           (1.0f + luminance);
}

// The colour keeps its chromaticity: scaled by L_d / L.
Color reinhard(const Color& c, float whitePoint) {
    float l = luminance(c);
    if (!(l > 0.0f)) return c;
    return c * (reinhardLuminance(l, whitePoint) / l);
}

// Narkowicz 2016: f(x) = x (a x + b) / (x (c x + d) + e), a 2.51, b 0.03, c 2.43,
// d 0.59, e 0.14, clamped to [0, 1].
float acesFit(float x) {
    float mapped = x * (2.51f * x + 0.03f) / (x * (2.43f * x + 0.59f) + 0.14f);
    return std::clamp(mapped, 0.0f, 1.0f);
}

Color aces(const Color& c) { return Color(acesFit(c.r), acesFit(c.g), acesFit(c.b)); }

// Khronos PBR Neutral: the offset f takes the darkest channel x down by x - x^2 / (4
// F_90) up to 2 F_90, by F_90 above; a peak p = max(c - f) above K_s is compressed to
// p_n = 1 - (1 - K_s)^2 / (p + 1 - 2 K_s), and the colour desaturated towards p_n by
// 1 - g, g = 1 / (K_d (p - p_n) + 1).
Color pbrNeutral(const Color& c) {
    constexpr float kF90 = 0.04f;
    constexpr float kStartCompression = 0.8f - kF90;  // K_s
    constexpr float kDesaturation = 0.15f;            // K_d
    float x = std::min({c.r, c.g, c.b});
    float offset = x <= 2.0f * kF90 ? x - x * x / (4.0f * kF90) : kF90;
    Color shifted = c - offset;
    float peak = std::max({shifted.r, shifted.g, shifted.b});
    if (peak <= kStartCompression) return shifted;
    constexpr float d = 1.0f - kStartCompression;
    float newPeak = 1.0f - d * d / (peak + d - kStartCompression);
    float g = 1.0f / (kDesaturation * (peak - newPeak) + 1.0f);
    return shifted * (newPeak / peak * g) + Color(newPeak * (1.0f - g));
}

Color toneMapped(const Color& exposed, const ToneSettings& tone) {
    switch (tone.curve) {
        case ToneCurve::Clip:
            return exposed;
        case ToneCurve::Reinhard:
            return reinhard(exposed, tone.whitePoint);
        case ToneCurve::Aces:
            return aces(exposed);
        case ToneCurve::PbrNeutral:
            return pbrNeutral(exposed);
    }
    return exposed;
}

ToneSettings ToneSettings::resolved(const Image& linear) const {
    ToneSettings fixed = *this;
    if (autoExposure) fixed.exposure = illum::autoExposure(linear);
    fixed.autoExposure = false;
    return fixed;
}

const Image& forOutput(const Image& linear, const ToneSettings& settings, OutputKind kind,
                       Image& storage, int threads) {
    bool display = kind == OutputKind::Display;
    if (!settings.autoExposure && settings.exposure == 0.0f &&
        (!display || settings.curve == ToneCurve::Clip))
        return linear;
    ToneSettings tone = settings.resolved(linear);
    float scale = std::exp2(tone.exposure);
    storage = Image(linear.width(), linear.height());
    forEachRow(linear.height(), threads, [&](int y) {
        for (int x = 0; x < linear.width(); ++x) {
            Color exposed = linear.at(x, y) * scale;
            storage.at(x, y) = display ? toneMapped(exposed, tone) : exposed;
        }
    });
    return storage;
}

double logAverageLuminance(const Image& linear) {
    // Each row's sum on its own, then the rows in order: the same sum at any threads.
    std::vector<double> rowSums(size_t(linear.height()), 0.0);
    std::vector<long long> rowCounts(size_t(linear.height()), 0);
    forEachRow(linear.height(), 0, [&](int y) {
        double sum = 0.0;
        long long count = 0;
        for (int x = 0; x < linear.width(); ++x) {
            double l = luminance(linear.at(x, y));
            if (!(l > 0.0) || !std::isfinite(l)) continue;
            sum += std::log(kLogAverageDelta + l);
            ++count;
        }
        rowSums[size_t(y)] = sum;
        rowCounts[size_t(y)] = count;
    });
    double sum = 0.0;
    long long count = 0;
    for (size_t y = 0; y < rowSums.size(); ++y) {
        sum += rowSums[y];
        count += rowCounts[y];
    }
    return count > 0 ? std::exp(sum / double(count)) : 0.0;
}

float autoExposure(const Image& linear) {
    double average = logAverageLuminance(linear);
    if (!(average > 0.0)) return 0.0f;
    double stops = std::round(std::log2(kAutoExposureKey / average) * 1000.0) / 1000.0;
    return float(
        std::clamp(stops, -double(kMaxExposureStops), double(kMaxExposureStops)));
}

}  // namespace illum
