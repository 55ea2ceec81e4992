#pragma once
// An image's finest level held whole in memory, as linear floats: closest and bilinear
// lookups without a cache's tile search (the texture plugin's fast path for images that
// fit render.textureCacheMB). Its texels, wraps and interpolation are OpenImageIO's, so
// that a lookup gives the TextureSystem's value (tests/texture/texel_grid_test.cpp):
// texel (x, y) covers s in [x, x + 1) / width, rows run down from t = 0 at the top.

#include <vector>

#include "engine/scene/texture.h"

namespace illum {

struct TexelGrid {
    int width = 0, height = 0, channels = 0;
    std::vector<float> texels;  // row-major from the top row, `channels` per texel

    // `count` values from channel `first` at (s, t) (t down from the top), the texel
    // under it (closest) or the four around it weighted by distance (bilinear). A channel
    // past the image's is `missing`; a grey image's channels 0 to 2 are its grey; a texel
    // outside the image under TextureWrap::Black is 0.
    void closest(float s, float t, TextureWrap wrapS, TextureWrap wrapT, int first,
                 int count, float missing, float* values) const;
    void bilinear(float s, float t, TextureWrap wrapS, TextureWrap wrapT, int first,
                  int count, float missing, float* values) const;
};

}  // namespace illum
