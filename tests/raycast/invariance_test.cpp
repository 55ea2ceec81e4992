// The same scene moved by 10^5 or scaled by 10^-3 and 10^3 (camera, lights and fog
// density with it) renders the same picture: camera-relative coordinates and
// scale-relative secondary-ray offsets. Threshold: PSNR >= 40 dB on display values.

#include <gtest/gtest.h>

#include <cstdio>
#include <ostream>
#include <string>

#include "engine/image/compare.h"
#include "engine/image/image_io.h"
#include "engine/image/srgb.h"
#include "engine/raycast/render_raycast.h"
#include "engine/scene/scene_file.h"

namespace illum {
namespace {

struct Placement {
    double scale;
    double offsetX, offsetY, offsetZ;
};

// A glass sphere and a tilted glass slab over a checkerboard, in fog.
std::string sceneText(const Placement& at) {
    auto point = [&](double x, double y, double z) {
        char text[160];
        std::snprintf(text, sizeof text, "[%.17g, %.17g, %.17g]",
                      x * at.scale + at.offsetX, y * at.scale + at.offsetY,
                      z * at.scale + at.offsetZ);
        return std::string(text);
    };
    auto length = [&](double v) { return std::to_string(v * at.scale); };
    std::string size2 =
        std::string("[").append(length(12)).append(", ").append(length(12)) + "]";
    return R"({
      "camera": {"eye": )" +
           point(0, 2, 7) + R"(, "lookAt": )" + point(0, 0.7, 0) + R"(,
                 "fovY": 40, "width": 160, "height": 120},
      "ambient": 0.25, "background": [0.2, 0.3, 0.5],
      "render": {"spp": 1, "maxDepth": 8},
      "lights": [{"type": "point", "intensity": 0.9, "position": )" +
           point(3, 6, 4) + R"(}],
      "materials": {
        "dark": {"ambient": 0.1, "diffuse": 0.15},
        "light": {"ambient": 0.9, "diffuse": 0.8},
        "glass": {"ambient": 0, "diffuse": 0.05, "specular": 0.8, "shininess": 120,
                  "transparency": 0.9, "refractiveIndex": 1.5}
      },
      "objects": [
        {"type": "checkerboard", "size": )" +
           size2 + R"(, "divisions": [12, 12],
         "materials": ["dark", "light"], "transform": {"translate": )" +
           point(0, 0, 0) + R"(}},
        {"type": "sphere", "center": )" +
           point(-1, 1, 0) + R"(, "radius": )" + length(1) + R"(,
         "material": "glass"},
        {"type": "box", "size": [)" +
           length(1.2) + ", " + length(1.8) + ", " + length(0.5) + R"(],
         "material": "glass",
         "transform": {"rotate": [0, 35, 0], "translate": )" +
           point(1.4, 0.9, 0.4) + R"(}}
      ],
      "fog": {"density": )" +
           std::to_string(0.04 / at.scale) + R"(, "color": 0.7}
    })";
}

Image displayValues(const Placement& at) {
    Scene scene = parseSceneText(sceneText(at), "invariance.json");
    RenderResult result = renderRaycast(scene);
    EXPECT_GT(result.stats.secondaryRays, 0u);
    EXPECT_EQ(result.stats.nonFinitePixels, 0u);
    return encodeSrgb(result.image);
}

void PrintTo(const Placement& p, std::ostream* out) {
    *out << "scale " << p.scale << " offset (" << p.offsetX << ", " << p.offsetY << ", "
         << p.offsetZ << ")";
}

class Invariance : public ::testing::TestWithParam<Placement> {};

TEST_P(Invariance, RendersTheSamePictureAsAtUnitScaleAndOrigin) {
    Image reference = displayValues(Placement{1.0, 0.0, 0.0, 0.0});
    CompareResult comparison = compareImages(displayValues(GetParam()), reference);
    RecordProperty("psnr", std::to_string(comparison.psnr));
    std::printf("PSNR %.1f dB\n", comparison.psnr);
    EXPECT_GE(comparison.psnr, 40.0) << "RMSE " << comparison.rmse;
}

INSTANTIATE_TEST_SUITE_P(MovedAndScaled, Invariance,
                         ::testing::Values(Placement{1.0, 1e5, 0.0, 0.0},
                                           Placement{1.0, 1e5, -1e5, 1e5},
                                           Placement{1e-3, 0.0, 0.0, 0.0},
                                           Placement{1e3, 0.0, 0.0, 0.0},
                                           Placement{1e-3, 1e5, 0.0, 1e5}));

}  // namespace
}  // namespace illum
