#include "engine/scene/environment_map.h"

#include <variant>

#include "engine/core/error.h"
#include "engine/math/guide_table.h"

namespace illum {

std::shared_ptr<const EnvironmentMap> makeEnvironmentMap(int width, int height,
                                                         std::vector<Color> radiance) {
    auto map = std::make_shared<EnvironmentMap>();
    map->width = width;
    map->height = height;
    map->radiance = std::move(radiance);
    map->rowCumulative.assign(size_t(height) + 1, 0.0);
    map->cellCumulative.assign(size_t(height) * size_t(width + 1), 0.0f);
    constexpr double kPi = 3.14159265358979323846;
    std::vector<double> power(static_cast<size_t>(width));
    double total = 0.0;
    for (int row = 0; row < height; ++row) {
        // A cell's power: its largest component (so that no colour is left unsampled)
        // times its solid angle, proportional to sin(theta) at its middle.
        double sinTheta = std::sin(kPi * (row + 0.5) / height);
        double rowSum = 0.0;
        for (int column = 0; column < width; ++column) {
            const Color& c = map->radiance[size_t(row) * size_t(width) + size_t(column)];
            power[size_t(column)] = double(std::max({c.r, c.g, c.b})) * sinTheta;
            rowSum += power[size_t(column)];
        }
        float* cumulative = map->cellCumulative.data() + size_t(row) * size_t(width + 1);
        double running = 0.0;
        for (int column = 0; column < width; ++column) {
            running += power[size_t(column)];
            cumulative[column + 1] = rowSum > 0.0 ? float(running / rowSum) : 0.0f;
        }
        if (rowSum > 0.0) cumulative[width] = 1.0f;
        total += rowSum;
        map->rowCumulative[size_t(row) + 1] = total;
    }
    for (double& value : map->rowCumulative) value = total > 0.0 ? value / total : 0.0;
    if (total > 0.0) map->rowCumulative[size_t(height)] = 1.0;
    map->rowGuide = guideTable(map->rowCumulative.data(), size_t(height));
    map->cellGuide.reserve(size_t(height) * size_t(width + 1));
    for (int row = 0; row < height; ++row) {
        std::vector<uint32_t> guide = guideTable(
            map->cellCumulative.data() + size_t(row) * size_t(width + 1), size_t(width));
        map->cellGuide.insert(map->cellGuide.end(), guide.begin(), guide.end());
    }
    return map;
}

SkyView skyView(std::span<const Light> lights, const Color& background) {
    SkyView sky{background, {}};
    for (const Light& light : lights) {
        const auto* environment = std::get_if<EnvironmentLight>(&light);
        if (!environment || !environment->image) continue;
        if (!environment->map)
            throw Error(
                "the environment light's image has no map: make it with "
                "withEnvironmentMaps (texture/environment_bake.h)");
        sky.images.push_back(environment->map.get());
    }
    return sky;
}

}  // namespace illum
