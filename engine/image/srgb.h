#pragma once
// The sRGB transfer function (IEC 61966-2-1) and the 8-bit codes it gives, for the image
// writers (image_io.h), halftoning (halftone.h) and whoever shows or compares images.
// Linear values are clamped to [0, 1] first; NaN and -0 count as 0, so NaN never reaches
// a file.

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <vector>

#include "engine/image/image.h"

namespace illum {

// Linear to encoded and back, each on a value clamped to [0, 1].
float linearToSrgb(float linear);
float srgbToLinear(float encoded);

// Display values: every channel clamped to [0, 1] and sRGB-encoded, as a PNG stores
// them (before quantizing); and back.
Image encodeSrgb(const Image& linear);
Image decodeSrgb(const Image& encoded);

// The 8-bit sRGB codes by table, lround(255 linearToSrgb(v)) exactly: code k starts at
// the linear value starts[k], the smallest float whose formula code is k (found by
// bisection over float bit patterns); buckets[b] holds the code at the bottom of the
// bucket of floats whose bits >> 16 are b. Within a bucket (1/128 of an octave) the code
// rises by at most one, so one comparison finishes the lookup; the loop keeps it exact
// regardless.
class Srgb8Table {
  public:
    Srgb8Table();

    uint8_t code(float linear) const {
        float v = std::clamp(linear, 0.0f, 1.0f);
        // NaN never reaches a file; -0 (its sign bit would index past the buckets) is 0.
        if (!(v > 0.0f)) v = 0.0f;
        int code = buckets_[std::bit_cast<uint32_t>(v) >> 16];
        while (v >= starts_[size_t(code) + 1]) ++code;
        return uint8_t(code);
    }

  private:
    std::array<float, 257> starts_{};
    std::vector<uint8_t> buckets_;
};

// The one table, made on first use.
const Srgb8Table& srgb8Table();

// The 8-bit code of a linear value, lround(255 linearToSrgb(v)), read from the table.
inline uint8_t srgbCode8(float linear) { return srgb8Table().code(linear); }

}  // namespace illum
