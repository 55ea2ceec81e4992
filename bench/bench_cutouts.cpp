// What cut-outs (issue 31; glTF alpha MASK, MTL map_d) cost in the ray-cast path, where
// Embree's intersection and occlusion filter functions reject the hits a coverage map
// cuts away (raycast/embree_scene.cpp). A field of upright leaf squares, each with a
// checker coverage of 4 x 4 cells, over a Lambert floor under a directional light with
// shadows, seen by every variant from the same camera:
//   opaque      the leaves untextured, no filter: the untextured render;
//   geometry    the leaves' kept cells as squares of their own, untextured: the very
//               picture the cut-outs make, made of triangles;
//   filter      the cut-outs, the coverage from a procedural checker lookup (no
//               OpenImageIO: the filter's own cost);
//   filter-oiio the cut-outs, the coverage a 64 x 64 PNG read through the texture
//               plugin (OpenImageIO), closest filtering.
// Prints each variant's render time, the median of --repetitions renders, the variants
// interleaved, and its ratio to `opaque`.
// Then the two ways the issue names, traced without shading on one thread (camera rays
// through each pixel centre in 4 x 4 packets, then one shadow ray from each hit): the
// filter functions, against a re-trace, which traces the scene without filters and, where
// a hit is cut away, traces again from just past it (spawnRay), one ray at a time; a
// re-traced shadow ray must find closest hits, as an any-hit query cannot say what it
// hit.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "bench/bench_support.h"
#include "engine/image/image_io.h"
#include "engine/math/robust.h"
#include "engine/raycast/detail/embree_scene_impl.h"
#include "engine/raycast/detail/packet_surface.h"
#include "engine/raycast/detail/trace.h"
#include "engine/raycast/embree_scene.h"
#include "engine/raycast/render_raycast.h"
#include "engine/scene/scene_files.h"
#include "engine/texture/texture_lookup.h"

namespace illum {
namespace {

constexpr int kCells = 4;          // per leaf side
constexpr int kLeavesAcross = 12;  // per row
constexpr int kRows = 6;           // rows of leaves, one behind the other
constexpr float kLeaf = 0.5f;      // a leaf's side, m

bool keptCell(int i, int j) { return (i + j) % 2 == 0; }

class CheckerCoverage final : public TextureLookup {
  public:
    void lookup(const TextureBinding&, const TextureQuery& q, int channels,
                float* values) const override {
        int i = int(std::floor(q.s * kCells)), j = int(std::floor(q.t * kCells));
        for (int k = 0; k < channels; ++k) values[k] = keptCell(i, j) ? 1.0f : 0.0f;
    }
};

// An upright square x in [x0, x0 + w], y in [y0, y0 + h] at depth z, with (u, v) over
// the part [u0, u0 + du] x [v0, v0 + dv] of its leaf.
void addSquare(TriangleMesh& mesh, float x0, float y0, float w, float h, float z,
               Vec2 uv0, Vec2 duv) {
    auto first = uint32_t(mesh.positions.size());
    mesh.positions.insert(mesh.positions.end(),
                          {Vec3(x0, y0, z), Vec3(x0 + w, y0, z), Vec3(x0 + w, y0 + h, z),
                           Vec3(x0, y0 + h, z)});
    mesh.normals.insert(mesh.normals.end(), 4, Vec3(0, 0, 1));
    mesh.uvSets[0].insert(mesh.uvSets[0].end(),
                          {uv0, uv0 + Vec2(duv.x, 0), uv0 + duv, uv0 + Vec2(0, duv.y)});
    mesh.triangles.push_back(glm::uvec3(first, first + 1, first + 2));
    mesh.triangles.push_back(glm::uvec3(first, first + 2, first + 3));
    mesh.materialIds.insert(mesh.materialIds.end(), 2, 0u);
}

// The leaves, whole or (`asGeometry`) as their kept cells only.
TriangleMesh leaves(bool asGeometry) {
    TriangleMesh mesh;
    mesh.name = "leaves";
    mesh.uvSets.resize(1);
    for (int row = 0; row < kRows; ++row) {
        float z = -1.2f * float(row);
        float shift = 0.5f * kLeaf * float(row % 2);
        for (int k = 0; k < kLeavesAcross; ++k) {
            float x0 = -0.5f * kLeavesAcross * kLeaf * 1.2f + 1.2f * kLeaf * k + shift;
            float y0 = 0.2f + 0.3f * float((k + row) % 3);
            if (!asGeometry) {
                addSquare(mesh, x0, y0, kLeaf, kLeaf, z, Vec2(0), Vec2(1));
                continue;
            }
            float cell = kLeaf / kCells, duv = 1.0f / kCells;
            for (int j = 0; j < kCells; ++j)
                for (int i = 0; i < kCells; ++i)
                    if (keptCell(i, j))
                        addSquare(mesh, x0 + cell * i, y0 + cell * j, cell, cell, z,
                                  Vec2(duv * i, duv * j), Vec2(duv));
        }
    }
    return mesh;
}

Scene leafScene(bool cutouts, bool asGeometry, const std::string& coverageImage,
                int width, int height) {
    Scene scene;
    scene.camera = CameraSettings{
        Vec3(0.3f, 1.6f, 4.0f), Vec3(0, 0.6f, -3), Vec3(0, 1, 0), 55.0f, width, height};
    scene.settings.shading = ShadingMode::Phong;
    scene.settings.shadows = true;
    scene.background = Color(0.3f, 0.4f, 0.6f);
    scene.ambientIntensity = Color(0.2f);
    Material leaf;
    leaf.ambient = leaf.diffuse = Color(0.2f, 0.6f, 0.2f);
    leaf.specular = Color(0.1f);
    leaf.shininess = 20.0f;
    Material floor;
    floor.ambient = floor.diffuse = Color(0.7f);
    floor.specular = Color(0.0f);
    if (cutouts) {
        leaf.textures = 0;
        MaterialTextures textures;
        textures.coverage = TextureBinding{};
        scene.materialTextures = {textures};
        scene.textures = {
            TextureImage{coverageImage, "bench: coverage", TextureColorSpace::Linear}};
    }
    scene.materials = {leaf, floor};
    TriangleMesh ground;
    ground.name = "floor";
    ground.positions = {Vec3(-20, 0, 10), Vec3(20, 0, 10), Vec3(20, 0, -40),
                        Vec3(-20, 0, -40)};
    ground.normals.assign(4, Vec3(0, 1, 0));
    ground.triangles = {glm::uvec3(0, 1, 2), glm::uvec3(0, 2, 3)};
    ground.materialIds = {1, 1};
    scene.meshes = {leaves(asGeometry), ground};
    scene.lights = {DirectionalLight{Color(0.9f), glm::normalize(Vec3(-0.3f, -1, -0.4f)),
                                     std::nullopt}};
    return scene;
}

// The 64 x 64 coverage image: cells of 16 x 16 texels, kept (white) or cut (black); the
// map reads channel 0, as an MTL map_d does.
void writeCoverageImage(const std::string& path) {
    constexpr int kSide = 64;
    Image image(kSide, kSide);
    for (int y = 0; y < kSide; ++y)
        for (int x = 0; x < kSide; ++x) {
            int i = x * kCells / kSide, j = (kSide - 1 - y) * kCells / kSide;  // t up
            image.at(x, y) = Color(keptCell(i, j) ? 1.0f : 0.0f);
        }
    writeImage(path, image, WriteOptions{});
}

// The ways to trace past cut-outs, for the trace-only comparison.
enum class Way { Filter, Retrace };

// What one trace-only pass found: primary hits and occluded shadow rays (equal for both
// ways, or one of them is wrong).
struct Traced {
    uint64_t hits = 0, occluded = 0;
};

// Whether the hit is on a cut-out material cut away there.
bool cutAt(const Scene& scene, const EmbreeScene& embree, const TextureLookup& lookup,
           const SurfaceHit& hit) {
    if (hit.geometryId >= embree.shadingMeshes().size()) return false;
    const ShadingMesh& mesh = embree.shadingMeshes()[hit.geometryId];
    const TriangleRecord& record = mesh.records[hit.primitiveId];
    const Material& material = scene.materials[record.materialId];
    if (!material.textured()) return false;
    return cutAway(scene.materialTextures[material.textures], lookup, *mesh.mesh,
                   record.vertices, hit.u, hit.v);
}

// The re-trace: from just past each cut hit, the next closest hit, until one is kept;
// `ray` becomes the ray the kept hit is on.
std::optional<SurfaceHit> retrace(const Scene& scene, const EmbreeScene& embree,
                                  const TextureLookup& lookup, Ray& ray,
                                  std::optional<SurfaceHit> hit) {
    while (hit && cutAt(scene, embree, lookup, *hit)) {
        Vec3 at = ray.at(hit->t);
        Vec3 geometric = normalizeOr(hit->geometricNormal, -ray.direction);
        float left = ray.tMax - hit->t;
        ray = spawnRay(at, geometric, ray.direction, ray.origin);
        ray.tMax = left;
        hit = closestHit(embree.impl().surfaces(), ray);
    }
    return hit;
}

Traced traceOnly(const Scene& scene, const EmbreeScene& embree,
                 const TextureLookup& lookup, Way way) {
    Camera camera(scene.camera, scene.camera.width, scene.camera.height);
    const TextureLookup* filterLookup = way == Way::Filter ? &lookup : nullptr;
    Vec3 toLight = -std::get<DirectionalLight>(scene.lights[0]).direction;
    Traced traced;
    for (int py = 0; py < scene.camera.height; py += 4) {
        for (int px = 0; px < scene.camera.width; px += 4) {
            PrimaryPacket packet;
            alignas(64) int valid[16];
            setPrimaryRays(camera, px, py, std::min(px + 4, scene.camera.width),
                           std::min(py + 4, scene.camera.height), 0, SampleGrid{}, packet,
                           valid);
            intersectPacket(embree.impl().seen(filterLookup), valid, packet);
            ShadowPacket shadows;
            alignas(64) int shadowValid[16];
            for (int lane = 0; lane < 16; ++lane) {
                shadowValid[lane] = 0;
                if (!valid[lane]) continue;
                Ray ray = packetLaneRay(packet, lane);
                std::optional<SurfaceHit> hit;
                if (packet.hits.geometryId[lane] != kNoGeometry)
                    hit = surfaceHit(packet, lane);
                if (way == Way::Retrace) hit = retrace(scene, embree, lookup, ray, hit);
                if (!hit) continue;
                ++traced.hits;
                Vec3 face = normalizeOr(hit->geometricNormal, -ray.direction);
                if (glm::dot(face, ray.direction) > 0.0f) face = -face;
                if (glm::dot(face, toLight) <= 0.0f) continue;
                Ray shadow = spawnRay(ray.at(hit->t), face, toLight, ray.origin);
                if (way == Way::Filter) {
                    setShadowLane(shadows, lane, shadow.origin, toLight, shadow.tMax);
                    shadowValid[lane] = -1;
                } else {
                    std::optional<SurfaceHit> first =
                        closestHit(embree.impl().surfaces(), shadow);
                    traced.occluded +=
                        retrace(scene, embree, lookup, shadow, first).has_value();
                }
            }
            if (way == Way::Filter) {
                occludedPacket(embree.impl().scene, filterLookup, shadowValid, shadows);
                for (int lane = 0; lane < 16; ++lane)
                    traced.occluded += shadowValid[lane] && occludedLane(shadows, lane);
            }
        }
    }
    return traced;
}

struct Variant {
    std::string name;
    Scene scene;
    std::unique_ptr<EmbreeScene> embree;
    const TextureLookup* textures = nullptr;
    std::vector<double> milliseconds;
};

}  // namespace
}  // namespace illum

int main(int argc, char** argv) {
    using namespace illum;
    bench::CommonOptions options{"", 1280, 720, 2, 5};
    bench::parseCommonOptions(
        argc, argv, options,
        [](const std::string&, const std::string&) { return false; });
    std::filesystem::path dir =
        std::filesystem::temp_directory_path() / "illum-bench-cutouts";
    std::filesystem::create_directories(dir);
    std::string png = (dir / "coverage.png").string();
    writeCoverageImage(png);

    CheckerCoverage checker;
    std::vector<Variant> variants;
    variants.push_back(
        {"opaque", leafScene(false, false, png, options.width, options.height)});
    variants.push_back(
        {"geometry", leafScene(false, true, png, options.width, options.height)});
    variants.push_back(
        {"filter", leafScene(true, false, png, options.width, options.height)});
    variants.back().textures = &checker;
    variants.push_back(
        {"filter-oiio", leafScene(true, false, png, options.width, options.height)});
    TextureOptions closest;
    closest.filter = TextureFilter::Closest;
    std::unique_ptr<TextureLookup> oiio =
        openTextures(variants.back().scene, SceneFiles(), closest);
    variants.back().textures = oiio.get();
    for (Variant& v : variants) v.embree = std::make_unique<EmbreeScene>(v.scene);

    RenderOptions render;
    render.threads = options.threads;
    for (Variant& v : variants) {  // a warm-up render each, then interleaved rounds
        render.textures = v.textures;
        renderRaycast(v.scene, *v.embree, render);
    }
    for (int round = 0; round < options.repetitions; ++round) {
        for (Variant& v : variants) {
            render.textures = v.textures;
            RenderResult result = renderRaycast(v.scene, *v.embree, render);
            v.milliseconds.push_back(result.stats.renderSeconds * 1e3);
        }
    }
    // The cut-outs and their picture in triangles: how many pixels differ (shading
    // alike; only where a cell's edge falls may they part).
    auto imageOf = [&](Variant& v) {
        render.textures = v.textures;
        return renderRaycast(v.scene, *v.embree, render).image;
    };
    Image geometry = imageOf(variants[1]), filter = imageOf(variants[2]);
    size_t differ = 0;
    for (int y = 0; y < geometry.height(); ++y)
        for (int x = 0; x < geometry.width(); ++x) {
            Color d = geometry.at(x, y) - filter.at(x, y);
            differ += std::abs(d.r) + std::abs(d.g) + std::abs(d.b) > 1e-3f;
        }
    auto median = [](std::vector<double> values) {
        std::sort(values.begin(), values.end());
        return values[values.size() / 2];
    };
    std::printf(
        "Cut-outs: %d x %d leaves of %d x %d checker cells over a floor, shadows, "
        "%dx%d, 1 spp, %d threads; render ms, median of %d, variants interleaved\n\n",
        kLeavesAcross, kRows, kCells, kCells, options.width, options.height,
        options.threads, options.repetitions);
    std::printf("geometry and filter differ at %zu of %d pixels\n\n", differ,
                geometry.width() * geometry.height());
    std::printf(
        "| variant | triangles | render (ms) | against opaque |\n|---|---|---|---|\n");
    double opaque = median(variants.front().milliseconds);
    for (const Variant& v : variants) {
        double ms = median(v.milliseconds);
        std::printf("| %s | %zu | %.1f | %.2f |\n", v.name.c_str(),
                    v.scene.triangleCount(), ms, ms / opaque);
    }

    // The trace-only comparison: the filter scene as the renderer builds it, and the
    // same scene with no coverage (so no filter) for the re-trace.
    Scene filtered = leafScene(true, false, png, options.width, options.height);
    Scene unfiltered = filtered;
    unfiltered.materialTextures[0].coverage.reset();
    EmbreeScene withFilter(filtered), withoutFilter(unfiltered);
    struct Way {
        const char* name;
        const EmbreeScene* embree;
        illum::Way way;
        std::vector<double> milliseconds;
        Traced traced;
    };
    std::vector<Way> ways = {
        {"filter functions", &withFilter, illum::Way::Filter, {}, {}},
        {"re-trace", &withoutFilter, illum::Way::Retrace, {}, {}},
        {"nothing cut (no filter)", &withoutFilter, illum::Way::Filter, {}, {}}};
    for (const TextureLookup* lookup : {static_cast<const TextureLookup*>(&checker),
                                        static_cast<const TextureLookup*>(oiio.get())}) {
        for (Way& w : ways) w.milliseconds.clear();
        for (int round = 0; round <= options.repetitions; ++round) {
            for (Way& w : ways) {
                auto start = std::chrono::steady_clock::now();
                w.traced = traceOnly(filtered, *w.embree, *lookup, w.way);
                double ms = std::chrono::duration<double, std::milli>(
                                std::chrono::steady_clock::now() - start)
                                .count();
                if (round > 0) w.milliseconds.push_back(ms);  // round 0 warms up
            }
        }
        std::printf(
            "\nTrace only, 1 thread, coverage from %s: camera rays and one shadow "
            "ray per hit\n\n| way | hits | occluded | ms | against filter |\n"
            "|---|---|---|---|---|\n",
            lookup == &checker ? "the procedural checker" : "OIIO (closest)");
        double first = median(ways.front().milliseconds);
        for (const Way& w : ways) {
            double ms = median(w.milliseconds);
            std::printf("| %s | %llu | %llu | %.1f | %.2f |\n", w.name,
                        static_cast<unsigned long long>(w.traced.hits),
                        static_cast<unsigned long long>(w.traced.occluded), ms,
                        ms / first);
        }
    }
    return 0;
}
