// Throughput (docs/performance.md): the shaded ray-cast render against Embree alone on
// the same primary rays, the BVH build against Embree's default build, 1 thread against
// all, and the render time at three image sizes, all measured side by side in one run.
// Usage:
//   illum_bench [--models DIR] [--width W --height H] [--threads N] [--repetitions R]
//               [--write DIR] [--bvh fast|compact] [google benchmark flags]
//   illum_bench --memory [--models DIR] [--bvh fast|compact]
//                                  peak memory per triangle for the armadillo
// DIR defaults to ../shared/models beside the repository.

#include <benchmark/benchmark.h>
#include <tbb/task_arena.h>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "bench/bench_scenes.h"
#include "bench/bench_support.h"
#include "bench/trace_only.h"
#include "engine/image/image_io.h"
#include "engine/raycast/embree_scene.h"
#include "engine/raycast/render_raycast.h"
#include "engine/scene/settings.h"

namespace {

using namespace illum;
using bench::BenchScene;

struct Options {
    bench::CommonOptions common{ILLUM_DEFAULT_MODELS_DIR, 1920, 1080, 0, 5};
    std::string writeDir;  // when set, each scene's shaded render is saved there as PNG
    bool memory = false;   // measure peak memory instead of time
    BvhLayout bvh = BvhLayout::Fast;
};

// Image sizes for the pixel-count series, as multiples of the main size's sides.
constexpr double kSideScales[] = {0.5, 1.0, 2.0};

double seconds(std::chrono::steady_clock::duration d) {
    return std::chrono::duration<double>(d).count();
}

// Both builds start from the heap a fresh `illum render` has: EmbreeScene hands its freed
// temporaries back to the system (malloc_trim), so, without this, its builds would page
// in fresh memory while the default build reused the pages freed before it.
void coldHeap() {
#if defined(__GLIBC__)
    malloc_trim(0);
#endif
}

// The models, under --models.
constexpr const char* kConference = "/conference/conference.obj.gz";
constexpr const char* kArmadillo = "/armadillo/armadillo.obj.gz";
constexpr const char* kSponza = "/sponza-dabrovic/sponza.obj";

std::vector<BenchScene> loadScenes(const Options& options) {
    const bench::CommonOptions& o = options.common;
    std::vector<BenchScene> scenes;
    struct Source {
        const char* name;
        const char* path;
        bench::Framing framing;
    };
    for (const Source& source :
         {Source{"conference", kConference, bench::Framing::ConferenceCorner},
          Source{"armadillo", kArmadillo, bench::Framing::ObjectFront},
          Source{"sponza", kSponza, bench::Framing::SponzaAtrium}}) {
        scenes.push_back(bench::loadBenchScene(source.name, o.modelsDir + source.path,
                                               source.framing, o.width, o.height,
                                               o.threads, options.bvh));
    }
    return scenes;
}

Scene resized(const Scene& scene, double sideScale) {
    Scene copy = scene;
    copy.camera.width = std::max(1, int(std::lround(scene.camera.width * sideScale)));
    copy.camera.height = std::max(1, int(std::lround(scene.camera.height * sideScale)));
    return copy;
}

std::string sizeName(const Scene& scene) {
    return std::to_string(scene.camera.width) + "x" + std::to_string(scene.camera.height);
}

void registerBenchmarks(std::vector<BenchScene>& scenes, std::vector<Scene>& sizedScenes,
                        const Options& options) {
    int threads = options.common.threads;
    int repetitions = options.common.repetitions;
    auto tune = [repetitions](benchmark::internal::Benchmark* registered) {
        registered->UseManualTime()
            ->Unit(benchmark::kMillisecond)
            ->Repetitions(repetitions)
            ->ReportAggregatesOnly(true)
            ->Iterations(2);
    };
    auto shaded = [&](const std::string& name, const Scene* scene,
                      const EmbreeScene* embree, int renderThreads) {
        tune(benchmark::RegisterBenchmark(name.c_str(), [=](benchmark::State& state) {
            RenderOptions renderOptions;
            renderOptions.threads = renderThreads;
            double megaRays = 0.0;
            for (auto _ : state) {
                RenderStats stats = renderRaycast(*scene, *embree, renderOptions).stats;
                state.SetIterationTime(stats.renderSeconds);
                megaRays += stats.megaRaysPerSecond();
            }
            state.counters["Mrays/s"] =
                benchmark::Counter(megaRays, benchmark::Counter::kAvgIterations);
        }));
    };
    auto traced = [&](const std::string& name, const Scene* scene, const BenchScene* b,
                      TraceMethod method, int traceThreads) {
        tune(benchmark::RegisterBenchmark(name.c_str(), [=](benchmark::State& state) {
            Camera camera(scene->camera, scene->camera.width, scene->camera.height);
            tbb::task_arena arena(traceThreads > 0 ? traceThreads
                                                   : tbb::task_arena::automatic);
            uint64_t hits = 0;
            double rays = double(camera.width()) * camera.height(), megaRays = 0.0;
            for (auto _ : state) {
                auto start = std::chrono::steady_clock::now();
                arena.execute(
                    [&] { hits = tracePrimaryRays(*b->embree, camera, method); });
                double elapsed = seconds(std::chrono::steady_clock::now() - start);
                state.SetIterationTime(elapsed);
                megaRays += rays / elapsed * 1e-6;
            }
            state.counters["hit_fraction"] = double(hits) / rays;
            state.counters["Mrays/s"] =
                benchmark::Counter(megaRays, benchmark::Counter::kAvgIterations);
        }));
    };
    auto tracedWithShadows = [&](const std::string& name, const Scene* scene,
                                 const BenchScene* b, int traceThreads) {
        tune(benchmark::RegisterBenchmark(name.c_str(), [=](benchmark::State& state) {
            Camera camera(scene->camera, scene->camera.width, scene->camera.height);
            tbb::task_arena arena(traceThreads > 0 ? traceThreads
                                                   : tbb::task_arena::automatic);
            uint64_t hits = 0, shadowRays = 0;
            double megaRays = 0.0;
            for (auto _ : state) {
                auto start = std::chrono::steady_clock::now();
                arena.execute([&] {
                    shadowRays = tracePrimaryAndShadowRays(*b->embree, camera,
                                                           scene->lights, hits);
                });
                double elapsed = seconds(std::chrono::steady_clock::now() - start);
                state.SetIterationTime(elapsed);
                double rays =
                    double(camera.width()) * camera.height() + double(shadowRays);
                megaRays += rays / elapsed * 1e-6;
            }
            state.counters["shadow_rays"] = double(shadowRays);
            state.counters["Mrays/s"] =
                benchmark::Counter(megaRays, benchmark::Counter::kAvgIterations);
        }));
    };
    // No reallocation below: the benchmarks keep pointers into it.
    sizedScenes.reserve(scenes.size() * (std::size(kSideScales) + 1));
    for (BenchScene& bench : scenes) {
        BenchScene* b = &bench;
        tune(benchmark::RegisterBenchmark(
            ("build/" + b->name).c_str(), [b, threads](benchmark::State& state) {
                for (auto _ : state) {
                    tbb::task_arena arena(threads > 0 ? threads
                                                      : tbb::task_arena::automatic);
                    double built = 0.0;
                    coldHeap();
                    arena.execute([&] { built = EmbreeScene(b->scene).buildSeconds(); });
                    state.SetIterationTime(built);
                }
            }));
        tune(benchmark::RegisterBenchmark(
            ("build/" + b->name + "/embree-default").c_str(),
            [b, threads](benchmark::State& state) {
                for (auto _ : state) {
                    tbb::task_arena arena(threads > 0 ? threads
                                                      : tbb::task_arena::automatic);
                    double built = 0.0;
                    coldHeap();
                    arena.execute([&] { built = embreeDefaultBuildSeconds(b->scene); });
                    state.SetIterationTime(built);
                }
            }));
        for (auto [methodName, method] : {std::pair{"single", TraceMethod::Single},
                                          {"packet16", TraceMethod::Packet16},
                                          {"stream", TraceMethod::Stream}}) {
            traced("trace/" + b->name + "/" + methodName, &b->scene, b, method, threads);
        }
        traced("trace/" + b->name + "/packet16/1-thread", &b->scene, b,
               TraceMethod::Packet16, 1);
        shaded("shaded/" + b->name + "/phong", &b->scene, b->embree.get(), threads);
        shaded("shaded/" + b->name + "/phong/1-thread", &b->scene, b->embree.get(), 1);
        Scene& withShadows = sizedScenes.emplace_back(b->scene);
        withShadows.settings.shadows = true;
        shaded("shadows/" + b->name + "/shaded", &withShadows, b->embree.get(), threads);
        tracedWithShadows("shadows/" + b->name + "/trace", &withShadows, b, threads);
        for (double scale : kSideScales) {
            if (scale == 1.0) continue;
            const Scene& sized = sizedScenes.emplace_back(resized(b->scene, scale));
            shaded("shaded/" + b->name + "/phong/" + sizeName(sized), &sized,
                   b->embree.get(), threads);
            traced("trace/" + b->name + "/packet16/" + sizeName(sized), &sized, b,
                   TraceMethod::Packet16, threads);
        }
    }
}

void printSummary(const std::vector<BenchScene>& scenes,
                  const bench::MedianCollector& collector, const Options& options) {
    const bench::CommonOptions& o = options.common;
    auto median = [&](const std::string& key) {
        auto found = collector.medianMilliseconds.find(key);
        return found == collector.medianMilliseconds.end() ? 0.0 : found->second;
    };
    std::printf("\nSummary (median of %d, ms; %dx%d, 1 spp, %s threads)\n", o.repetitions,
                o.width, o.height,
                o.threads > 0 ? std::to_string(o.threads).c_str() : "all");
    std::printf(
        "| scene | triangles | BVH build (illum, medium) | Embree default build | "
        "trace single | trace packet16 | trace stream | shaded Phong | shaded Mrays/s | "
        "shaded / fastest trace |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
    for (const BenchScene& b : scenes) {
        if (median("shaded/" + b.name + "/phong") == 0.0) continue;  // filtered out
        double single = median("trace/" + b.name + "/single");
        double packet = median("trace/" + b.name + "/packet16");
        double stream = median("trace/" + b.name + "/stream");
        double shaded = median("shaded/" + b.name + "/phong");
        double fastest = std::min(packet, std::min(stream, single));
        double rays = double(o.width) * o.height;
        std::printf(
            "| %s | %zu | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f | %.2f |\n",
            b.name.c_str(), b.scene.triangleCount(), median("build/" + b.name),
            median("build/" + b.name + "/embree-default"), single, packet, stream, shaded,
            rays / (shaded * 1e-3) * 1e-6, shaded / fastest);
    }
    std::printf("\nThreads: shaded Phong at %dx%d\n", o.width, o.height);
    std::printf(
        "| scene | shaded, 1 thread ms | shaded, %s threads ms | shaded speed-up | "
        "trace packet16 speed-up |\n|---|---|---|---|---|\n",
        o.threads > 0 ? std::to_string(o.threads).c_str() : "all");
    for (const BenchScene& b : scenes) {
        if (median("shaded/" + b.name + "/phong") == 0.0) continue;  // filtered out
        double one = median("shaded/" + b.name + "/phong/1-thread");
        double all = median("shaded/" + b.name + "/phong");
        double traceOne = median("trace/" + b.name + "/packet16/1-thread");
        double traceAll = median("trace/" + b.name + "/packet16");
        std::printf("| %s | %.1f | %.1f | %.2f | %.2f |\n", b.name.c_str(), one, all,
                    one / all, traceOne / traceAll);
    }
    std::printf(
        "\nShadows (render.shadows): shaded Phong with a shadow ray per lit pixel and "
        "light, against Embree tracing the same primary and shadow rays alone\n"
        "| scene | lights | shaded, no shadows ms | shaded with shadows ms | trace "
        "primary + "
        "shadow rays ms | with shadows / trace | cost per light ms |\n"
        "|---|---|---|---|---|---|---|\n");
    for (const BenchScene& b : scenes) {
        double with = median("shadows/" + b.name + "/shaded");
        if (with == 0.0) continue;  // filtered out
        double without = median("shaded/" + b.name + "/phong");
        double traced = median("shadows/" + b.name + "/trace");
        size_t lights = b.scene.lights.size();
        // A figure filtered out of the run shows as "-", and so does what needs it.
        auto cell = [](bool known, double value, const char* format) {
            char text[32] = "-";
            if (known) std::snprintf(text, sizeof text, format, value);
            return std::string(text);
        };
        std::printf("| %s | %zu | %s | %.1f | %s | %s | %s |\n", b.name.c_str(), lights,
                    cell(without > 0.0, without, "%.1f").c_str(), with,
                    cell(traced > 0.0, traced, "%.1f").c_str(),
                    cell(traced > 0.0, with / traced, "%.2f").c_str(),
                    cell(without > 0.0 && lights > 0,
                         (with - without) / double(std::max<size_t>(lights, 1)), "%.1f")
                        .c_str());
    }
    std::printf(
        "\nPixel count: shaded Phong and trace packet16 per image size (same view); "
        "ns per pixel\n| scene | size | shaded ms | shaded ns/pixel | trace ms | "
        "trace ns/pixel | shaded / trace |\n|---|---|---|---|---|---|---|\n");
    for (const BenchScene& b : scenes) {
        if (median("shaded/" + b.name + "/phong") == 0.0) continue;  // filtered out
        for (double scale : kSideScales) {
            Scene sized = resized(b.scene, scale);
            std::string suffix;
            if (scale != 1.0) suffix.append("/").append(sizeName(sized));
            double shaded = median("shaded/" + b.name + "/phong" + suffix);
            double traced = median("trace/" + b.name + "/packet16" + suffix);
            double pixels = double(sized.camera.width) * sized.camera.height;
            std::printf("| %s | %s | %.2f | %.1f | %.2f | %.1f | %.2f |\n",
                        b.name.c_str(), sizeName(sized).c_str(), shaded,
                        shaded * 1e6 / pixels, traced, traced * 1e6 / pixels,
                        shaded / traced);
        }
    }
}

// /proc/self/status fields in bytes ("VmRSS", "VmHWM").
size_t statusBytes(const char* field) {
    std::ifstream status("/proc/self/status");
    std::string line;
    size_t length = std::strlen(field);
    while (std::getline(status, line)) {
        if (line.compare(0, length, field) == 0 && line.size() > length &&
            line[length] == ':') {
            return size_t(std::stoull(line.substr(length + 1))) * 1024;  // kB
        }
    }
    return 0;
}

// Peak memory of loading, building and rendering the armadillo in this process: the
// high-water mark of its resident set above where it stood before loading (the peak is
// reset first through /proc/self/clear_refs), with what the large parts take.
int measureMemory(const Options& options) {
    const bench::CommonOptions& o = options.common;
    bool peakReset = static_cast<bool>(std::ofstream("/proc/self/clear_refs") << "5");
    size_t before = statusBytes("VmRSS");
    BenchScene b = bench::loadBenchScene("armadillo", o.modelsDir + kArmadillo,
                                         bench::Framing::ObjectFront, o.width, o.height,
                                         o.threads, options.bvh);
    size_t afterBuild = statusBytes("VmHWM");
    size_t residentAfterBuild = statusBytes("VmRSS");
    RenderOptions renderOptions;
    renderOptions.threads = o.threads;
    RenderResult result = renderRaycast(b.scene, *b.embree, renderOptions);
    size_t peak = statusBytes("VmHWM");
    double triangles = double(b.scene.triangleCount());
    size_t meshBytes = 0;
    for (const TriangleMesh& mesh : b.scene.meshes) meshBytes += mesh.bytes();
    size_t imageBytes = result.image.pixels().capacity() * sizeof(Color);
    auto perTriangle = [&](double bytes) { return bytes / triangles; };
    std::printf("Peak memory, armadillo (%zu triangles), %dx%d, %s BVH, %s threads%s\n",
                b.scene.triangleCount(), o.width, o.height,
                std::string(name(options.bvh)).c_str(),
                o.threads > 0 ? std::to_string(o.threads).c_str() : "all",
                peakReset ? "" : " (peak not reset: it includes start-up)");
    std::printf("| what | MB | bytes per triangle |\n|---|---|---|\n");
    auto row = [&](const char* what, double bytes) {
        std::printf("| %s | %.1f | %.1f |\n", what, bytes * 1e-6, perTriangle(bytes));
    };
    row("peak resident set above the start, load + build + render",
        double(peak - before));
    row("of which: peak after load + build (before the render)",
        double(afterBuild - before));
    row("the mesh (positions, normals, indices, materials)", double(meshBytes));
    row("the triangle records", double(b.embree->recordBytes()));
    row("Embree at most (BVH and buffers, by its memory monitor)",
        double(b.embree->peakEmbreeBytes()));
    row("resident after load + build", double(residentAfterBuild - before));
    row("Embree after the build", double(b.embree->embreeBytes()));
    row("the float image", double(imageBytes));
    row("peak less the image", double(peak - before) - double(imageBytes));
    return 0;
}

Options parseOptions(int& argc, char** argv) {
    Options options;
    int kept = 1;  // --memory takes no value: out before the common flags
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "--memory") == 0) {
            options.memory = true;
        } else {
            argv[kept++] = argv[i];
        }
    }
    argc = kept;
    bench::parseCommonOptions(argc, argv, options.common,
                              [&](const std::string& flag, const std::string& value) {
                                  if (flag == "--write") {
                                      options.writeDir = value;
                                      return true;
                                  }
                                  if (flag == "--bvh" && parseName<BvhLayout>(value)) {
                                      options.bvh = *parseName<BvhLayout>(value);
                                      return true;
                                  }
                                  return false;
                              });
    return options;
}

}  // namespace

int main(int argc, char** argv) {
    Options options = parseOptions(argc, argv);
    if (options.memory) {
        if (!bench::modelsPresent("illum_bench", options.common, {kArmadillo})) return 1;
        try {
            return measureMemory(options);
        } catch (const std::exception& e) {
            std::fprintf(stderr, "illum_bench: %s\n", e.what());
            return 1;
        }
    }
    if (!bench::modelsPresent("illum_bench", options.common,
                              {kConference, kArmadillo, kSponza})) {
        return 1;
    }
    bench::initializeInterleaved(argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 2;
    std::vector<BenchScene> scenes;
    try {
        scenes = loadScenes(options);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "illum_bench: %s\n", e.what());
        return 1;
    }
    for (const BenchScene& b : scenes) {
        if (options.writeDir.empty()) break;
        std::string path = options.writeDir + "/bench-" + b.name + ".png";
        writeImage(path, renderRaycast(b.scene, *b.embree).image, {});
        std::printf("wrote %s\n", path.c_str());
    }
    std::vector<Scene> sizedScenes;
    registerBenchmarks(scenes, sizedScenes, options);
    bench::MedianCollector collector;
    benchmark::RunSpecifiedBenchmarks(&collector);
    printSummary(scenes, collector, options);
    benchmark::Shutdown();
    return 0;
}
