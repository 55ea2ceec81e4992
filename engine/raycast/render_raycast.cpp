#include "engine/raycast/render_raycast.h"

#include <tbb/blocked_range2d.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <atomic>
#include <chrono>
#include <cmath>

#include "engine/raycast/embree_scene.h"
#include "engine/raycast/embree_scene_impl.h"
#include "engine/raycast/surface.h"
#include "engine/render/sampling.h"

namespace illum {

namespace {

constexpr int kPacketSide = 4;  // 4x4 pixels: one RTCRayHit16
constexpr int kPacketSize = kPacketSide * kPacketSide;

struct TileRenderer {
    const Scene& scene;
    const Camera& camera;
    RTCScene rtcScene;
    SurfaceContext surface;
    int samplesPerAxis;
    std::atomic<uint64_t>& nonFinitePixels;

    void renderTile(int x0, int y0, int x1, int y1, Image& image) const {
        for (int py = y0; py < y1; py += kPacketSide) {
            for (int px = x0; px < x1; px += kPacketSide) {
                renderPacket(px, py, std::min(px + kPacketSide, x1),
                             std::min(py + kPacketSide, y1), image);
            }
        }
    }

    void renderPacket(int x0, int y0, int x1, int y1, Image& image) const {
        Color sums[kPacketSize] = {};
        int samples = samplesPerAxis * samplesPerAxis;
        for (int sample = 0; sample < samples; ++sample) {
            alignas(64) RTCRayHit16 packet;
            alignas(64) int valid[kPacketSize];
            Ray rays[kPacketSize];
            for (int lane = 0; lane < kPacketSize; ++lane) {
                int x = x0 + lane % kPacketSide, y = y0 + lane / kPacketSide;
                valid[lane] = x < x1 && y < y1 ? -1 : 0;
                Vec2 offset = stratifiedOffset(x, y, sample, samplesPerAxis);
                rays[lane] = camera.primaryRay(float(x) + offset.x, float(y) + offset.y);
                setLane(packet, lane, rays[lane]);
            }
            RTCIntersectContext context;
            rtcInitIntersectContext(&context);
            context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
            rtcIntersect16(valid, rtcScene, &context, &packet);
            for (int lane = 0; lane < kPacketSize; ++lane) {
                if (!valid[lane]) continue;
                sums[lane] += shadeLane(packet, lane, rays[lane]);
            }
        }
        float weight = 1.0f / float(samples);
        for (int lane = 0; lane < kPacketSize; ++lane) {
            int x = x0 + lane % kPacketSide, y = y0 + lane / kPacketSide;
            if (x >= x1 || y >= y1) continue;
            Color pixel = sums[lane] * weight;
            if (!std::isfinite(pixel.r + pixel.g + pixel.b)) {
                pixel = Color(0.0f);
                nonFinitePixels.fetch_add(1, std::memory_order_relaxed);
            }
            image.at(x, y) = pixel;
        }
    }

    static void setLane(RTCRayHit16& packet, int lane, const Ray& ray) {
        packet.ray.org_x[lane] = ray.origin.x;
        packet.ray.org_y[lane] = ray.origin.y;
        packet.ray.org_z[lane] = ray.origin.z;
        packet.ray.dir_x[lane] = ray.direction.x;
        packet.ray.dir_y[lane] = ray.direction.y;
        packet.ray.dir_z[lane] = ray.direction.z;
        packet.ray.tnear[lane] = ray.tMin;
        packet.ray.tfar[lane] = ray.tMax;
        packet.ray.time[lane] = 0.0f;
        packet.ray.mask[lane] = ~0u;
        packet.ray.id[lane] = unsigned(lane);
        packet.ray.flags[lane] = 0;
        packet.hit.geomID[lane] = RTC_INVALID_GEOMETRY_ID;
    }

    Color shadeLane(const RTCRayHit16& packet, int lane, const Ray& ray) const {
        if (packet.hit.geomID[lane] == RTC_INVALID_GEOMETRY_ID) return scene.background;
        SurfaceHit hit{packet.hit.geomID[lane], packet.hit.primID[lane], packet.hit.u[lane],
                       packet.hit.v[lane], packet.ray.tfar[lane]};
        return shadeSurface(hit, ray, surface);
    }
};

int samplesPerAxis(int samplesPerPixel) {
    int n = int(std::lround(std::sqrt(double(samplesPerPixel))));
    return std::max(n, 1);
}

}  // namespace

RenderResult renderRaycast(const Scene& scene, const RenderOptions& options) {
    int width = scene.camera.width, height = scene.camera.height;
    RenderResult result{Image(width, height), RenderStats{}};
    RenderStats& stats = result.stats;
    stats.width = width;
    stats.height = height;
    stats.triangles = scene.triangleCount();
    stats.spheres = scene.spheres.size();

    tbb::task_arena arena(options.threads > 0 ? options.threads
                                              : tbb::task_arena::automatic);
    arena.execute([&] {
        EmbreeScene embreeScene(scene);
        stats.buildSeconds = embreeScene.buildSeconds();
        Camera camera(scene.camera, width, height);
        std::atomic<uint64_t> nonFinite{0};
        int perAxis = samplesPerAxis(scene.settings.samplesPerPixel);
        stats.samplesPerPixel = perAxis * perAxis;
        TileRenderer renderer{scene, camera, embreeScene.impl().scene,
                              makeSurfaceContext(scene, embreeScene.sphereGeometryId()),
                              perAxis, nonFinite};

        int tilesX = (width + kTileSize - 1) / kTileSize;
        int tilesY = (height + kTileSize - 1) / kTileSize;
        std::atomic<int> tilesDone{0};
        auto start = std::chrono::steady_clock::now();
        tbb::parallel_for(
            tbb::blocked_range2d<int>(0, tilesY, 1, 0, tilesX, 1),
            [&](const tbb::blocked_range2d<int>& range) {
                for (int ty = range.rows().begin(); ty < range.rows().end(); ++ty) {
                    for (int tx = range.cols().begin(); tx < range.cols().end(); ++tx) {
                        int x0 = tx * kTileSize, y0 = ty * kTileSize;
                        renderer.renderTile(x0, y0, std::min(x0 + kTileSize, width),
                                            std::min(y0 + kTileSize, height), result.image);
                        int done = tilesDone.fetch_add(1) + 1;
                        if (options.progress) options.progress(done, tilesX * tilesY);
                    }
                }
            });
        stats.renderSeconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        stats.primaryRays = uint64_t(width) * uint64_t(height) * uint64_t(stats.samplesPerPixel);
        stats.nonFinitePixels = nonFinite.load();
    });
    return result;
}

}  // namespace illum
