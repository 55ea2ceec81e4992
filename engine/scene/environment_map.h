#pragma once
// An environment light's image (light.h), prepared for sampling by radiance: the
// equirectangular grid it is lit and seen by, and the tables that pick a cell in
// proportion to its power over the sphere. Plain data, made by
// texture/environment_bake.h's withEnvironmentMaps from the image's texels; sampled by
// shading/lights.h.

#include <algorithm>
#include <cmath>
#include <memory>
#include <span>
#include <vector>

#include "engine/math/guide_table.h"
#include "engine/math/sin_cos.h"
#include "engine/math/types.h"
#include "engine/scene/light.h"

namespace illum {

// The equirectangular mapping (Cycles', turned from Blender's z up to illum's y up as its
// glTF exporter turns scenes, (x, y, z) to (x, z, -y)): s = 1/2 + atan2(z, x) / 2 pi
// around, the image's middle seen looking along +x and s = 3/4 along +z; t = 1/2 +
// asin(y) / pi up, t = 1 straight up. Checked against Cycles with a four-coloured image
// (docs/area-lights.md, Environment images).
inline Vec2 equirectangularCoordinates(const Vec3& direction) {
    constexpr double kPi = 3.14159265358979323846;
    double s = 0.5 + std::atan2(double(direction.z), double(direction.x)) / (2.0 * kPi);
    double t = 0.5 + std::asin(std::clamp(double(direction.y), -1.0, 1.0)) / kPi;
    return Vec2(float(s), float(t));
}

// The unit direction at (s, t), the inverse of equirectangularCoordinates, and its
// sin(theta) (the radius about the y axis) in `sinTheta`. Its angles by sinCosOfTurns:
// the same bits on every CPU.
inline Vec3 equirectangularDirection(double s, double t, double& sinTheta) {
    double y = -sinCosOfTurns(0.5 * t).cos;  // -cos(pi t)
    sinTheta = std::sqrt(std::max(0.0, 1.0 - y * y));
    SinCos around = sinCosOfTurns(s - 0.5);  // phi = 2 pi (s - 1/2)
    return Vec3(float(sinTheta * around.cos), float(y), float(sinTheta * around.sin));
}
inline Vec3 equirectangularDirection(double s, double t) {
    double sinTheta;
    return equirectangularDirection(s, t, sinTheta);
}

struct EnvironmentMap {
    int width = 0, height = 0;  // cells around and up
    // Radiance per cell, row r (from the bottom, t in [r, r + 1) / height) at
    // [r * width, (r + 1) * width), the light's intensity factor included.
    std::vector<Color> radiance;
    // Each row's share of the power (its cells' largest component times the solid
    // angle), summed: height + 1 values from 0 to 1.
    std::vector<double> rowCumulative;
    // Within each row, its cells' shares summed: width + 1 values per row, 0 to 1.
    std::vector<float> cellCumulative;
    // Guide tables (math/guide_table.h), which start each search near its end:
    // rowGuide[g] is the row holding u1 = g / height, and cellGuide[row * width + g]
    // the cell of that row holding u2 = g / width (height + 1 and width + 1 entries
    // each, the last the end).
    std::vector<uint32_t> rowGuide, cellGuide;

    // A direction drawn from (u1, u2) in [0, 1)^2, the cell's radiance, and the
    // density per steradian it was drawn with (0: none; the map is black).
    struct Sample {
        Vec3 direction;
        Color radiance;
        double density;
    };
    Sample sample(double u1, double u2) const {
        size_t row =
            findInterval(rowCumulative.data(), size_t(height), rowGuide.data(), u1);
        double rowShare = rowCumulative[row + 1] - rowCumulative[row];
        if (!(rowShare > 0.0)) return {Vec3(0.0f, 1.0f, 0.0f), Color(0.0f), 0.0};
        double withinRow = std::clamp((u1 - rowCumulative[row]) / rowShare, 0.0, 1.0);
        const float* cells = cellCumulative.data() + row * size_t(width + 1);
        size_t column = findInterval(cells, size_t(width),
                                     cellGuide.data() + row * size_t(width + 1), u2);
        double cellShare = double(cells[column + 1]) - double(cells[column]);
        double withinCell = cellShare > 0.0
                                ? std::clamp((u2 - cells[column]) / cellShare, 0.0, 1.0)
                                : 0.5;
        double s = (double(column) + withinCell) / width;
        double t = (double(row) + withinRow) / height;
        double sinTheta;
        Vec3 direction = equirectangularDirection(s, t, sinTheta);
        // dw = 2 pi^2 sin(theta) ds dt, and (s, t) is uniform over the cell.
        constexpr double kPi = 3.14159265358979323846;
        double density = rowShare * cellShare * double(width) * double(height) /
                         (2.0 * kPi * kPi * std::max(sinTheta, 1e-12));
        return {direction, radiance[row * size_t(width) + column], density};
    }

    // The radiance seen along `direction`: the grid's cells interpolated bilinearly
    // (around wrapping, up clamped), for rays that miss everything.
    Color seen(const Vec3& direction) const {
        Vec2 st = equirectangularCoordinates(direction);
        float x = st.x * float(width) - 0.5f, y = st.y * float(height) - 0.5f;
        float x0 = std::floor(x), y0 = std::floor(y);
        float fx = x - x0, fy = y - y0;
        auto cell = [&](int i, int j) {
            i = ((i % width) + width) % width;
            j = std::clamp(j, 0, height - 1);
            return radiance[size_t(j) * size_t(width) + size_t(i)];
        };
        int i = int(x0), j = int(y0);
        return (1.0f - fy) * ((1.0f - fx) * cell(i, j) + fx * cell(i + 1, j)) +
               fy * ((1.0f - fx) * cell(i, j + 1) + fx * cell(i + 1, j + 1));
    }
};

// The map of `width` x `height` cells of `radiance` (rows from the bottom), its tables
// made. Every value finite and >= 0.
std::shared_ptr<const EnvironmentMap> makeEnvironmentMap(int width, int height,
                                                         std::vector<Color> radiance);

// What a ray that meets nothing sees: the scene's background (the constant skies' sum,
// when there are any) plus each environment image along the ray.
struct SkyView {
    Color background{0.0f};
    std::vector<const EnvironmentMap*> images;

    bool varies() const { return !images.empty(); }
    Color seen(const Vec3& direction) const {
        Color sum = background;
        for (const EnvironmentMap* image : images) sum += image->seen(direction);
        return sum;
    }
};

// The sky of `lights` over `background`; throws Error for an environment image whose
// map is not made (texture/environment_bake.h's withEnvironmentMaps).
SkyView skyView(std::span<const Light> lights, const Color& background);

}  // namespace illum
