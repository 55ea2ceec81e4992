#include "engine/raycast/face_probe.h"

#include "engine/raycast/detail/embree_scene_impl.h"
#include "engine/raycast/detail/trace.h"
#include "engine/raycast/embree_scene.h"

namespace illum {

FaceProbe::FaceProbe(const Scene& scene)
    : embree_(std::make_unique<EmbreeScene>(
          scene, BvhOptions{BvhLayout::Fast, BuildQuality::Low})) {}

FaceProbe::~FaceProbe() = default;

std::optional<FaceProbe::Hit> FaceProbe::firstHit(const Ray& ray) const {
    Ray unit = ray;
    unit.direction = glm::normalize(ray.direction);
    // The surfaces only: strip lights' tubes are no part of the model.
    std::optional<SurfaceHit> hit = closestHit(embree_->impl().surfaces(), unit);
    if (!hit) return std::nullopt;
    return Hit{hit->t, glm::dot(hit->geometricNormal, unit.direction) < 0.0f,
               uint64_t(hit->geometryId) << 32 | hit->primitiveId};
}

FaceCounts FaceProbe::count(const std::vector<Ray>& rays,
                            std::vector<uint64_t>* frontFaces) const {
    FaceCounts counts;
    for (const Ray& ray : rays) {
        std::optional<Hit> hit = firstHit(ray);
        if (!hit)
            ++counts.missed;
        else if (hit->front) {
            ++counts.front;
            if (frontFaces) frontFaces->push_back(hit->face);
        } else
            ++counts.back;
    }
    return counts;
}

}  // namespace illum
