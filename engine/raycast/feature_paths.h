#pragma once
// For the feature benchmark only (bench/bench_features.cpp), compiled with the CMake
// option ILLUM_FEATURE_PATHS: the ray-cast render through a path compiled with only
// `features` (model_features.h): kAllModelFeatures, all but one, or 0; anything else
// throws std::invalid_argument. A path left without a feature renders a scene that uses
// it wrongly: not for users, so not in render_raycast.h.

#include <cstdint>

#include "engine/render/render.h"
#include "engine/scene/scene.h"

namespace illum {

#if ILLUM_FEATURE_PATHS
class EmbreeScene;
RenderResult renderRaycastWithFeatures(const Scene& scene, const EmbreeScene& embreeScene,
                                       const RenderOptions& options, uint32_t features);
#endif

}  // namespace illum
