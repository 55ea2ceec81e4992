#include "engine/raycast/render_raycast.h"

#include <tbb/task_arena.h>

#include <algorithm>
#include <atomic>
#include <bit>
#include <chrono>
#include <cmath>
#include <limits>
#include <vector>

#include "engine/core/compiled_features.h"
#include "engine/core/threads.h"
#include "engine/raycast/detail/embree_scene_impl.h"
#include "engine/raycast/detail/packet_surface.h"
#include "engine/raycast/detail/shadows.h"
#include "engine/raycast/detail/trace.h"
#include "engine/raycast/embree_scene.h"
#include "engine/raycast/surface.h"
#include "engine/raycast/transmission.h"
#include "engine/render/sampling.h"
#include "engine/render/tiles.h"
#include "engine/shading/phong_lanes.h"

namespace illum {

namespace {

constexpr int kPacketSide = 4;  // 4x4 pixels: one PrimaryPacket
constexpr int kPacketSize = kPacketSide * kPacketSide;

// Colours per lane as structure of arrays: a Color written as three floats and read
// back as 8 + 4 bytes stalls store-to-load forwarding.
void setLane(ColorLanes& lanes, int lane, const Color& color) {
    lanes.r[lane] = color.r;
    lanes.g[lane] = color.g;
    lanes.b[lane] = color.b;
}

void addLane(ColorLanes& lanes, int lane, const Color& color) {
    lanes.r[lane] += color.r;
    lanes.g[lane] += color.g;
    lanes.b[lane] += color.b;
}

Color laneColor(const ColorLanes& lanes, int lane) {
    return Color(lanes.r[lane], lanes.g[lane], lanes.b[lane]);
}

// What textureLanes asks of a packet's lanes, as bits (lane l: bit l): the active
// ones; those on a triangle mesh (not the analytic spheres nor a strip's tube); and
// whether every active lane has the material of the first.
struct TexturedLaneClasses {
    unsigned active = 0, onMeshes = 0;
    bool oneMaterial = false;
};
ILLUM_VECTOR_BODY void classifyTexturedLanes(const int* active,
                                             const uint32_t* materialIds,
                                             const uint32_t* geometryIds,
                                             const SurfaceContext& surface,
                                             TexturedLaneClasses& out) {
    unsigned on = 0, onMeshes = 0;  // without branches: vector compares
    for (int lane = 0; lane < kPacketSize; ++lane) {
        const uint32_t geometry = geometryIds[lane];
        on |= unsigned(active[lane] != 0) << lane;
        onMeshes |= unsigned((geometry < surface.meshCount) &
                             (geometry != surface.sphereGeometryId) &
                             !surface.isEmitter(geometry))
                    << lane;
    }
    out.active = on;
    out.onMeshes = onMeshes & on;
    if (!on) return;
    const uint32_t first = materialIds[std::countr_zero(on)];
    int others = 0;
    for (int lane = 0; lane < kPacketSize; ++lane)
        others |= (active[lane] != 0) & (materialIds[lane] != first);
    out.oneMaterial = others == 0;
}

struct TileRenderer {
    const Scene& scene;
    const Camera& camera;
    SeenScenes seen;
    SurfaceContext surface;
    MaterialTable materials;
    TransmissionContext transmission;
    SampleGrid grid;
    std::atomic<uint64_t>& nonFinitePixels;
    // Decided once per render: whether meshes are shaded per hit point (Phong), and
    // whether any transmission or fog pass runs.
    bool phongMeshes = surface.shading == ShadingMode::Phong;
    bool transmissionPasses = transmission.anyWork();
    // Whether anything counts per lane: flat or Gouraud hits, shadow rays, samples of
    // lights with a shape, transmission passes. Else the lanes' counters stay 0 and are
    // not reset per packet.
    bool countsPaths =
        !phongMeshes || surface.shadows != nullptr ||
        surface.lighting.lightVectorCount() < surface.lighting.lights.size() ||
        transmissionPasses;
    // How the packets' lanes read each material's textures (none without a lookup).
    std::vector<LaneTexturePlan> texturePlans =
        laneTexturePlans(scene, surface.textures, scene.settings.textureFilter);

    // Renders the tile; returns its path counters' totals.
    PathCounters renderTile(const Tile& tile, RenderResult& result) const {
        PathCounters totals;
        PathCounters counters[kPacketSize];
        for (int py = tile.y0; py < tile.y1; py += kPacketSide) {
            for (int px = tile.x0; px < tile.x1; px += kPacketSide) {
                if (countsPaths)
                    std::fill(counters, counters + kPacketSize, PathCounters{});
                renderPacket(px, py, std::min(px + kPacketSide, tile.x1),
                             std::min(py + kPacketSide, tile.y1), counters, result);
                // Lanes outside the image count nothing.
                if (countsPaths) {
                    for (const PathCounters& lane : counters) totals += lane;
                }
            }
        }
        return totals;
    }

    // Renders the 4x4 block at (x0, y0) clipped to (x1, y1), adding each lane's path
    // counts to `counters`.
    void renderPacket(int x0, int y0, int x1, int y1, PathCounters* counters,
                      RenderResult& result) const {
        ColorLanes sums{};
        int samples = grid.samples();
        for (int sample = 0; sample < samples; ++sample) {
            PrimaryPacket packet;
            alignas(64) int valid[kPacketSize];
            setPrimaryRays(camera, x0, y0, x1, y1, sample, grid, packet, valid);
            intersectPacket(seen, valid, packet);
            shadePacket(packet, valid, sums, counters);
            if (samples == 1 && !result.primitiveIds.empty()) {
                recordIds(packet, valid, x0, y0, result);
            }
        }
        if (samples > 1 && !result.primitiveIds.empty()) {  // the centres, apart
            PrimaryPacket packet;
            alignas(64) int valid[kPacketSize];
            setPrimaryRays(camera, x0, y0, x1, y1, 0, SampleGrid{}, packet, valid);
            intersectPacket(seen, valid, packet);
            recordIds(packet, valid, x0, y0, result);
        }
        float weight = 1.0f / float(samples);
        for (int y = y0; y < y1; ++y) {
            Color* row = &result.image.at(x0, y);
            for (int x = x0; x < x1; ++x) {
                int lane = (y - y0) * kPacketSide + (x - x0);
                Color pixel = laneColor(sums, lane) * weight;
                if (!std::isfinite(pixel.r + pixel.g + pixel.b)) {
                    pixel = Color(0.0f);
                    nonFinitePixels.fetch_add(1, std::memory_order_relaxed);
                }
                row[x - x0] = pixel;
            }
        }
        if (!result.diagnostics.empty()) {
            for (int y = y0; y < y1; ++y) {
                for (int x = x0; x < x1; ++x) {
                    result.diagnostics[size_t(y) * size_t(result.image.width()) +
                                       size_t(x)] =
                        counters[(y - y0) * kPacketSide + (x - x0)];
                }
            }
        }
    }

    // Sorts the packet's lanes: background, per-point hits (spheres; meshes unless
    // `VertexShaded`) into `corners`, and, when `VertexShaded`, mesh hits shaded from
    // their vertices at once into `reflected`. Returns whether any lane is per-point. The
    // mesh case is a template parameter so that a Phong render's loop holds no call to
    // the per-vertex code.
    // What lane `lane`'s primary ray, which met nothing, sees.
    Color skySeen(const PrimaryPacket& packet, int lane) const {
        const SkyView& sky = surface.sky;
        if (!sky.varies()) return sky.background;
        return sky.seen(Vec3(packet.rays.directionX[lane], packet.rays.directionY[lane],
                             packet.rays.directionZ[lane]));
    }

    template <bool VertexShaded>
    bool classifyLanes(const PrimaryPacket& packet, const int* valid,
                       PacketCorners& corners, ColorLanes& reflected,
                       PathCounters* counters) const {
        bool anyPerPoint = false;
        reflected = ColorLanes{};
        for (int lane = 0; lane < kPacketSize; ++lane) {
            if (!valid[lane]) continue;
            uint32_t geometry = packet.hits.geometryId[lane];
            if (geometry == kNoGeometry) {
                setLane(reflected, lane, skySeen(packet, lane));
            } else if (geometry == surface.sphereGeometryId) {
                corners.setSphere(lane, packet,
                                  scene.spheres[packet.hits.primitiveId[lane]]);
                anyPerPoint = true;
            } else if (surface.isEmitter(geometry)) {
                // Black in a bench-only build without strips (compiled_features.h).
                if constexpr (compiledWith(kStripLights))
                    setLane(reflected, lane,
                            emitterEmission(surface, surfaceHit(packet, lane),
                                            packetLaneRay(packet, lane).direction));
            } else if constexpr (VertexShaded) {
                setLane(
                    reflected, lane,
                    shadeSurface(surfaceHit(packet, lane), packetLaneRay(packet, lane),
                                 surface, counters[lane]));
            } else {
                corners.setTriangle(
                    lane, packet,
                    surface.meshes[geometry].records[packet.hits.primitiveId[lane]]);
                anyPerPoint = true;
            }
        }
        return anyPerPoint;
    }

    // The mesh that every valid lane either hits or misses, if some lane hits one, so
    // that the packet takes the fused pass (setMeshShadingPoints), with one of its
    // primIDs hit in `standIn`; else kNoGeometry.
    uint32_t soleMesh(const PrimaryPacket& packet, const int* valid,
                      uint32_t& standIn) const {
        uint32_t mesh = kNoGeometry;
        for (int lane = 0; lane < kPacketSize; ++lane) {
            uint32_t geometry = packet.hits.geometryId[lane];
            if (!valid[lane] || geometry == kNoGeometry) continue;
            if (mesh == kNoGeometry) {
                mesh = geometry;
                standIn = packet.hits.primitiveId[lane];
            } else if (geometry != mesh) {
                return kNoGeometry;
            }
        }
        return mesh < surface.meshCount ? mesh : kNoGeometry;
    }

    // Adds each valid lane's intensity to sums. Hits shaded at the hit point (Phong
    // meshes, spheres) gather their record into lanes and go through the vectorized
    // core together; flat and Gouraud hits are shaded one by one. Then, only where the
    // scene has transparent materials or fog, the transmission and fog passes.
    void shadePacket(const PrimaryPacket& packet, const int* valid, ColorLanes& sums,
                     PathCounters* counters) const {
        ColorLanes reflected;
        ShadingLanes lanes;
        alignas(64) int active[kPacketSize];  // per-point hits
        uint32_t standIn = 0;                 // a primID hit in the packet
        uint32_t mesh = phongMeshes ? soleMesh(packet, valid, standIn) : kNoGeometry;
        bool anyPerPoint = mesh != kNoGeometry;
        if (anyPerPoint) {  // the common case: one mesh's hits, and misses
            for (int lane = 0; lane < kPacketSize; ++lane) {
                bool background =
                    valid[lane] != 0 && packet.hits.geometryId[lane] == kNoGeometry;
                setLane(reflected, lane,
                        background ? skySeen(packet, lane) : Color(0.0f));
            }
            alignas(64) uint32_t materialIds[kPacketSize];
            setMeshShadingPoints(packet, valid, mesh, standIn,
                                 surface.meshes[mesh].records.data(), lanes, materialIds,
                                 active);
            lanes.setMaterials(materials, materialIds);
            if (surface.textures) textureLanes(packet, active, materialIds, lanes);
        } else {
            alignas(64) PacketCorners corners{};  // all lanes inactive, material 0
            if constexpr (compiledWith(kVertexShading)) {
                if (!phongMeshes) {
                    anyPerPoint =
                        classifyLanes<true>(packet, valid, corners, reflected, counters);
                } else {
                    anyPerPoint =
                        classifyLanes<false>(packet, valid, corners, reflected, counters);
                }
            } else {
                anyPerPoint =
                    classifyLanes<false>(packet, valid, corners, reflected, counters);
            }
            if (anyPerPoint) {
                setShadingPoints(packet, corners, lanes);
                lanes.setMaterials(materials, corners.materialId);
                if (surface.textures)
                    textureLanes(packet, corners.active, corners.materialId, lanes);
            }
            std::copy(corners.active, corners.active + kPacketSize, active);
        }
        if (anyPerPoint) {
            ColorLanes intensity;
            LaneVisibility visibility;
            if (compiledWith(kShadows) && surface.shadows) {
                thread_local std::vector<ColorLanes> seen;  // per light sample
                laneVisibility(*surface.shadows, packet, lanes, active, seen, counters);
                visibility = seen;
            }
            shadeLanes(lanes, surface.lighting, intensity, visibility);
            if (compiledWith(kStripLights)) countLightSamples(lanes, active, counters);
            for (int lane = 0; lane < kPacketSize; ++lane) {
                bool shaded = active[lane] != 0;
                reflected.r[lane] = shaded ? intensity.r[lane] : reflected.r[lane];
                reflected.g[lane] = shaded ? intensity.g[lane] : reflected.g[lane];
                reflected.b[lane] = shaded ? intensity.b[lane] : reflected.b[lane];
            }
        }
        constexpr bool kPassesCompiled = compiledWith(kFog) ||
                                         compiledWith(kTransmission) ||
                                         compiledWith(kMirrorReflection);
        if (!kPassesCompiled || !transmissionPasses) {
            for (int lane = 0; lane < kPacketSize; ++lane) {
                bool inside = valid[lane] != 0;
                sums.r[lane] += inside ? reflected.r[lane] : 0.0f;
                sums.g[lane] += inside ? reflected.g[lane] : 0.0f;
                sums.b[lane] += inside ? reflected.b[lane] : 0.0f;
            }
            return;
        }
        for (int lane = 0; lane < kPacketSize; ++lane) {
            if (!valid[lane]) continue;
            if (packet.hits.geometryId[lane] == kNoGeometry) {
                addLane(sums, lane,
                        missColor(transmission, transmission.eyeMedia,
                                  packetLaneRay(packet, lane).direction));
            } else {
                addLane(sums, lane,
                        finishHit(transmission, packetLaneRay(packet, lane),
                                  surfaceHit(packet, lane), laneColor(reflected, lane),
                                  transmission.eyeMedia, PathState{}, counters[lane]));
            }
        }
    }

    // Per-point lanes on a textured material get its terms at their hits, with their
    // pixels' footprints (primary rays): the lanes of each material at once. Not
    // inlined: in the packet loop its arrays and code made the untextured render 6-11%
    // slower (performance.md).
    __attribute__((noinline)) void textureLanes(const PrimaryPacket& packet,
                                                const int* active,
                                                const uint32_t* materialIds,
                                                ShadingLanes& lanes) const {
        TexturedLaneClasses classes;
        vectorized<&classifyTexturedLanes>(active, materialIds, packet.hits.geometryId,
                                           surface, classes);
        const uint16_t activeLanes = uint16_t(classes.active);
        if (!activeLanes) return;
        // Most packets are of one material: its plan is then read once.
        const bool oneMaterial = classes.oneMaterial;
        const uint32_t firstId = materialIds[std::countr_zero(activeLanes)];
        uint16_t pending = 0;     // active lanes whose material's textures shade
        bool footprints = false;  // whether some lane's lookups filter over one
        if (oneMaterial) {
            const LaneTexturePlan& plan = texturePlans[firstId];
            if (plan.shades) pending = activeLanes, footprints = plan.footprints;
        } else {
            for (int lane = 0; lane < kPacketSize; ++lane) {
                if (!(activeLanes >> lane & 1)) continue;
                const LaneTexturePlan& plan = texturePlans[materialIds[lane]];
                if (!plan.shades) continue;
                pending |= uint16_t(1u << lane);
                footprints |= plan.footprints;
            }
        }
        if (!pending) return;
        SurfaceUvLanes uv;
        const uint16_t onMeshes =  // the lanes whose UVs come from triangles
            uint16_t(classes.onMeshes & pending);
        if (onMeshes) {
            setPacketSurfaceUvs(packet, onMeshes, surface.meshes, *seen.geometry,
                                footprints, surface.filmForward, surface.filmRight,
                                surface.filmDown, uv);
        }
        if (pending & ~onMeshes) {  // spheres: one point at a time
            if (uv.count == 0) uv.clear(1);
            for (int lane = 0; lane < kPacketSize; ++lane) {
                if ((pending & ~onMeshes) >> lane & 1)
                    uv.set(lane, surfaceUvAt(surfaceHit(packet, lane),
                                             packetLaneRay(packet, lane), surface));
            }
        }
        TermsAt<kPacketSize> terms;
        while (pending) {
            const uint32_t id = materialIds[std::countr_zero(pending)];
            uint16_t group = oneMaterial ? pending : 0;  // the pending lanes of `id`
            for (int lane = 0; lane < kPacketSize && !oneMaterial; ++lane)
                if ((pending >> lane & 1) && materialIds[lane] == id)
                    group |= uint16_t(1u << lane);
            pending &= uint16_t(~group);
            const Material& material = scene.materials[id];
            texturedLanes(material, scene.materialTextures[material.textures],
                          texturePlans[id].reads, *surface.textures, uv, group, terms,
                          lanes.normalX, lanes.normalY, lanes.normalZ);
            lanes.setMaterials(group, material, terms.ambient, terms.diffuse,
                               terms.specular, terms.shininess, terms.emission,
                               surface.lighting);
        }
    }

    // Each active lane's samples of lights with a shape, into its counters (illum info).
    void countLightSamples(const ShadingLanes& lanes, const int* active,
                           PathCounters* counters) const {
        for (const Light& light : surface.lighting.lights) {
            if (hasOneSample(light)) continue;
            int counts[kShadingLanes];
            laneSampleCounts(light, lanes, counts);
            for (int lane = 0; lane < kPacketSize; ++lane) {
                if (active[lane]) counters[lane].lightSamples += uint32_t(counts[lane]);
            }
        }
    }

    // Each valid lane's visible triangle id and eye distance (unit directions: t).
    void recordIds(const PrimaryPacket& packet, const int* valid, int x0, int y0,
                   RenderResult& result) const {
        for (int lane = 0; lane < kPacketSize; ++lane) {
            if (!valid[lane]) continue;
            size_t pixel =
                size_t(y0 + lane / kPacketSide) * size_t(result.image.width()) +
                size_t(x0 + lane % kPacketSide);
            uint32_t geometry = packet.hits.geometryId[lane],
                     primitive = packet.hits.primitiveId[lane];
            bool hit = geometry != kNoGeometry;
            result.primitiveIds[pixel] =
                !hit || surface.isEmitter(geometry) ? kNoPrimitive
                : geometry == surface.sphereGeometryId
                    ? uint32_t(scene.triangleCount()) + primitive
                    : surface.meshes[geometry].records[primitive].triangleId;
            result.depth[pixel] =
                hit ? packet.hits.t[lane] : std::numeric_limits<float>::infinity();
        }
    }
};

void renderTiles(const Scene& scene, const EmbreeScene& embreeScene,
                 const RenderOptions& options, RenderResult& result) {
    int width = scene.camera.width, height = scene.camera.height;
    RenderStats& stats = result.stats;
    Camera camera(scene.camera, width, height);
    std::atomic<uint64_t> nonFinite{0};
    SampleGrid grid = samplesPerAxis(scene.settings.samplesPerPixel);
    stats.samplesPerPixel = grid.samples();
    SurfaceContext surface = makeSurfaceContext(scene, embreeScene.shadingMeshes(),
                                                embreeScene.sphereGeometryId(),
                                                embreeScene.firstEmitterGeometryId());
    setSurfaceTextures(surface, options.textures, camera);
    ShadowContext shadows(scene, surface.lighting.lights, embreeScene.impl().scene,
                          surface.meshes, surface.sphereGeometryId);
    shadows.geometry = &embreeScene.impl().hitGeometry;
    shadows.textures = surface.textures;
    if (compiledWith(kShadows) && shadows.any) surface.shadows = &shadows;
    TileRenderer renderer{scene,
                          camera,
                          embreeScene.impl().seen(surface.textures),
                          surface,
                          MaterialTable(scene.materials, surface.lighting),
                          makeTransmissionContext(scene, embreeScene, surface),
                          grid,
                          nonFinite};

    size_t pixels = size_t(width) * size_t(height);
    if (options.diagnostics) result.diagnostics.assign(pixels, {});
    if (options.ids) {
        result.primitiveIds.assign(pixels, kNoPrimitive);
        result.depth.assign(pixels, std::numeric_limits<float>::infinity());
    }
    // Each tile's counters in a slot of its own, summed after the render: atomics per
    // tile on one shared cache line cost 3% of a Phong render.
    int tiles = tileCount(width, height, kTileSize);
    std::vector<PathCounters> tileCounters(static_cast<size_t>(tiles));
    std::atomic<int> tilesDone{0};
    std::vector<uint32_t> tilePixels;  // with a tile source: which tiles were rendered
    if (options.tiles) tilePixels.assign(size_t(tiles), 0);
    auto start = std::chrono::steady_clock::now();
    forEachTileInParallel(
        width, height,
        [&](const Tile& tile) {
            tileCounters[size_t(tile.index)] = renderer.renderTile(tile, result);
            if (options.tiles) {
                tilePixels[size_t(tile.index)] =
                    uint32_t((tile.x1 - tile.x0) * (tile.y1 - tile.y0));
                options.tiles->finished(tile, result);
            }
            if (options.progress) options.progress(tilesDone.fetch_add(1) + 1, tiles);
        },
        options.tiles);
    for (const PathCounters& counters : tileCounters) {  // in 64 bits
        stats.secondaryRays += counters.secondaryRays;
        stats.totalInternalReflections += counters.totalInternalReflections;
        stats.depthCutoffs += counters.depthCutoffs;
        stats.mirrorRays += counters.mirrorRays;
        stats.bailouts += counters.bailouts;
        stats.shadowRays += counters.shadowRays;
        stats.lightSamples += counters.lightSamples;
    }
    stats.renderSeconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    uint64_t pixelsRendered = uint64_t(width) * uint64_t(height);
    if (options.tiles) {
        pixelsRendered = 0;
        for (uint32_t count : tilePixels) pixelsRendered += count;
    }
    stats.primaryRays = pixelsRendered * uint64_t(stats.samplesPerPixel);
    stats.nonFinitePixels = nonFinite.load();
}

RenderResult emptyResult(const Scene& scene) {
    RenderResult result;
    result.image = Image(scene.camera.width, scene.camera.height);
    result.stats.width = scene.camera.width;
    result.stats.height = scene.camera.height;
    result.stats.triangles = scene.triangleCount();
    result.stats.spheres = scene.spheres.size();
    return result;
}

tbb::task_arena makeArena(int threads) {
    return tbb::task_arena(threads > 0 ? arenaThreads(threads)
                                       : tbb::task_arena::automatic);
}

}  // namespace

RenderResult renderRaycast(const Scene& scene, const RenderOptions& options) {
    RenderResult result = emptyResult(scene);
    makeArena(options.threads).execute([&] {
        EmbreeScene embreeScene(scene);
        result.stats.buildSeconds = embreeScene.buildSeconds();
        renderTiles(scene, embreeScene, options, result);
    });
    return result;
}

RenderResult renderRaycast(const Scene& scene, const EmbreeScene& embreeScene,
                           const RenderOptions& options) {
    RenderResult result = emptyResult(scene);
    result.stats.buildSeconds = embreeScene.buildSeconds();
    makeArena(options.threads).execute([&] {
        renderTiles(scene, embreeScene, options, result);
    });
    return result;
}

}  // namespace illum
