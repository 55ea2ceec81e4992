// The quick look of every model in a folder (docs/scene-format.md, "Quick look"), as one
// contact sheet labelled with what the probe decided (object and its azimuth, or
// interior), and the probe's cost per model (its BVH build and rays, median of --runs).
//
//   illum_quick_look_sheet MODELS_DIR [--width 320] [--height 180] [--runs 5]
//                          [--out docs/quick-look/contact-sheet.png]

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "bench/figure_support.h"
#include "engine/core/error.h"
#include "engine/image/image_io.h"
#include "engine/raycast/face_probe.h"
#include "engine/raycast/render_raycast.h"
#include "engine/scene/quick_look.h"
#include "tools/compose.h"

namespace illum {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> modelsUnder(const std::string& folder) {
    std::vector<std::string> models;
    for (const auto& entry : fs::recursive_directory_iterator(folder)) {
        if (entry.is_regular_file() && isModelPath(entry.path().string()))
            models.push_back(entry.path().string());
    }
    std::sort(models.begin(), models.end());
    return models;
}

double probeMilliseconds(const std::string& model, int width, int height, int runs) {
    QuickLookOptions options;
    options.width = width;
    options.height = height;
    options.azimuth = 0.0;  // the scene alone, no probe
    const Scene scene = loadQuickLook(model, SceneFiles(), options);
    std::vector<double> times;
    for (int run = 0; run < runs; ++run) {
        auto start = std::chrono::steady_clock::now();
        const FaceProbe probe(scene);
        const Bounds bounds = worldBounds(scene);
        QuickLookFraming framing =
            chooseFraming(probe, scene, bounds, width, height, scene.camera.fovYDegrees);
        if (framing.interior) interiorView(probe, scene, bounds);
        times.push_back(std::chrono::duration<double, std::milli>(
                            std::chrono::steady_clock::now() - start)
                            .count());
    }
    std::sort(times.begin(), times.end());
    return times[times.size() / 2];
}

int run(int argc, char** argv) {
    std::string folder, out = "docs/quick-look/contact-sheet.png";
    int width = 320, height = 180, runs = 5;
    for (int i = 1; i < argc; ++i) {
        auto next = [&]() -> std::string {
            if (i + 1 >= argc) throw Error(std::string(argv[i]) + ": needs a value");
            return argv[++i];
        };
        if (!std::strcmp(argv[i], "--width"))
            width = std::stoi(next());
        else if (!std::strcmp(argv[i], "--height"))
            height = std::stoi(next());
        else if (!std::strcmp(argv[i], "--runs"))
            runs = std::max(1, std::stoi(next()));
        else if (!std::strcmp(argv[i], "--out"))
            out = next();
        else
            folder = argv[i];
    }
    if (folder.empty()) throw Error("usage: illum_quick_look_sheet MODELS_DIR [options]");
    std::vector<LabelledPanel> panels;
    for (const std::string& model : modelsUnder(folder)) {
        QuickLookOptions options;
        options.width = width;
        options.height = height;
        QuickLookContents contents;
        const Scene scene = loadQuickLook(model, SceneFiles(), options, &contents);
        const double probe = probeMilliseconds(model, width, height, runs);
        const std::string name = fs::relative(model, folder).string();
        char what[64];
        if (contents.interior)
            std::snprintf(what, sizeof(what), "interior");
        else
            std::snprintf(what, sizeof(what), "object, azimuth %g", contents.azimuth);
        std::printf("%-48s %-22s probe %7.1f ms\n", name.c_str(), what, probe);
        panels.push_back({renderRaycast(scene).image, name + "\n" + what});
    }
    bench::writeContactSheet(out, panels, 4, 6, 13);
    std::printf("wrote %s\n", out.c_str());
    return 0;
}

}  // namespace
}  // namespace illum

int main(int argc, char** argv) {
    return illum::bench::runMain("illum_quick_look_sheet", illum::run, argc, argv);
}
