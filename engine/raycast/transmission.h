#pragma once
// Lecture 07 §V-VI in the ray-cast path: the K_t blend I = (1 - K_t) I_refl + K_t I_trans
// with the transmission ray refracted by Snell's law or sent straight on (the basic
// model), and exponential fog on every segment that runs through air.
//
// Media: a ray carries the stack of objects it is inside. Entering an object (its face's
// winding normal points against the ray) goes from the index on top of the stack (air,
// 1, when empty) into the object's; leaving removes the object and goes into what is then
// on top. So a bubble of air (n = 1) in water goes 1.33 -> 1 and back, and a liquid
// touching the inside of its glass crosses glass -> air -> liquid through a layer of no
// thickness, which by Snell's law bends the ray as glass -> liquid would.
//
// Thin sheets: a transparent surface with no inside (an open mesh, a quad, a window, or
// any surface with "thin": true) blends and tints like any other, but its ray goes
// straight on in the medium it was in: it enters nothing, bends nothing and leaves the
// fog on.

#include <cstdint>
#include <vector>

#include "engine/math/ray.h"
#include "engine/raycast/surface.h"
#include "engine/render/render.h"
#include "engine/shading/optics.h"

namespace illum {

// The objects a ray is inside, innermost last, and, in a birefringent crystal, which of
// its two waves the ray is.
class MediumStack {
  public:
    static constexpr int kCapacity = 16;  // deeper nesting: the innermost are kept

    MediumStack() = default;
    MediumStack(const MediumStack& other) { *this = other; }
    MediumStack& operator=(const MediumStack& other);  // copies the entries in use only

    bool inAir() const { return size_ == 0; }
    // The index the ray travels with: the innermost object's, or its extraordinary
    // wave's |k|.
    float refractiveIndex() const {
        if (extraordinary_) return glm::length(waveVector_);
        return size_ ? entries_[size_ - 1].index : 1.0f;
    }
    // `crystal`: the object is birefringent (its index is then n_o). Entering or leaving
    // makes the ray an ordinary wave until travelExtraordinary().
    void enter(uint32_t objectId, float index,
               const std::optional<UniaxialCrystal>& crystal = std::nullopt);
    void leave(uint32_t objectId);  // removes its innermost entry, if any

    // The innermost object, when it is a birefringent crystal.
    std::optional<UniaxialCrystal> crystal() const;
    bool innermostIs(uint32_t objectId) const {
        return size_ && entries_[size_ - 1].objectId == objectId;
    }
    // The ray is the innermost crystal's extraordinary wave, of wave vector k.
    void travelExtraordinary(const Vec3& waveVector) {
        extraordinary_ = true;
        waveVector_ = waveVector;
    }
    bool extraordinary() const { return extraordinary_; }
    const Vec3& waveVector() const { return waveVector_; }  // when extraordinary()

  private:
    struct Entry {
        uint32_t objectId;
        float index;
        float nExtraordinary;  // 0: isotropic
        Vec3 opticAxis;
    };
    Entry entries_[kCapacity];
    int size_ = 0;
    bool extraordinary_ = false;
    Vec3 waveVector_{0.0f};
};

class EmbreeScene;

// Where a ray is on its path: how many secondary rays led to it, and the weight its
// intensity gets in the pixel (the product of the K_t, Tf, F and k_r factors on the way),
// which render.adcBailout compares with; and the distance the path travelled before the
// ray's origin (texture footprints' cone rule, texture/surface_terms.h).
struct PathState {
    int depth = 0;
    float weight = 1.0f;
    float travelled = 0.0f;

    // The path after a ray's hit at distance `segment` along it.
    PathState next(float factor, float segment) const {
        return {depth + 1, weight * factor, travelled + segment};
    }
    RayPath rayPath() const { return RayPath{depth > 0, travelled}; }
};

// What the passes after the first hit read, per render.
struct TransmissionContext {
    const EmbreeScene* embree;
    const SurfaceContext* surface;
    TransparencyModel model;
    int maxDepth;
    Fog fog;
    const SkyView* sky;  // what rays that meet nothing see (SurfaceContext::sky)

    // Whether any of it applies: some material has K_t > 0 or k_r > 0, or fog.
    bool transparency = false;
    bool mirrors = false;
    bool birefringence = false;  // some transparent material is a uniaxial crystal
    bool anyWork() const { return transparency || mirrors || fog.enabled(); }
    std::optional<FresnelMode> fresnel;  // render.fresnel: every material's, when set
    float adcBailout = 0.0f;  // render.adcBailout: rays whose path weight is below it end

    // The objects the eye is inside (a camera in a glass or under water): where every
    // primary ray starts.
    MediumStack eyeMedia;
};

TransmissionContext makeTransmissionContext(const Scene& scene, const EmbreeScene& embree,
                                            const SurfaceContext& surface);

// The transparent objects that contain `eye`, innermost last: found once per render by
// following a ray from the eye out of the scene; an object whose first crossing is a
// face seen from behind (leaving it) holds the eye. Thin sheets hold nothing.
MediumStack mediaAroundEye(const TransmissionContext& context, const Vec3& eye);

// The intensity seen along `ray` (travelling through `media`) at its hit, given the hit
// surface's own shading I_refl: the K_t blend with the transmitted ray and the mirror
// reflection, then fog over the segment if it ran through air. At maxDepth no further
// ray is traced: I_trans is what a ray leaving the scene would see (missColor: the
// background, or I_atmo in fog), so a path cut off is never black unless the background
// is.
Color finishHit(const TransmissionContext& context, const Ray& ray, const SurfaceHit& hit,
                const Color& reflected, const MediumStack& media, PathState path,
                PathCounters& counters);

// What a ray along `direction` that hits nothing sees: the sky (the background, or an
// environment image along it), or I_atmo through fog when fog.background is set and the
// ray is in air. A path cut off sees it along the ray's last direction.
Color missColor(const TransmissionContext& context, const MediumStack& media,
                const Vec3& direction);

}  // namespace illum
