#pragma once
// Textured terms at a surface point (issue 31), in one place for every surface method of
// both renderers: flat at the centroid, Gouraud at the vertices, fast Phong and Phong at
// the point, and the transmission path's K_t. Each bound term is factor x texel at
// (s, t) = uvTransform (u, v, 1); glTF's metallic-roughness model goes through
// gltf_mapping.h. Untextured materials never come here.

#include <cmath>
#include <cstdint>
#include <vector>

#include "engine/math/types.h"
#include "engine/scene/material.h"
#include "engine/scene/texture.h"
#include "engine/texture/texture_lookup.h"

namespace illum {

struct Scene;
struct TriangleMesh;

// UV sets a surface point carries; a binding's uvSet beyond them reads set 0.
inline constexpr int kMaxUvSets = 4;

// A point's coordinates (u, v) in each of its mesh's UV sets and their change per pixel
// along the image's x and y (its footprint; all zero: the texel under (u, v) alone).
// With each set's tangent frame, the surface's dP/du and dP/dv (normal maps' T and B).
struct SurfaceUv {
    Vec2 uv[kMaxUvSets]{};
    Vec2 perPixelX[kMaxUvSets]{}, perPixelY[kMaxUvSets]{};
    Vec3 dPdu[kMaxUvSets]{}, dPdv[kMaxUvSets]{};
};

// A packet's coordinates in one UV set, SurfaceUv's fields at 16 lanes (lane l at [l]):
// u, v, their change per pixel along x and y ([0] u, [1] v), dP/du and dP/dv (axis a
// at [a]).
struct alignas(64) UvSetLanes {
    float u[16], v[16];
    float perPixelX[2][16], perPixelY[2][16];
    float dPdu[3][16], dPdv[3][16];
};

// A packet's UV sets: sets [0, count) are written at every lane, the others read as 0
// (as a SurfaceUv's sets past its mesh's).
struct SurfaceUvLanes {
    UvSetLanes sets[kMaxUvSets];
    int count = 0;
    // Sets [0, count) zero at every lane.
    void clear(int count);
    // Lane `lane`'s sets [0, count) from one point's.
    void set(int lane, const SurfaceUv& uv);
    // Set `set`, or a set of zeros past count.
    const UvSetLanes& at(int set) const;
};

// The terms a texture can replace.
struct SurfaceTerms {
    Color ambient, diffuse, specular;  // k_a, k_d, k_s
    float shininess;                   // n_s
    Color emission;                    // I_emiss
    float transparency;                // K_t
};

// The binding's query at (u, v) with its change per pixel along x and y: (s, t) =
// uvTransform (u, v, 1), its derivatives by the transform's linear part (glm:
// m[column][row]). Inline: a packet's lanes compute it in one loop.
inline TextureQuery queryAt(const Mat3& m, float u, float v, float dudx, float dvdx,
                            float dudy, float dvdy) {
    return {m[0][0] * u + m[1][0] * v + m[2][0], m[0][1] * u + m[1][1] * v + m[2][1],
            m[0][0] * dudx + m[1][0] * dvdx,     m[0][1] * dudx + m[1][1] * dvdx,
            m[0][0] * dudy + m[1][0] * dvdy,     m[0][1] * dudy + m[1][1] * dvdy};
}

// The binding's query at `uv`, in the binding's UV set (queryAt).
TextureQuery textureQuery(const TextureBinding& binding, const SurfaceUv& uv);

// The texel reads a material's textured terms take, each once (terms that read the
// same texels of one image, as MTL's map_Ka and map_Kd often do, share it), in a fixed
// order, and which read each term takes (-1: none).
struct TermReads {
    static constexpr int kMax = 10;
    const TextureBinding* bindings[kMax]{};
    int channels[kMax]{};
    int count = 0;
    int8_t baseColor = -1, metallicRoughness = -1, ambient = -1, diffuse = -1,
           specular = -1, emission = -1, shininess = -1, transparency = -1,
           occlusion = -1,
           coverage = -1;  // coverage: glTF BLEND's, read as opacity
};
TermReads termReadsOf(const MaterialTextures& textures);

// SurfaceTerms at `Width` points at once, point l at [l] (colours: channel c at [c]).
template <int Width>
struct TermsAt {
    float ambient[3][Width], diffuse[3][Width], specular[3][Width];
    float shininess[Width];
    float emission[3][Width];
    float transparency[Width];
};

// The terms from each read's values at `Width` points (read[r][c * Width + l]: read r's
// channel c at point l), every point computed alike: Width 1 for one point, 16 for a
// packet's lanes.
template <int Width>
void termsFromReads(const Material& material, const MaterialTextures& textures,
                    const TermReads& reads, const float (*read)[4 * Width],
                    TermsAt<Width>& terms);

// How a packet's lanes read a material's textures, decided once per render.
struct LaneTexturePlan {
    bool shades = false;      // shadesWithTextures
    bool footprints = false;  // a read's filter uses the footprint, or a bump map's step
    TermReads reads;
};

// Each material's plan, by material id, for lookups under `filter`
// (render.textureFilter); empty without a lookup.
std::vector<LaneTexturePlan> laneTexturePlans(const Scene& scene,
                                              const TextureLookup* lookup,
                                              TextureFilter filter);

// The material's terms at the point: each bound one factor x texel (colour terms read 3
// channels from binding.channel, n_s and K_t one), glTF's base colour and
// metallic-roughness through surfaceFromMetallicRoughness and shininessFromRoughness,
// its occlusion onto k_a and its BLEND alpha into K_t (texturedTransparency); unbound
// terms are the material's constants.
SurfaceTerms texturedTerms(const Material& material, const MaterialTextures& textures,
                           const TextureLookup& lookup, const SurfaceUv& uv);

// K_t alone at the point, as texturedTerms gives it: the K_t term, and for glTF BLEND
// max(it, 1 - coverage). Shadow rays read it at their crossings (with no footprint), the
// raster path's flat and Gouraud fragments at theirs.
float texturedTransparency(const Material& material, const MaterialTextures& textures,
                           const TextureLookup& lookup, const SurfaceUv& uv);

// Whether `material`'s textures change how a point is shaded: textured, and not only
// with a coverage (a cut-out alone shades with its constants).
bool shadesWithTextures(const Material& material, const Scene& scene);

// `material` with its textured terms at `uv`, written into `scratch` (one per thread,
// reused: assigning keeps its name's buffer). Returns `material` itself unless
// shadesWithTextures and the render has a lookup: untextured materials cost a test.
const Material& texturedMaterial(const Material& material, const Scene& scene,
                                 const TextureLookup* lookup, const SurfaceUv& uv,
                                 Material& scratch);

// A packet's lanes at once (bit l of `lanes`: lane l), all of one material whose
// textures shade, read as `reads` says: each lane's texturedTerms at [l] of `terms`, and
// its shading normal (normalX/Y/Z[l], in: the interpolated one) as mappedNormal gives
// it, the same values; each read looked up for every lane by one lookup16. Lanes outside
// `lanes` keep their normals, and their terms are not to be read.
void texturedLanes(const Material& material, const MaterialTextures& textures,
                   const TermReads& reads, const TextureLookup& lookup,
                   const SurfaceUvLanes& uv, uint16_t lanes, TermsAt<16>& terms,
                   float* normalX, float* normalY, float* normalZ);

// A tangent-space normal map (MaterialTextures::normal) at the point: the texel's
// n = 2 texel - 1, its x and y scaled by normalScale, in the frame T (dP/du made
// orthogonal to N), B = +-N x T (the sign of dP/dv), N; `normal` itself where the
// material has none or the frame degenerates. `normal`: unit, the shading normal.
Vec3 mappedNormal(const MaterialTextures& textures, const TextureLookup& lookup,
                  const SurfaceUv& uv, const Vec3& normal);

// A height map (MaterialTextures::bump: h = bumpMultiplier x texel) at the point, as
// Blinn's bump mapping: N' ~ |P_u x P_v| N + h_u (N x P_v) + h_v (P_u x N), with P_u, P_v
// the surface's dP/du, dP/dv and h_u, h_v central differences over half the point's
// footprint (at least 1e-4 in u and v); `normal` where there is none.
Vec3 bumpedNormal(const MaterialTextures& textures, const TextureLookup& lookup,
                  const SurfaceUv& uv, const Vec3& normal);

// The shading normal from a material: its normal map's, then its bump map's; `normal`
// unless it is textured with either and the render has a lookup.
Vec3 mappedNormal(const Material& material, const Scene& scene,
                  const TextureLookup* lookup, const SurfaceUv& uv, const Vec3& normal);

// Cut-outs (glTF alpha MASK, MTL map_d): a material whose coverage is bound and not
// read as opacity (glTF BLEND) hides its surface from every ray, and from the raster
// path's z-buffer, wherever coverage = factor x texel < alphaCutoff.
inline bool cutsOut(const MaterialTextures& textures) {
    return textures.coverage.has_value() && !textures.blend;
}
bool cutsOut(const Material& material, const Scene& scene);

// Whether the surface is cut away at barycentrics (b1, b2) of `mesh`'s triangle
// `vertices` (as triangleUv interpolates the binding's UV set). The coverage is read
// with no footprint (the finest level, under render.textureFilter), so that every ray
// and the raster path decide alike. False unless cutsOut(textures).
bool cutAway(const MaterialTextures& textures, const TextureLookup& lookup,
             const TriangleMesh& mesh, const glm::uvec3& vertices, float b1, float b2);

// Whether the render reads any texture: a lookup, and a textured material.
bool rendersTextures(const Scene& scene, const TextureLookup* lookup);

// The change of barycentrics (b1, b2) for in-plane offsets dPdx and dPdy of a point on
// a triangle of edges e1, e2: the edges' dual basis, through their Gram matrix in double
// (a sliver's determinant cancels), divided once (0 for a degenerate triangle). Inline,
// as uvSetAt: triangleUv and the packet's vectorized lanes compute them alike.
inline void barycentricChange(const Vec3& e1, const Vec3& e2, const Vec3& dPdx,
                              const Vec3& dPdy, Vec2& wx, Vec2& wy) {
    double a = glm::dot(e1, e1), b = glm::dot(e1, e2), c = glm::dot(e2, e2);
    double det = a * c - b * b;
    const double inverse = 1.0 / (det > 0.0 ? det : 1.0);
    auto weights = [&](const Vec3& d) {
        double x = glm::dot(e1, d), y = glm::dot(e2, d);
        return det > 0.0 ? Vec2(float((c * x - b * y) * inverse),
                                float((a * y - b * x) * inverse))
                         : Vec2(0.0f);
    };
    wx = weights(dPdx);
    wy = weights(dPdy);
}

// One UV set at barycentrics (b1, b2) of corners with UVs uv0, uv1, uv2 and edges e1,
// e2: (u, v), its change per pixel for barycentric changes wx, wy, and dP/du, dP/dv
// (e1 = d1.u dP/du + d1.v dP/dv, e2 likewise, solved; 0 where the UVs are degenerate).
inline void uvSetAt(const Vec2& uv0, const Vec2& uv1, const Vec2& uv2, float b1, float b2,
                    const Vec3& e1, const Vec3& e2, const Vec2& wx, const Vec2& wy,
                    Vec2& uv, Vec2& perPixelX, Vec2& perPixelY, Vec3& dPdu, Vec3& dPdv) {
    float b0 = 1.0f - b1 - b2;
    uv = b0 * uv0 + b1 * uv1 + b2 * uv2;
    Vec2 d1 = uv1 - uv0, d2 = uv2 - uv0;
    perPixelX = wx.x * d1 + wx.y * d2;
    perPixelY = wy.x * d1 + wy.y * d2;
    float uvDet = d1.x * d2.y - d2.x * d1.y;
    bool solvable = uvDet != 0.0f;
    float divisor = solvable ? uvDet : 1.0f;
    dPdu = solvable ? (d2.y * e1 - d1.y * e2) / divisor : Vec3(0.0f);
    dPdv = solvable ? (d1.x * e2 - d2.x * e1) / divisor : Vec3(0.0f);
}

// A triangle's UV Jacobian: the (u, v) of corner c of `mesh`'s triangle `vertices` in
// every set, at barycentrics (b1, b2), with the change of (u, v) for the in-plane
// offsets dPdx, dPdy of the point (the footprint) through the triangle's edges.
// Sets the mesh lacks stay 0.
SurfaceUv triangleUv(const TriangleMesh& mesh, const glm::uvec3& vertices, float b1,
                     float b2, const Vec3& dPdx = Vec3(0.0f),
                     const Vec3& dPdy = Vec3(0.0f));

// An analytic sphere's (u, v) (mesh.h's sphereUvOfDirection) at unit object-space normal
// `n`, with its change for the offsets dPdx, dPdy on a sphere of radius `radius` whose
// object space is turned by `orientation` (AnalyticSphere::orientation): set 0 only.
SurfaceUv sphereSurfaceUv(const Vec3& sceneNormal, const Mat3& orientation, float radius,
                          const Vec3& dPdx = Vec3(0.0f), const Vec3& dPdy = Vec3(0.0f));

// Footprints. A ray of unit direction d hitting a surface of normal N at distance
// `distance` moves its hit point, per pixel along x, by
//   distance (spread - (N.spread) / (N.d) d),
// `spread` being the change of direction per pixel: for primary rays the exact ray
// differential (Igehy 1999) of a pinhole camera, spread = (d.filmForward) filmRight;
// for mirror and refraction rays the cone rule (secondaryFootprint).
inline Vec3 footprintOffset(const Vec3& spread, const Vec3& direction, float distance,
                            const Vec3& normal) {
    constexpr float kGrazing = 1e-4f;  // |N.d| below it: taken as this (a long footprint)
    float cosine = glm::dot(normal, direction);
    if (!(std::abs(cosine) >= kGrazing)) cosine = cosine < 0.0f ? -kGrazing : kGrazing;
    return distance * (spread - (glm::dot(normal, spread) / cosine) * direction);
}

// A primary ray's spreads per pixel in x and y, for film vectors right and down and the
// camera's forward axis scaled so that filmOrigin . filmForward = 1.
struct PixelSpread {
    Vec3 x{0.0f}, y{0.0f};
};
inline PixelSpread primarySpread(const Vec3& direction, const Vec3& filmForward,
                                 const Vec3& filmRight, const Vec3& filmDown) {
    float scale = glm::dot(direction, filmForward);
    return {scale * filmRight, scale * filmDown};
}

// What one sample of a pixel's columns x rows grid (render.spp) filters over: its own
// cell, 1 / columns of the pixel across and 1 / rows down, so that the pixel's samples
// together cover the pixel once (more samples, finer footprints; Igehy 1999 scales the
// differentials alike). The film vectors per pixel become per cell; 1 x 1: unchanged.
struct SampleFilm {
    Vec3 right, down;
};
inline SampleFilm sampleFilm(const Vec3& filmRight, const Vec3& filmDown, int columns,
                             int rows) {
    return {filmRight / float(columns), filmDown / float(rows)};
}

// The cone rule for secondary rays (mirror, refraction, straight on): the ray is given
// the pixel's spread angle `pixelAngle` (|filmRight| at the film's centre) around its
// own direction, isotropic, and its hit is taken at the whole path's length from the eye
// (footprintOffset's distance): the footprint grows with the distance travelled, as a
// flat mirror's ray differentials do exactly. Curved mirrors and lenses, which widen or
// narrow a real pencil, are not followed.
PixelSpread secondarySpread(const Vec3& direction, float pixelAngle);

}  // namespace illum
