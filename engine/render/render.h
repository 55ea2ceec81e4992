#pragma once
// What a render is asked to do and what it reports; shared by both rendering paths.

#include <cstdint>
#include <functional>

#include "engine/image/image.h"
#include "engine/scene/scene.h"

namespace illum {

struct RenderOptions {
    int threads = 0;  // 0: all cores. The image does not depend on it.
    // Called after each finished tile with (tiles done, tiles in all), from any thread.
    std::function<void(int, int)> progress;
};

struct RenderStats {
    int width = 0, height = 0, samplesPerPixel = 1;
    size_t triangles = 0, spheres = 0;
    double buildSeconds = 0.0;   // BVH build
    double renderSeconds = 0.0;  // tracing and shading, without the build
    uint64_t primaryRays = 0;
    uint64_t nonFinitePixels = 0;  // replaced by 0; a test asserts none

    double megaRaysPerSecond() const {
        return renderSeconds > 0.0 ? double(primaryRays) / renderSeconds * 1e-6 : 0.0;
    }
};

struct RenderResult {
    Image image;
    RenderStats stats;
};

}  // namespace illum
