#include "engine/texture/surface_terms.h"

#include <algorithm>
#include <cmath>

#include "engine/scene/gltf_mapping.h"
#include "engine/scene/mesh.h"
#include "engine/scene/scene.h"

namespace illum {

namespace {

// The (s, t) change for a (u, v) change: the transform's linear part (glm:
// m[column][row]).
Vec2 transformed(const Mat3& m, const Vec2& d) {
    return Vec2(m[0][0] * d.x + m[1][0] * d.y, m[0][1] * d.x + m[1][1] * d.y);
}

int setOf(const TextureBinding& binding) {
    return binding.uvSet < uint32_t(kMaxUvSets) ? int(binding.uvSet) : 0;
}

// Whether two bindings read the same texels: one image, UV set, transform and wraps from
// the same channel (their factors may differ). MTL's map_Ka and map_Kd are often one.
bool readsSameTexels(const TextureBinding& a, const TextureBinding& b) {
    return a.image == b.image && a.uvSet == b.uvSet && a.uvTransform == b.uvTransform &&
           a.wrapS == b.wrapS && a.wrapT == b.wrapT && a.channel == b.channel &&
           a.filter == b.filter;
}

// K_t at a point, `read(binding, value)` giving one channel of a binding there: the K_t
// term (factor x texel, or the material's constant), and for glTF BLEND the opacity's
// complement 1 - factor x alpha, the larger (as the reader's max(transmission,
// 1 - alpha) for an untextured alpha).
template <typename Read>
float transparencyWith(const Material& material, const MaterialTextures& textures,
                       const Read& read) {
    float kt = material.transparency;
    float texel = 0.0f;
    if (textures.transparency) {
        read(*textures.transparency, texel);
        kt = textures.transparency->factor.r * texel;
    }
    if (textures.coverage && textures.blend) {
        read(*textures.coverage, texel);
        kt = std::max(kt, 1.0f - textures.coverage->factor.r * texel);
    }
    return std::clamp(kt, 0.0f, 1.0f);
}

}  // namespace

TextureQuery textureQuery(const TextureBinding& binding, const SurfaceUv& uv) {
    int set = setOf(binding);
    Vec3 st = binding.uvTransform * Vec3(uv.uv[set], 1.0f);
    Vec2 x = transformed(binding.uvTransform, uv.perPixelX[set]);
    Vec2 y = transformed(binding.uvTransform, uv.perPixelY[set]);
    return TextureQuery{st.x, st.y, x.x, x.y, y.x, y.y};
}

SurfaceTerms texturedTerms(const Material& material, const MaterialTextures& textures,
                           const TextureLookup& lookup, const SurfaceUv& uv) {
    SurfaceTerms terms{material.ambient,   material.diffuse,  material.specular,
                       material.shininess, material.emission, material.transparency};
    // The point's texels so far: a binding that reads the same ones reuses them.
    struct Read {
        const TextureBinding* binding;
        int channels;
        float values[3];
    };
    Read reads[8];
    int readCount = 0;
    auto texel = [&](const TextureBinding& binding, int channels, float* values) {
        for (int i = 0; i < readCount; ++i) {
            if (reads[i].channels == channels &&
                readsSameTexels(*reads[i].binding, binding))
                return (void)std::copy_n(reads[i].values, channels, values);
        }
        lookup.lookup(binding, textureQuery(binding, uv), channels, values);
        if (readCount < 8) {
            reads[readCount] = {&binding, channels, {}};
            std::copy_n(values, channels, reads[readCount++].values);
        }
    };
    auto colour = [&](const std::optional<TextureBinding>& binding, Color& term) {
        if (!binding) return;
        float v[3];
        texel(*binding, 3, v);
        term = binding->factor * Color(v[0], v[1], v[2]);
    };
    auto number = [&](const std::optional<TextureBinding>& binding, float& term) {
        if (!binding) return;
        float v = 0.0f;
        texel(*binding, 1, &v);
        term = binding->factor.r * v;
    };
    if (textures.baseColor || textures.metallicRoughness) {  // glTF's model
        Color base = textures.baseColorFactor;
        if (textures.baseColor) {
            float v[3];
            texel(*textures.baseColor, 3, v);
            base *= textures.baseColor->factor * Color(v[0], v[1], v[2]);
        }
        float metallic = textures.metallicFactor;
        if (textures.metallicRoughness) {
            const TextureBinding& binding = *textures.metallicRoughness;
            float v[2];  // roughness (G), metallic (B) from binding.channel (1)
            texel(binding, 2, v);
            terms.shininess = shininessFromRoughness(std::clamp(
                textures.roughnessFactor * binding.factor.g * v[0], 0.0f, 1.0f));
            metallic *= binding.factor.b * v[1];
        }
        GltfSurface surface = surfaceFromMetallicRoughness(
            base, std::clamp(metallic, 0.0f, 1.0f), textures.ior, textures.specularWeight,
            textures.specularColor);
        terms.diffuse = surface.diffuse;
        terms.specular = surface.specular;
    }
    colour(textures.ambient, terms.ambient);
    colour(textures.diffuse, terms.diffuse);
    colour(textures.specular, terms.specular);
    colour(textures.emission, terms.emission);
    if (textures.occlusion) {  // glTF: occlusion = 1 + strength (texel - 1)
        float r = 1.0f;
        texel(*textures.occlusion, 1, &r);
        terms.ambient *=
            1.0f + textures.occlusionStrength * (textures.occlusion->factor.r * r - 1.0f);
    }
    number(textures.shininess, terms.shininess);
    terms.shininess = std::max(terms.shininess, 1.0f);  // n_s >= 1, as the readers check
    terms.transparency = transparencyWith(
        material, textures, [&](const TextureBinding& b, float& v) { texel(b, 1, &v); });
    return terms;
}

float texturedTransparency(const Material& material, const MaterialTextures& textures,
                           const TextureLookup& lookup, const SurfaceUv& uv) {
    return transparencyWith(material, textures, [&](const TextureBinding& b, float& v) {
        lookup.lookup(b, textureQuery(b, uv), 1, &v);
    });
}

bool shadesWithTextures(const Material& material, const Scene& scene) {
    return material.textured() && scene.materialTextures[material.textures].shades();
}

const Material& texturedMaterial(const Material& material, const Scene& scene,
                                 const TextureLookup* lookup, const SurfaceUv& uv,
                                 Material& scratch) {
    if (!lookup || !shadesWithTextures(material, scene)) return material;
    SurfaceTerms terms =
        texturedTerms(material, scene.materialTextures[material.textures], *lookup, uv);
    scratch = material;
    scratch.ambient = terms.ambient;
    scratch.diffuse = terms.diffuse;
    scratch.specular = terms.specular;
    scratch.shininess = terms.shininess;
    scratch.emission = terms.emission;
    scratch.transparency = terms.transparency;
    return scratch;
}

Vec3 mappedNormal(const MaterialTextures& textures, const TextureLookup& lookup,
                  const SurfaceUv& uv, const Vec3& normal) {
    if (!textures.normal) return normal;
    const TextureBinding& binding = *textures.normal;
    int set = setOf(binding);
    Vec3 tangent = uv.dPdu[set] - glm::dot(uv.dPdu[set], normal) * normal;
    float length = glm::length(tangent);
    if (!(length > 0.0f) || !std::isfinite(length)) return normal;
    tangent /= length;
    Vec3 bitangent = glm::cross(normal, tangent);
    if (glm::dot(bitangent, uv.dPdv[set]) < 0.0f) bitangent = -bitangent;
    float v[3];
    lookup.lookup(binding, textureQuery(binding, uv), 3, v);
    Vec3 n(textures.normalScale * (2.0f * v[0] - 1.0f),
           textures.normalScale * (2.0f * v[1] - 1.0f), 2.0f * v[2] - 1.0f);
    Vec3 mapped = n.x * tangent + n.y * bitangent + n.z * normal;
    float mappedLength = glm::length(mapped);
    return mappedLength > 0.0f && std::isfinite(mappedLength) ? mapped / mappedLength
                                                              : normal;
}

Vec3 bumpedNormal(const MaterialTextures& textures, const TextureLookup& lookup,
                  const SurfaceUv& uv, const Vec3& normal) {
    if (!textures.bump) return normal;
    const TextureBinding& binding = *textures.bump;
    int set = setOf(binding);
    const Vec3 &pu = uv.dPdu[set], &pv = uv.dPdv[set];
    auto height = [&](Vec2 offset) {
        SurfaceUv there = uv;
        there.uv[set] += offset;
        float v = 0.0f;
        lookup.lookup(binding, textureQuery(binding, there), 1, &v);
        return textures.bumpMultiplier * binding.factor.r * v;
    };
    auto step = [](float a, float b) {
        return std::max(0.5f * std::max(std::abs(a), std::abs(b)), 1e-4f);
    };
    float du = step(uv.perPixelX[set].x, uv.perPixelY[set].x);
    float dv = step(uv.perPixelX[set].y, uv.perPixelY[set].y);
    float hu = (height(Vec2(du, 0.0f)) - height(Vec2(-du, 0.0f))) / (2.0f * du);
    float hv = (height(Vec2(0.0f, dv)) - height(Vec2(0.0f, -dv))) / (2.0f * dv);
    Vec3 across = glm::cross(pu, pv);
    float area = glm::length(across);
    if (!(area > 0.0f) || !std::isfinite(area)) return normal;
    // The frame's own orientation against N (a mirrored UV layout, or N turned to the
    // viewer's side) flips the offsets with it.
    float side = glm::dot(across, normal) < 0.0f ? -1.0f : 1.0f;
    Vec3 bumped = area * normal +
                  side * (hu * glm::cross(normal, pv) + hv * glm::cross(pu, normal));
    float length = glm::length(bumped);
    return length > 0.0f && std::isfinite(length) ? bumped / length : normal;
}

Vec3 mappedNormal(const Material& material, const Scene& scene,
                  const TextureLookup* lookup, const SurfaceUv& uv, const Vec3& normal) {
    if (!lookup || !material.textured()) return normal;
    const MaterialTextures& textures = scene.materialTextures[material.textures];
    return bumpedNormal(textures, *lookup, uv,
                        mappedNormal(textures, *lookup, uv, normal));
}

bool rendersTextures(const Scene& scene, const TextureLookup* lookup) {
    return lookup && std::any_of(scene.materials.begin(), scene.materials.end(),
                                 [](const Material& m) { return m.textured(); });
}

bool cutsOut(const Material& material, const Scene& scene) {
    return material.textured() && cutsOut(scene.materialTextures[material.textures]);
}

bool cutAway(const MaterialTextures& textures, const TextureLookup& lookup,
             const TriangleMesh& mesh, const glm::uvec3& vertices, float b1, float b2) {
    if (!cutsOut(textures)) return false;
    const TextureBinding& binding = *textures.coverage;
    SurfaceUv uv;  // only the binding's set, as triangleUv has it; no footprint
    int set = setOf(binding);
    if (size_t(set) < mesh.uvSets.size() && !mesh.uvSets[size_t(set)].empty()) {
        const std::vector<Vec2>& uvs = mesh.uvSets[size_t(set)];
        uv.uv[set] = (1.0f - b1 - b2) * uvs[vertices[0]] + b1 * uvs[vertices[1]] +
                     b2 * uvs[vertices[2]];
    }
    float texel = 1.0f;
    lookup.lookup(binding, textureQuery(binding, uv), 1, &texel);
    return binding.factor.r * texel < textures.alphaCutoff;
}

SurfaceUv triangleUv(const TriangleMesh& mesh, const glm::uvec3& vertices, float b1,
                     float b2, const Vec3& dPdx, const Vec3& dPdy) {
    SurfaceUv out;
    const Vec3& p0 = mesh.positions[vertices[0]];
    Vec3 e1 = mesh.positions[vertices[1]] - p0, e2 = mesh.positions[vertices[2]] - p0;
    // The barycentric change (of b1, b2) for an offset in the plane: the dual basis of
    // the edges, through their Gram matrix.
    double a = glm::dot(e1, e1), b = glm::dot(e1, e2), c = glm::dot(e2, e2);
    double det = a * c - b * b;
    auto weights = [&](const Vec3& d) {
        if (!(det > 0.0)) return Vec2(0.0f);
        double x = glm::dot(e1, d), y = glm::dot(e2, d);
        return Vec2(float((c * x - b * y) / det), float((a * y - b * x) / det));
    };
    Vec2 wx = weights(dPdx), wy = weights(dPdy);
    float b0 = 1.0f - b1 - b2;
    int sets = std::min(int(mesh.uvSets.size()), kMaxUvSets);
    for (int k = 0; k < sets; ++k) {
        const std::vector<Vec2>& set = mesh.uvSets[size_t(k)];
        if (set.empty()) continue;
        const Vec2 &uv0 = set[vertices[0]], &uv1 = set[vertices[1]],
                   &uv2 = set[vertices[2]];
        out.uv[k] = b0 * uv0 + b1 * uv1 + b2 * uv2;
        Vec2 d1 = uv1 - uv0, d2 = uv2 - uv0;
        out.perPixelX[k] = wx.x * d1 + wx.y * d2;
        out.perPixelY[k] = wy.x * d1 + wy.y * d2;
        // dP/du, dP/dv: e1 = d1.u dP/du + d1.v dP/dv, e2 likewise, solved.
        float uvDet = d1.x * d2.y - d2.x * d1.y;
        if (uvDet != 0.0f) {
            out.dPdu[k] = (d2.y * e1 - d1.y * e2) / uvDet;
            out.dPdv[k] = (d1.x * e2 - d2.x * e1) / uvDet;
        }
    }
    return out;
}

SurfaceUv sphereSurfaceUv(const Vec3& sceneNormal, const Mat3& orientation, float radius,
                          const Vec3& dPdx, const Vec3& dPdy) {
    SurfaceUv out;
    Mat3 toObject = glm::inverse(orientation);
    Vec3 n = glm::normalize(toObject * sceneNormal);
    out.uv[0] = sphereUvOfDirection(n);
    // d(u, v) of sphereUvOfDirection for the normal's change dn = (dP - (dP.N) N) / r:
    // du = (z dx - x dz) / (2 pi (x^2 + z^2)), dv = dy / (pi sqrt(1 - y^2)).
    float around = n.x * n.x + n.z * n.z;
    auto change = [&](const Vec3& dP) {
        if (!(around > 1e-12f) || !(radius > 0.0f)) return Vec2(0.0f);
        Vec3 dn = toObject * ((dP - glm::dot(dP, sceneNormal) * sceneNormal) / radius);
        return Vec2((n.z * dn.x - n.x * dn.z) / (2.0f * kPi * around),
                    dn.y / (kPi * std::sqrt(around)));
    };
    out.perPixelX[0] = change(dPdx);
    out.perPixelY[0] = change(dPdy);
    // dP/du = 2 pi r dn/dphi, dP/dv = pi r dn/dlambda (longitude phi, latitude lambda).
    float c = std::sqrt(around);
    if (c > 1e-6f) {
        out.dPdu[0] = orientation * (2.0f * kPi * radius * Vec3(n.z, 0.0f, -n.x));
        out.dPdv[0] =
            orientation * (kPi * radius * Vec3(-n.x * n.y / c, c, -n.z * n.y / c));
    }
    return out;
}

Vec3 footprintOffset(const Vec3& spread, const Vec3& direction, float distance,
                     const Vec3& normal) {
    constexpr float kGrazing = 1e-4f;  // |N.d| below it: taken as this (a long footprint)
    float cosine = glm::dot(normal, direction);
    if (!(std::abs(cosine) >= kGrazing)) cosine = cosine < 0.0f ? -kGrazing : kGrazing;
    return distance * (spread - (glm::dot(normal, spread) / cosine) * direction);
}

PixelSpread secondarySpread(const Vec3& direction, float pixelAngle) {
    Vec3 helper = std::abs(direction.x) < 0.9f ? Vec3(1, 0, 0) : Vec3(0, 1, 0);
    Vec3 a = glm::normalize(glm::cross(direction, helper));
    Vec3 b = glm::cross(direction, a);
    return {pixelAngle * a, pixelAngle * b};
}

}  // namespace illum
