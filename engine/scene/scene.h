#pragma once
// A parsed, checked scene: plain data shared by the ray-cast and raster paths.

#include <cstdint>
#include <string>
#include <vector>

#include "engine/image/tone_map.h"
#include "engine/math/types.h"
#include "engine/scene/camera.h"
#include "engine/scene/light.h"
#include "engine/scene/material.h"
#include "engine/scene/mesh.h"
#include "engine/scene/texture.h"

namespace illum {

// Lecture 07 §IX: how a mesh's intensities are spread over its triangles.
// Fast Phong interpolates N, V and each light's L and attenuation from the vertices
// instead of recomputing them from the interpolated position (§IX.C-ii).
enum class ShadingMode { Flat, Gouraud, FastPhong, Phong };

// Lecture 07 §V.B-vi: refraction through T, or the basic blend that ignores refraction.
enum class TransparencyModel { Refract, Blend };

// How Embree stores its BVH (ray-cast path): Fast copies each triangle's vertices into
// the leaves; Compact keeps indices only (read from the triangle records), about 35 bytes
// less per triangle for a slower trace (docs/performance.md, Memory).
enum class BvhLayout { Fast, Compact };

// Which path renders: Embree's rays, or the scanline rasterizer (Lecture 07 §IX).
enum class Renderer { Raycast, Raster };

// How the raster path interpolates along edges and spans: linearly in screen space (the
// chapter's §IX.B) or perspective-correct.
enum class Interpolation { Screen, Perspective };

// Lecture 07 §VI: f = exp(-density * d), I = f I_obj + (1 - f) I_atmo. density 0 is no
// fog.
struct Fog {
    float density = 0.0f;    // rho >= 0, per scene unit; larger is denser
    Color color{0.5f};       // I_atmo
    bool background = true;  // fog rays that hit nothing, as if at infinity (I_atmo)

    bool enabled() const { return density > 0.0f; }
};

// Settings a scene file chooses and the command line may override.
struct RenderSettings {
    int samplesPerPixel = 1;  // stratified, on samplesPerAxis(spp) (render/sampling.h)
    ShadingMode shading = ShadingMode::Phong;
    // When set, every material uses this specular form instead of its own.
    bool overrideSpecular = false;
    SpecularForm specular = SpecularForm::Phong;
    TransparencyModel transparency = TransparencyModel::Refract;
    int maxDepth = 8;
    BvhLayout bvh = BvhLayout::Fast;
    // Shadow rays from each lit point to each light (beyond the chapter, §III: off keeps
    // its model); a light's castShadows overrides it.
    bool shadows = false;
    // When set, every material uses this Fresnel mode instead of its own.
    std::optional<FresnelMode> fresnel;
    // A secondary ray whose weight in the pixel (the product of the K_t, Tf, F and k_r
    // factors along its path) is below this is not traced: POV-Ray's adc_bailout. 0
    // traces every ray up to maxDepth.
    float adcBailout = 0.0f;
    Renderer renderer = Renderer::Raycast;
    Interpolation interpolation = Interpolation::Perspective;  // the raster path's
    // Each analytic sphere as a mesh of this many segments (tessellateSphere); 0: the
    // ray-cast path keeps them analytic, the raster path takes 256.
    int sphereSegments = 0;
    // The command line's values for every light with a shape's samples (0: auto) and
    // error target, as applied to those lights (setShapeSampling); empty: each light's
    // own.
    std::optional<int> lightSamples;
    std::optional<float> lightErrorTarget;
    // How the render becomes its outputs (image/tone_map.h): exposure for every output,
    // the tone curve for display outputs only; the render itself is not changed. With
    // render.exposure "auto", a command resolves the exposure from the image it rendered
    // before it writes it.
    ToneSettings tone;
    // Textured scenes (texture/texture_lookup.h): how lookups filter over a point's
    // footprint, and the bound of the texture cache, in megabytes.
    TextureFilter textureFilter = TextureFilter::Trilinear;
    int textureCacheMegabytes = 256;
    // Whether emitting materials (MTL Ke, glTF emissive, a scene file's emission) light
    // the scene as mesh lights, where a material does not say (Material::emitsLight).
    bool emissiveLights = false;
};

struct Scene {
    std::string sourcePath;  // the scene file, as given
    std::string sourceHash;  // "fnv1a64:<16 hex digits>" of the file's bytes

    glm::dvec3 worldOrigin{0.0};  // world position of the Scene's (0,0,0): the camera
                                  // eye; all positions are stored relative to it
    CameraSettings camera;
    Color ambientIntensity{0.0f};  // I_a
    Color background{0.0f};
    std::vector<Light> lights;  // in the file's order, strip lights among them
    std::vector<Material> materials;
    // The images textured materials read (engine/scene/texture.h), and each textured
    // material's bindings (Material::textures indexes them).
    std::vector<TextureImage> textures;
    std::vector<MaterialTextures> materialTextures;
    std::vector<TriangleMesh> meshes;
    std::vector<AnalyticSphere> spheres;
    Fog fog;
    RenderSettings settings;
    std::vector<std::string>
        warnings;  // e.g. "usemtl 'light' is not in the MTL"; printed by the CLI

    size_t triangleCount() const {
        size_t count = 0;
        for (const TriangleMesh& mesh : meshes) count += mesh.triangleCount();
        return count;
    }
};

}  // namespace illum
