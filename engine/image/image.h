#pragma once
// A float RGB image in linear intensity, row 0 at the top. Clamping and quantizing
// happen only when writing (image_io.cpp). Large images live on huge pages.

#include <string>
#include <utility>
#include <vector>

#include "engine/core/huge_pages.h"
#include "engine/math/types.h"

namespace illum {

class Image {
  public:
    Image() = default;
    Image(int width, int height, Color fill = Color(0.0f))
        : width_(width), height_(height), pixels_(size_t(width) * size_t(height), fill) {}

    int width() const { return width_; }
    int height() const { return height_; }
    Color& at(int x, int y) { return pixels_[size_t(y) * size_t(width_) + size_t(x)]; }
    const Color& at(int x, int y) const {
        return pixels_[size_t(y) * size_t(width_) + size_t(x)];
    }
    using Pixels = std::vector<Color, HugePageAllocator<Color>>;
    const Pixels& pixels() const { return pixels_; }

  private:
    int width_ = 0, height_ = 0;
    Pixels pixels_;
};

// Key-value strings stored in the output file's metadata ("illum:scene", ...).
using ImageMetadata = std::vector<std::pair<std::string, std::string>>;

}  // namespace illum
