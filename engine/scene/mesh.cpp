#include "engine/scene/mesh.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>
#include <unordered_map>

namespace illum {
namespace {

// Triangles (a, b, c) are wound counter-clockwise seen from outside:
// cross(b - a, c - a) points along the outward normal.
void addTriangle(TriangleMesh& mesh, uint32_t a, uint32_t b, uint32_t c,
                 uint32_t materialId) {
    mesh.triangles.emplace_back(a, b, c);
    mesh.materialIds.push_back(materialId);
}

uint32_t addVertex(TriangleMesh& mesh, Vec3 position, Vec3 normal) {
    mesh.positions.push_back(position);
    mesh.normals.push_back(normal);
    return uint32_t(mesh.positions.size() - 1);
}

// Unit direction at polar angle theta from +y and azimuth phi; d/dphi x d/dtheta is
// outward, so "east" then "south" is counter-clockwise seen from outside.
Vec3 sphereDirection(float theta, float phi) {
    return {std::sin(theta) * std::cos(phi), std::cos(theta),
            std::sin(theta) * std::sin(phi)};
}

// One face of a box: corners center +- u +- v with u x v along the outward normal. With
// UVs, the whole image upright seen from outside (mesh.h): up +y, or -z / +z on a face
// looking up / down; right = up x normal.
void addBoxFace(TriangleMesh& mesh, Vec3 center, Vec3 u, Vec3 v, uint32_t materialId,
                bool withUvs) {
    Vec3 normal = glm::normalize(glm::cross(u, v));
    uint32_t first = uint32_t(mesh.positions.size());
    for (Vec3 corner : {-u - v, u - v, u + v, -u + v}) {
        addVertex(mesh, center + corner, normal);
        if (!withUvs) continue;
        Vec3 up =
            std::abs(normal.y) > 0.5f ? Vec3(0, 0, normal.y > 0 ? -1 : 1) : Vec3(0, 1, 0);
        Vec3 right = glm::cross(up, normal);
        auto along = [&](Vec3 axis) {
            float half = std::abs(glm::dot(u, axis)) + std::abs(glm::dot(v, axis));
            return glm::dot(corner, axis) / (2.0f * half) + 0.5f;
        };
        mesh.uvSets[0].push_back(Vec2(along(right), along(up)));
    }
    addTriangle(mesh, first, first + 1, first + 2, materialId);
    addTriangle(mesh, first, first + 2, first + 3, materialId);
}

// A mesh to be built with (one, empty) or without UV sets.
TriangleMesh namedMesh(const char* name, bool withUvs) {
    TriangleMesh mesh;
    mesh.name = name;
    if (withUvs) mesh.uvSets.resize(1);
    return mesh;
}

}  // namespace

Vec2 sphereUvOfDirection(Vec3 d) {
    constexpr double kPiDouble = 3.14159265358979323846;
    double phi = std::atan2(double(d.z), double(d.x));
    if (phi < 0.0) phi += 2.0 * kPiDouble;
    double theta = std::acos(std::clamp(double(d.y), -1.0, 1.0));
    return Vec2(float(1.0 - phi / (2.0 * kPiDouble)), float(1.0 - theta / kPiDouble));
}

Vec2 sphereUv(const AnalyticSphere& sphere, Vec3 point) {
    glm::dvec3 d = glm::inverse(glm::dmat3(sphere.orientation)) *
                   (glm::dvec3(point) - glm::dvec3(sphere.center));
    double length = glm::length(d);
    return sphereUvOfDirection(length > 0.0 ? Vec3(d / length) : Vec3(0, 1, 0));
}

// A UV sphere with one vertex at each pole (no degenerate triangles, no NaN normals) and
// `rings - 1` rings of `segments` vertices between them. With UVs, a ring has a vertex
// more (the seam's u 0 beside its u 1) and a pole one per segment.
TriangleMesh tessellateSphere(Vec3 center, float radius, int segments,
                              uint32_t materialId, bool withUvs) {
    segments = std::max(segments, 3);
    const int rings = std::max(segments / 2, 2);
    const uint32_t around = uint32_t(segments);
    const uint32_t perRing = withUvs ? around + 1 : around;
    TriangleMesh mesh = namedMesh("sphere", withUvs);
    auto addPole = [&](float y, float v) {
        uint32_t first = uint32_t(mesh.positions.size());
        for (uint32_t s = 0; s < (withUvs ? around : 1); ++s) {
            addVertex(mesh, center + Vec3(0, y * radius, 0), Vec3(0, y, 0));
            if (withUvs)
                mesh.uvSets[0].push_back(
                    Vec2(1.0f - (float(s) + 0.5f) / float(around), v));
        }
        return first;
    };
    const uint32_t north = addPole(1.0f, 1.0f);  // index 0
    const uint32_t firstRing = uint32_t(mesh.positions.size());
    for (int ring = 1; ring < rings; ++ring) {
        float theta = kPi * float(ring) / float(rings);
        for (uint32_t s = 0; s < perRing; ++s) {
            Vec3 direction =
                sphereDirection(theta, 2.0f * kPi * float(s % around) / float(segments));
            addVertex(mesh, center + radius * direction, direction);
            if (withUvs) {
                mesh.uvSets[0].push_back(Vec2(1.0f - float(s) / float(around),
                                              1.0f - float(ring) / float(rings)));
            }
        }
    }
    const uint32_t south = addPole(-1.0f, 0.0f);
    auto ringVertex = [&](int ring, uint32_t s) {
        return firstRing + uint32_t(ring - 1) * perRing + (withUvs ? s : s % around);
    };
    auto pole = [&](uint32_t first, uint32_t s) { return withUvs ? first + s : first; };
    for (uint32_t s = 0; s < around; ++s) {
        addTriangle(mesh, pole(north, s), ringVertex(1, s + 1), ringVertex(1, s),
                    materialId);
        for (int ring = 1; ring + 1 < rings; ++ring) {
            uint32_t upper = ringVertex(ring, s), upperEast = ringVertex(ring, s + 1);
            uint32_t lower = ringVertex(ring + 1, s),
                     lowerEast = ringVertex(ring + 1, s + 1);
            addTriangle(mesh, upper, upperEast, lower, materialId);
            addTriangle(mesh, upperEast, lowerEast, lower, materialId);
        }
        addTriangle(mesh, pole(south, s), ringVertex(rings - 1, s),
                    ringVertex(rings - 1, s + 1), materialId);
    }
    return mesh;
}

TriangleMesh makeQuad(Vec2 size, uint32_t materialId, bool withUvs) {
    TriangleMesh mesh = namedMesh("quad", withUvs);
    // u = +z, v = +x: u x v = +y.
    addBoxFace(mesh, Vec3(0.0f), Vec3(0, 0, 0.5f * size.y), Vec3(0.5f * size.x, 0, 0),
               materialId, withUvs);
    return mesh;
}

TriangleMesh makeBox(Vec3 size, uint32_t materialId, bool withUvs) {
    TriangleMesh mesh = namedMesh("box", withUvs);
    const Vec3 half = 0.5f * size;
    const Vec3 x(half.x, 0, 0), y(0, half.y, 0), z(0, 0, half.z);
    addBoxFace(mesh, x, y, z, materialId, withUvs);   // +x: y x z = +x
    addBoxFace(mesh, -x, z, y, materialId, withUvs);  // -x: z x y = -x
    addBoxFace(mesh, y, z, x, materialId, withUvs);   // +y: z x x = +y
    addBoxFace(mesh, -y, x, z, materialId, withUvs);  // -y: x x z = -y
    addBoxFace(mesh, z, x, y, materialId, withUvs);   // +z: x x y = +z
    addBoxFace(mesh, -z, y, x, materialId, withUvs);  // -z: y x x = -z
    return mesh;
}

TriangleMesh makeCheckerboard(Vec2 size, glm::ivec2 divisions, uint32_t materialA,
                              uint32_t materialB, bool withUvs) {
    TriangleMesh mesh = namedMesh("checkerboard", withUvs);
    const int nx = std::max(divisions.x, 1), nz = std::max(divisions.y, 1);
    // Cell edge j of n; neighbours compute their shared edge identically, so no cracks.
    auto edge = [](float side, int j, int n) {
        return float(double(side) * (double(j) / double(n) - 0.5));
    };
    const Vec3 up(0, 1, 0);
    const size_t cells = size_t(nx) * size_t(nz);
    mesh.positions.reserve(4 * cells);
    mesh.normals.reserve(4 * cells);
    mesh.triangles.reserve(2 * cells);
    mesh.materialIds.reserve(2 * cells);
    if (withUvs) mesh.uvSets[0].reserve(4 * cells);
    for (int k = 0; k < nz; ++k) {
        const float z0 = edge(size.y, k, nz), z1 = edge(size.y, k + 1, nz);
        for (int i = 0; i < nx; ++i) {
            const float x0 = edge(size.x, i, nx), x1 = edge(size.x, i + 1, nx);
            const uint32_t material = (i + k) % 2 == 0 ? materialA : materialB;
            // (x0, z0) -> (x0, z1) -> (x1, z1): counter-clockwise seen from +y.
            uint32_t first = addVertex(mesh, Vec3(x0, 0, z0), up);
            addVertex(mesh, Vec3(x0, 0, z1), up);
            addVertex(mesh, Vec3(x1, 0, z1), up);
            addVertex(mesh, Vec3(x1, 0, z0), up);
            addTriangle(mesh, first, first + 1, first + 2, material);
            addTriangle(mesh, first, first + 2, first + 3, material);
            if (!withUvs) continue;
            // The quad's u = x / size.x + 1/2, v = 1/2 - z / size.y, from the cell's
            // edges.
            const float u0 = float(i) / float(nx), u1 = float(i + 1) / float(nx);
            const float v0 = 1.0f - float(k) / float(nz),
                        v1 = 1.0f - float(k + 1) / float(nz);
            for (Vec2 uv : {Vec2(u0, v0), Vec2(u0, v1), Vec2(u1, v1), Vec2(u1, v0)})
                mesh.uvSets[0].push_back(uv);
        }
    }
    return mesh;
}

void computeVertexNormals(TriangleMesh& mesh) {
    std::vector<glm::dvec3> sums(mesh.positions.size(), glm::dvec3(0.0));
    for (const glm::uvec3& triangle : mesh.triangles) {
        glm::dvec3 a(mesh.positions[triangle.x]);
        glm::dvec3 b(mesh.positions[triangle.y]);
        glm::dvec3 c(mesh.positions[triangle.z]);
        glm::dvec3 areaWeighted = glm::cross(b - a, c - a);  // length = 2 * area
        for (int corner = 0; corner < 3; ++corner) sums[triangle[corner]] += areaWeighted;
    }
    mesh.normals.resize(mesh.positions.size());
    for (size_t i = 0; i < sums.size(); ++i) {
        double length = glm::length(sums[i]);
        bool usable = std::isfinite(length) && length > 0.0;
        mesh.normals[i] = usable ? Vec3(sums[i] / length) : Vec3(0, 0, 1);
    }
}

namespace {

// Vertex indices with one index per distinct position (-0 and +0 alike).
std::vector<uint32_t> weldByPosition(const TriangleMesh& mesh) {
    struct Hash {
        size_t operator()(const glm::uvec3& k) const {
            return size_t(k.x) * 0x9E3779B97F4A7C15ull ^
                   size_t(k.y) * 0xC2B2AE3D27D4EB4Full ^
                   size_t(k.z) * 0x165667B19E3779F9ull;
        }
    };
    std::unordered_map<glm::uvec3, uint32_t, Hash> ids;
    ids.reserve(mesh.positions.size());
    std::vector<uint32_t> welded(mesh.positions.size());
    for (size_t i = 0; i < mesh.positions.size(); ++i) {
        Vec3 p = mesh.positions[i] + Vec3(0.0f);  // -0 becomes +0
        glm::uvec3 bits;
        std::memcpy(&bits, &p, sizeof bits);
        welded[i] = ids.emplace(bits, uint32_t(ids.size())).first->second;
    }
    return welded;
}

uint32_t findRoot(std::vector<uint32_t>& parent, uint32_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
}

}  // namespace

std::vector<uint8_t> closedSurfaces(const TriangleMesh& mesh) {
    std::vector<uint32_t> welded = weldByPosition(mesh);
    struct Edge {
        uint64_t key;  // lower vertex << 32 | higher vertex
        bool forward;  // lower -> higher in the triangle's winding
        uint32_t triangle;
    };
    std::vector<Edge> edges;
    edges.reserve(mesh.triangles.size() * 3);
    for (uint32_t t = 0; t < mesh.triangles.size(); ++t) {
        const glm::uvec3& tri = mesh.triangles[t];
        uint32_t v[3] = {welded[tri[0]], welded[tri[1]], welded[tri[2]]};
        if (v[0] == v[1] || v[1] == v[2] || v[2] == v[0]) continue;  // degenerate
        for (int k = 0; k < 3; ++k) {
            uint32_t a = v[k], b = v[(k + 1) % 3];
            edges.push_back({uint64_t(std::min(a, b)) << 32 | std::max(a, b), a < b, t});
        }
    }
    std::sort(edges.begin(), edges.end(), [](const Edge& x, const Edge& y) {
        return x.key != y.key ? x.key < y.key : x.triangle < y.triangle;
    });
    std::vector<uint32_t> parent(mesh.triangles.size());
    std::iota(parent.begin(), parent.end(), 0u);
    std::vector<uint8_t> open(mesh.triangles.size(), 0);
    for (size_t first = 0; first < edges.size();) {
        size_t last = first;
        while (last < edges.size() && edges[last].key == edges[first].key) ++last;
        // Closed and consistently wound here: two uses, one each way.
        bool manifold =
            last - first == 2 && edges[first].forward != edges[first + 1].forward;
        for (size_t i = first; i < last; ++i) {
            if (!manifold) open[edges[i].triangle] = 1;
            parent[findRoot(parent, edges[i].triangle)] =
                findRoot(parent, edges[first].triangle);
        }
        first = last;
    }
    // A closed surface must enclose a volume: a sheet modelled with two sides is closed
    // edge by edge but has no inside. Volume and area per surface, in double.
    std::vector<double> volume(mesh.triangles.size(), 0.0),
        area(mesh.triangles.size(), 0.0);
    for (uint32_t t = 0; t < mesh.triangles.size(); ++t) {
        const glm::uvec3& tri = mesh.triangles[t];
        uint32_t root = findRoot(parent, t);
        glm::dvec3 o(
            mesh.positions[mesh.triangles[root][0]]);  // near: little cancellation
        glm::dvec3 a = glm::dvec3(mesh.positions[tri[0]]) - o,
                   b = glm::dvec3(mesh.positions[tri[1]]) - o,
                   c = glm::dvec3(mesh.positions[tri[2]]) - o;
        volume[root] += glm::dot(a, glm::cross(b, c)) / 6.0;
        area[root] += 0.5 * glm::length(glm::cross(b - a, c - a));
    }
    std::vector<uint8_t> openComponent(mesh.triangles.size(), 0);
    for (uint32_t t = 0; t < open.size(); ++t) {
        uint32_t root = findRoot(parent, t);
        // A sphere encloses 0.094 A^1.5; a flat sheet nothing but rounding.
        if (open[t] || std::abs(volume[root]) <= 1e-9 * std::pow(area[root], 1.5)) {
            openComponent[root] = 1;
        }
    }
    std::vector<uint8_t> closed(mesh.triangles.size());
    for (uint32_t t = 0; t < closed.size(); ++t)
        closed[t] = !openComponent[findRoot(parent, t)];
    return closed;
}

bool mayTransmit(const Material& material,
                 const std::vector<MaterialTextures>& textures) {
    return material.transparency > 0.0f ||
           (material.textured() && material.textures < textures.size() &&
            textures[material.textures].transmits());
}

std::vector<uint8_t> thinSheetTriangles(
    const TriangleMesh& mesh, const std::vector<Material>& materials,
    const std::vector<MaterialTextures>& materialTextures) {
    auto transparent = [&](uint32_t materialId) {
        return mayTransmit(materials[materialId], materialTextures);
    };
    if (std::none_of(mesh.materialIds.begin(), mesh.materialIds.end(), transparent)) {
        return {};
    }
    std::vector<uint8_t> closed;  // computed only where no override decides
    std::vector<uint8_t> thin(mesh.triangles.size(), 0);
    for (size_t t = 0; t < thin.size(); ++t) {
        uint32_t materialId = mesh.materialIds[t];
        if (!transparent(materialId)) continue;
        std::optional<bool> told = mesh.thin ? mesh.thin : materials[materialId].thin;
        if (!told) {
            if (closed.empty()) closed = closedSurfaces(mesh);
            told = !closed[t];
        }
        thin[t] = *told ? 1 : 0;
    }
    return thin;
}

bool isThinSheet(const AnalyticSphere& sphere, const std::vector<Material>& materials) {
    const Material& material = materials[sphere.materialId];
    return material.transparency > 0.0f &&
           sphere.thin.value_or(material.thin.value_or(false));
}

Vec3 sceneOpticAxis(const Material& material, const Mat3& orientation) {
    glm::dvec3 axis = glm::dmat3(orientation) * glm::dvec3(material.opticAxis);
    double length = glm::length(axis);
    if (!(length > 0.0) || !std::isfinite(length)) return {0.0f, 1.0f, 0.0f};
    return Vec3(axis / length);
}

}  // namespace illum
