// The raster path's geometry stages on their own: projection against Camera, near-plane
// clipping, and the scanline converter's fill rule and incremental interpolation.

#include "engine/raster/rasterizer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <utility>
#include <vector>

#include "engine/scene/camera.h"

namespace illum {
namespace {

// Sample coverage counts of a width x height grid, filled by scanning triangles.
struct CoverageGrid {
    int width, height;
    std::vector<int> count;
    ScanConverter converter;

    CoverageGrid(int w, int h) : width(w), height(h), count(size_t(w) * size_t(h), 0) {}

    void add(const ScanVertex (&corners)[3], double columns = 1.0, double rows = 1.0) {
        const float* none[3] = {nullptr, nullptr, nullptr};
        converter.scan(corners, none, 0, Interpolation::Perspective, columns, rows, 0,
                       height, width, [&](const Span& span) {
                           for (int x = span.xBegin; x < span.xEnd; ++x) {
                               ++count[size_t(span.y) * size_t(width) + size_t(x)];
                           }
                       });
    }
    int at(int x, int y) const { return count[size_t(y) * size_t(width) + size_t(x)]; }
};

TEST(Rasterizer, ProjectionInvertsThePrimaryDirection) {
    CameraSettings settings{
        Vec3(0.3f, 1.2f, 4.0f), Vec3(-0.2f, 0.1f, 0.0f), Vec3(0, 1, 0), 50.0f, 64, 48};
    Camera camera(settings, 64, 48);
    FilmProjection projection(camera.eye(), camera.filmOrigin(), camera.filmRight(),
                              camera.filmDown());
    std::mt19937 random(7);
    std::uniform_real_distribution<float> coordinate(-3.0f, 3.0f);
    for (int i = 0; i < 100; ++i) {
        Vec3 p(coordinate(random), coordinate(random), coordinate(random) - 2.0f);
        Homogeneous h = projection.project(p);
        ASSERT_GT(h.w, 0.0);
        double x = h.xw / h.w, y = h.yw / h.w;
        Vec3 direction = camera.primaryDirection(float(x), float(y));
        Vec3 toPoint = glm::normalize(p - camera.eye());
        EXPECT_NEAR(glm::length(glm::cross(direction, toPoint)), 0.0f, 2e-6f);
        EXPECT_GT(glm::dot(direction, toPoint), 0.0f);
        EXPECT_NEAR(projection.eyeDistance(x, y, h.w), glm::length(p - camera.eye()),
                    1e-5);
    }
}

TEST(Rasterizer, ClippingKeepsThePartInFrontOfTheNearPlane) {
    Vec3 corners[3] = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
    // w = 1, -1, 3: one corner behind the plane w = 0.5 -> a quadrilateral.
    Homogeneous projected[3] = {{0, 0, 1}, {-2, 0, -1}, {0, 6, 3}};
    ClipVertex polygon[4];
    ASSERT_EQ(clipToNearPlane(projected, corners, 0.5, polygon), 4);
    int onPlane = 0;
    for (const ClipVertex& v : polygon) {
        EXPECT_GE(v.position.w, 0.5);
        EXPECT_NEAR(v.weights.x + v.weights.y + v.weights.z, 1.0, 1e-12);
        // The weights reproduce the position: the clip is linear in camera space.
        double w = v.weights.x * 1 + v.weights.y * -1 + v.weights.z * 3;
        EXPECT_NEAR(w, v.position.w, 1e-12);
        if (v.position.w == 0.5) ++onPlane;
    }
    EXPECT_EQ(onPlane, 2);
    // Two corners behind: a triangle; all three: nothing.
    Homogeneous twoBehind[3] = {{0, 0, 1}, {-2, 0, -1}, {0, 6, -3}};
    EXPECT_EQ(clipToNearPlane(twoBehind, corners, 0.5, polygon), 3);
    Homogeneous allBehind[3] = {{0, 0, -1}, {-2, 0, -1}, {0, 6, -3}};
    EXPECT_EQ(clipToNearPlane(allBehind, corners, 0.5, polygon), 0);
}

TEST(Rasterizer, TopLeftRuleOnEdgesThroughSampleCentres) {
    // Legs along x = 0.5 (left) and y = 0.5 (top) are in; the hypotenuse x + y = 5
    // (right) is out: centres (i + 0.5, j + 0.5) with i + j <= 3.
    CoverageGrid grid(8, 8);
    grid.add({{0.5, 0.5, 1.0}, {4.5, 0.5, 1.0}, {0.5, 4.5, 1.0}});
    int covered = 0;
    for (int y = 0; y < 8; ++y) {
        for (int x = 0; x < 8; ++x) {
            EXPECT_EQ(grid.at(x, y), x + y <= 3 ? 1 : 0) << x << "," << y;
            covered += grid.at(x, y);
        }
    }
    EXPECT_EQ(covered, 10);
    // The mirror image: now the vertical leg x = 4.5 is a right edge and the horizontal
    // leg y = 4.5 a bottom edge, both out; the hypotenuse is a left edge, in.
    CoverageGrid mirrored(8, 8);
    mirrored.add({{4.5, 4.5, 1.0}, {0.5, 4.5, 1.0}, {4.5, 0.5, 1.0}});
    for (int y = 0; y < 8; ++y) {
        for (int x = 0; x < 8; ++x) {
            bool inside = x < 4 && y < 4 && x + y >= 4;
            EXPECT_EQ(mirrored.at(x, y), inside ? 1 : 0) << x << "," << y;
        }
    }
}

TEST(Rasterizer, PixelCentresInsideAreCovered) {
    ScanVertex corners[3] = {{2.3, 1.7, 1.0}, {29.1, 9.4, 1.0}, {8.6, 27.2, 1.0}};
    CoverageGrid grid(32, 32);
    grid.add(corners);
    auto edge = [&](int a, int b, double x, double y) {
        return (corners[b].x - corners[a].x) * (y - corners[a].y) -
               (corners[b].y - corners[a].y) * (x - corners[a].x);
    };
    for (int y = 0; y < 32; ++y) {
        for (int x = 0; x < 32; ++x) {
            double cx = x + 0.5, cy = y + 0.5;
            double e0 = edge(0, 1, cx, cy), e1 = edge(1, 2, cx, cy),
                   e2 = edge(2, 0, cx, cy);
            bool inside = e0 > 0 && e1 > 0 && e2 > 0;  // this winding, y down
            EXPECT_EQ(grid.at(x, y), inside ? 1 : 0) << x << "," << y;
        }
    }
}

TEST(Rasterizer, TrianglesSharingEdgesCoverEachSampleOnce) {
    // A jittered grid of vertices over [1.5, 41.5)^2 whose border runs through sample
    // centres, triangulated both ways: every sample of the square exactly once.
    constexpr int kCells = 9;
    std::mt19937 random(3);
    std::uniform_real_distribution<double> jitter(-1.7, 1.7);
    double vertex[kCells + 1][kCells + 1][2];
    for (int j = 0; j <= kCells; ++j) {
        for (int i = 0; i <= kCells; ++i) {
            bool borderX = i == 0 || i == kCells, borderY = j == 0 || j == kCells;
            vertex[j][i][0] = 1.5 + 40.0 * i / kCells + (borderX ? 0.0 : jitter(random));
            vertex[j][i][1] = 1.5 + 40.0 * j / kCells + (borderY ? 0.0 : jitter(random));
        }
    }
    // Pixel centres, a 3 x 3 grid per pixel, and a 4 x 2 one (samples per pixel not a
    // square).
    for (auto [columns, rows] : {std::pair{1.0, 1.0}, {3.0, 3.0}, {4.0, 2.0}}) {
        int width = int(44 * columns), height = int(44 * rows);
        CoverageGrid grid(width, height);
        for (int j = 0; j < kCells; ++j) {
            for (int i = 0; i < kCells; ++i) {
                auto v = [&](int di, int dj) {
                    return ScanVertex{vertex[j + dj][i + di][0],
                                      vertex[j + dj][i + di][1], 1.0};
                };
                if ((i + j) % 2 == 0) {
                    grid.add({v(0, 0), v(1, 0), v(1, 1)}, columns, rows);
                    grid.add({v(0, 0), v(1, 1), v(0, 1)}, columns, rows);
                } else {
                    grid.add({v(0, 0), v(1, 0), v(0, 1)}, columns, rows);
                    grid.add({v(1, 0), v(1, 1), v(0, 1)}, columns, rows);
                }
            }
        }
        for (int y = 0; y < height; ++y) {
            for (int x = 0; x < width; ++x) {
                double cx = (x + 0.5) / columns, cy = (y + 0.5) / rows;
                bool inside = cx >= 1.5 && cx < 41.5 && cy >= 1.5 && cy < 41.5;
                ASSERT_EQ(grid.at(x, y), inside ? 1 : 0)
                    << x << "," << y << " grid " << columns << " x " << rows;
            }
        }
    }
}

TEST(Rasterizer, IncrementalInterpolationReproducesLinearAttributes) {
    // Attributes x and y of each corner: in screen interpolation each sample gets its own
    // centre; in perspective-correct interpolation attribute w gives w = 1 / (1 / w).
    ScanVertex corners[3] = {
        {0.7, 0.2, 1.0 / 2.0}, {61.3, 17.9, 1.0 / 9.0}, {12.4, 58.8, 1.0 / 4.0}};
    float attributes[3][3];
    for (int c = 0; c < 3; ++c) {
        attributes[c][0] = float(corners[c].x);
        attributes[c][1] = float(corners[c].y);
        attributes[c][2] = float(1.0 / corners[c].inverseW);
    }
    const float* pointers[3] = {attributes[0], attributes[1], attributes[2]};
    ScanConverter converter;
    int samples = 0;
    converter.scan(corners, pointers, 3, Interpolation::Screen, 1.0, 1.0, 0, 64, 64,
                   [&](const Span& span) {
                       SpanWalker walker(span);
                       for (int x = span.xBegin; x < span.xEnd; ++x, walker.advance()) {
                           EXPECT_NEAR(walker.attribute(0), x + 0.5, 1e-4);
                           EXPECT_NEAR(walker.attribute(1), span.y + 0.5, 1e-4);
                           ++samples;
                       }
                   });
    EXPECT_GT(samples, 1000);
    converter.scan(corners, pointers, 3, Interpolation::Perspective, 1.0, 1.0, 0, 64, 64,
                   [&](const Span& span) {
                       SpanWalker walker(span);
                       for (int x = span.xBegin; x < span.xEnd; ++x, walker.advance()) {
                           EXPECT_NEAR(walker.attribute(2), walker.w(),
                                       1e-5 * walker.w());
                       }
                   });
}

TEST(Rasterizer, BandsSeeTheRowsOfTheWholeTriangle) {
    // Scanning in bands of rows gives the same spans as one pass over all rows.
    ScanVertex corners[3] = {{3.3, -5.0, 1.0}, {50.2, 20.6, 1.0}, {10.1, 70.4, 1.0}};
    const float* none[3] = {nullptr, nullptr, nullptr};
    ScanConverter converter;
    std::vector<int> whole(64 * 64, 0), banded(64 * 64, 0);
    auto fill = [&](std::vector<int>& grid, int rowBegin, int rowEnd) {
        converter.scan(corners, none, 0, Interpolation::Screen, 1.0, 1.0, rowBegin,
                       rowEnd, 64, [&](const Span& span) {
                           ASSERT_GE(span.y, rowBegin);
                           ASSERT_LT(span.y, rowEnd);
                           for (int x = span.xBegin; x < span.xEnd; ++x)
                               ++grid[span.y * 64 + x];
                       });
    };
    fill(whole, 0, 64);
    for (int row = 0; row < 64; row += 16) fill(banded, row, row + 16);
    EXPECT_EQ(whole, banded);
}

}  // namespace
}  // namespace illum
