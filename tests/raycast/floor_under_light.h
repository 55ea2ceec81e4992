#pragma once
// What the render tests of lights with a shape share: a matte floor under a light 2 up,
// a point light above both, and a small sphere between the light and the floor.

#include <gtest/gtest.h>

#include <string>

#include "engine/image/image.h"
#include "engine/scene/scene_file.h"

namespace illum::testing {

// The lights with a shape the floor tests take in turn: a strip along x, a quad emitting
// down and a sphere light, each 2 up with 32 samples.
inline const char* const kStripOverFloor =
    R"({"type": "strip", "points": [[-2, 2, 0], [2, 2, 0]], "radius": 0.3,
        "intensity": 1, "attenuation": [0, 0, 1], "samples": 32})";
inline const char* const kShapedLights[] = {
    kStripOverFloor,
    R"({"type": "quad", "corner": [-1, 2, -0.5], "edge1": [2, 0, 0], "edge2": [0, 0, 1],
        "intensity": 1, "samples": 32})",
    R"({"type": "sphere", "center": [0, 2, 0], "radius": 0.5, "intensity": 0.3,
        "samples": 32})"};

// How a render with shadows compares with the same without, pixel by pixel (red): the
// shadowed never brighter; the lit pixels (above 1e-3 without) in penumbra (10-90% of
// their light) and in umbra (below 10%).
struct ShadowRegions {
    int penumbra = 0, umbra = 0;
};
inline ShadowRegions shadowRegions(const Image& with, const Image& without) {
    ShadowRegions regions;
    for (size_t i = 0; i < with.pixels().size(); ++i) {
        float a = with.pixels()[i].r, b = without.pixels()[i].r;
        EXPECT_LE(a, b * (1.0f + 1e-6f));
        if (!(b > 1e-3f)) continue;
        float ratio = a / b;
        regions.penumbra += ratio > 0.1f && ratio < 0.9f;
        regions.umbra += ratio < 0.1f;
    }
    return regions;
}

// A floor under `light` (lights[0]), and a point light above both (lights[1]); a sphere
// between the light and the floor when `occluder`.
inline Scene floorUnder(const std::string& light, bool shadows, bool occluder) {
    std::string text = R"({
        "camera": {"eye": [0, 6, 6], "lookAt": [0, 0, 0], "fovY": 45, "width": 96, "height": 72},
        "render": {"shadows": )" +
                       std::string(shadows ? "true" : "false") + R"(},
        "lights": [)" + light +
                       R"(,
                   {"type": "point", "position": [0, 4, 0], "intensity": 0.5}],
        "materials": {"matte": {"ambient": 0, "diffuse": 1}},
        "objects": [{"type": "quad", "size": [12, 12], "material": "matte"})";
    if (occluder)
        text +=
            R"(, {"type": "sphere", "center": [0.3, 1, 0.2], "radius": 0.35, "material": "matte"})";
    return parseSceneText(text + "]}", "floor.json");
}

}  // namespace illum::testing
