#pragma once
// Halftoning and dithering: tones made of fewer intensities (Lecture 07 §IV, "producing
// color tones with limited color intensities ... newspapers: small black circles of
// various radius to produce grays"). An output option: writeImage applies it to the codes
// it is about to store (image_io.h, WriteOptions::halftone), so it works on sRGB-encoded
// values, what the eye and print see, and costs one branch when off.
//
// Every method maps a channel's code c (0..M, M = 255 or 65535) to one of `levels` tones
// k = 0..L (L = levels - 1), stored as the code nearest k M / L. Between the two tones
// around c L / M the point-wise methods choose by a threshold t in (0, 1) at the pixel:
// the upper one when the fraction of the way up exceeds t. So a value on a tone never
// moves (levels = M + 1 leaves every code as it is), and over a threshold pattern's tile
// the share of upper tones is the fraction, within half a tile pixel.
//   dots:  an amplitude-modulated dot screen; dark dots at the cells' centres, grown with
//          the ink. The screen is a rational-tangent one: cell vectors (p, q) and (-q, p)
//          pixels, (p, q) the integers nearest cell (cos angle, sin angle), so that every
//          cell holds exactly p^2 + q^2 pixels, ranked from the centre out (ties by
//          angle). Colour: R, G and B at angle - 30, angle + 30 and angle - 45 degrees
//          (15, 75 and 0 at 45: the cyan, magenta and yellow of print); grey: at angle.
//   bayer: ordered dithering by the recursive Bayer matrix of side `matrix` (2..16).
//   floyd-steinberg: error diffusion, 7/16 3/16 5/16 1/16, serpentine rows, one thread.
//   blue-noise: a 64x64 threshold mask made by illum with Ulichney's void-and-cluster
//          (a Gaussian of sigma 1.5 on the torus, integer energies, a fixed-seed start),
//          once per process; G and B use it shifted by half its side in x and in y.
// With `grey`, each pixel's luma Y' = 0.2126 R' + 0.7152 G' + 0.0722 B' (its codes) is
// halftoned once and stored in all three channels. Results depend only on the input and
// the settings: the same bytes at any thread count.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

#include "engine/image/image.h"

namespace illum {

enum class HalftoneMethod { Off, Dots, Bayer, FloydSteinberg, BlueNoise };

// The methods' spellings (settings.h's EnumNames<HalftoneMethod> lists these).
inline constexpr std::array<std::pair<std::string_view, HalftoneMethod>, 5>
    kHalftoneMethodNames{{{"off", HalftoneMethod::Off},
                          {"dots", HalftoneMethod::Dots},
                          {"bayer", HalftoneMethod::Bayer},
                          {"floyd-steinberg", HalftoneMethod::FloydSteinberg},
                          {"blue-noise", HalftoneMethod::BlueNoise}}};

inline constexpr int kMaxHalftoneLevels = 65536;
inline constexpr int kMinHalftoneCell = 2, kMaxHalftoneCell = 32;
inline constexpr int kMaxBayerMatrix = 16;
inline constexpr int kBlueNoiseSide = 64;

struct HalftoneSettings {
    HalftoneMethod method = HalftoneMethod::Off;
    int levels = 2;       // tones per channel, 2..65536 (2: black and white)
    int cell = 6;         // dots: the screen's cell side in pixels, 2..32
    double angle = 45.0;  // dots: the screen angle in degrees, [-360, 360]
    bool grey = false;    // one luma tone per pixel instead of one per channel
    int matrix = 8;       // bayer: the matrix side, a power of two 2..16
};

// The settings that have limits, for callers to name in their own terms (--levels on the
// command line, levels in a sweep).
enum class HalftoneField { Levels, Cell, Angle, Matrix };

struct HalftoneProblem {
    HalftoneField field;
    std::string message;  // "expected ..., got ..."
};

// The first field out of its limits, if any.
std::optional<HalftoneProblem> validate(const HalftoneSettings& settings);

// Sets `field` from text as a person typed it; the message ("expected an integer from 2
// to 65536, got 'x'") if the text is not a value the field takes.
std::optional<std::string> setHalftoneField(HalftoneSettings& settings,
                                            HalftoneField field, const std::string& text);

// "halftone=dots levels=2 cell=6 angle=45 channels=rgb": the settings as metadata names
// them (only the method's own); empty when off.
std::string halftoneSummary(const HalftoneSettings& settings);

// In place over interleaved RGB codes (width * height * 3, rows from the top; 8-bit
// codes 0..255 or 16-bit 0..65535), on at most `threads` threads (0: all). More levels
// than codes count as one per code (every code a tone: nothing changes). The settings
// must pass validate().
void halftoneCodes(uint8_t* codes, int width, int height,
                   const HalftoneSettings& settings, int threads = 0);
void halftoneCodes(uint16_t* codes, int width, int height,
                   const HalftoneSettings& settings, int threads = 0);

// A linear image halftoned as its `bits`-bit (8 or 16) sRGB codes would be, returned
// sRGB-encoded: each stored code over M, in [0, 1]; values above 1 are white, as on
// display.
Image halftoneEncoded(const Image& linear, const HalftoneSettings& settings, int bits,
                      int threads = 0);

// The same, returned as linear values (each tone decoded): what writeImage stores in an
// EXR, halftoned at 16-bit precision. With levels 65536 the image is returned unchanged.
Image halftoneLinear(const Image& linear, const HalftoneSettings& settings,
                     int threads = 0);

// The blue-noise mask's thresholds' ranks, 0..4095, row-major (for tests and benchmarks).
const uint16_t* blueNoiseRanks();

}  // namespace illum
