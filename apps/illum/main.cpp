// illum: render a scene file to an image (see `illum render --help`).

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <mutex>
#include <optional>
#include <sstream>
#include <string>

#include "engine/core/error.h"
#include "engine/image/image_io.h"
#include "engine/raycast/render_raycast.h"
#include "engine/scene/names.h"
#include "engine/scene/scene_file.h"

namespace {

using namespace illum;

struct RenderCommand {
    std::string scenePath;
    std::string outputPath;
    std::optional<int> width, height, samplesPerPixel;
    int threads = 0;
    int bitDepth = 8;
    std::optional<std::string> shading, specular;
    bool quiet = false;
};

// Command-line values replace the scene's; they are checked like the scene's own.
void applyOverrides(const RenderCommand& command, Scene& scene) {
    auto checkRange = [](const char* flag, int value, int low, int high) {
        if (value < low || value > high) {
            throw Error(std::string(flag) + ": expected " + std::to_string(low) + ".." +
                        std::to_string(high) + ", got " + std::to_string(value));
        }
    };
    if (command.width) checkRange("--width", *command.width, 1, 16384);
    if (command.height) checkRange("--height", *command.height, 1, 16384);
    if (command.width) scene.camera.width = *command.width;
    if (command.height) scene.camera.height = *command.height;
    if (command.samplesPerPixel) {
        int spp = *command.samplesPerPixel;
        int root = int(std::lround(std::sqrt(double(std::max(spp, 0)))));
        if (spp < 1 || spp > 1024 || root * root != spp) {
            throw Error("--spp: expected a square number n*n in 1..1024 (1, 4, 9, 16, ...), got " +
                        std::to_string(spp));
        }
        scene.settings.samplesPerPixel = spp;
    }
    if (command.shading) scene.settings.shading = *parseShadingMode(*command.shading);
    if (command.specular) {
        scene.settings.overrideSpecular = true;
        scene.settings.specular = *parseSpecularForm(*command.specular);
    }
}

std::string settingsSummary(const Scene& scene, int bitDepth) {
    std::ostringstream text;
    text << "renderer=raycast width=" << scene.camera.width
         << " height=" << scene.camera.height << " spp=" << scene.settings.samplesPerPixel
         << " shading=" << name(scene.settings.shading) << " specular="
         << (scene.settings.overrideSpecular ? name(scene.settings.specular) : "per-material")
         << " bitDepth=" << bitDepth;
    return text.str();
}

// A progress bar on stderr, drawn only on a terminal and once the render passes 1 s.
class ProgressBar {
public:
    ProgressBar() : enabled_(::isatty(STDERR_FILENO)), start_(Clock::now()) {}

    void update(int done, int total) {
        if (!enabled_) return;
        std::lock_guard lock(mutex_);
        auto now = Clock::now();
        if (now - start_ < std::chrono::seconds(1) || now - lastDrawn_ < kInterval) return;
        lastDrawn_ = now;
        drawn_ = true;
        int filled = 40 * done / total;
        std::fprintf(stderr, "\r[%s%s] %3d%%", std::string(filled, '#').c_str(),
                     std::string(40 - filled, ' ').c_str(), 100 * done / total);
    }

    void finish() {
        if (drawn_) std::fprintf(stderr, "\r%60s\r", "");
    }

private:
    using Clock = std::chrono::steady_clock;
    static constexpr auto kInterval = std::chrono::milliseconds(100);
    bool enabled_, drawn_ = false;
    Clock::time_point start_, lastDrawn_{};
    std::mutex mutex_;
};

int runRender(const RenderCommand& command) {
    checkOutputPath(command.outputPath, command.bitDepth);
    Scene scene = parseSceneFile(command.scenePath);
    applyOverrides(command, scene);
    for (const std::string& warning : scene.warnings) {
        std::cerr << "illum: warning: " << warning << "\n";
    }

    ProgressBar progressBar;
    RenderOptions options;
    options.threads = command.threads;
    options.progress = [&](int done, int total) { progressBar.update(done, total); };
    RenderResult result = renderRaycast(scene, options);
    progressBar.finish();

    WriteOptions writeOptions;
    writeOptions.bitsPerChannel = command.bitDepth;
    writeOptions.metadata = {{"illum:scene", scene.sourcePath},
                             {"illum:sceneHash", scene.sourceHash},
                             {"illum:settings", settingsSummary(scene, command.bitDepth)}};
    writeImage(command.outputPath, result.image, writeOptions);

    const RenderStats& stats = result.stats;
    if (!command.quiet) {
        std::fprintf(stderr,
                     "illum: %dx%d, %d spp, %zu triangles, %zu spheres, BVH %.1f ms, "
                     "render %.1f ms, %.1f Mrays/s -> %s\n",
                     stats.width, stats.height, stats.samplesPerPixel, stats.triangles,
                     stats.spheres, stats.buildSeconds * 1e3, stats.renderSeconds * 1e3,
                     stats.megaRaysPerSecond(), command.outputPath.c_str());
    }
    if (stats.nonFinitePixels > 0) {
        std::fprintf(stderr, "illum: warning: %llu non-finite pixels were set to 0\n",
                     static_cast<unsigned long long>(stats.nonFinitePixels));
    }
    return 0;
}

CLI::App* addRenderCommand(CLI::App& app, RenderCommand& command) {
    CLI::App* render = app.add_subcommand(
        "render", "Render a scene file to an image (ray-cast path: Embree primary rays, "
                  "Lecture 07 lighting).");
    render->add_option("scene", command.scenePath, "Scene file (JSON; docs/scene-format.md)")
        ->required();
    render->add_option("-o,--output", command.outputPath,
                       "Output image: .png .tif .tiff .jpg (sRGB-encoded) or .exr "
                       "(linear float); written to a temporary, then renamed")
        ->required();
    render->add_option("--width", command.width, "Image width in pixels (overrides camera.width)");
    render->add_option("--height", command.height,
                       "Image height in pixels (overrides camera.height)");
    render->add_option("--spp", command.samplesPerPixel,
                       "Samples per pixel, a square n*n for n x n stratified supersampling "
                       "(overrides render.spp)");
    render->add_option("--threads", command.threads,
                       "Worker threads; 0 uses every core. The image is the same for any count")
        ->check(CLI::Range(0, 1024));
    render->add_option("--shading", command.shading,
                       "Surface rendering method for meshes: flat (face normal), gouraud "
                       "(vertex intensities interpolated), phong (normals interpolated)")
        ->check(CLI::IsMember({"flat", "gouraud", "phong"}));
    render->add_option("--specular", command.specular,
                       "Specular form for every material: phong (V.R)^n_s or halfway "
                       "(N.H)^n_s (default: each material's own)")
        ->check(CLI::IsMember({"phong", "halfway"}));
    render->add_option("--bit-depth", command.bitDepth,
                       "Bits per channel for PNG and TIFF: 8 or 16 (JPEG: 8; EXR is float)")
        ->check(CLI::IsMember({8, 16}));
    render->add_flag("-q,--quiet", command.quiet, "Do not print the summary line");
    return render;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"illum: a ray-cast illumination engine for the lighting model of "
                 "Lecture 07 (point, directional and spot lights; ambient, diffuse, "
                 "Phong and halfway specular; emission)."};
    app.require_subcommand(1);
    RenderCommand renderCommand;
    CLI::App* render = addRenderCommand(app, renderCommand);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e);
    }
    try {
        if (render->parsed()) return runRender(renderCommand);
    } catch (const std::exception& e) {
        std::cerr << "illum: error: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
