#include "engine/image/srgb.h"

#include <cmath>

namespace illum {

float linearToSrgb(float linear) {
    float v = std::clamp(linear, 0.0f, 1.0f);
    if (!(v == v)) v = 0.0f;  // NaN never reaches a file
    return v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f;
}

float srgbToLinear(float encoded) {
    float v = std::clamp(encoded, 0.0f, 1.0f);
    return v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f);
}

namespace {

template <typename Transfer>
Image mapChannels(const Image& image, Transfer transfer) {
    Image out(image.width(), image.height());
    for (int y = 0; y < image.height(); ++y) {
        for (int x = 0; x < image.width(); ++x) {
            const Color& c = image.at(x, y);
            out.at(x, y) = Color(transfer(c.r), transfer(c.g), transfer(c.b));
        }
    }
    return out;
}

constexpr uint32_t kOneBits = 0x3F800000u;  // the bits of 1.0f

int formulaCode(float linear) { return int(std::lround(linearToSrgb(linear) * 255.0f)); }

}  // namespace

Image encodeSrgb(const Image& linear) { return mapChannels(linear, linearToSrgb); }
Image decodeSrgb(const Image& encoded) { return mapChannels(encoded, srgbToLinear); }

Srgb8Table::Srgb8Table() {
    starts_[0] = 0.0f;
    for (int code = 1; code <= 255; ++code) {
        uint32_t low = 0,
                 high = kOneBits;  // formulaCode(low) < code <= formulaCode(high)
        while (high - low > 1) {
            uint32_t middle = low + (high - low) / 2;
            (formulaCode(std::bit_cast<float>(middle)) >= code ? high : low) = middle;
        }
        starts_[size_t(code)] = std::bit_cast<float>(high);
    }
    starts_[256] = 2.0f;  // above every clamped value
    buckets_.resize((kOneBits >> 16) + 1);
    int code = 0;
    for (uint32_t bucket = 0; bucket < buckets_.size(); ++bucket) {
        float bottom = std::bit_cast<float>(bucket << 16);
        while (bottom >= starts_[size_t(code) + 1]) ++code;
        buckets_[bucket] = uint8_t(code);
    }
}

const Srgb8Table& srgb8Table() {
    static const Srgb8Table table;
    return table;
}

}  // namespace illum
