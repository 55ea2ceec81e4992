#pragma once
// The ray-cast path: Embree finds primary-ray hits in 4x4 packets over 16x16 tiles,
// run in parallel with TBB; the shading core lights each hit.

#include "engine/render/render.h"
#include "engine/scene/scene.h"

namespace illum {

// Renders `scene` with scene.settings and scene.camera as given (the CLI applies its
// overrides to the Scene first). Deterministic: the same bytes at any thread count.
RenderResult renderRaycast(const Scene& scene, const RenderOptions& options = {});

class EmbreeScene;
// The same with a BVH built beforehand from the same `scene` (benchmarks, sweeps).
RenderResult renderRaycast(const Scene& scene, const EmbreeScene& embreeScene,
                           const RenderOptions& options = {});

}  // namespace illum
