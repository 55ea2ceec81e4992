#pragma once
// Triangle meshes in scene space (object transforms are applied at load) and the
// built-in primitives. Analytic spheres stay analytic for the ray-cast path. Scene space
// is world space shifted so that Scene::worldOrigin (the camera eye) is at (0, 0, 0).

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "engine/math/types.h"
#include "engine/scene/material.h"
#include "engine/scene/texture.h"

namespace illum {

struct TriangleMesh {
    std::string name;                   // for messages and statistics
    std::vector<Vec3> positions;        // scene space (relative to Scene::worldOrigin)
    std::vector<Vec3> normals;          // unit, one per position (computed if missing)
    std::vector<glm::uvec3> triangles;  // indices into positions/normals
    std::vector<uint32_t> materialIds;  // one per triangle, into Scene::materials
    // Texture coordinates (u, v), v up the image: set k is empty or one per position
    // (OBJ's vt is set 0, glTF's TEXCOORD_k set k; built-in primitives get canonical
    // ones, docs/scene-format.md, Textures). Empty when no material of the mesh is
    // textured.
    std::vector<std::vector<Vec2>> uvSets;
    // The scene file's "thin" for this object: a transparent surface that blends and
    // tints but is no medium (docs/scene-format.md, Thin sheets). Unset: decided per
    // triangle by its material's "thin", else by closedSurfaces().
    std::optional<bool> thin{};
    // The linear part of the object's transform: turns its materials' optic axes
    // (Material::opticAxis) from object space into scene space.
    Mat3 orientation{1.0f};

    size_t triangleCount() const { return triangles.size(); }
    // What its arrays hold in memory.
    size_t bytes() const {
        return positions.capacity() * sizeof(Vec3) + normals.capacity() * sizeof(Vec3) +
               triangles.capacity() * sizeof(glm::uvec3) +
               materialIds.capacity() * sizeof(uint32_t) + uvBytes();
    }
    size_t uvBytes() const {
        size_t bytes = 0;
        for (const std::vector<Vec2>& set : uvSets)
            bytes += set.capacity() * sizeof(Vec2);
        return bytes;
    }
};

struct AnalyticSphere {
    std::string name;
    Vec3 center{0.0f};  // scene space (relative to Scene::worldOrigin)
    float radius = 1.0f;
    uint32_t materialId = 0;
    std::optional<bool> thin{};  // as TriangleMesh::thin; unset: closed, a medium
    Mat3 orientation{1.0f};      // as TriangleMesh::orientation
};

// Per triangle, 1 where the triangle's surface is closed: the triangles joined to it
// through shared edges (vertices matched by position, so split normals do not open a
// mesh) use every edge exactly twice, once in each direction (consistent winding). A
// closed surface has an inside and can be a medium; an open one (a quad, a window, a
// mesh with holes) is a thin sheet, and so is a surface that encloses no volume (a
// sheet modelled with two sides, back to back).
std::vector<uint8_t> closedSurfaces(const TriangleMesh& mesh);

// Whether light may pass through `material` somewhere: a constant K_t > 0, or a
// texture giving K_t at each point (MaterialTextures::transmits; `textures` is
// Scene::materialTextures). Such a material takes the renderers' transparent path.
bool mayTransmit(const Material& material, const std::vector<MaterialTextures>& textures);

// Per triangle, 1 where it may transmit (mayTransmit) and is a thin sheet: by the mesh's
// "thin", else its material's, else by closedSurfaces() (computed only when needed).
// Empty when the mesh has no such triangle.
std::vector<uint8_t> thinSheetTriangles(
    const TriangleMesh& mesh, const std::vector<Material>& materials,
    const std::vector<MaterialTextures>& materialTextures = {});
// The same for an analytic sphere, which is closed: thin only when told.
bool isThinSheet(const AnalyticSphere& sphere, const std::vector<Material>& materials);

// A birefringent material's optic axis in scene space, on an object turned by
// `orientation`: unit, (0, 1, 0) where the transform collapses it.
Vec3 sceneOpticAxis(const Material& material, const Mat3& orientation);

// A sphere's canonical texture coordinates (docs/scene-format.md, Textures) at unit
// direction `d` from its centre, in object space: longitude and latitude, u = 1 -
// phi / 2 pi with phi = atan2(d.z, d.x) in [0, 2 pi) (the seam on +x, u increasing
// eastward seen from outside), v = 1 - theta / pi with theta = acos(d.y) (1 at the north
// pole +y, 0 at the south pole, 0.5 on the equator).
Vec2 sphereUvOfDirection(Vec3 d);
// The same at scene-space `point` on an analytic sphere, turned back by its orientation.
Vec2 sphereUv(const AnalyticSphere& sphere, Vec3 point);

// Builders for the built-in primitives, in object space (the caller transforms). With
// `withUvs` each gets its canonical texture coordinates as uvSets[0]
// (docs/scene-format.md, Textures); without, no uvSets and the very mesh built before
// textures. A UV sphere: `segments` around the axis, segments / 2 rings, smooth vertex
// normals. With UVs its seam column is doubled (u 1 and 0) and each pole is one vertex
// per segment, at the segment's middle u.
TriangleMesh tessellateSphere(Vec3 center, float radius, int segments,
                              uint32_t materialId, bool withUvs = false);
// A unit square in the xz-plane, normal +y, centered at the origin, side `size`.
// UVs: u = x / size.x + 1/2, v = 1/2 - z / size.y (seen from above, +x right, -z up).
TriangleMesh makeQuad(Vec2 size, uint32_t materialId, bool withUvs = false);
// An axis-aligned box centered at the origin with the given full extents; flat faces.
// UVs: the whole image on each face, seen from outside upright: up +y on the four sides,
// -z on the top, +z on the bottom (right = up x the outward normal).
TriangleMesh makeBox(Vec3 size, uint32_t materialId, bool withUvs = false);
// makeQuad's rectangle cut into divisions.x * divisions.y cells (along x, along z), each
// with its own 4 vertices and 2 triangles. Cell (i, k) counts from the -x, -z corner and
// uses materialA when i + k is even, else materialB. UVs: the quad's, over the whole
// board.
TriangleMesh makeCheckerboard(Vec2 size, glm::ivec2 divisions, uint32_t materialA,
                              uint32_t materialB, bool withUvs = false);

// Replaces the normals by area-weighted vertex normals of the triangles; a vertex used by
// only degenerate triangles gets (0, 0, 1).
void computeVertexNormals(TriangleMesh& mesh);

}  // namespace illum
