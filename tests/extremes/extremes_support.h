#pragma once
// Helpers for the extremes suite (tests/extremes): the scan every test makes of its
// output image, small scenes built in code, and the SceneError text of a bad input.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "engine/core/error.h"
#include "engine/image/image.h"
#include "engine/raster/render_raster.h"
#include "engine/raycast/render_raycast.h"
#include "engine/render/render.h"
#include "engine/scene/scene.h"
#include "engine/scene/scene_file.h"

namespace illum::extremes {

// A NaN or Inf pixel anywhere is a failure.
inline void expectAllFinite(const Image& image) {
    int bad = 0, firstX = -1, firstY = -1;
    for (int y = 0; y < image.height(); ++y) {
        for (int x = 0; x < image.width(); ++x) {
            const Color& c = image.at(x, y);
            if (!(std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b))) {
                if (bad++ == 0) firstX = x, firstY = y;
            }
        }
    }
    EXPECT_EQ(bad, 0) << "non-finite pixels; first at (" << firstX << ", " << firstY
                      << ")";
}

// The render's own count of non-finite pixels (it replaces them by 0) and the scan.
inline void expectFiniteRender(const RenderResult& result) {
    EXPECT_EQ(result.stats.nonFinitePixels, 0u);
    expectAllFinite(result.image);
}

inline RenderOptions diagnosticOptions(bool ids = false) {
    RenderOptions options;
    options.diagnostics = true;
    options.ids = ids;
    return options;
}

inline RenderResult raycastChecked(const Scene& scene,
                                   const RenderOptions& options = {}) {
    RenderResult result = renderRaycast(scene, options);
    expectFiniteRender(result);
    return result;
}

inline RenderResult rasterChecked(const Scene& scene, int sphereSegments = 32) {
    RasterOptions options;
    options.sphereSegments = sphereSegments;
    RenderResult result = renderRaster(scene, options);
    expectFiniteRender(result);
    return result;
}

inline Material plainMaterial(Color diffuse, Color specular = Color(0.0f),
                              float shininess = 1.0f) {
    Material m;
    m.ambient = Color(0.1f);
    m.diffuse = diffuse;
    m.specular = specular;
    m.shininess = shininess;
    return m;
}

// A floor quad (y = 0, side 4) seen from above at 32 x 24, lit by `light`.
inline Scene floorScene(const Light& light,
                        const Material& material = plainMaterial(Color(0.8f))) {
    Scene scene;
    scene.camera =
        CameraSettings{Vec3(0, 3, 3), Vec3(0, 0, 0), Vec3(0, 1, 0), 50.0f, 32, 24};
    scene.ambientIntensity = Color(0.2f);
    scene.background = Color(0.1f, 0.2f, 0.3f);
    scene.materials = {material};
    scene.lights = {light};
    scene.meshes.push_back(makeQuad(Vec2(4, 4), 0));
    return scene;
}

// The SceneError text of parsing `text`, or "" if it parses.
inline std::string sceneErrorOf(const std::string& text) {
    try {
        parseSceneText(text, "extreme.json");
    } catch (const SceneError& error) {
        return error.what();
    }
    return "";
}

inline double maxChannel(const Image& image) {
    double m = 0.0;
    for (const Color& c : image.pixels())
        m = std::max({m, double(c.r), double(c.g), double(c.b)});
    return m;
}

}  // namespace illum::extremes
