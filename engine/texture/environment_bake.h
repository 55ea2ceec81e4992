#pragma once
// An environment light's image made into the grid it is lit and seen by
// (scene/environment_map.h), through the renderers' texture lookup.

#include <vector>

#include "engine/scene/light.h"

namespace illum {

class TextureLookup;

// Whether any of `lights` is an environment image without its map.
bool needsEnvironmentMaps(const std::vector<Light>& lights);

// `lights` with each environment image's map made: cell (i, j) of its resolution x
// resolution / 2 grid is the image filtered over the cell (a lookup at its middle, its
// footprint the cell), times the light's intensity. Throws Error without `textures`.
std::vector<Light> withEnvironmentMaps(std::vector<Light> lights,
                                       const TextureLookup* textures);

}  // namespace illum
