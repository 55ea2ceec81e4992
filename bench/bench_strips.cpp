// Strip lights' speed-accuracy trade (docs/strip-lights.md): a straight uniform strip
// under f_rad = 1/d^2 over a Lambert floor, where the closed form (tests/
// strip_reference.h) gives every pixel's exact intensity. For 1 to 256 samples and for
// "auto" at several error targets: the relative error against the closed form (mean
// and worst over the floor's pixels) and the render time (median of --repetitions).
// Writes the table to stdout and, with --out DIR, DIR/plot.svg (time against error).

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "bench/bench_support.h"
#include "engine/raycast/embree_scene.h"
#include "engine/raycast/render_raycast.h"
#include "engine/scene/camera.h"
#include "engine/scene/scene_file.h"
#include "tests/strip_reference.h"
#include "tools/plot.h"

namespace illum {
namespace {

constexpr const char* kScene = R"({
    "comment": "A straight uniform strip, 1/d^2, over a Lambert floor: the closed form's case.",
    "camera": {"eye": [0, 3, 3.5], "lookAt": [0, 0, 0.2], "fovY": 50},
    "lights": [{"type": "strip", "points": [[-1, 0.6, 0], [1, 0.6, 0.5]], "radius": 0.01,
                "intensity": 1, "attenuation": [0, 0, 1]}],
    "materials": {"lambert": {"ambient": 0, "diffuse": 1}},
    "objects": [{"type": "quad", "size": [6, 6], "material": "lambert"}]})";

struct Case {
    std::string label;
    int samples;  // 0: auto
    float errorTarget;
};

struct Result {
    double meanError = 0, worstError = 0, milliseconds = 0, samplesPerPixel = 0;
};

double median(std::vector<double> values) {
    std::sort(values.begin(), values.end());
    return values[values.size() / 2];
}

// Each floor pixel's exact intensity: the closed form at the point its centre ray meets
// y = 0 (scene coordinates are relative to the eye), k_d = 1.
Result measure(Scene scene, const EmbreeScene& embree, const Case& c, int repetitions,
               int threads) {
    std::get<StripLight>(scene.lights[0]).samples = c.samples;
    std::get<StripLight>(scene.lights[0]).errorTarget = c.errorTarget;
    RenderOptions options;
    options.threads = threads;
    options.ids = true;
    RenderResult first = renderRaycast(scene, embree, options);
    Result r;
    const StripLight& strip = std::get<StripLight>(scene.lights[0]);
    Camera camera(scene.camera, scene.camera.width, scene.camera.height);
    glm::dvec3 floorPoint(scene.meshes[0].positions[0]);
    size_t pixels = 0;
    for (int y = 0; y < scene.camera.height; ++y) {
        for (int x = 0; x < scene.camera.width; ++x) {
            glm::dvec3 direction =
                glm::normalize(glm::dvec3(camera.filmOrigin()) +
                               (x + 0.5) * glm::dvec3(camera.filmRight()) +
                               (y + 0.5) * glm::dvec3(camera.filmDown()));
            double t = floorPoint.y / direction.y;
            size_t i = size_t(y) * size_t(scene.camera.width) + size_t(x);
            // The floor, not the tube or the background.
            if (!(t > 0.0) || std::abs(first.depth[i] - t) > 1e-3 * t) continue;
            glm::dvec3 point = t * direction;
            double exact = references::straightStripIrradiance(
                glm::dvec3(strip.points[0]), glm::dvec3(strip.points[1]), point,
                glm::dvec3(0, 1, 0), 1.0);
            double error = std::abs(double(first.image.at(x, y).r) / exact - 1.0);
            r.meanError += error;
            r.worstError = std::max(r.worstError, error);
            ++pixels;
        }
    }
    r.meanError /= double(std::max<size_t>(pixels, 1));
    r.samplesPerPixel =
        double(first.stats.lightSamples) / double(std::max<size_t>(pixels, 1));
    std::vector<double> times;
    options.ids = false;
    for (int k = 0; k < repetitions; ++k)
        times.push_back(renderRaycast(scene, embree, options).stats.renderSeconds * 1e3);
    r.milliseconds = median(times);
    return r;
}

}  // namespace
}  // namespace illum

int main(int argc, char** argv) {
    using namespace illum;
    bench::CommonOptions options{"", 640, 480, 0, 5};
    std::string out;
    bench::parseCommonOptions(argc, argv, options,
                              [&](const std::string& flag, const std::string& value) {
                                  if (flag != "--out") return false;
                                  out = value;
                                  return true;
                              });
    Scene scene = parseSceneText(kScene, "strip-convergence.json");
    scene.camera.width = options.width;
    scene.camera.height = options.height;
    EmbreeScene embree(scene);
    std::vector<Case> cases;
    for (int n : {1, 2, 4, 8, 16, 32, 64, 128, 256})
        cases.push_back({std::to_string(n), n, 0.01f});
    for (float e : {0.1f, 0.03f, 0.01f, 0.003f}) {
        char label[32];
        std::snprintf(label, sizeof label, "auto %g", double(e));
        cases.push_back({label, 0, e});
    }
    std::printf(
        "Strip convergence: straight uniform strip, 1/d^2, Lambert floor, %dx%d, 1 spp, "
        "%s threads; time: median of %d renders\n\n",
        options.width, options.height,
        options.threads > 0 ? std::to_string(options.threads).c_str() : "all",
        options.repetitions);
    std::printf(
        "| samples | per floor pixel | mean error | worst error | render ms |\n"
        "|---|---|---|---|---|\n");
    std::vector<PlotPoint> points;
    for (const Case& c : cases) {
        Result r = measure(scene, embree, c, options.repetitions, options.threads);
        std::printf("| %s | %.1f | %.2e | %.2e | %.1f |\n", c.label.c_str(),
                    r.samplesPerPixel, r.meanError, r.worstError, r.milliseconds);
        points.push_back({r.milliseconds, std::max(r.worstError, 1e-9), c.label,
                          c.samples > 0 ? 0 : 1, c.samples > 0 ? 0 : 1, false});
    }
    if (!out.empty()) {
        PlotAxes axes;
        axes.title = "Strip light: worst relative error against the closed form";
        axes.xLabel = "render time, ms";
        axes.yLabel = "worst relative error";
        axes.seriesNames = {"fixed samples", "auto (error target)"};
        axes.markerNames = {"fixed", "auto"};
        axes.logX = true;
        axes.logY = true;
        axes.showFront = false;
        writeScatterSvg(out + "/plot.svg", points, axes);
        std::printf("\nplot: %s/plot.svg\n", out.c_str());
    }
    return 0;
}
