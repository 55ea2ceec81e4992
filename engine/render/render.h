#pragma once
// What a render is asked to do and what it reports; shared by both rendering paths.

#include <cstdint>
#include <functional>
#include <vector>

#include "engine/core/model_features.h"
#include "engine/image/image.h"
#include "engine/render/tiles.h"
#include "engine/scene/scene.h"

namespace illum {

class TextureLookup;

// Per pixel: where the transmission budget went, summed over the pixel's samples.
struct PathCounters {
    uint32_t secondaryRays = 0;
    uint32_t totalInternalReflections = 0;
    uint32_t depthCutoffs = 0;  // transparent hits at the depth limit (no ray traced)
    uint32_t mirrorRays = 0;  // of the secondary rays, mirror reflections (k_r, Fresnel)
    uint32_t bailouts = 0;    // rays not traced: path weight below render.adcBailout
    uint32_t shadowRays = 0;  // towards lights (render.shadows), not secondary rays
    uint32_t lightSamples =
        0;  // samples of lights with a shape at shaded points (ray cast)

    PathCounters& operator+=(const PathCounters& o) {
        secondaryRays += o.secondaryRays;
        totalInternalReflections += o.totalInternalReflections;
        depthCutoffs += o.depthCutoffs;
        mirrorRays += o.mirrorRays;
        bailouts += o.bailouts;
        shadowRays += o.shadowRays;
        lightSamples += o.lightSamples;
        return *this;
    }
};

struct RenderOptions {
    int threads = 0;           // 0: all cores. The image does not depend on it.
    bool diagnostics = false;  // fill RenderResult::diagnostics
    bool ids = false;          // fill RenderResult::primitiveIds and depth
    // Called after each finished tile with (tiles done, tiles in all), from any thread.
    std::function<void(int, int)> progress;
    // Only the tiles it hands out (tiles.h), the rest of the image left black: a rank's
    // share of a distributed render. nullptr: every tile. Ray-cast path only.
    TileSource* tiles = nullptr;
    // The scene's textures (openTextures' result; texture/texture_lookup.h), read by both
    // paths. Null: every material renders with its constants, as without textures.
    const TextureLookup* textures = nullptr;
};

struct RenderStats {
    int width = 0, height = 0, samplesPerPixel = 1;
    size_t triangles = 0, spheres = 0;
    double buildSeconds = 0.0;   // BVH build
    double renderSeconds = 0.0;  // tracing and shading, without the build
    // Rays (docs/scene-format.md, "What the counters count"): primary, one per sample
    // of the pixels rendered
    // (the raster path: one fragment sample per pixel sample, no ray); secondary, every
    // transmission ray traced after a hit, refracted, straight on or totally reflected.
    uint64_t primaryRays = 0;
    uint64_t secondaryRays = 0;             // totals of PathCounters over the image
    uint64_t totalInternalReflections = 0;  // of the secondary rays, those reflected
    uint64_t mirrorRays = 0;                // of the secondary rays, mirror rays
    uint64_t bailouts = 0;                  // rays left out by render.adcBailout
    uint64_t depthCutoffs = 0;              // transparent hits with no ray traced
    uint64_t shadowRays = 0;                // towards lights (render.shadows)
    uint64_t lightSamples = 0;  // samples of lights with a shape at per-point shaded hits
    uint64_t nonFinitePixels = 0;  // replaced by 0; a test asserts none

    uint64_t totalRays() const { return primaryRays + secondaryRays + shadowRays; }
    // Every ray traced, primary, secondary and shadow, per second of render (without the
    // build).
    double megaRaysPerSecond() const {
        return renderSeconds > 0.0 ? double(totalRays()) / renderSeconds * 1e-6 : 0.0;
    }
};

struct RenderResult {
    Image image;
    RenderStats stats;
    std::vector<PathCounters> diagnostics;  // row-major, when RenderOptions::diagnostics
    // Row-major, when RenderOptions::ids, for the ray through each pixel's centre: the
    // visible triangle's id (kNoPrimitive for background) and its eye distance (+inf for
    // background). Triangle id: the triangle counts of the meshes before it in
    // Scene::meshes plus its index in its mesh; analytic sphere k: all mesh triangles +
    // k.
    std::vector<uint32_t> primitiveIds;
    std::vector<float> depth;
};

inline constexpr uint32_t kNoPrimitive = 0xffffffffu;

}  // namespace illum
