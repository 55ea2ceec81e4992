// Samples per pixel on the grid of samplesPerAxis (render/sampling.h): its shape, the
// offsets it gives, and both renderers at counts that are not squares.

#include "engine/render/sampling.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <set>
#include <utility>
#include <vector>

#include "engine/raster/render_raster.h"
#include "engine/raycast/render_raycast.h"
#include "engine/scene/settings.h"

namespace illum {
namespace {

TEST(SampleGrid, TheDivisorPairClosestToSquare) {
    for (int spp = 1; spp <= kMaxSamplesPerPixel; ++spp) {
        SampleGrid grid = samplesPerAxis(spp);
        ASSERT_EQ(grid.columns * grid.rows, spp) << spp;
        ASSERT_GE(grid.columns, grid.rows) << spp;
        int closest = 1;  // the largest divisor of spp not above its square root
        for (int d = 1; d * d <= spp; ++d) {
            if (spp % d == 0) closest = d;
        }
        ASSERT_EQ(grid.rows, closest) << spp;
    }
    for (int n = 1; n * n <= kMaxSamplesPerPixel; ++n) {
        EXPECT_EQ(samplesPerAxis(n * n).columns, n);
        EXPECT_EQ(samplesPerAxis(n * n).rows, n);
    }
    EXPECT_EQ(samplesPerAxis(8).columns, 4);
    EXPECT_EQ(samplesPerAxis(8).rows, 2);
    EXPECT_EQ(samplesPerAxis(7).columns, 7);
    EXPECT_EQ(samplesPerAxis(7).rows, 1);
    EXPECT_EQ(samplesPerAxis(0).samples(), 1);
}

// The n x n offsets as they were computed before other counts were allowed.
Vec2 squareGridOffset(int x, int y, int index, int n) {
    uint32_t seed = hashBits(uint32_t(x) * 73856093u ^ uint32_t(y) * 19349663u ^
                             uint32_t(index) * 83492791u);
    float jitterX = float(seed & 0xffffu) * (1.0f / 65536.0f);
    float jitterY = float(seed >> 16) * (1.0f / 65536.0f);
    float scale = 1.0f / float(n);
    if (n == 1) return Vec2(0.5f);
    return Vec2((float(index % n) + jitterX) * scale,
                (float(index / n) + jitterY) * scale);
}

TEST(SampleGrid, SquareCountsKeepTheirOffsetsBitForBit) {
    for (int n = 1; n * n <= kMaxSamplesPerPixel; ++n) {
        SampleGrid grid = samplesPerAxis(n * n);
        for (int y : {0, 7, 480}) {
            for (int x : {0, 13, 639}) {
                for (int index = 0; index < n * n; ++index) {
                    Vec2 now = stratifiedOffset(x, y, index, Stratum(index, grid));
                    Vec2 before = squareGridOffset(x, y, index, n);
                    ASSERT_EQ(std::memcmp(&now, &before, sizeof now), 0)
                        << n << " x " << n << ", sample " << index;
                }
            }
        }
    }
}

TEST(SampleGrid, EverySampleInACellOfItsOwn) {
    // Each sample's offset lies in [0, 1)^2 and in its cell [c / n, (c + 1) / n) x
    // [r / m, (r + 1) / m), the cell's lower edges up to the float rounding of c / n;
    // the samples' cells are all the n x m cells, each once.
    for (int spp = 2; spp <= kMaxSamplesPerPixel; ++spp) {
        SampleGrid grid = samplesPerAxis(spp);
        for (auto [x, y] : {std::pair{0, 0}, {5, 3}, {1919, 1079}}) {
            std::set<std::pair<int, int>> cells;
            for (int index = 0; index < spp; ++index) {
                Stratum stratum(index, grid);
                Vec2 offset = stratifiedOffset(x, y, index, stratum);
                ASSERT_GE(offset.x, 0.0f);
                ASSERT_LT(offset.x, 1.0f);
                ASSERT_GE(offset.y, 0.0f);
                ASSERT_LT(offset.y, 1.0f);
                double u = double(offset.x) * grid.columns,
                       v = double(offset.y) * grid.rows;
                double slack = 1e-6 * grid.columns;
                ASSERT_GE(u, stratum.column - slack) << spp << " sample " << index;
                ASSERT_LT(u, stratum.column + 1) << spp << " sample " << index;
                ASSERT_GE(v, stratum.row - slack) << spp << " sample " << index;
                ASSERT_LT(v, stratum.row + 1) << spp << " sample " << index;
                cells.insert({stratum.column, stratum.row});
            }
            ASSERT_EQ(int(cells.size()), spp);
        }
    }
}

TEST(SampleGrid, OneSampleIsThePixelCentre) {
    Vec2 offset = stratifiedOffset(3, 4, 0, Stratum(0, samplesPerAxis(1)));
    EXPECT_EQ(offset, Vec2(0.5f));
}

// A sphere before a wall, lit by one directional light: silhouettes and shading for the
// samples to resolve. Both renderers draw it (no shadows).
Scene sphereBeforeAWall() {
    Scene scene;
    scene.camera =
        CameraSettings{Vec3(0, 0, 5), Vec3(0.0f), Vec3(0, 1, 0), 30.0f, 64, 48};
    scene.ambientIntensity = Color(0.2f);
    scene.background = Color(0.05f, 0.1f, 0.15f);
    Material plastic;
    plastic.ambient = Color(0.2f);
    plastic.diffuse = Color(0.7f, 0.5f, 0.3f);
    plastic.specular = Color(0.5f);
    plastic.shininess = 20.0f;
    scene.materials = {plastic};
    scene.spheres = {AnalyticSphere{"ball", Vec3(0.3f, 0.1f, 0.0f), 1.0f, 0}};
    TriangleMesh wall;  // z = -2, x in [-1.2, 4], y in [-0.4, 4]: a corner in view
    wall.positions = {Vec3(-1.2f, -0.4f, -2), Vec3(4, -0.4f, -2), Vec3(4, 4, -2),
                      Vec3(-1.2f, 4, -2)};
    wall.normals.assign(4, Vec3(0, 0, 1));
    wall.triangles = {glm::uvec3(0, 1, 2), glm::uvec3(0, 2, 3)};
    wall.materialIds = {0, 0};
    scene.meshes = {wall};
    scene.lights = {
        DirectionalLight{Color(1.0f), glm::normalize(Vec3(-0.3f, -0.5f, -1))}};
    return scene;
}

RenderResult renderWith(bool raster, Scene scene, int spp, int threads = 0,
                        bool ids = false) {
    scene.settings.samplesPerPixel = spp;
    RenderOptions options;
    options.threads = threads;
    options.ids = ids;
    return raster ? renderRaster(scene, RasterOptions{options})
                  : renderRaycast(scene, options);
}

const char* rendererName(bool raster) { return raster ? "raster" : "raycast"; }

TEST(SamplesPerPixel, AnyCountIsCountedAndFinite) {
    for (bool raster : {false, true}) {
        for (int spp : {2, 3, 7, 8, 12}) {
            RenderResult result = renderWith(raster, sphereBeforeAWall(), spp);
            EXPECT_EQ(result.stats.samplesPerPixel, spp) << rendererName(raster);
            EXPECT_EQ(result.stats.primaryRays, uint64_t(64 * 48 * spp));
            EXPECT_EQ(result.stats.nonFinitePixels, 0u);
        }
    }
}

TEST(SamplesPerPixel, AConstantSceneAveragesToItsValue) {
    // Ambient light only, k_a I_a = 0.5 * 0.5 = the background: every sample 0.25
    // (Lecture 07 §IV.A, I = k_a I_a), so the mean of spp samples is 0.25: exactly when 1
    // / spp is exact, else within the rounding of 1 / spp (one step of 2^-26 below 0.25).
    Scene scene = sphereBeforeAWall();
    scene.lights.clear();
    scene.materials[0].ambient = Color(0.5f);
    scene.ambientIntensity = Color(0.5f);
    scene.background = Color(0.25f);
    for (bool raster : {false, true}) {
        for (int spp : {2, 3, 7, 8, 12, 32}) {
            bool exact = (spp & (spp - 1)) == 0;
            RenderResult result = renderWith(raster, scene, spp);
            for (const Color& pixel : result.image.pixels()) {
                for (int c = 0; c < 3; ++c) {
                    if (exact) {
                        ASSERT_EQ(pixel[c], 0.25f) << rendererName(raster) << " " << spp;
                    } else {
                        ASSERT_NEAR(pixel[c], 0.25f, std::ldexp(1.0f, -26))
                            << rendererName(raster) << " " << spp;
                    }
                }
            }
        }
    }
}

TEST(SamplesPerPixel, SameBytesAtAnyThreadCount) {
    Scene scene = sphereBeforeAWall();
    scene.camera.width = 61;  // not a multiple of the tile or packet size
    scene.camera.height = 45;
    for (bool raster : {false, true}) {
        for (int spp : {7, 8}) {
            Image one = renderWith(raster, scene, spp, 1).image;
            for (int threads : {2, 7}) {
                Image many = renderWith(raster, scene, spp, threads).image;
                ASSERT_EQ(std::memcmp(one.pixels().data(), many.pixels().data(),
                                      one.pixels().size() * sizeof(Color)),
                          0)
                    << rendererName(raster) << " spp " << spp << ", " << threads
                    << " threads";
            }
        }
    }
}

TEST(SamplesPerPixel, IdsAndDepthStayThePixelCentres) {
    for (bool raster : {false, true}) {
        RenderResult centre = renderWith(raster, sphereBeforeAWall(), 1, 0, true);
        RenderResult eight = renderWith(raster, sphereBeforeAWall(), 8, 0, true);
        EXPECT_EQ(centre.primitiveIds, eight.primitiveIds) << rendererName(raster);
        EXPECT_EQ(centre.depth, eight.depth) << rendererName(raster);
    }
}

double rmse(const Image& a, const Image& b) {
    double sum = 0.0;
    for (size_t i = 0; i < a.pixels().size(); ++i) {
        Color d = a.pixels()[i] - b.pixels()[i];
        sum += double(d.r) * d.r + double(d.g) * d.g + double(d.b) * d.b;
    }
    return std::sqrt(sum / (3.0 * double(a.pixels().size())));
}

TEST(SamplesPerPixel, ErrorFallsTowardsAHighCountReference) {
    // Against 1024 samples (32 x 32): 1, 8 (4 x 2) and 32 (8 x 4) each closer. The error
    // is at the silhouettes, where stratified samples converge as spp^(-3/4) and a
    // regular grid's as about 1 / (samples along an axis); from 8 to 32 either falls by a
    // factor of at least 2, asserted here as 1.5.
    Scene scene = sphereBeforeAWall();
    for (bool raster : {false, true}) {
        Image reference = renderWith(raster, scene, kMaxSamplesPerPixel).image;
        double one = rmse(renderWith(raster, scene, 1).image, reference);
        double eight = rmse(renderWith(raster, scene, 8).image, reference);
        double thirtyTwo = rmse(renderWith(raster, scene, 32).image, reference);
        EXPECT_GT(one, eight) << rendererName(raster);
        EXPECT_GT(eight, 1.5 * thirtyTwo) << rendererName(raster);
        EXPECT_GT(thirtyTwo, 0.0) << rendererName(raster);
    }
}

}  // namespace
}  // namespace illum
