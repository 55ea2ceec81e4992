#pragma once
// Exposure and tone mapping: how a render's linear intensities become an output's values.
// Beyond the chapter, whose intensities are clipped to [0, 1] when they are stored.
//   exposure: every output's values times 2^exposure (stops), EXR's too;
//   the tone curve: display outputs only (PNG, TIFF, JPEG, halftones), applied to the
//   exposed linear values before the sRGB encoding; an EXR stays scene-linear.
// Curves (linear Rec. 709 in, linear out; values over 1 are clipped when stored):
//   clip:        identity: the chapter's clipping, the default;
//   reinhard:    Reinhard et al. 2002, "Photographic Tone Reproduction for Digital
//                Images", eq. 4, on the luminance L: L_d = L (1 + L / L_w^2) / (1 + L),
//                the colour scaled by L_d / L; L_w, the white point, is the smallest
//                luminance that becomes 1;
//   aces:        Narkowicz 2016, "ACES Filmic Tone Mapping Curve" (a fit of ACES' RRT +
//                ODT, pre-exposed so that 1 gives about 0.8), per channel, clamped to
//                [0, 1]: f(x) = x (2.51 x + 0.03) / (x (2.43 x + 0.59) + 0.14);
//   pbr-neutral: Khronos PBR Neutral (KhronosGroup/ToneMapping, PBR_Neutral/README.md),
//                as its specification gives it: F_90 0.04, K_s = 0.8 - F_90, K_d 0.15.
// Luminance is Rec. 709's: Y = 0.2126 R + 0.7152 G + 0.0722 B.

#include <array>
#include <string_view>
#include <utility>

#include "engine/image/image.h"

namespace illum {

enum class ToneCurve { Clip, Reinhard, Aces, PbrNeutral };

inline constexpr std::array<std::pair<std::string_view, ToneCurve>, 4> kToneCurveNames{
    {{"clip", ToneCurve::Clip},
     {"reinhard", ToneCurve::Reinhard},
     {"aces", ToneCurve::Aces},
     {"pbr-neutral", ToneCurve::PbrNeutral}}};

inline constexpr float kMaxExposureStops = 20.0f;  // exposure in [-20, 20]
inline constexpr float kDefaultWhitePoint = 4.0f;  // two stops over 1 become white
inline constexpr float kMaxWhitePoint = 10000.0f;  // white point in (0, 10000]

struct ToneSettings {
    float exposure = 0.0f;  // stops: values times 2^exposure
    // The exposure is to be chosen from the image (autoExposure() below); resolved()
    // chooses it.
    bool autoExposure = false;
    ToneCurve curve = ToneCurve::Clip;
    float whitePoint = kDefaultWhitePoint;  // L_w of reinhard, in exposed units; > 0

    // With autoExposure, these settings with the exposure chosen from `linear` (and
    // autoExposure off); otherwise these as they are.
    ToneSettings resolved(const Image& linear) const;
};

float luminance(const Color& c);  // Rec. 709

// The curves, on exposed linear values.
float reinhardLuminance(float luminance, float whitePoint);
Color reinhard(const Color& c, float whitePoint);
float acesFit(float x);
Color aces(const Color& c);
Color pbrNeutral(const Color& c);
Color toneMapped(const Color& exposed, const ToneSettings& tone);

enum class OutputKind {
    Display,  // PNG, TIFF, JPEG (and halftones): exposure, then the curve
    Linear,   // EXR: exposure only
};

// `linear` as an output of `kind` stores it (the exposure resolved first). Returns
// `linear` itself, untouched and with no pass over it, when there is nothing to do
// (exposure 0, not auto, and for a display clip); otherwise fills `storage` and returns
// it. The same values at any thread count.
const Image& forOutput(const Image& linear, const ToneSettings& tone, OutputKind kind,
                       Image& storage, int threads = 0);

// Automatic exposure, after Reinhard et al. 2002, eq. 1 and 2: the stops log2(0.18 /
// L_avg) that take the log-average luminance L_avg = exp(mean(log(delta + L))) to the
// key 0.18 (middle grey), delta = 1e-4. The mean is over the pixels whose luminance is
// above 0: a black background would otherwise pull L_avg towards delta (a scene on
// black would get about 7 stops). Rounded to 1/1000 stop, so that the printed value
// gives the same bytes, and kept in [-20, 20]; 0 for an image with no lit pixel.
inline constexpr double kAutoExposureKey = 0.18;
inline constexpr double kLogAverageDelta = 1e-4;
double logAverageLuminance(const Image& linear);  // over the lit pixels; 0 if none
float autoExposure(const Image& linear);

}  // namespace illum
