#pragma once
// An image's levels held whole in memory, as linear floats: closest, bilinear and
// trilinear lookups without a cache's tile search (the texture plugin's fast path for
// images that fit render.textureCacheMB). Texels, wraps, interpolation and the choice of
// MIP levels are OpenImageIO's, so that a lookup gives the TextureSystem's value
// (tests/texture/texture_lookup_test.cpp, HeldImagesReadAsTheCacheReadsThem): texel
// (x, y) covers s in [x, x + 1) / width, rows run down from t = 0 at the top.

#include <cstdint>
#include <vector>

#include "engine/scene/texture.h"

namespace illum {

// Which vector reads a 16-lane read takes (texel_grid_wide.h): none (the scalar loop over
// the lanes), AVX2's or AVX-512's. Every choice gives the same bits.
enum class WideReads { None, Avx2, Avx512 };

struct TexelGrid {
    int width = 0, height = 0, channels = 0;
    std::vector<float> texels;  // row-major from the top row, `channels` per texel
    // Or, once packed: each value as a byte code into its channel's 256-value palette.
    std::vector<uint8_t> codes;  // and kCodePadding bytes past the last
    std::vector<float> palette;  // channel c's values at [256 c, 256 c + 256)

    // Holds the texels as codes when every channel takes at most 256 values, as an 8-bit
    // image's do (linear, or decoded from sRGB: then as halves): the same values in a
    // quarter of the memory. Otherwise they stay floats. Returns whether it packed.
    bool pack();
    size_t bytes() const {
        return texels.size() * sizeof(float) + codes.size() +
               palette.size() * sizeof(float);
    }

    // `count` values from channel `first` at (s, t) (t down from the top), the texel
    // under it (closest) or the four around it weighted by distance (bilinear). A channel
    // past the image's is `missing`; a grey image's channels 0 to 2 are its grey; a texel
    // outside the image under TextureWrap::Black is 0.
    void closest(float s, float t, TextureWrap wrapS, TextureWrap wrapT, int first,
                 int count, float missing, float* values) const;
    void bilinear(float s, float t, TextureWrap wrapS, TextureWrap wrapT, int first,
                  int count, float missing, float* values) const;
    // The same at each of 16 lanes where `active` is set, lane l at (s[l], t[l]), into
    // values[k * 16 + l]: the image's layout and wraps resolved once for the lanes. With
    // `wide` other than None (the render's ISA's reads, wideReads holding for them, the
    // grid and wraps: callers decide it once per image), in vector registers
    // (texel_grid_wide.h): the same values.
    void closest16(const float* s, const float* t, uint16_t active, TextureWrap wrapS,
                   TextureWrap wrapT, int first, int count, float missing, float* values,
                   WideReads wide = WideReads::None) const;
    void bilinear16(const float* s, const float* t, uint16_t active, TextureWrap wrapS,
                    TextureWrap wrapT, int first, int count, float missing, float* values,
                    WideReads wide = WideReads::None) const;

    // Bytes held past the last code, so that a code can be gathered as the 32 bits at
    // its byte.
    static constexpr size_t kCodePadding = 3;
};

// An image's MIP levels, level 0 the finest (each as OpenImageIO made it).
struct TexelPyramid {
    std::vector<TexelGrid> levels;

    // Trilinear, as OpenImageIO's: `footprint` is the largest |derivative| of s and t
    // (along x and y); the first level m where footprint x min(width, height) <= 1 and
    // the one before it are each read bilinearly and blended by w = 2 footprint x
    // min(width, height) - 1 (clamped to [0, 1]) towards level m; the finest level alone
    // for a footprint under a texel, the coarsest for one past every level.
    void trilinear(float s, float t, float footprint, TextureWrap wrapS,
                   TextureWrap wrapT, int first, int count, float missing,
                   float* values) const;
    // The same at each of 16 lanes where `active` is set (TexelGrid::closest16's layout),
    // lane l's footprint at footprint[l]; `wide` as closest16's, readsWide holding.
    void trilinear16(const float* s, const float* t, const float* footprint,
                     uint16_t active, TextureWrap wrapS, TextureWrap wrapT, int first,
                     int count, float missing, float* values,
                     WideReads wide = WideReads::None) const;
    // Whether `reads` serve every level under these wraps (wideReads).
    bool readsWide(TextureWrap wrapS, TextureWrap wrapT, WideReads reads) const;
};

}  // namespace illum
