#pragma once
// A few rays traced against a scene's surfaces to learn which side of them a viewpoint
// sees, for the quick look's framing (scene/quick_look.h). A front face is one whose
// winding normal, (p1 - p0) x (p2 - p0) (a sphere's outward radius), points against the
// ray: the side a closed, outward-wound model shows from outside and a room whose walls
// are wound inwards shows from inside.

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "engine/math/ray.h"
#include "engine/scene/scene.h"

namespace illum {

class EmbreeScene;

// What the first hits of a set of rays were.
struct FaceCounts {
    int front = 0, back = 0, missed = 0;
    int hits() const { return front + back; }
};

class FaceProbe {
  public:
    // Builds an EmbreeScene of `scene`'s meshes and spheres (Embree's low build quality:
    // few rays follow). Rays are in scene space (relative to Scene::worldOrigin).
    explicit FaceProbe(const Scene& scene);
    ~FaceProbe();
    FaceProbe(const FaceProbe&) = delete;
    FaceProbe& operator=(const FaceProbe&) = delete;

    struct Hit {
        float t;        // along the unit direction
        bool front;     // the side the winding normal faces
        uint64_t face;  // which triangle or sphere: geometry id << 32 | primitive id
    };
    // The first hit along `ray` (its direction need not be unit length; it is made so).
    std::optional<Hit> firstHit(const Ray& ray) const;
    // The rays' first hits counted; each front face's `face`, as often as hit, appended
    // to `frontFaces` when given.
    FaceCounts count(const std::vector<Ray>& rays,
                     std::vector<uint64_t>* frontFaces = nullptr) const;

  private:
    std::unique_ptr<EmbreeScene> embree_;
};

}  // namespace illum
