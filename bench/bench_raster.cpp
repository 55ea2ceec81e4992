// The chapter's cost claims measured (Lecture 07 §IX.C-iii: fast Phong about 2x and Phong
// about 7x Gouraud): the rasterizer's four surface rendering methods on the same scenes,
// each method's time as a ratio to Gouraud, measured side by side in one run, and each
// method's error against ray-cast Phong with 8x8 supersampling. Usage:
//   illum_bench_raster [--models DIR] [--width W --height H] [--threads N]
//                      [--repetitions R] [--plot FILE.svg] [google benchmark flags]

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "bench/bench_support.h"
#include "engine/image/compare.h"
#include "engine/image/image_io.h"
#include "engine/image/srgb.h"
#include "engine/raster/render_raster.h"
#include "engine/raycast/render_raycast.h"
#include "engine/scene/scene_file.h"
#include "engine/scene/settings.h"
#include "tools/plot.h"

namespace {

using namespace illum;

struct Options {
    bench::CommonOptions common{ILLUM_DEFAULT_MODELS_DIR, 1280, 720, 0, 5};
    std::string sourceDir = ILLUM_SOURCE_DIR;
    std::string plotPath;
};

constexpr ShadingMode kMethods[] = {ShadingMode::Flat, ShadingMode::Gouraud,
                                    ShadingMode::FastPhong, ShadingMode::Phong};

struct BenchScene {
    std::string name;
    Scene scene;
    Image reference;  // ray-cast Phong, 8 x 8 samples, display values
};

Material plastic(Color diffuse) {
    Material m;
    m.ambient = 0.3f * diffuse;
    m.diffuse = diffuse;
    m.specular = Color(0.4f);
    m.shininess = 30.0f;
    return m;
}

void addReference(BenchScene& bench, const Options& options) {
    Scene reference = bench.scene;
    reference.settings.shading = ShadingMode::Phong;
    reference.settings.samplesPerPixel = 64;
    RenderOptions renderOptions;
    renderOptions.threads = options.common.threads;
    bench.reference = encodeSrgb(renderRaycast(reference, renderOptions).image);
}

constexpr const char* kBunny = "/bunny/stanford-bunny.obj";  // under --models

std::vector<BenchScene> loadScenes(const Options& options) {
    std::vector<BenchScene> scenes;
    auto sized = [&](Scene scene) {
        scene.camera.height = options.common.height;
        scene.camera.width = options.common.width;
        scene.settings.samplesPerPixel = 1;
        return scene;
    };
    {  // a smooth, finely tessellated sphere
        Scene scene;
        scene.camera =
            CameraSettings{Vec3(0.5f, 1.0f, 3.2f), Vec3(0.0f), Vec3(0, 1, 0), 40.0f};
        scene.ambientIntensity = Color(0.2f);
        scene.materials = {plastic(Color(0.7f, 0.4f, 0.3f))};
        scene.lights = {PointLight{Color(0.9f), Vec3(3, 4, 5), Attenuation{}},
                        PointLight{Color(0.4f), Vec3(-4, 1, 3), Attenuation{}}};
        scene.meshes = {tessellateSphere(Vec3(0.0f), 1.0f, 256, 0)};
        scenes.push_back({"sphere", sized(scene), {}});
    }
    scenes.push_back(
        {"cornell-box",
         sized(parseSceneFile(options.sourceDir + "/scenes/cornell-box.json")),
         {}});
    {
        Scene scene;
        scene.materials = {plastic(Color(0.8f, 0.75f, 0.7f))};
        loadObjMesh(options.common.modelsDir + kBunny, Mat4(1.0f), "bunny", scene);
        scene.camera = CameraSettings{Vec3(-0.02f, 0.12f, 0.3f),
                                      Vec3(-0.017f, 0.11f, 0.0f), Vec3(0, 1, 0), 36.0f};
        scene.ambientIntensity = Color(0.2f);
        scene.lights = {PointLight{Color(0.8f), Vec3(0.3f, 0.5f, 0.5f), Attenuation{}},
                        PointLight{Color(0.3f), Vec3(-0.4f, 0.2f, 0.3f), Attenuation{}}};
        scenes.push_back({"bunny", sized(scene), {}});
    }
    for (BenchScene& bench : scenes) addReference(bench, options);
    return scenes;
}

std::string key(const std::string& scene, ShadingMode method) {
    return scene + "/" + std::string(name(method));
}

struct Measured {
    double rmse = 0.0, psnr = 0.0;
    double interiorRmse = 0.0;  // only pixels whose 3x3 neighbourhood is all covered
};

// RMSE over pixels away from silhouettes, where 1 spp against 64 spp is not aliasing.
double interiorRmse(const Image& actual, const Image& reference,
                    const std::vector<uint32_t>& ids) {
    double sum = 0.0;
    size_t count = 0;
    int w = actual.width(), h = actual.height();
    for (int y = 1; y + 1 < h; ++y) {
        for (int x = 1; x + 1 < w; ++x) {
            bool covered = true;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx)
                    covered = covered &&
                              ids[size_t(y + dy) * w + size_t(x + dx)] != kNoPrimitive;
            if (!covered) continue;
            Vec3 d = actual.at(x, y) - reference.at(x, y);
            sum += glm::dot(d, d) / 3.0;
            ++count;
        }
    }
    return count ? std::sqrt(sum / double(count)) : 0.0;
}

void registerBenchmarks(std::vector<BenchScene>& scenes,
                        std::map<std::string, Measured>& errors, const Options& options) {
    for (BenchScene& bench : scenes) {
        for (ShadingMode method : kMethods) {
            BenchScene* b = &bench;
            Measured* measured = &errors[key(bench.name, method)];
            int threads = options.common.threads;
            benchmark::RegisterBenchmark(
                ("raster/" + key(bench.name, method)).c_str(),
                [b, measured, method, threads](benchmark::State& state) {
                    Scene scene = b->scene;
                    scene.settings.shading = method;
                    RasterOptions rasterOptions;
                    rasterOptions.render.threads = threads;
                    rasterOptions.render.ids = true;
                    RenderResult result;
                    for (auto _ : state) {
                        result = renderRaster(scene, rasterOptions);
                        state.SetIterationTime(result.stats.renderSeconds);
                    }
                    Image shown = encodeSrgb(result.image);
                    CompareResult c = compareImages(shown, b->reference);
                    *measured =
                        Measured{c.rmse, c.psnr,
                                 interiorRmse(shown, b->reference, result.primitiveIds)};
                    state.counters["RMSE"] = c.rmse;
                    state.counters["PSNR"] = c.psnr;
                })
                ->UseManualTime()
                ->Unit(benchmark::kMillisecond)
                ->Repetitions(options.common.repetitions)
                ->ReportAggregatesOnly(true)
                ->Iterations(1);
        }
    }
}

struct Point {
    std::string scene;
    ShadingMode method;
    double milliseconds, ratio, rmse, psnr, interiorRmse;
};

// Time (as a ratio to Gouraud) against error away from silhouettes: a colour per
// method, a marker per scene.
void writePlot(const std::string& path, const std::vector<Point>& points,
               const std::vector<BenchScene>& scenes) {
    std::vector<PlotPoint> plotted;
    std::vector<std::string> sceneNames;
    for (const BenchScene& b : scenes) sceneNames.push_back(b.name);
    for (const Point& p : points) {
        int marker = int(std::find(sceneNames.begin(), sceneNames.end(), p.scene) -
                         sceneNames.begin());
        plotted.push_back({p.ratio, p.interiorRmse, "", int(p.method), marker, false});
    }
    std::vector<std::string> methods;
    for (ShadingMode method : kMethods) methods.emplace_back(name(method));
    writeScatterSvg(path, plotted,
                    PlotAxes{"Raster surface rendering methods: time against error",
                             "render time / Gouraud's (same scene)",
                             "RMSE vs ray-cast Phong 64 spp, away from silhouettes",
                             methods, sceneNames, false, false});
}

Options parseOptions(int& argc, char** argv) {
    Options options;
    bench::parseCommonOptions(argc, argv, options.common,
                              [&](const std::string& flag, const std::string& value) {
                                  if (flag != "--plot") return false;
                                  options.plotPath = value;
                                  return true;
                              });
    return options;
}

}  // namespace

int main(int argc, char** argv) {
    Options options = parseOptions(argc, argv);
    if (!bench::modelsPresent("illum_bench_raster", options.common, {kBunny})) return 1;
    bench::initializeInterleaved(argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 2;
    std::vector<BenchScene> scenes;
    try {
        scenes = loadScenes(options);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "illum_bench_raster: %s\n", e.what());
        return 1;
    }
    std::map<std::string, Measured> errors;
    registerBenchmarks(scenes, errors, options);
    bench::MedianCollector collector;
    benchmark::RunSpecifiedBenchmarks(&collector);

    std::vector<Point> points;
    std::printf(
        "\nSummary (median of %d, %dx%d, 1 spp; error against ray-cast Phong at 64 spp, "
        "sRGB-encoded values)\n",
        options.common.repetitions, options.common.width, options.common.height);
    std::printf(
        "| scene | method | ms | time / Gouraud | chapter's claim | RMSE | PSNR dB | "
        "RMSE away from silhouettes |\n");
    std::printf("|---|---|---|---|---|---|---|---|\n");
    for (const BenchScene& b : scenes) {
        double gouraud =
            collector.medianMilliseconds["raster/" + key(b.name, ShadingMode::Gouraud)];
        for (ShadingMode method : kMethods) {
            double ms = collector.medianMilliseconds["raster/" + key(b.name, method)];
            const Measured& m = errors[key(b.name, method)];
            const char* claim = method == ShadingMode::FastPhong ? "about 2"
                                : method == ShadingMode::Phong   ? "about 7"
                                : method == ShadingMode::Gouraud ? "1"
                                                                 : "";
            double ratio = gouraud > 0 ? ms / gouraud : 0.0;
            std::printf("| %s | %s | %.1f | %.2f | %s | %.4f | %.1f | %.4f |\n",
                        b.name.c_str(), std::string(name(method)).c_str(), ms, ratio,
                        claim, m.rmse, m.psnr, m.interiorRmse);
            points.push_back({b.name, method, ms, ratio, m.rmse, m.psnr, m.interiorRmse});
        }
    }
    if (!options.plotPath.empty()) {
        writePlot(options.plotPath, points, scenes);
        std::printf("wrote %s\n", options.plotPath.c_str());
    }
    benchmark::Shutdown();
    return 0;
}
