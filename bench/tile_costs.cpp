// What each tile of a render costs, for the distributed render's scaling model
// (bench/mpi_model.py, docs/scaling.md): the scene is read and its BVH built once,
// as every rank of `mpirun illum render` does, then rendered --runs times through a
// TileSource that hands out every tile once, in index order (row-major, as rank 0 deals
// them). A tile's time runs from next() handing it out to finished() on the thread that
// rendered it (steady_clock); each tile keeps its median over the runs. One untimed
// render first warms the caches. Usage:
//   illum_tile_costs SCENE.json|conference [--models DIR] [--width W --height H]
//                    [--runs R] [--threads N] [--build-threads N] [--csv OUT.csv]
// `conference` is illum_bench's conference room (bench/bench_scenes.h), read from
// --models. The render has --threads threads (default 1), the BVH build
// --build-threads (default: --threads), as a rank of that many threads would. Writes
// OUT.csv as tile,x0,y0,x1,y1,seconds and prints a summary.

#include <sys/resource.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "bench/bench_scenes.h"
#include "bench/bench_support.h"
#include "engine/raycast/embree_scene.h"
#include "engine/raycast/render_raycast.h"
#include "engine/render/tiles.h"
#include "engine/scene/scene_file.h"

namespace illum {
namespace {

using Clock = std::chrono::steady_clock;

double seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

// The process's peak resident set so far, in bytes (Linux reports kilobytes).
double peakRssBytes() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return double(usage.ru_maxrss) * 1024.0;
}

// Every tile once, in index order, each timed from next() to finished(). Each index is
// touched by the one thread that took it, so the slots need no lock.
class TimedTiles : public TileSource {
  public:
    explicit TimedTiles(int count)
        : count_(count), started_(size_t(count)), seconds_(size_t(count), 0.0) {}

    int next() override {
        int index = next_.fetch_add(1);
        if (index >= count_) return -1;
        started_[size_t(index)] = Clock::now();
        return index;
    }
    void finished(const Tile& tile, const RenderResult&) override {
        seconds_[size_t(tile.index)] =
            seconds(Clock::now() - started_[size_t(tile.index)]);
    }
    const std::vector<double>& tileSeconds() const { return seconds_; }

  private:
    int count_;
    std::atomic<int> next_{0};
    std::vector<Clock::time_point> started_;
    std::vector<double> seconds_;
};

double median(std::vector<double> values) {
    std::sort(values.begin(), values.end());
    size_t n = values.size();
    return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

// Nearest rank: the smallest value with at least `percent`% of the values at or below it.
double percentile(const std::vector<double>& sorted, double percent) {
    size_t rank = size_t(std::ceil(percent / 100.0 * double(sorted.size())));
    return sorted[std::clamp<size_t>(rank, 1, sorted.size()) - 1];
}

struct Options {
    bench::CommonOptions common{ILLUM_DEFAULT_MODELS_DIR, 1920, 1080, 1, 5};
    int buildThreads = -1;  // -1: --threads
    std::string scenePath, csvPath;
};

constexpr const char* kConference = "/conference/conference.obj.gz";  // under --models

// The scene, sized, and the bytes rank 0 would share for it: the scene file, or the
// conference room's OBJ and MTL (a scene file's meshes are not counted).
Scene loadScene(const Options& options, double& sceneBytes) {
    const bench::CommonOptions& o = options.common;
    if (options.scenePath == "conference") {
        std::string obj = o.modelsDir + kConference;
        std::string mtl =
            std::filesystem::path(obj).replace_filename("conference.mtl").string();
        sceneBytes =
            double(std::filesystem::file_size(obj) +
                   (std::filesystem::exists(mtl) ? std::filesystem::file_size(mtl) : 0));
        return bench::benchScene(obj, bench::Framing::ConferenceCorner, o.width,
                                 o.height);
    }
    Scene scene = parseSceneFile(options.scenePath);
    sceneBytes = double(std::filesystem::file_size(options.scenePath));
    scene.camera.width = o.width;
    scene.camera.height = o.height;
    return scene;
}

int run(const Options& options) {
    const bench::CommonOptions& o = options.common;
    double loadAtStart = 0.0;
    getloadavg(&loadAtStart, 1);
    double sceneBytes = 0.0;
    Clock::time_point start = Clock::now();
    Scene scene = loadScene(options, sceneBytes);
    double parseSeconds = seconds(Clock::now() - start), parseRss = peakRssBytes();
    int buildThreads = options.buildThreads >= 0 ? options.buildThreads : o.threads;
    tbb::task_arena arena(buildThreads > 0 ? buildThreads : tbb::task_arena::automatic);
    std::unique_ptr<EmbreeScene> embree;
    start = Clock::now();
    arena.execute([&] { embree = std::make_unique<EmbreeScene>(scene); });
    double bvhSeconds = seconds(Clock::now() - start), bvhRss = peakRssBytes();

    int width = scene.camera.width, height = scene.camera.height;
    int count = tileCount(width, height, kTileSize);
    RenderOptions renderOptions;
    renderOptions.threads = o.threads;
    {
        TimedTiles warmUp(count);
        renderOptions.tiles = &warmUp;
        renderRaycast(scene, *embree, renderOptions);
    }
    // Per tile, its seconds in each run.
    std::vector<std::vector<double>> runs(static_cast<size_t>(count));
    std::vector<double> renderSeconds;
    for (int r = 0; r < o.repetitions; ++r) {
        TimedTiles tiles(count);
        renderOptions.tiles = &tiles;
        renderSeconds.push_back(
            renderRaycast(scene, *embree, renderOptions).stats.renderSeconds);
        for (int i = 0; i < count; ++i)
            runs[size_t(i)].push_back(tiles.tileSeconds()[size_t(i)]);
    }
    std::vector<double> costs(static_cast<size_t>(count));
    for (int i = 0; i < count; ++i) costs[size_t(i)] = median(runs[size_t(i)]);

    if (!options.csvPath.empty()) {
        FILE* csv = std::fopen(options.csvPath.c_str(), "w");
        if (!csv) {
            std::fprintf(stderr, "illum_tile_costs: cannot write %s\n",
                         options.csvPath.c_str());
            return 1;
        }
        std::fprintf(csv, "tile,x0,y0,x1,y1,seconds\n");
        for (int i = 0; i < count; ++i) {
            Tile tile = tileAt(width, height, i);
            std::fprintf(csv, "%d,%d,%d,%d,%d,%.9g\n", i, tile.x0, tile.y0, tile.x1,
                         tile.y1, costs[size_t(i)]);
        }
        std::fclose(csv);
    }

    std::vector<double> sorted = costs;
    std::sort(sorted.begin(), sorted.end());
    double total = 0.0, squares = 0.0;
    for (double c : costs) total += c;
    double mean = total / double(count);
    for (double c : costs) squares += (c - mean) * (c - mean);
    double deviation = std::sqrt(squares / double(count));
    double gatherBytes = double(width) * double(height) * 12.0;  // 3 floats a pixel
    std::printf(
        "Tile costs: %s, %dx%d, %d spp, %zu triangles, %s thread(s); each tile's median "
        "of %d runs (seconds from next() to finished())\n",
        options.scenePath.c_str(), width, height, scene.settings.samplesPerPixel,
        scene.triangleCount(), o.threads > 0 ? std::to_string(o.threads).c_str() : "all",
        o.repetitions);
    double wall = median(renderSeconds);
    std::printf(
        "  tiles %d (%dx%d px), total tile seconds %.6f; render wall, median %.6f: "
        "%.4f s outside the tiles\n",
        count, kTileSize, kTileSize, total, wall, wall - total);
    std::printf(
        "  per tile: mean %.3e  median %.3e  p90 %.3e  p99 %.3e  max %.3e s (max/mean "
        "%.1f)  coefficient of variation %.3f\n",
        mean, percentile(sorted, 50), percentile(sorted, 90), percentile(sorted, 99),
        sorted.back(), sorted.back() / mean, deviation / mean);
    double meshBytes = 0.0;  // what sharing the parsed scene instead would send
    for (const TriangleMesh& mesh : scene.meshes) meshBytes += double(mesh.bytes());
    std::printf(
        "  scene read %.4f s (%.0f bytes to share; its meshes' arrays %.1f MB), BVH "
        "build %.4f s on %s thread(s) (Embree's commit %.4f s); peak RSS %.1f MB after "
        "the read, %.1f MB after the build; Embree peak %.1f MB\n",
        parseSeconds, sceneBytes, meshBytes / 1e6, bvhSeconds,
        buildThreads > 0 ? std::to_string(buildThreads).c_str() : "all",
        embree->buildSeconds(), parseRss / 1e6, bvhRss / 1e6,
        double(embree->peakEmbreeBytes()) / 1e6);
    std::printf("  gather: %d x %d x 12 = %.0f bytes (%.1f MB)\n", width, height,
                gatherBytes, gatherBytes / 1e6);
    std::printf("  load average at the start %.2f%s\n", loadAtStart,
                loadAtStart > 0.5 ? " (other processes compete: times inflated)" : "");
    if (!options.csvPath.empty()) {
        std::printf(
            "model: python3 bench/mpi_model.py %s --bvh-seconds %.4f --parse-seconds "
            "%.4f --render-setup-seconds %.4f --scene-bytes %.0f\n",
            options.csvPath.c_str(), bvhSeconds, parseSeconds,
            std::max(0.0, wall - total), sceneBytes);
    }
    return 0;
}

}  // namespace
}  // namespace illum

int main(int argc, char** argv) {
    using namespace illum;
    Options options;
    bench::parseCommonOptions(
        argc, argv, options.common,
        [&](const std::string& flag, const std::string& value) {
            if (flag == "--runs") {
                options.common.repetitions = std::max(1, std::atoi(value.c_str()));
            } else if (flag == "--build-threads") {
                options.buildThreads = std::max(0, std::atoi(value.c_str()));
            } else if (flag == "--csv") {
                options.csvPath = value;
            } else {
                return false;
            }
            return true;
        });
    for (int i = 1; i < argc; ++i) {
        if (argv[i][0] == '-' || !options.scenePath.empty()) {
            std::fprintf(stderr, "illum_tile_costs: unknown argument '%s'\n", argv[i]);
            return 2;
        }
        options.scenePath = argv[i];
    }
    if (options.scenePath.empty()) {
        std::fprintf(stderr,
                     "usage: illum_tile_costs SCENE.json|conference [--models DIR] "
                     "[--width W --height H] [--runs R] [--threads N] "
                     "[--build-threads N] [--csv OUT.csv]\n");
        return 2;
    }
    if (options.scenePath == "conference" &&
        !bench::modelsPresent("illum_tile_costs", options.common, {kConference}))
        return 1;
    try {
        return run(options);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "illum_tile_costs: %s\n", e.what());
        return 1;
    }
}
