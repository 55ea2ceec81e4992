#pragma once
// Textures (Lecture 07 §I.C names texture among what photorealism needs): which image a
// material term reads, and how a surface point's texture coordinates reach its texels.
// Plain data, filled by the readers (MTL maps, glTF textures, the JSON scene's
// {"texture": ...}); the images themselves are read and filtered by the texture plugin
// (engine/texture/), loaded only when Scene::textures is not empty.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/math/types.h"

namespace illum {

// What lies outside [0, 1] in s or t: OIIO's periodic, clamp, mirror and black.
enum class TextureWrap { Repeat, Clamp, Mirror, Black };

// How an image's codes become values: colour maps (k_d, k_a, k_s, emission, glTF's base
// colour and emissive) are sRGB-encoded, data maps (normal, bump, roughness, opacity) are
// linear, as each format says; the JSON scene may say either.
enum class TextureColorSpace { Srgb, Linear };

// One image file the scene's materials use, once however many terms read it.
struct TextureImage {
    std::string path;   // as SceneFiles opens it (absolute, or the scene's own name)
    std::string where;  // what named it first: "room.json: materials.floor.diffuse",
                        // "chair.mtl:12: map_Kd", "model.glb: images[3]"
    TextureColorSpace colorSpace = TextureColorSpace::Srgb;
    // An image inside its model (a .glb's buffer view, a data URI): its encoded bytes (a
    // PNG, a JPEG), and `path` only names it ("model.glb#images[3]"). Null: read `path`.
    std::shared_ptr<const std::vector<uint8_t>> bytes;
};

// How a lookup filters texels over the point's footprint (render.textureFilter), OIIO's
// modes: the nearest texel, 2x2 texels of the finest level, bilinear between two mip
// levels, or an anisotropic footprint across several.
enum class TextureFilter { Closest, Bilinear, Trilinear, Anisotropic };

// A material term read from an image: the term's value at a point is `factor` times the
// texel at (s, t, 1) = uvTransform (u, v, 1), with (u, v) the point's coordinates in set
// `uvSet` (TriangleMesh::uvSets). t runs up the image, as OBJ's vt and as glTF's after
// its flip (the readers store glTF's v as 1 - v).
struct TextureBinding {
    uint32_t image = 0;  // into Scene::textures
    uint32_t uvSet = 0;  // glTF's texCoord; 0 for OBJ and for built-in primitives
    // -o/-s of an MTL map, KHR_texture_transform, the JSON's scale and offset.
    Mat3 uvTransform{1.0f};
    TextureWrap wrapS = TextureWrap::Repeat, wrapT = TextureWrap::Repeat;
    Color factor{1.0f};
    // For a one-number term: the image channel it reads (glTF's roughness is G, its
    // metallic B, its occlusion R; an MTL map_Ns or map_d reads channel 0).
    int channel = 0;
    // The image's own filter (a glTF sampler's NEAREST magFilter: Closest), whatever
    // render.textureFilter says; none: the render's.
    std::optional<TextureFilter> filter;
};

// A material's textured terms. Unset terms keep the material's constant. How each is
// applied at a point is the renderers' (engine/texture/surface_terms.h).
struct MaterialTextures {
    // The chapter's terms, as the MTL's maps and the JSON scene give them.
    std::optional<TextureBinding> ambient;       // k_a (map_Ka)
    std::optional<TextureBinding> diffuse;       // k_d (map_Kd)
    std::optional<TextureBinding> specular;      // k_s (map_Ks)
    std::optional<TextureBinding> shininess;     // n_s (map_Ns)
    std::optional<TextureBinding> emission;      // I_emiss (map_Ke, glTF emissive)
    std::optional<TextureBinding> transparency;  // K_t (1 - map_d; glTF transmission)
    // glTF's occlusionTexture (R), onto the ambient term: k_a x (1 + strength (R - 1)).
    std::optional<TextureBinding> occlusion;
    float occlusionStrength = 1.0f;
    // glTF's metallic-roughness model: base colour and metallic/roughness decide k_d,
    // k_s and n_s at each point (gltf_mapping.h's surfaceFromMetallicRoughness).
    std::optional<TextureBinding> baseColor;
    std::optional<TextureBinding> metallicRoughness;  // roughness G, metallic B
    // The model's constants where either is bound (glTF's factors; the bindings' own
    // factors multiply too): base = baseColorFactor x texel, roughness and metallic
    // factor x texel, then k_d, k_s, n_s as the reader maps them.
    Color baseColorFactor{1.0f};
    float metallicFactor = 1.0f, roughnessFactor = 1.0f, ior = 1.5f;
    float specularWeight = 1.0f;  // KHR_materials_specular's factor and colour
    Color specularColor{1.0f};
    // Cut-outs: coverage below alphaCutoff hides the surface from every ray (glTF MASK,
    // MTL map_d, the scene file's coverageMap and alphaCutoff); with `blend` (glTF BLEND)
    // nothing is cut and coverage is opacity: K_t = max(the K_t term, 1 - coverage) at
    // each point.
    std::optional<TextureBinding> coverage;
    float alphaCutoff = 0.5f;
    bool blend = false;
    // Shading normals: a tangent-space normal map (MTL norm, glTF normalTexture, with its
    // scale; the scene file's normalMap, normalScale) or a height map (MTL bump /
    // map_Bump, -bm its multiplier; the scene file's bumpMap, bumpMultiplier).
    std::optional<TextureBinding> normal;
    float normalScale = 1.0f;
    std::optional<TextureBinding> bump;
    float bumpMultiplier = 1.0f;

    // Whether a binding changes what a point is shaded with (all but a cut-out's
    // coverage, which only decides whether the surface is there).
    bool shades() const {
        return ambient || diffuse || specular || shininess || emission || transmits() ||
               occlusion || baseColor || metallicRoughness || normal || bump;
    }
    // Whether a binding gives K_t at each point (a material K_t 0 may still let light
    // through: the renderers' transparent path must take it).
    bool transmits() const { return transparency || (coverage && blend); }
    bool empty() const { return !shades() && !coverage; }
};

}  // namespace illum
