#pragma once
// The scene's geometry as one Embree scene, behind a pimpl so that no Embree type
// leaves raycast/*.cpp. Meshes get geomIDs 0..M-1 in Scene order, their triangles in
// the order of shadingMeshes()[geomID].records (primID); analytic spheres, if any, form
// geometry M with primID = index into Scene::spheres; strip lights' tubes follow.

#include <cstdint>
#include <memory>
#include <vector>

#include "engine/core/isa.h"
#include "engine/raycast/triangle_records.h"
#include "engine/scene/scene.h"

namespace illum {

enum class BuildQuality { Low, Medium, High };  // Embree's RTC_BUILD_QUALITY_*

// How the BVH is built: its layout (the scene's render.bvh) and Embree's build quality.
struct BvhOptions {
    BvhLayout layout = BvhLayout::Fast;
    BuildQuality quality = BuildQuality::Medium;
};

class EmbreeScene {
  public:
    // Builds the BVH (the scene's layout, medium quality, or `options`) on a device
    // fixed to activeIsa(); throws Error with Embree's message on failure.
    explicit EmbreeScene(const Scene& scene);
    EmbreeScene(const Scene& scene, const BvhOptions& options);
    ~EmbreeScene();
    EmbreeScene(const EmbreeScene&) = delete;
    EmbreeScene& operator=(const EmbreeScene&) = delete;

    // The instruction set of Embree's kernels: activeIsa() when the scene was built.
    Isa isa() const;
    double buildSeconds() const;    // Embree's BVH build (rtcCommitScene)
    double prepareSeconds() const;  // ordering triangles and writing their records
    // Memory: what Embree allocated (BVH and geometry buffers) at most so far, by its
    // memory monitor; and the triangle records' bytes.
    size_t peakEmbreeBytes() const;
    size_t embreeBytes() const;  // now
    size_t recordBytes() const;  // and their edges (triangle_records.h)
    const std::vector<ShadingMesh>& shadingMeshes() const;
    uint32_t sphereGeometryId() const;  // == meshes.size(); valid only with spheres
    // Strip light k's tube is geometry firstEmitterGeometryId() + k, chord i of its path
    // primitive i; 0xffffffff without strips.
    uint32_t firstEmitterGeometryId() const;

    struct Impl;  // raycast/detail/embree_scene_impl.h
    const Impl& impl() const { return *impl_; }

  private:
    std::unique_ptr<Impl> impl_;
};

}  // namespace illum
