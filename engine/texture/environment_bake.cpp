#include "engine/texture/environment_bake.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <variant>

#include "engine/core/error.h"
#include "engine/scene/environment_map.h"
#include "engine/texture/texture_lookup.h"

namespace illum {
namespace {

bool needsMap(const Light& light) {
    const auto* sky = std::get_if<EnvironmentLight>(&light);
    return sky && sky->image && !sky->map;
}

std::shared_ptr<const EnvironmentMap> bake(const EnvironmentLight& sky,
                                           const TextureLookup& textures) {
    const int width = sky.resolution, height = std::max(1, sky.resolution / 2);
    std::vector<Color> radiance(size_t(width) * size_t(height));
    const TextureBinding& binding = *sky.image;
    tbb::parallel_for(0, height, [&](int row) {
        for (int column = 0; column < width; ++column) {
            // (s, t) of the cell's middle, through the binding's scale and offset.
            Vec3 st = binding.uvTransform * Vec3((column + 0.5f) / float(width),
                                                 (row + 0.5f) / float(height), 1.0f);
            TextureQuery query{st.x, st.y, 1.0f / float(width),
                               0.0f, 0.0f, 1.0f / float(height)};
            float values[3];
            textures.lookup(binding, query, 3, values);
            Color c(values[0], values[1], values[2]);
            c = glm::max(c, Color(0.0f));  // no negative radiance
            if (!std::isfinite(c.r) || !std::isfinite(c.g) || !std::isfinite(c.b))
                c = Color(0.0f);
            radiance[size_t(row) * size_t(width) + size_t(column)] = c * sky.intensity;
        }
    });
    return makeEnvironmentMap(width, height, std::move(radiance));
}

}  // namespace

bool needsEnvironmentMaps(const std::vector<Light>& lights) {
    return std::any_of(lights.begin(), lights.end(), needsMap);
}

std::vector<Light> withEnvironmentMaps(std::vector<Light> lights,
                                       const TextureLookup* textures) {
    for (Light& light : lights) {
        if (!needsMap(light)) continue;
        if (!textures)
            throw Error(
                "an environment light's image needs the texture plugin, and the "
                "render was given no texture lookup");
        auto& sky = std::get<EnvironmentLight>(light);
        sky.map = bake(sky, *textures);
    }
    return lights;
}

}  // namespace illum
