// Shaded ray-cast render against Embree alone on the same primary rays, measured side by
// side in one run (docs/performance.md). Usage:
//   illum_bench [--models DIR] [--width W --height H] [--threads N] [google benchmark flags]
// DIR defaults to ../shared/models beside the repository.

#include <benchmark/benchmark.h>
#include <tbb/task_arena.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "engine/image/image_io.h"
#include "engine/raycast/embree_scene.h"
#include "engine/raycast/render_raycast.h"
#include "engine/raycast/trace_only.h"
#include "engine/scene/scene_file.h"
#include "bench/bench_support.h"

namespace {

using namespace illum;

struct Options {
    std::string modelsDir = ILLUM_DEFAULT_MODELS_DIR;
    int width = 1920, height = 1080, threads = 0, repetitions = 5;
    std::string writeDir;  // when set, each scene's shaded render is saved there as PNG
};

struct BenchScene {
    std::string name;
    Scene scene;
    std::unique_ptr<EmbreeScene> embree;
};

struct Bounds {
    Vec3 lower{1e30f}, upper{-1e30f};
    Vec3 center() const { return 0.5f * (lower + upper); }
    Vec3 extent() const { return upper - lower; }
};

Bounds meshBounds(const Scene& scene) {
    Bounds bounds;
    for (const TriangleMesh& mesh : scene.meshes) {
        for (const Vec3& p : mesh.positions) {
            bounds.lower = glm::min(bounds.lower, p);
            bounds.upper = glm::max(bounds.upper, p);
        }
    }
    return bounds;
}

// An object seen from -z (the armadillo's front), zoomed in so that it covers most of
// the frame.
void frameFromOutside(Scene& scene) {
    Bounds bounds = meshBounds(scene);
    Vec3 extent = bounds.extent(), center = bounds.center();
    float halfFov = radians(scene.camera.fovYDegrees) * 0.5f;
    float distance = 0.5f * extent.z + 0.14f * extent.y / std::tan(halfFov);
    center.y += 0.12f * extent.y;  // the chest
    scene.camera.lookAt = center;
    scene.camera.eye = center - Vec3(0.0f, 0.0f, distance);
    float r = glm::length(extent);
    scene.lights = {PointLight{Color(0.8f), center + Vec3(r, r, -r), Attenuation{}},
                    PointLight{Color(0.5f), center + Vec3(-r, 0.2f * r, -r), Attenuation{}}};
}

// The conference room from inside, from one corner across the table.
void frameFromInside(Scene& scene) {
    scene.camera.eye = Vec3(1500, 500, -900);
    scene.camera.lookAt = Vec3(0, 150, 0);
    scene.camera.fovYDegrees = 60.0f;
    scene.lights = {PointLight{Color(0.7f), Vec3(333, 550, -193), Attenuation{}},
                    PointLight{Color(0.4f), Vec3(1200, 550, -700), Attenuation{}}};
}

BenchScene loadBenchScene(const std::string& name, const std::string& objPath, bool inside,
                          const Options& options) {
    BenchScene bench{name, Scene{}, nullptr};
    Scene& scene = bench.scene;
    Material material;
    material.name = "default";
    material.ambient = Color(0.1f);
    material.diffuse = Color(0.7f);
    material.specular = Color(0.3f);
    material.shininess = 32.0f;
    scene.materials = {material};
    scene.ambientIntensity = Color(0.2f);
    scene.camera.width = options.width;
    scene.camera.height = options.height;
    scene.camera.fovYDegrees = 40.0f;
    scene.settings.shading = ShadingMode::Phong;
    loadObjMesh(objPath, Mat4(1.0f), "bench", scene);
    if (inside) {
        frameFromInside(scene);
    } else {
        frameFromOutside(scene);
    }
    tbb::task_arena arena(options.threads > 0 ? options.threads : tbb::task_arena::automatic);
    arena.execute([&] { bench.embree = std::make_unique<EmbreeScene>(scene); });
    return bench;
}

double seconds(std::chrono::steady_clock::duration d) {
    return std::chrono::duration<double>(d).count();
}

void registerBenchmarks(std::vector<BenchScene>& scenes, const Options& options) {
    for (BenchScene& bench : scenes) {
        BenchScene* b = &bench;
        int threads = options.threads;
        int repetitions = options.repetitions;
        auto tune = [repetitions](benchmark::internal::Benchmark* registered) {
            registered->UseManualTime()->Unit(benchmark::kMillisecond)->Repetitions(repetitions)
                ->ReportAggregatesOnly(true)->Iterations(2);
        };
        tune(benchmark::RegisterBenchmark(("build/" + b->name).c_str(),
                                          [b, threads](benchmark::State& state) {
            for (auto _ : state) {
                tbb::task_arena arena(threads > 0 ? threads : tbb::task_arena::automatic);
                double built = 0.0;
                arena.execute([&] { built = EmbreeScene(b->scene).buildSeconds(); });
                state.SetIterationTime(built);
            }
        }));
        for (auto [methodName, method] :
             {std::pair{"single", TraceMethod::Single}, {"packet16", TraceMethod::Packet16},
              {"stream", TraceMethod::Stream}}) {
            tune(benchmark::RegisterBenchmark(
                ("trace/" + b->name + "/" + methodName).c_str(),
                [b, threads, method = method](benchmark::State& state) {
                    Camera camera(b->scene.camera, b->scene.camera.width, b->scene.camera.height);
                    tbb::task_arena arena(threads > 0 ? threads : tbb::task_arena::automatic);
                    uint64_t hits = 0;
                    double rays = double(camera.width()) * camera.height(), megaRays = 0.0;
                    for (auto _ : state) {
                        auto start = std::chrono::steady_clock::now();
                        arena.execute([&] { hits = tracePrimaryRays(*b->embree, camera, method); });
                        double elapsed = seconds(std::chrono::steady_clock::now() - start);
                        state.SetIterationTime(elapsed);
                        megaRays += rays / elapsed * 1e-6;
                    }
                    state.counters["hit_fraction"] = double(hits) / rays;
                    state.counters["Mrays/s"] =
                        benchmark::Counter(megaRays, benchmark::Counter::kAvgIterations);
                }));
        }
        tune(benchmark::RegisterBenchmark(("shaded/" + b->name + "/phong").c_str(),
                                          [b, threads](benchmark::State& state) {
            RenderOptions renderOptions;
            renderOptions.threads = threads;
            double megaRays = 0.0;
            for (auto _ : state) {
                RenderStats stats = renderRaycast(b->scene, *b->embree, renderOptions).stats;
                state.SetIterationTime(stats.renderSeconds);
                megaRays += stats.megaRaysPerSecond();
            }
            state.counters["Mrays/s"] =
                benchmark::Counter(megaRays, benchmark::Counter::kAvgIterations);
        }));
    }
}

void printSummary(const std::vector<BenchScene>& scenes, const bench::MedianCollector& collector,
                  const Options& options) {
    auto median = [&](const std::string& key) {
        auto found = collector.medianMilliseconds.find(key);
        return found == collector.medianMilliseconds.end() ? 0.0 : found->second;
    };
    std::printf("\nSummary (median of %d, ms; %dx%d, 1 spp, %s threads)\n",
                options.repetitions, options.width, options.height,
                options.threads > 0 ? std::to_string(options.threads).c_str() : "all");
    std::printf("| scene | triangles | BVH build | trace single | trace packet16 | "
                "trace stream | shaded Phong | shaded Mrays/s | shaded / fastest trace |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|\n");
    for (const BenchScene& b : scenes) {
        double single = median("trace/" + b.name + "/single");
        double packet = median("trace/" + b.name + "/packet16");
        double stream = median("trace/" + b.name + "/stream");
        double shaded = median("shaded/" + b.name + "/phong");
        double fastest = std::min(packet, std::min(stream, single));
        double rays = double(options.width) * options.height;
        std::printf("| %s | %zu | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f | %.2f |\n",
                    b.name.c_str(), b.scene.triangleCount(), median("build/" + b.name), single,
                    packet, stream, shaded, rays / (shaded * 1e-3) * 1e-6, shaded / fastest);
    }
}

Options parseOptions(int& argc, char** argv) {
    Options options;
    bench::CommonOptions common{options.modelsDir, options.width, options.height,
                                options.threads, options.repetitions};
    bench::parseCommonOptions(argc, argv, common, [&](const std::string& flag,
                                                      const std::string& value) {
        if (flag != "--write") return false;
        options.writeDir = value;
        return true;
    });
    options.modelsDir = common.modelsDir;
    options.width = common.width;
    options.height = common.height;
    options.threads = common.threads;
    options.repetitions = common.repetitions;
    return options;
}

}  // namespace

int main(int argc, char** argv) {
    Options options = parseOptions(argc, argv);
    benchmark::Initialize(&argc, argv);
    std::vector<BenchScene> scenes;
    try {
        scenes.push_back(loadBenchScene(
            "conference", options.modelsDir + "/conference/conference.obj.gz", true, options));
        scenes.push_back(loadBenchScene(
            "armadillo", options.modelsDir + "/armadillo/armadillo.obj.gz", false, options));
    } catch (const std::exception& e) {
        std::fprintf(stderr, "illum_bench: %s\n(pass --models DIR with the models)\n", e.what());
        return 1;
    }
    for (const BenchScene& b : scenes) {
        if (options.writeDir.empty()) break;
        std::string path = options.writeDir + "/bench-" + b.name + ".png";
        writeImage(path, renderRaycast(b.scene, *b.embree).image, {});
        std::printf("wrote %s\n", path.c_str());
    }
    registerBenchmarks(scenes, options);
    bench::MedianCollector collector;
    benchmark::RunSpecifiedBenchmarks(&collector);
    printSummary(scenes, collector, options);
    benchmark::Shutdown();
    return 0;
}
