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
    Vec3 st = binding.uvTransform * Vec3(uv.uv[set], 1.0f);
    Vec2 x = transformed(binding.uvTransform, uv.perPixelX[set]);
    Vec2 y = transformed(binding.uvTransform, uv.perPixelY[set]);
    return TextureQuery{st.x, st.y, x.x, x.y, y.x, y.y};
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

SurfaceTerms termsFromReads(const Material& material, const MaterialTextures& textures,
                            const TermReads& reads, const float (*values)[4]) {
    SurfaceTerms terms{material.ambient,   material.diffuse,  material.specular,
                       material.shininess, material.emission, material.transparency};
    auto colour = [&](const std::optional<TextureBinding>& binding, int read,
                      Color& term) {
        if (read < 0) return;
        const float* v = values[read];
        term = binding->factor * Color(v[0], v[1], v[2]);
    };
    auto number = [&](const std::optional<TextureBinding>& binding, int read,
                      float& term) {
        if (read >= 0) term = binding->factor.r * values[read][0];
    };
    if (textures.baseColor || textures.metallicRoughness) {  // glTF's model
        Color base = textures.baseColorFactor;
        if (reads.baseColor >= 0) {
            const float* v = values[reads.baseColor];
            base *= textures.baseColor->factor * Color(v[0], v[1], v[2]);
        }
        float metallic = textures.metallicFactor;
        if (reads.metallicRoughness >= 0) {
            const TextureBinding& binding = *textures.metallicRoughness;
            const float* v = values[reads.metallicRoughness];  // roughness, metallic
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
    colour(textures.ambient, reads.ambient, terms.ambient);
    colour(textures.diffuse, reads.diffuse, terms.diffuse);
    colour(textures.specular, reads.specular, terms.specular);
    colour(textures.emission, reads.emission, terms.emission);
    if (reads.occlusion >= 0) {  // glTF: occlusion = 1 + strength (texel - 1)
        const float r = values[reads.occlusion][0];
        terms.ambient *=
            1.0f + textures.occlusionStrength * (textures.occlusion->factor.r * r - 1.0f);
    }
    number(textures.shininess, reads.shininess, terms.shininess);
    terms.shininess = std::max(terms.shininess, 1.0f);  // n_s >= 1, as the readers check
    terms.transparency =
        transparencyWith(material, textures, [&](const TextureBinding& b, float& v) {
            const bool term = textures.transparency && &b == &*textures.transparency;
            v = values[term ? reads.transparency : reads.coverage][0];
        });
    return terms;
}

SurfaceTerms texturedTerms(const Material& material, const MaterialTextures& textures,
                           const TextureLookup& lookup, const SurfaceUv& uv) {
    const TermReads reads = termReadsOf(textures);
    float values[TermReads::kMax][4];
    for (int r = 0; r < reads.count; ++r) {
        const TextureBinding& binding = *reads.bindings[r];
        lookup.lookup(binding, textureQuery(binding, uv), reads.channels[r], values[r]);
    }
    return termsFromReads(material, textures, reads, values);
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
// to N, B = +-N x T (the sign of dP/dv); `normal` where the frame degenerates.
Vec3 normalFromTexel(const MaterialTextures& textures, const SurfaceUv& uv,
                     const Vec3& normal, const float* v) {
    int set = setOf(*textures.normal);
    Vec3 tangent = uv.dPdu[set] - glm::dot(uv.dPdu[set], normal) * normal;
    float length = glm::length(tangent);
    if (!(length > 0.0f) || !std::isfinite(length)) return normal;
    tangent /= length;
    Vec3 bitangent = glm::cross(normal, tangent);
    if (glm::dot(bitangent, uv.dPdv[set]) < 0.0f) bitangent = -bitangent;
    Vec3 n(textures.normalScale * (2.0f * v[0] - 1.0f),
           textures.normalScale * (2.0f * v[1] - 1.0f), 2.0f * v[2] - 1.0f);
    Vec3 mapped = n.x * tangent + n.y * bitangent + n.z * normal;
    float mappedLength = glm::length(mapped);
    return mappedLength > 0.0f && std::isfinite(mappedLength) ? mapped / mappedLength
                                                              : normal;
}

// A height map's central differences: its four points (u + du, u - du, v + dv, v - dv),
// du and dv half the footprint (at least 1e-4).
struct BumpQueries {
    TextureQuery at[4];
    float du, dv;
};
BumpQueries bumpQueries(const TextureBinding& binding, const SurfaceUv& uv) {
    int set = setOf(binding);
    auto step = [](float a, float b) {
        return std::max(0.5f * std::max(std::abs(a), std::abs(b)), 1e-4f);
    };
    BumpQueries q;
    q.du = step(uv.perPixelX[set].x, uv.perPixelY[set].x);
    q.dv = step(uv.perPixelX[set].y, uv.perPixelY[set].y);
    // textureQuery at (u, v) moved by each offset: the same footprint at every point.
    const TextureQuery centre = textureQuery(binding, uv);
    const Vec2 offsets[4] = {Vec2(q.du, 0.0f), Vec2(-q.du, 0.0f), Vec2(0.0f, q.dv),
                             Vec2(0.0f, -q.dv)};
    for (int k = 0; k < 4; ++k) {
        Vec3 st = binding.uvTransform * Vec3(uv.uv[set] + offsets[k], 1.0f);
        q.at[k] = centre;
        q.at[k].s = st.x;
        q.at[k].t = st.y;
    }
    return q;
}

// Blinn's bumped normal from the four texels at bumpQueries' points.
Vec3 bumpFromTexels(const MaterialTextures& textures, const SurfaceUv& uv,
                    const Vec3& normal, const BumpQueries& q, const float* texels) {
    const TextureBinding& binding = *textures.bump;
    int set = setOf(binding);
    const Vec3 &pu = uv.dPdu[set], &pv = uv.dPdv[set];
    float h[4];
    for (int k = 0; k < 4; ++k)
        h[k] = textures.bumpMultiplier * binding.factor.r * texels[k];
    float hu = (h[0] - h[1]) / (2.0f * q.du);
    float hv = (h[2] - h[3]) / (2.0f * q.dv);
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

}  // namespace

Vec3 mappedNormal(const MaterialTextures& textures, const TextureLookup& lookup,
                  const SurfaceUv& uv, const Vec3& normal) {
    if (!textures.normal) return normal;
    const TextureBinding& binding = *textures.normal;
    float v[3];
    lookup.lookup(binding, textureQuery(binding, uv), 3, v);
    return normalFromTexel(textures, uv, normal, v);
}

Vec3 bumpedNormal(const MaterialTextures& textures, const TextureLookup& lookup,
                  const SurfaceUv& uv, const Vec3& normal) {
    if (!textures.bump) return normal;
    const BumpQueries q = bumpQueries(*textures.bump, uv);
    float texels[4];
    for (int k = 0; k < 4; ++k) lookup.lookup(*textures.bump, q.at[k], 1, &texels[k]);
    return bumpFromTexels(textures, uv, normal, q, texels);
}

void texturedLanes(const Material& material, const MaterialTextures& textures,
                   const TextureLookup& lookup, const SurfaceUv* uv, uint16_t lanes,
                   SurfaceTerms* terms, Vec3* normals) {
    constexpr int kLanes = 16;
    TextureQuery queries[kLanes];
    auto forLanes = [&](auto&& body) {
        for (int lane = 0; lane < kLanes; ++lane)
            if (lanes >> lane & 1) body(lane);
    };
    // Each read once for every lane: values [channel x 16 + lane].
    const TermReads reads = termReadsOf(textures);
    float read[TermReads::kMax][4 * kLanes];
    for (int r = 0; r < reads.count; ++r) {
        const TextureBinding& binding = *reads.bindings[r];
        forLanes([&](int lane) { queries[lane] = textureQuery(binding, uv[lane]); });
        lookup.lookup16(binding, queries, lanes, reads.channels[r], read[r]);
    }
    forLanes([&](int lane) {
        float values[TermReads::kMax][4];
        for (int r = 0; r < reads.count; ++r)
            for (int c = 0; c < reads.channels[r]; ++c)
                values[r][c] = read[r][c * kLanes + lane];
        terms[lane] = termsFromReads(material, textures, reads, values);
    });
    // The shading normal: the normal map's, then the bump map's (mappedNormal's order).
    if (textures.normal) {
        const TextureBinding& binding = *textures.normal;
        float texels[3 * kLanes];
        forLanes([&](int lane) { queries[lane] = textureQuery(binding, uv[lane]); });
        lookup.lookup16(binding, queries, lanes, 3, texels);
        forLanes([&](int lane) {
            const float v[3] = {texels[lane], texels[kLanes + lane],
                                texels[2 * kLanes + lane]};
            normals[lane] = normalFromTexel(textures, uv[lane], normals[lane], v);
        });
    }
    if (textures.bump) {
        BumpQueries bump[kLanes];
        forLanes([&](int lane) { bump[lane] = bumpQueries(*textures.bump, uv[lane]); });
        float texels[4][kLanes];
        for (int k = 0; k < 4; ++k) {
            forLanes([&](int lane) { queries[lane] = bump[lane].at[k]; });
            lookup.lookup16(*textures.bump, queries, lanes, 1, texels[k]);
        }
        forLanes([&](int lane) {
            const float v[4] = {texels[0][lane], texels[1][lane], texels[2][lane],
                                texels[3][lane]};
            normals[lane] =
                bumpFromTexels(textures, uv[lane], normals[lane], bump[lane], v);
        });
    }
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
