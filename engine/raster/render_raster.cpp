#include "engine/raster/render_raster.h"

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>

#include "engine/core/error.h"
#include "engine/core/threads.h"
#include "engine/render/sampling.h"
#include "engine/render/tiles.h"
#include "engine/shading/fog.h"
#include "engine/shading/lights.h"
#include "engine/shading/phong.h"
#include "engine/shading/surface_methods.h"
#include "engine/texture/surface_terms.h"

namespace illum {

namespace {

constexpr double kNearFraction = 1e-5;  // near plane: this fraction of the scene's radius
constexpr float kInfinity = std::numeric_limits<float>::infinity();

// A triangle of the scene: mesh triangles, then the tessellated analytic spheres.
struct TriangleRef {
    const TriangleMesh* mesh;
    uint32_t index;                          // in mesh->triangles
    ShadingMode shading;                     // the scene's method; Phong for the spheres
    const AnalyticSphere* sphere = nullptr;  // the analytic sphere it tessellates
};

// A triangle ready to scan: its part in front of the near plane as 0-2 triangles.
struct PreparedTriangle {
    int parts = 0;
    ScanVertex corners[2][3];
    Vec3 weights[2][3];  // each part corner's barycentric weights on the source corners
    const Material* material = nullptr;
    // Textured: its source triangle (UVs) or analytic sphere (sphereUv); its corners
    // carry the barycentrics b1, b2 after the method's values.
    const TriangleRef* textured = nullptr;
    bool cutout = false;  // textured with a cut-out (surface_terms.h's cutsOut)
    ShadingMode shading = ShadingMode::Phong;
    Vec3 faceNormal{0.0f};  // unit, on the eye's side
    bool leaving = false;   // the winding normal points away from the eye
    Color flat{0.0f};       // flat shading's one intensity
    float centroidDistance = 0.0f;
    int rowBegin = 0, rowEnd = 0;  // the pixel rows it may cover
};

// Everything a band reads.
struct RasterContext {
    const Scene& scene;
    const FilmProjection& projection;
    LightingEnvironment lighting;
    Interpolation interpolation;
    int width, height;
    SampleGrid grid;  // each pixel's samples
    size_t stride;    // floats per corner in cornerAttributes
    std::vector<PreparedTriangle> triangles;
    std::vector<float> cornerAttributes;  // [triangle][corner][stride]
    std::vector<std::vector<uint32_t>> opaqueBins, transparentBins;  // per band
    const TextureLookup* textures = nullptr;  // set when some material is textured
    Vec3 filmRight{0.0f}, filmDown{0.0f};     // per sample cell (sampleFilm)
    uint32_t meshTriangles = 0;               // ids below this are mesh triangles
    uint32_t sphereTriangles = 1;             // triangles per tessellated analytic sphere

    // RenderResult::primitiveIds numbering: mesh triangles as they are, analytic sphere
    // k (whatever its triangle) meshTriangles + k, as the ray-cast path reports it.
    uint32_t publicId(uint32_t id) const {
        if (id == kNoPrimitive || id < meshTriangles) return id;
        return meshTriangles + (id - meshTriangles) / sphereTriangles;
    }
    // Fast Phong's light vectors per corner: every light's, as checkRasterScene refuses
    // lights with a shape (lightVectorCount).
    size_t lightVectors = lighting.lightVectorCount();
};

// Lecture 07 §IX: what each method computes once per face or per vertex
// (shading/surface_methods.h), before clipping; the clipper and the scan converter
// interpolate it.
// Texture coordinates, with their footprint, at barycentrics (b1, b2) of the textured
// triangle, at depth w on the primary ray of film direction `direction` (unnormalized):
// the point moves by footprintOffset(filmRight, direction, w, N) per pixel, the analytic
// derivative of the perspective-correct interpolation.
SurfaceUv rasterUv(const RasterContext& context, const PreparedTriangle& t, float b1,
                   float b2, const Vec3& direction, float w) {
    const TriangleRef& ref = *t.textured;
    Vec3 dPdx = footprintOffset(context.filmRight, direction, w, t.faceNormal);
    Vec3 dPdy = footprintOffset(context.filmDown, direction, w, t.faceNormal);
    if (ref.sphere) {
        Vec3 position = context.scene.camera.eye + w * direction;
        Vec3 normal = normalizeOr(position - ref.sphere->center, t.faceNormal);
        return sphereSurfaceUv(normal, ref.sphere->orientation, ref.sphere->radius, dPdx,
                               dPdy);
    }
    return triangleUv(*ref.mesh, ref.mesh->triangles[ref.index], b1, b2, dPdx, dPdy);
}

// The textured material's terms at barycentrics (b1, b2) of the point p.
const Material& texturedAt(const RasterContext& context, const PreparedTriangle& t,
                           float b1, float b2, const Vec3& p, Material& scratch) {
    Homogeneous h = context.projection.project(p);
    bool inFront = h.w > 0.0;  // else no footprint (a clipped corner)
    Vec3 direction = (p - context.scene.camera.eye) / float(inFront ? h.w : 1.0);
    if (!inFront) h.w = 0.0;
    return texturedMaterial(*t.material, context.scene, context.textures,
                            rasterUv(context, t, b1, b2, direction, float(h.w)), scratch);
}

void shadeCorners(const RasterContext& context, const Vec3 (&p)[3], const Vec3 (&n)[3],
                  PreparedTriangle& t, float* attributes) {
    TriangleCorners triangle{
        {p[0], p[1], p[2]}, {n[0], n[1], n[2]}, t.faceNormal, t.material};
    if (t.textured) {  // flat's terms at the centroid, Gouraud's at the vertices
        thread_local Material atCentroid, atCorner[3];
        if (t.shading == ShadingMode::Flat) {
            triangle.material = &texturedAt(context, t, 1.0f / 3.0f, 1.0f / 3.0f,
                                            (p[0] + p[1] + p[2]) / 3.0f, atCentroid);
        } else if (t.shading == ShadingMode::Gouraud) {
            for (int c = 0; c < 3; ++c) {
                triangle.cornerMaterial[c] =
                    &texturedAt(context, t, c == 1 ? 1.0f : 0.0f, c == 2 ? 1.0f : 0.0f,
                                p[c], atCorner[c]);
            }
        }
        size_t count = cornerValueCount(t.shading, context.lightVectors);
        for (int c = 0; c < 3; ++c) {
            attributes[size_t(c) * context.stride + count] = c == 1 ? 1.0f : 0.0f;
            attributes[size_t(c) * context.stride + count + 1] = c == 2 ? 1.0f : 0.0f;
        }
    }
    t.flat = illum::shadeCorners(t.shading, triangle, context.lighting,
                                 context.scene.camera.eye, attributes, context.stride);
}

// Clips and projects the triangle; the film rows it may cover.
void projectTriangle(const RasterContext& context, const Vec3 (&p)[3], double nearDepth,
                     PreparedTriangle& t) {
    Homogeneous projected[3];
    for (int c = 0; c < 3; ++c) projected[c] = context.projection.project(p[c]);
    ClipVertex polygon[4];
    int count = clipToNearPlane(projected, p, nearDepth, polygon);
    if (count < 3) return;
    t.parts = count - 2;
    double top = std::numeric_limits<double>::infinity(), bottom = -top;
    double left = top, right = bottom;
    for (int part = 0; part < t.parts; ++part) {
        int fan[3] = {0, part + 1, part + 2};  // (0, 1, 2) and (0, 2, 3)
        for (int c = 0; c < 3; ++c) {
            const ClipVertex& v = polygon[fan[c]];
            ScanVertex& s = t.corners[part][c];
            s = ScanVertex{v.position.xw / v.position.w, v.position.yw / v.position.w,
                           1.0 / v.position.w};
            t.weights[part][c] = Vec3(v.weights);
            top = std::min(top, s.y);
            bottom = std::max(bottom, s.y);
            left = std::min(left, s.x);
            right = std::max(right, s.x);
        }
    }
    if (!(right >= 0.0 && left <= double(context.width))) return;  // beside the film
    t.rowBegin = int(std::clamp(std::floor(top), 0.0, double(context.height)));
    t.rowEnd = int(std::clamp(std::floor(bottom) + 1.0, 0.0, double(context.height)));
}

void prepareTriangle(RasterContext& context, const TriangleRef& ref, size_t id,
                     double nearDepth) {
    const TriangleMesh& mesh = *ref.mesh;
    const glm::uvec3& corners = mesh.triangles[ref.index];
    Vec3 p[3], n[3];
    for (int c = 0; c < 3; ++c) {
        p[c] = mesh.positions[corners[c]];
        n[c] = mesh.normals[corners[c]];
    }
    PreparedTriangle& t = context.triangles[id];
    t.material = &context.scene.materials[mesh.materialIds[ref.index]];
    if (context.textures && t.material->textured()) t.textured = &ref;
    t.cutout = t.textured && !ref.sphere && cutsOut(*t.material, context.scene);
    t.shading = ref.shading;
    const Vec3& eye = context.scene.camera.eye;
    Vec3 centroid = (p[0] + p[1] + p[2]) / 3.0f;
    Vec3 winding = normalizeOr(glm::cross(p[1] - p[0], p[2] - p[0]), Vec3(0, 0, 1));
    t.leaving = glm::dot(winding, centroid - eye) > 0.0f;
    t.faceNormal = t.leaving ? -winding : winding;
    t.centroidDistance = glm::length(centroid - eye);
    projectTriangle(context, p, nearDepth, t);
    if (t.rowBegin < t.rowEnd) {
        shadeCorners(context, p, n, t,
                     context.cornerAttributes.data() + id * 3 * context.stride);
    }
}

double sceneRadius(const Scene& scene) {
    double radius = 0.0;
    glm::dvec3 eye(scene.camera.eye);
    for (const TriangleMesh& mesh : scene.meshes) {
        for (const Vec3& p : mesh.positions) {
            radius = std::max(radius, glm::length(glm::dvec3(p) - eye));
        }
    }
    for (const AnalyticSphere& sphere : scene.spheres) {
        radius = std::max(radius,
                          glm::length(glm::dvec3(sphere.center) - eye) + sphere.radius);
    }
    return radius;
}

// Bins per band: opaque triangles by id, transparent ones back to front.
void binTriangles(RasterContext& context) {
    int bands = (context.height + kTileSize - 1) / kTileSize;
    context.opaqueBins.assign(size_t(bands), {});
    context.transparentBins.assign(size_t(bands), {});
    std::vector<uint32_t> transparent;
    auto addTo = [&](std::vector<std::vector<uint32_t>>& bins, uint32_t id) {
        const PreparedTriangle& t = context.triangles[id];
        if (t.rowBegin >= t.rowEnd) return;
        int last = (t.rowEnd - 1) / kTileSize;
        for (int band = t.rowBegin / kTileSize; band <= last; ++band) {
            bins[size_t(band)].push_back(id);
        }
    };
    for (uint32_t id = 0; id < context.triangles.size(); ++id) {
        const Material& material = *context.triangles[id].material;
        if (mayTransmit(material, context.scene.materialTextures)) {
            transparent.push_back(id);
        } else {
            addTo(context.opaqueBins, id);
        }
    }
    std::sort(transparent.begin(), transparent.end(), [&](uint32_t a, uint32_t b) {
        float da = context.triangles[a].centroidDistance;
        float db = context.triangles[b].centroidDistance;
        return da != db ? da > db : a < b;
    });
    for (uint32_t id : transparent) addTo(context.transparentBins, id);
}

// Lecture 07 §VI over a stretch of air of length d (infinite: a ray that hits nothing).
Color fogSegment(const Fog& fog, const Color& intensity, float distance) {
    if (!fog.enabled()) return intensity;
    if (std::isinf(distance)) return fog.background ? fog.color : intensity;
    return applyFog(intensity, fogFactor(fog.density, distance), fog.color);
}

// One band of kTileSize pixel rows: its own sample buffers, all triangles that overlap
// it.
class BandRenderer {
  public:
    BandRenderer(const RasterContext& context, int band)
        : context_(context),
          band_(band),
          grid_(context.grid),
          sampleWidth_(context.width * context.grid.columns),
          pixelRow0_(band * kTileSize),
          pixelRow1_(std::min(pixelRow0_ + kTileSize, context.height)),
          interpolated_(
              std::max(cornerValueCount(ShadingMode::FastPhong, context.lightVectors),
                       cornerValueCount(ShadingMode::Phong, 0))) {}

    void render(RenderResult& result, std::atomic<uint64_t>& nonFinite) {
        int rows = (pixelRow1_ - pixelRow0_) * grid_.rows;
        size_t samples = size_t(rows) * size_t(sampleWidth_);
        depth_.assign(samples, kInfinity);
        ids_.assign(samples, kNoPrimitive);
        const auto& opaque = context_.opaqueBins[size_t(band_)];
        const auto& transparent = context_.transparentBins[size_t(band_)];
        visibility(opaque, grid_, depth_, ids_);
        color_.assign(samples, context_.scene.background);
        distance_.assign(samples, kInfinity);
        for (uint32_t id : opaque) shadeOpaque(id);
        for (uint32_t id : transparent) blendTransparent(id);
        resolve(result, nonFinite);
        if (!result.primitiveIds.empty()) recordIds(opaque, transparent, result);
    }

  private:
    // Calls fragment(sample index, film x, film y, walker) for each covered sample of
    // triangle `id` in this band, with its attributes when `attributes` is set.
    template <typename Fragment>
    void rasterize(uint32_t id, SampleGrid grid, bool attributes, Fragment&& fragment) {
        const PreparedTriangle& t = context_.triangles[id];
        size_t count = attributes ? attributeCount(t) : 0;
        const float* source =
            context_.cornerAttributes.data() + size_t(id) * 3 * context_.stride;
        int rowBegin = pixelRow0_ * grid.rows, rowEnd = pixelRow1_ * grid.rows;
        int width = context_.width * grid.columns;
        for (int part = 0; part < t.parts; ++part) {
            const float* corners[3];
            for (int c = 0; c < 3; ++c) {
                mixed_[c].resize(count);
                for (size_t k = 0; k < count; ++k) {
                    const Vec3& w = t.weights[part][c];
                    mixed_[c][k] = w[0] * source[k] + w[1] * source[context_.stride + k] +
                                   w[2] * source[2 * context_.stride + k];
                }
                corners[c] = mixed_[c].data();
            }
            converter_.scan(t.corners[part], corners, count, context_.interpolation,
                            double(grid.columns), double(grid.rows), rowBegin, rowEnd,
                            width, [&](const Span& span) {
                                SpanWalker walker(span);
                                size_t row = size_t(span.y - rowBegin) * size_t(width);
                                double filmY = (span.y + 0.5) / grid.rows;
                                for (int x = span.xBegin; x < span.xEnd; ++x) {
                                    fragment(row + size_t(x), (x + 0.5) / grid.columns,
                                             filmY, walker);
                                    walker.advance();
                                }
                            });
        }
    }

    // The method's values per corner, then a textured triangle's barycentrics.
    size_t attributeCount(const PreparedTriangle& t) const {
        return cornerValueCount(t.shading, context_.lightVectors) + (t.textured ? 2 : 0);
    }

    // The material at the fragment: a textured one's terms there.
    const Material& fragmentMaterial(const PreparedTriangle& t, double x, double y,
                                     const SpanWalker& walker) {
        if (!t.textured || t.shading == ShadingMode::Flat ||
            t.shading == ShadingMode::Gouraud)
            return *t.material;  // flat's and Gouraud's are in their corners
        size_t count = cornerValueCount(t.shading, context_.lightVectors);
        Vec3 direction(context_.projection.rayDirection(x, y));
        fragmentUv_ = rasterUv(context_, t, walker.attribute(count),
                               walker.attribute(count + 1), direction, float(walker.w()));
        return texturedMaterial(*t.material, context_.scene, context_.textures,
                                fragmentUv_, textured_);
    }

    // N at the fragment: a normal map's, from what fragmentMaterial last read (Phong and
    // fast Phong), else `normal`.
    Vec3 fragmentNormal(const PreparedTriangle& t, const Vec3& normal) const {
        if (!t.textured) return normal;
        return mappedNormal(*t.material, context_.scene, context_.textures, fragmentUv_,
                            normal);
    }

    // Whether a cut-out triangle is cut away at the fragment: its coverage at the
    // interpolated barycentrics, as the ray-cast path's filter reads it.
    bool cutAwayAt(const PreparedTriangle& t, const SpanWalker& walker) const {
        if (!t.cutout) return false;
        size_t count = cornerValueCount(t.shading, context_.lightVectors);
        const TriangleRef& ref = *t.textured;
        const Material& material = *t.material;
        return cutAway(context_.scene.materialTextures[material.textures],
                       *context_.textures, *ref.mesh, ref.mesh->triangles[ref.index],
                       walker.attribute(count), walker.attribute(count + 1));
    }

    // The z-buffer pass: nearest (w, id) per sample; cut-away fragments are not there.
    void visibility(const std::vector<uint32_t>& bin, SampleGrid grid,
                    std::vector<float>& depth, std::vector<uint32_t>& ids) {
        for (uint32_t id : bin) {
            const PreparedTriangle& t = context_.triangles[id];
            rasterize(id, grid, t.cutout,
                      [&](size_t s, double, double, const SpanWalker& walker) {
                          float w = float(walker.w());
                          if (w < depth[s] || (w == depth[s] && id < ids[s])) {
                              if (cutAwayAt(t, walker)) return;
                              depth[s] = w;
                              ids[s] = id;
                          }
                      });
        }
    }

    bool inFront(size_t s, float w, uint32_t id) const {
        return w < depth_[s] || (w == depth_[s] && id < ids_[s]);
    }

    // Each sample the z-buffer gave to triangle `id`: its intensity and eye distance.
    void shadeOpaque(uint32_t id) {
        const PreparedTriangle& t = context_.triangles[id];
        rasterize(
            id, grid_, true, [&](size_t s, double x, double y, const SpanWalker& walker) {
                if (ids_[s] != id) return;
                color_[s] = shadeFragment(t, walker, fragmentMaterial(t, x, y, walker));
                distance_[s] = float(context_.projection.eyeDistance(x, y, walker.w()));
            });
    }

    // `m` with K_t at the fragment, where a texture gives it (a K_t map, glTF BLEND's
    // alpha) and `m` is not the fragment's already: flat and Gouraud shade with their
    // centroid's or corners' terms, but let light through as the point does.
    const Material& fragmentTransparency(const PreparedTriangle& t, double x, double y,
                                         const SpanWalker& walker, const Material& m) {
        if (!t.textured || &m != t.material) return m;
        const MaterialTextures& textures =
            context_.scene.materialTextures[t.material->textures];
        if (!textures.transmits()) return m;
        size_t count = cornerValueCount(t.shading, context_.lightVectors);
        Vec3 direction(context_.projection.rayDirection(x, y));
        SurfaceUv uv =
            rasterUv(context_, t, walker.attribute(count), walker.attribute(count + 1),
                     direction, float(walker.w()));
        transparent_ = m;
        transparent_.transparency =
            texturedTransparency(m, textures, *context_.textures, uv);
        return transparent_;
    }

    // Lecture 07 §V.B-vi, the basic model: I = (1 - K_t) I_refl + K_t Tf I_behind.
    void blendTransparent(uint32_t id) {
        const PreparedTriangle& t = context_.triangles[id];
        rasterize(
            id, grid_, true, [&](size_t s, double x, double y, const SpanWalker& walker) {
                if (!inFront(s, float(walker.w()), id) || cutAwayAt(t, walker)) return;
                const Material& m = t.textured && t.shading == ShadingMode::Flat
                                        ? *t.material
                                        : fragmentMaterial(t, x, y, walker);
                const Material& seen = fragmentTransparency(t, x, y, walker, m);
                float d = float(context_.projection.eyeDistance(x, y, walker.w()));
                Color behind = color_[s];
                if (t.leaving) {  // the stretch behind runs through air
                    behind = fogSegment(context_.scene.fog, behind,
                                        std::max(distance_[s] - d, 0.0f));
                }
                color_[s] = blendTransmitted(seen, shadeFragment(t, walker, m), behind);
                distance_[s] = d;
            });
    }

    // Lecture 07 §IX: the method's intensity from the interpolated attributes.
    Color shadeFragment(const PreparedTriangle& t, const SpanWalker& walker,
                        const Material& material) {
        if (t.shading == ShadingMode::Flat) return t.flat;
        // At most the scratch's size (the constructor's).
        size_t count = cornerValueCount(t.shading, context_.lightVectors);
        for (size_t k = 0; k < count; ++k) interpolated_[k] = walker.attribute(k);
        if (t.textured && t.shading == ShadingMode::FastPhong) {
            Vec3 normal = fragmentNormal(
                t, normalizeOr(Vec3(interpolated_[0], interpolated_[1], interpolated_[2]),
                               t.faceNormal));
            std::copy(&normal.x, &normal.x + 3, interpolated_.data());
        }
        if (t.shading != ShadingMode::Phong) {
            // No light here has a shape (checkRasterScene): none is sampled at a point.
            return shadeInterpolated(t.shading, interpolated_.data(), t.faceNormal,
                                     PointOnSurface{}, material, context_.lighting);
        }
        Vec3 normal(interpolated_[0], interpolated_[1], interpolated_[2]);
        Vec3 position(interpolated_[3], interpolated_[4], interpolated_[5]);
        Vec3 toViewer = normalizeOr(context_.scene.camera.eye - position, t.faceNormal);
        ShadingPoint point =
            phongPoint(normal, t.faceNormal, position, toViewer, material);
        point.normal = fragmentNormal(t, point.normal);
        return shade(point, context_.lighting);
    }

    // Fog over the stretch from the eye, then the average of each pixel's samples.
    void resolve(RenderResult& result, std::atomic<uint64_t>& nonFinite) const {
        float weight = 1.0f / float(grid_.samples());
        for (int y = pixelRow0_; y < pixelRow1_; ++y) {
            for (int x = 0; x < context_.width; ++x) {
                Color sum(0.0f);
                for (int j = 0; j < grid_.rows; ++j) {
                    size_t row =
                        size_t((y - pixelRow0_) * grid_.rows + j) * size_t(sampleWidth_);
                    for (int i = 0; i < grid_.columns; ++i) {
                        size_t s = row + size_t(x * grid_.columns + i);
                        sum += fogSegment(context_.scene.fog, color_[s], distance_[s]);
                    }
                }
                Color pixel = sum * weight;
                if (!std::isfinite(pixel.r + pixel.g + pixel.b)) {
                    pixel = Color(0.0f);
                    nonFinite.fetch_add(1, std::memory_order_relaxed);
                }
                result.image.at(x, y) = pixel;
            }
        }
    }

    // The nearest surface, transparent or not, at each pixel centre.
    void recordIds(const std::vector<uint32_t>& opaque,
                   const std::vector<uint32_t>& transparent, RenderResult& result) {
        size_t pixels = size_t(pixelRow1_ - pixelRow0_) * size_t(context_.width);
        std::vector<float> depth(pixels, kInfinity);
        std::vector<uint32_t> ids(pixels, kNoPrimitive);
        visibility(opaque, SampleGrid{}, depth, ids);
        visibility(transparent, SampleGrid{}, depth, ids);
        size_t first = size_t(pixelRow0_) * size_t(context_.width);
        for (size_t i = 0; i < pixels; ++i) {
            result.primitiveIds[first + i] = context_.publicId(ids[i]);
            if (ids[i] == kNoPrimitive) continue;
            double x = double(i % size_t(context_.width)) + 0.5;
            double y = double(pixelRow0_ + int(i / size_t(context_.width))) + 0.5;
            result.depth[first + i] =
                float(context_.projection.eyeDistance(x, y, depth[i]));
        }
    }

    const RasterContext& context_;
    int band_;
    SampleGrid grid_;
    int sampleWidth_, pixelRow0_, pixelRow1_;
    std::vector<float> interpolated_;
    Material textured_;     // a textured material's terms at the fragment being shaded
    SurfaceUv fragmentUv_;  // and its coordinates
    Material transparent_;  // a flat or Gouraud fragment's material with its own K_t
    ScanConverter converter_;
    std::vector<float> mixed_[3];
    std::vector<float> depth_;     // w of the nearest opaque surface
    std::vector<uint32_t> ids_;    // its triangle id
    std::vector<Color> color_;     // intensity arriving at distance_ from behind
    std::vector<float> distance_;  // eye distance it is seen at (+inf: background)
};

// Mesh triangles in Scene::meshes order, then the tessellated spheres.
std::vector<TriangleRef> gatherTriangles(const Scene& scene,
                                         const std::vector<TriangleMesh>& spheres) {
    std::vector<TriangleRef> refs;
    refs.reserve(scene.triangleCount());
    auto add = [&](const TriangleMesh& mesh, ShadingMode shading,
                   const AnalyticSphere* sphere) {
        for (uint32_t i = 0; i < mesh.triangleCount(); ++i)
            refs.push_back({&mesh, i, shading, sphere});
    };
    for (const TriangleMesh& mesh : scene.meshes)
        add(mesh, scene.settings.shading, nullptr);
    for (size_t k = 0; k < spheres.size(); ++k)
        add(spheres[k], ShadingMode::Phong, &scene.spheres[k]);
    return refs;
}

void render(const Scene& scene, const RasterOptions& options, RenderResult& result) {
    const RenderOptions& renderOptions = options.render;
    int width = scene.camera.width, height = scene.camera.height;
    Camera camera(scene.camera, width, height);
    FilmProjection projection(camera.eye(), camera.filmOrigin(), camera.filmRight(),
                              camera.filmDown());
    std::vector<TriangleMesh> spheres;
    for (const AnalyticSphere& s : scene.spheres) {
        spheres.push_back(
            tessellateSphere(s.center, s.radius, options.sphereSegments, s.materialId));
    }
    std::vector<TriangleRef> refs = gatherTriangles(scene, spheres);
    RasterContext context{scene,
                          projection,
                          lightingOf(scene),
                          options.interpolation,
                          width,
                          height,
                          samplesPerAxis(scene.settings.samplesPerPixel),
                          0,
                          {},
                          {},
                          {},
                          {}};
    context.meshTriangles = uint32_t(scene.triangleCount());
    if (!spheres.empty()) context.sphereTriangles = uint32_t(spheres[0].triangleCount());
    SampleFilm film = sampleFilm(camera.filmRight(), camera.filmDown(),
                                 context.grid.columns, context.grid.rows);
    context.filmRight = film.right;
    context.filmDown = film.down;
    context.textures =
        rendersTextures(scene, renderOptions.textures) ? renderOptions.textures : nullptr;
    for (const TriangleRef& ref : refs) {  // + 2: a textured triangle's barycentrics
        context.stride =
            std::max(context.stride, cornerValueCount(ref.shading, context.lightVectors) +
                                         (context.textures ? 2 : 0));
    }
    context.triangles.resize(refs.size());
    context.cornerAttributes.resize(refs.size() * 3 * context.stride);
    double nearDepth = std::max(kNearFraction * sceneRadius(scene),
                                double(std::numeric_limits<float>::min()));
    tbb::parallel_for(size_t(0), refs.size(), [&](size_t id) {
        prepareTriangle(context, refs[id], id, nearDepth);
    });
    binTriangles(context);

    RenderStats& stats = result.stats;
    stats.samplesPerPixel = context.grid.samples();
    stats.triangles = refs.size();
    size_t pixels = size_t(width) * size_t(height);
    if (renderOptions.ids) {
        result.primitiveIds.assign(pixels, kNoPrimitive);
        result.depth.assign(pixels, kInfinity);
    }
    if (renderOptions.diagnostics) result.diagnostics.assign(pixels, {});
    int bands = int(context.opaqueBins.size());
    std::atomic<uint64_t> nonFinite{0};
    std::atomic<int> bandsDone{0};
    tbb::parallel_for(0, bands, [&](int band) {
        BandRenderer(context, band).render(result, nonFinite);
        int done = bandsDone.fetch_add(1) + 1;
        if (renderOptions.progress) renderOptions.progress(done, bands);
    });
    stats.primaryRays = uint64_t(pixels) * uint64_t(stats.samplesPerPixel);
    stats.nonFinitePixels = nonFinite.load();
}

}  // namespace

void checkRasterScene(const Scene& scene) {
    for (size_t i = 0; i < scene.lights.size(); ++i) {
        if (const auto* mesh = std::get_if<MeshLight>(&scene.lights[i])) {
            throw Error("object '" + mesh->object +
                        "' emits light (a mesh light: render.emissiveLights or its "
                        "material's emitsLight), and the raster path draws none (its "
                        "samples depend on each shaded point); render it with the "
                        "ray-cast path");
        }
        if (!hasOneSample(scene.lights[i])) {
            std::string kind = lightKindName(scene.lights[i]);
            throw Error("lights[" + std::to_string(i) + "] is " +
                        (kind.starts_with("e") ? "an " : "a ") + kind +
                        " light, and the raster path draws none (a light with a shape: "
                        "its samples depend on each shaded point); render it with the "
                        "ray-cast path");
        }
    }
    for (size_t i = 0; i < scene.lights.size(); ++i) {
        if (castsShadows(scene.lights[i], scene.settings.shadows)) {
            throw Error("lights[" + std::to_string(i) +
                        "] casts shadows (render.shadows or its castShadows), and the "
                        "raster path draws none; render it with the ray-cast path, or "
                        "turn shadows off (--shadows off)");
        }
    }
}

RenderResult renderRaster(const Scene& scene, const RasterOptions& options) {
    checkRasterScene(scene);
    RenderResult result;
    result.image = Image(scene.camera.width, scene.camera.height);
    result.stats.width = scene.camera.width;
    result.stats.height = scene.camera.height;
    result.stats.spheres = scene.spheres.size();
    if (scene.camera.width <= 0 || scene.camera.height <= 0) return result;
    auto start = std::chrono::steady_clock::now();
    int threads = options.render.threads;
    tbb::task_arena arena(threads > 0 ? arenaThreads(threads)
                                      : tbb::task_arena::automatic);
    arena.execute([&] { render(scene, options, result); });
    result.stats.renderSeconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
}

}  // namespace illum
