#include "engine/texture/surface_terms.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/core/vectorize.h"
#include "engine/scene/gltf_mapping.h"
#include "engine/scene/mesh.h"
#include "engine/scene/scene.h"

namespace illum {

namespace {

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

// `material` with `terms` in place of its own, written into `scratch`.
const Material& withTerms(const Material& material, const SurfaceTerms& terms,
                          Material& scratch) {
    scratch = material;
    scratch.ambient = terms.ambient;
    scratch.diffuse = terms.diffuse;
    scratch.specular = terms.specular;
    scratch.shininess = terms.shininess;
    scratch.emission = terms.emission;
    scratch.transparency = terms.transparency;
    return scratch;
}

}  // namespace

TextureQuery textureQuery(const TextureBinding& binding, const SurfaceUv& uv) {
    int set = setOf(binding);
    return queryAt(binding.uvTransform, uv.uv[set].x, uv.uv[set].y, uv.perPixelX[set].x,
                   uv.perPixelX[set].y, uv.perPixelY[set].x, uv.perPixelY[set].y);
}

void SurfaceUvLanes::clear(int sets) {
    count = sets;
    for (int k = 0; k < sets; ++k) this->sets[k] = UvSetLanes{};
}

void SurfaceUvLanes::set(int lane, const SurfaceUv& uv) {
    for (int k = 0; k < count; ++k) {
        UvSetLanes& to = sets[k];
        to.u[lane] = uv.uv[k].x, to.v[lane] = uv.uv[k].y;
        for (int c = 0; c < 2; ++c) {
            to.perPixelX[c][lane] = uv.perPixelX[k][c];
            to.perPixelY[c][lane] = uv.perPixelY[k][c];
        }
        for (int a = 0; a < 3; ++a) {
            to.dPdu[a][lane] = uv.dPdu[k][a];
            to.dPdv[a][lane] = uv.dPdv[k][a];
        }
    }
}

const UvSetLanes& SurfaceUvLanes::at(int set) const {
    static const UvSetLanes zero{};
    return set < count ? sets[set] : zero;
}

TermReads termReadsOf(const MaterialTextures& textures) {
    TermReads reads;
    auto add = [&](const std::optional<TextureBinding>& binding, int channels) -> int8_t {
        if (!binding) return -1;
        for (int r = 0; r < reads.count; ++r) {
            if (reads.channels[r] == channels &&
                readsSameTexels(*reads.bindings[r], *binding))
                return int8_t(r);
        }
        reads.bindings[reads.count] = &*binding;
        reads.channels[reads.count] = channels;
        return int8_t(reads.count++);
    };
    reads.baseColor = add(textures.baseColor, 3);
    reads.metallicRoughness = add(textures.metallicRoughness, 2);  // G, B from channel 1
    reads.ambient = add(textures.ambient, 3);
    reads.diffuse = add(textures.diffuse, 3);
    reads.specular = add(textures.specular, 3);
    reads.emission = add(textures.emission, 3);
    reads.shininess = add(textures.shininess, 1);
    reads.transparency = add(textures.transparency, 1);
    reads.occlusion = add(textures.occlusion, 1);
    if (textures.blend) reads.coverage = add(textures.coverage, 1);
    return reads;
}

namespace {

// termsFromReads' body, inlined into each instruction set's variant for a packet.
template <int Width>
ILLUM_VECTOR_BODY void termsLoop(const Material& material,
                                 const MaterialTextures& textures, const TermReads& reads,
                                 const float (*read)[4 * Width], TermsAt<Width>& terms) {
    // Through __restrict pointers, so that the loops over the points vectorize.
    auto fill = [](float(&term)[3][Width], const Color& value) {
        for (int c = 0; c < 3; ++c) {
            float* __restrict to = term[c];
            for (int l = 0; l < Width; ++l) to[l] = value[c];
        }
    };
    // The constants of the terms no read replaces.
    const bool gltf = textures.baseColor || textures.metallicRoughness;
    if (reads.ambient < 0) fill(terms.ambient, material.ambient);
    if (reads.diffuse < 0 && !gltf) fill(terms.diffuse, material.diffuse);
    if (reads.specular < 0 && !gltf) fill(terms.specular, material.specular);
    if (reads.emission < 0) fill(terms.emission, material.emission);
    for (int l = 0; l < Width; ++l) terms.shininess[l] = material.shininess;
    // A colour term: factor x the read's texel, channel by channel.
    auto colour = [&](const std::optional<TextureBinding>& binding, int r,
                      float(&term)[3][Width]) {
        if (r < 0) return;
        for (int c = 0; c < 3; ++c) {
            const float factor = binding->factor[c];
            float* __restrict to = term[c];
            const float* __restrict from = read[r] + c * Width;
            for (int l = 0; l < Width; ++l) to[l] = factor * from[l];
        }
    };
    if (gltf) {  // glTF's model
        for (int l = 0; l < Width; ++l) {
            Color base = textures.baseColorFactor;
            if (reads.baseColor >= 0) {
                const float* v = read[reads.baseColor];
                base *= textures.baseColor->factor *
                        Color(v[l], v[Width + l], v[2 * Width + l]);
            }
            float metallic = textures.metallicFactor;
            if (reads.metallicRoughness >= 0) {
                const TextureBinding& binding = *textures.metallicRoughness;
                const float* v = read[reads.metallicRoughness];  // roughness, metallic
                terms.shininess[l] = shininessFromRoughness(std::clamp(
                    textures.roughnessFactor * binding.factor.g * v[l], 0.0f, 1.0f));
                metallic *= binding.factor.b * v[Width + l];
            }
            GltfSurface surface = surfaceFromMetallicRoughness(
                base, std::clamp(metallic, 0.0f, 1.0f), textures.ior,
                textures.specularWeight, textures.specularColor);
            for (int c = 0; c < 3; ++c) {
                terms.diffuse[c][l] = surface.diffuse[c];
                terms.specular[c][l] = surface.specular[c];
            }
        }
    }
    colour(textures.ambient, reads.ambient, terms.ambient);
    colour(textures.diffuse, reads.diffuse, terms.diffuse);
    colour(textures.specular, reads.specular, terms.specular);
    colour(textures.emission, reads.emission, terms.emission);
    if (reads.occlusion >= 0) {  // glTF: occlusion = 1 + strength (texel - 1)
        const float factor = textures.occlusion->factor.r;
        for (int l = 0; l < Width; ++l) {
            const float occlusion = 1.0f + textures.occlusionStrength *
                                               (factor * read[reads.occlusion][l] - 1.0f);
            for (int c = 0; c < 3; ++c) terms.ambient[c][l] *= occlusion;
        }
    }
    if (reads.shininess >= 0) {
        const float factor = textures.shininess->factor.r;
        for (int l = 0; l < Width; ++l)
            terms.shininess[l] = factor * read[reads.shininess][l];
    }
    // n_s >= 1, as the readers check.
    for (int l = 0; l < Width; ++l)
        terms.shininess[l] = std::max(terms.shininess[l], 1.0f);
    if (!textures.transparency && !(textures.coverage && textures.blend)) {
        const float kt = std::clamp(material.transparency, 0.0f, 1.0f);  // as below
        for (int l = 0; l < Width; ++l) terms.transparency[l] = kt;
        return;
    }
    for (int l = 0; l < Width; ++l) {
        terms.transparency[l] =
            transparencyWith(material, textures, [&](const TextureBinding& b, float& v) {
                const bool term = textures.transparency && &b == &*textures.transparency;
                v = read[term ? reads.transparency : reads.coverage][l];
            });
    }
}

}  // namespace

template <int Width>
void termsFromReads(const Material& material, const MaterialTextures& textures,
                    const TermReads& reads, const float (*read)[4 * Width],
                    TermsAt<Width>& terms) {
    if constexpr (Width == 1)
        termsLoop<1>(material, textures, reads, read, terms);
    else
        vectorized<&termsLoop<Width>>(material, textures, reads, read, terms);
}

template void termsFromReads<1>(const Material&, const MaterialTextures&,
                                const TermReads&, const float (*)[4], TermsAt<1>&);
template void termsFromReads<16>(const Material&, const MaterialTextures&,
                                 const TermReads&, const float (*)[64], TermsAt<16>&);

SurfaceTerms texturedTerms(const Material& material, const MaterialTextures& textures,
                           const TextureLookup& lookup, const SurfaceUv& uv) {
    const TermReads reads = termReadsOf(textures);
    float values[TermReads::kMax][4];
    for (int r = 0; r < reads.count; ++r) {
        const TextureBinding& binding = *reads.bindings[r];
        lookup.lookup(binding, textureQuery(binding, uv), reads.channels[r], values[r]);
    }
    TermsAt<1> at;
    termsFromReads<1>(material, textures, reads, values, at);
    auto colour = [](const float(&term)[3][1]) {
        return Color(term[0][0], term[1][0], term[2][0]);
    };
    return {colour(at.ambient), colour(at.diffuse),  colour(at.specular),
            at.shininess[0],    colour(at.emission), at.transparency[0]};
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
    return withTerms(
        material,
        texturedTerms(material, scene.materialTextures[material.textures], *lookup, uv),
        scratch);
}

namespace {

// A normal map's texel v (3 channels) in the point's frame: T is dP/du made orthogonal
// to N, B = +-N x T (the sign of dP/dv); `normal` where the frame degenerates. dPdu,
// dPdv: the map's UV set's.
Vec3 normalFromTexel(const MaterialTextures& textures, const Vec3& dPdu, const Vec3& dPdv,
                     const Vec3& normal, const float* v) {
    Vec3 tangent = dPdu - glm::dot(dPdu, normal) * normal;
    float length = glm::length(tangent);
    if (!(length > 0.0f) || !std::isfinite(length)) return normal;
    tangent /= length;
    Vec3 bitangent = glm::cross(normal, tangent);
    if (glm::dot(bitangent, dPdv) < 0.0f) bitangent = -bitangent;
    Vec3 n(textures.normalScale * (2.0f * v[0] - 1.0f),
           textures.normalScale * (2.0f * v[1] - 1.0f), 2.0f * v[2] - 1.0f);
    Vec3 mapped = n.x * tangent + n.y * bitangent + n.z * normal;
    float mappedLength = glm::length(mapped);
    return mappedLength > 0.0f && std::isfinite(mappedLength) ? mapped / mappedLength
                                                              : normal;
}

// A height map's central differences: its four points (u + du, u - du, v + dv, v - dv),
// du and dv half the footprint (at least 1e-4), at (u, v) of change perPixelX and
// perPixelY per pixel in the map's UV set.
struct BumpQueries {
    TextureQuery at[4];
    float du, dv;
};

// A central difference's step along u or v: half the larger change per pixel along it,
// at least 1e-4.
inline float bumpStep(float perPixelX, float perPixelY) {
    return std::max(0.5f * std::max(std::abs(perPixelX), std::abs(perPixelY)), 1e-4f);
}

// Point k of bumpQueries, (s, t) = m (u, v, 1) at (u + du, v), (u - du, v), (u, v + dv)
// and (u, v - dv) for k = 0 to 3, rounded as glm's Mat3 x Vec3 is.
inline void bumpPoint(const Mat3& m, int k, float u, float v, float du, float dv,
                      float& s, float& t) {
    const float pu = u + (k == 0 ? du : k == 1 ? -du : 0.0f);
    const float pv = v + (k == 2 ? dv : k == 3 ? -dv : 0.0f);
    s = m[0][0] * pu + m[1][0] * pv + m[2][0] * 1.0f;
    t = m[0][1] * pu + m[1][1] * pv + m[2][1] * 1.0f;
}
__attribute__((always_inline)) inline BumpQueries bumpQueries(
    const TextureBinding& binding, const Vec2& uv, const Vec2& perPixelX,
    const Vec2& perPixelY) {
    BumpQueries q;
    q.du = bumpStep(perPixelX.x, perPixelY.x);
    q.dv = bumpStep(perPixelX.y, perPixelY.y);
    // The query at (u, v) moved by each offset: the same footprint at every point.
    const TextureQuery centre = queryAt(binding.uvTransform, uv.x, uv.y, perPixelX.x,
                                        perPixelX.y, perPixelY.x, perPixelY.y);
    for (int k = 0; k < 4; ++k) {
        q.at[k] = centre;
        bumpPoint(binding.uvTransform, k, uv.x, uv.y, q.du, q.dv, q.at[k].s, q.at[k].t);
    }
    return q;
}

// bumpQueries at every lane of `set`, in one loop: point k of lane l at points[k], its
// steps at du[l], dv[l].
ILLUM_VECTOR_BODY void bumpQueryLoop(const TextureBinding& binding, const UvSetLanes& set,
                                     QueryLanes (&points)[4], float* du, float* dv) {
    const Mat3 m = binding.uvTransform;
    for (int l = 0; l < 16; ++l) {  // bumpQueries, field by field
        const float u = set.u[l], v = set.v[l];
        const float dudx = set.perPixelX[0][l], dvdx = set.perPixelX[1][l];
        const float dudy = set.perPixelY[0][l], dvdy = set.perPixelY[1][l];
        const float stepU = bumpStep(dudx, dudy), stepV = bumpStep(dvdx, dvdy);
        const TextureQuery centre = queryAt(m, u, v, dudx, dvdx, dudy, dvdy);
        for (int k = 0; k < 4; ++k) {
            bumpPoint(m, k, u, v, stepU, stepV, points[k].s[l], points[k].t[l]);
            points[k].dsdx[l] = centre.dsdx, points[k].dtdx[l] = centre.dtdx;
            points[k].dsdy[l] = centre.dsdy, points[k].dtdy[l] = centre.dtdy;
        }
        du[l] = stepU, dv[l] = stepV;
    }
}

// Blinn's bumped normal for the height's slopes hu = dh/du, hv = dh/dv on a surface of
// dP/du = pu, dP/dv = pv; `normal` where the frame or the result degenerates. Without a
// branch, so that a packet's lanes run it as one vector loop (bumpLanes).
inline Vec3 blinnNormal(const Vec3& normal, const Vec3& pu, const Vec3& pv, float hu,
                        float hv) {
    constexpr float kInfinity = std::numeric_limits<float>::infinity();
    Vec3 across = glm::cross(pu, pv);
    float area = glm::length(across);
    // The frame's own orientation against N (a mirrored UV layout, or N turned to the
    // viewer's side) flips the offsets with it.
    float side = glm::dot(across, normal) < 0.0f ? -1.0f : 1.0f;
    Vec3 bumped = area * normal +
                  side * (hu * glm::cross(normal, pv) + hv * glm::cross(pu, normal));
    float length = glm::length(bumped);
    bool kept = area > 0.0f && area < kInfinity && length > 0.0f && length < kInfinity;
    return kept ? bumped / length : normal;
}

// The slope of the height over bumpQueries' central differences: texels a and b at
// +-step.
inline float heightSlope(float scale, float a, float b, float step) {
    return (scale * a - scale * b) / (2.0f * step);
}

// Blinn's bumped normal from the four texels at bumpQueries' points; pu, pv: dP/du and
// dP/dv in the map's UV set.
Vec3 bumpFromTexels(const MaterialTextures& textures, const Vec3& pu, const Vec3& pv,
                    const Vec3& normal, const BumpQueries& q, const float* texels) {
    const float scale = textures.bumpMultiplier * textures.bump->factor.r;
    return blinnNormal(normal, pu, pv, heightSlope(scale, texels[0], texels[1], q.du),
                       heightSlope(scale, texels[2], texels[3], q.dv));
}

// bumpFromTexels at every lane (texels[k][lane], steps du[lane] and dv[lane]), into the
// normals of the lanes of `lanes`; the others are kept.
ILLUM_VECTOR_BODY void bumpLanes(float scale, const float (&texels)[4][16],
                                 const float* du, const float* dv, const UvSetLanes& set,
                                 const int* lanes, float* normalX, float* normalY,
                                 float* normalZ) {
    for (int l = 0; l < 16; ++l) {
        const Vec3 normal(normalX[l], normalY[l], normalZ[l]);
        const Vec3 pu(set.dPdu[0][l], set.dPdu[1][l], set.dPdu[2][l]);
        const Vec3 pv(set.dPdv[0][l], set.dPdv[1][l], set.dPdv[2][l]);
        const Vec3 bumped = blinnNormal(
            normal, pu, pv, heightSlope(scale, texels[0][l], texels[1][l], du[l]),
            heightSlope(scale, texels[2][l], texels[3][l], dv[l]));
        const bool in = lanes[l] != 0;
        normalX[l] = in ? bumped.x : normal.x;
        normalY[l] = in ? bumped.y : normal.y;
        normalZ[l] = in ? bumped.z : normal.z;
    }
}

// Lane l of a packet's UV set: dP/du and dP/dv.
Vec3 dPduOf(const UvSetLanes& set, int l) {
    return Vec3(set.dPdu[0][l], set.dPdu[1][l], set.dPdu[2][l]);
}
Vec3 dPdvOf(const UvSetLanes& set, int l) {
    return Vec3(set.dPdv[0][l], set.dPdv[1][l], set.dPdv[2][l]);
}

// Every lane's query under transform m (queryAt), in one vector loop.
ILLUM_VECTOR_BODY void queryLoop(const Mat3& m, const UvSetLanes& set,
                                 QueryLanes& queries) {
    for (int l = 0; l < 16; ++l) {
        queries.set(
            l, queryAt(m, set.u[l], set.v[l], set.perPixelX[0][l], set.perPixelX[1][l],
                       set.perPixelY[0][l], set.perPixelY[1][l]));
    }
}

}  // namespace

Vec3 mappedNormal(const MaterialTextures& textures, const TextureLookup& lookup,
                  const SurfaceUv& uv, const Vec3& normal) {
    if (!textures.normal) return normal;
    const TextureBinding& binding = *textures.normal;
    float v[3];
    lookup.lookup(binding, textureQuery(binding, uv), 3, v);
    const int set = setOf(binding);
    return normalFromTexel(textures, uv.dPdu[set], uv.dPdv[set], normal, v);
}

Vec3 bumpedNormal(const MaterialTextures& textures, const TextureLookup& lookup,
                  const SurfaceUv& uv, const Vec3& normal) {
    if (!textures.bump) return normal;
    const int set = setOf(*textures.bump);
    const BumpQueries q =
        bumpQueries(*textures.bump, uv.uv[set], uv.perPixelX[set], uv.perPixelY[set]);
    float texels[4];
    for (int k = 0; k < 4; ++k) lookup.lookup(*textures.bump, q.at[k], 1, &texels[k]);
    return bumpFromTexels(textures, uv.dPdu[set], uv.dPdv[set], normal, q, texels);
}

namespace {

// texturedLanes' body: the queries, terms and normals of its lanes in one variant, the
// lookups called from it.
ILLUM_VECTOR_BODY void texturedLanesLoop(
    const Material& material, const MaterialTextures& textures, const TermReads& reads,
    const TextureLookup& lookup, const SurfaceUvLanes& uv, uint16_t lanes,
    TermsAt<16>& terms, float* normalX, float* normalY, float* normalZ) {
    constexpr int kLanes = 16;
    QueryLanes queries;
    auto forLanes = [&](auto&& body) {
        for (int lane = 0; lane < kLanes; ++lane)
            if (lanes >> lane & 1) body(lane);
    };
    // Each read once for every lane: read[r][channel x 16 + lane] (0 where inactive).
    alignas(64) float read[TermReads::kMax][4 * kLanes];
    for (int r = 0; r < reads.count; ++r) {
        const TextureBinding& binding = *reads.bindings[r];
        std::fill(read[r], read[r] + reads.channels[r] * kLanes, 0.0f);
        queryLoop(binding.uvTransform, uv.at(setOf(binding)), queries);
        lookup.lookup16(binding, queries, lanes, reads.channels[r], read[r]);
    }
    termsLoop<kLanes>(material, textures, reads, read, terms);
    auto normalAt = [&](int lane) {
        return Vec3(normalX[lane], normalY[lane], normalZ[lane]);
    };
    auto setNormal = [&](int lane, const Vec3& n) {
        normalX[lane] = n.x, normalY[lane] = n.y, normalZ[lane] = n.z;
    };
    // The shading normal: the normal map's, then the bump map's (mappedNormal's order).
    if (textures.normal) {
        const TextureBinding& binding = *textures.normal;
        const UvSetLanes& set = uv.at(setOf(binding));
        alignas(64) float texels[3 * kLanes];
        queryLoop(binding.uvTransform, set, queries);
        lookup.lookup16(binding, queries, lanes, 3, texels);
        forLanes([&](int lane) {
            const float v[3] = {texels[lane], texels[kLanes + lane],
                                texels[2 * kLanes + lane]};
            setNormal(lane, normalFromTexel(textures, dPduOf(set, lane),
                                            dPdvOf(set, lane), normalAt(lane), v));
        });
    }
    if (textures.bump) {
        const TextureBinding& binding = *textures.bump;
        const UvSetLanes& set = uv.at(setOf(binding));
        QueryLanes points[4];  // the four points of every lane (inactive lanes' too)
        alignas(64) float du[kLanes], dv[kLanes];
        bumpQueryLoop(binding, set, points, du, dv);
        alignas(64) float texels[4][kLanes] = {};
        for (int k = 0; k < 4; ++k)
            lookup.lookup16(binding, points[k], lanes, 1, texels[k]);
        alignas(64) int in[kLanes];  // the mask as ints: the loop vectorizes
        for (int lane = 0; lane < kLanes; ++lane) in[lane] = lanes >> lane & 1;
        bumpLanes(textures.bumpMultiplier * binding.factor.r, texels, du, dv, set, in,
                  normalX, normalY, normalZ);
    }
}

}  // namespace

void texturedLanes(const Material& material, const MaterialTextures& textures,
                   const TermReads& reads, const TextureLookup& lookup,
                   const SurfaceUvLanes& uv, uint16_t lanes, TermsAt<16>& terms,
                   float* normalX, float* normalY, float* normalZ) {
    vectorized<&texturedLanesLoop>(material, textures, reads, lookup, uv, lanes, terms,
                                   normalX, normalY, normalZ);
}

std::vector<LaneTexturePlan> laneTexturePlans(const Scene& scene,
                                              const TextureLookup* lookup,
                                              TextureFilter filter) {
    std::vector<LaneTexturePlan> plans;
    if (!lookup) return plans;
    for (const Material& material : scene.materials) {
        LaneTexturePlan& plan = plans.emplace_back();
        plan.shades = shadesWithTextures(material, scene);
        if (!plan.shades) continue;
        const MaterialTextures& textures = scene.materialTextures[material.textures];
        plan.reads = termReadsOf(textures);
        auto filters = [&](const std::optional<TextureBinding>& binding) {
            if (!binding) return false;
            TextureFilter f = binding->filter.value_or(filter);
            return f == TextureFilter::Trilinear || f == TextureFilter::Anisotropic;
        };
        plan.footprints = textures.bump.has_value() || filters(textures.normal);
        for (int r = 0; r < plan.reads.count; ++r) {
            const TextureBinding& binding = *plan.reads.bindings[r];
            plan.footprints |= filters(binding);
        }
    }
    return plans;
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
    Vec2 wx, wy;
    barycentricChange(e1, e2, dPdx, dPdy, wx, wy);
    int sets = std::min(int(mesh.uvSets.size()), kMaxUvSets);
    for (int k = 0; k < sets; ++k) {
        const std::vector<Vec2>& set = mesh.uvSets[size_t(k)];
        if (set.empty()) continue;
        uvSetAt(set[vertices[0]], set[vertices[1]], set[vertices[2]], b1, b2, e1, e2, wx,
                wy, out.uv[k], out.perPixelX[k], out.perPixelY[k], out.dPdu[k],
                out.dPdv[k]);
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

PixelSpread secondarySpread(const Vec3& direction, float pixelAngle) {
    Vec3 helper = std::abs(direction.x) < 0.9f ? Vec3(1, 0, 0) : Vec3(0, 1, 0);
    Vec3 a = glm::normalize(glm::cross(direction, helper));
    Vec3 b = glm::cross(direction, a);
    return {pixelAngle * a, pixelAngle * b};
}

}  // namespace illum
