#include "engine/scene/settings.h"

#include <cmath>

namespace illum {

namespace {

std::optional<SettingsProblem> outOfRange(SettingsField field, long long value,
                                          long long low, long long high) {
    if (value >= low && value <= high) return std::nullopt;
    return SettingsProblem{field, "expected an integer in " + std::to_string(low) + ".." +
                                      std::to_string(high) + ", got " +
                                      std::to_string(value)};
}

}  // namespace

std::optional<SettingsProblem> validate(const CameraSettings& camera,
                                        const RenderSettings& settings) {
    if (auto p = outOfRange(SettingsField::Width, camera.width, 1, kMaxImageSide))
        return p;
    if (auto p = outOfRange(SettingsField::Height, camera.height, 1, kMaxImageSide))
        return p;
    if ((long long)camera.width * camera.height > kMaxImagePixels) {
        return SettingsProblem{SettingsField::Pixels,
                               "width * height must be at most " +
                                   std::to_string(kMaxImagePixels) + " pixels, got " +
                                   std::to_string(camera.width) + " x " +
                                   std::to_string(camera.height)};
    }
    if (auto p = outOfRange(SettingsField::SamplesPerPixel, settings.samplesPerPixel, 1,
                            kMaxSamplesPerPixel))
        return p;
    return outOfRange(SettingsField::MaxDepth, settings.maxDepth, 0, kMaxDepthLimit);
}

}  // namespace illum
