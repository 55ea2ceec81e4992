// illum: render a scene file to an image (`illum render --help`), or compare its two
// transparency models (`illum compare-transparency --help`).

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <mutex>
#include <optional>
#include <sstream>
#include <string>

#include "apps/illum/sweep.h"
#include "engine/core/error.h"
#include "engine/image/compare.h"
#include "tools/compose.h"
#include "engine/image/image_io.h"
#include "engine/raster/render_raster.h"
#include "engine/raycast/embree_scene.h"
#include "tools/scene_features.h"
#include "engine/raycast/render_raycast.h"
#include "engine/scene/settings.h"
#include "engine/scene/scene_file.h"

namespace {

using namespace illum;

struct RenderCommand {
    std::string scenePath;
    std::string outputPath;
    std::optional<int> width, height, samplesPerPixel;
    int threads = 0;
    int bitDepth = 8;
    std::optional<std::string> shading, specular, transparency, bvh;
    std::optional<int> maxDepth;
    std::string diagnosticsPath;
    std::string idsPath;
    std::string renderer = "raycast";
    std::string interpolation = "perspective";
    bool quiet = false;
};

// Command-line values replace the scene's; they are checked like the scene's own
// (settings.h's validate()), after all are set.
void applyOverrides(const RenderCommand& command, Scene& scene) {
    if (command.width) scene.camera.width = *command.width;
    if (command.height) scene.camera.height = *command.height;
    if (command.samplesPerPixel) scene.settings.samplesPerPixel = *command.samplesPerPixel;
    if (command.shading) scene.settings.shading = *parseName<ShadingMode>(*command.shading);
    if (command.specular) {
        scene.settings.overrideSpecular = true;
        scene.settings.specular = *parseName<SpecularForm>(*command.specular);
    }
    if (command.transparency) {
        scene.settings.transparency = *parseName<TransparencyModel>(*command.transparency);
    }
    if (command.maxDepth) scene.settings.maxDepth = *command.maxDepth;
    if (command.bvh) scene.settings.bvh = *parseName<BvhLayout>(*command.bvh);
    if (std::optional<SettingsProblem> problem = validate(scene.camera, scene.settings)) {
        constexpr SettingsFieldNames kFlags{"--width", "--height", "--width/--height", "--spp",
                                            "--max-depth"};
        throw Error(std::string(fieldName(problem->field, kFlags)) + ": " + problem->message);
    }
}

// Per pixel: the visible triangle's id (-1 for background; exact up to 2^24 triangles in
// a float channel) and its eye distance along the pixel-centre ray (+inf for background).
void writeIds(const std::string& path, const RenderResult& result,
              const ImageMetadata& metadata) {
    std::vector<float> values;
    values.reserve(result.primitiveIds.size() * 2);
    for (size_t i = 0; i < result.primitiveIds.size(); ++i) {
        uint32_t id = result.primitiveIds[i];
        values.push_back(id == kNoPrimitive ? -1.0f : float(id));
        values.push_back(result.depth[i]);
    }
    writeNamedChannels(path, result.image.width(), result.image.height(),
                       {"primitiveId", "depth"}, values, metadata);
}

// Per pixel: secondary rays, total internal reflections, depth cut-offs (see
// docs/scene-format.md), summed over the pixel's samples.
void writeDiagnostics(const std::string& path, const RenderResult& result,
                      const ImageMetadata& metadata) {
    std::vector<float> values;
    values.reserve(result.diagnostics.size() * 3);
    for (const PathCounters& counters : result.diagnostics) {
        values.push_back(float(counters.secondaryRays));
        values.push_back(float(counters.totalInternalReflections));
        values.push_back(float(counters.depthCutoffs));
    }
    writeNamedChannels(path, result.image.width(), result.image.height(),
                       {"secondaryRays", "totalInternalReflections", "depthCutoffs"}, values,
                       metadata);
}

std::string settingsSummary(const Scene& scene, int bitDepth, const std::string& renderer) {
    std::ostringstream text;
    text << "renderer=" << renderer << " width=" << scene.camera.width
         << " height=" << scene.camera.height << " spp=" << scene.settings.samplesPerPixel
         << " shading=" << name(scene.settings.shading) << " specular="
         << (scene.settings.overrideSpecular ? name(scene.settings.specular) : "per-material")
         << " transparency=" << name(scene.settings.transparency)
         << " maxDepth=" << scene.settings.maxDepth << " fogDensity=" << scene.fog.density
         << " bitDepth=" << bitDepth;
    if (renderer == "raycast") text << " bvh=" << name(scene.settings.bvh);
    return text.str();
}

// A count for people: 950, 12.3 k, 4.12 M.
std::string count(uint64_t n) {
    char text[32];
    if (n < 10000) {
        std::snprintf(text, sizeof text, "%llu", static_cast<unsigned long long>(n));
    } else if (n < 1000000) {
        std::snprintf(text, sizeof text, "%.1f k", double(n) * 1e-3);
    } else {
        std::snprintf(text, sizeof text, "%.2f M", double(n) * 1e-6);
    }
    return text;
}

// The render's one summary line. Ray-cast: every ray traced, primary and secondary
// apart, and their rate over the render; raster: the pixel samples shaded.
std::string summaryLine(const RenderStats& stats, bool raster) {
    char head[256];
    std::snprintf(head, sizeof head,
                  "%s, %dx%d, %d spp, %zu triangles, %zu spheres, BVH %.1f ms, render %.1f ms",
                  raster ? "raster" : "raycast", stats.width, stats.height,
                  stats.samplesPerPixel, stats.triangles, stats.spheres,
                  stats.buildSeconds * 1e3, stats.renderSeconds * 1e3);
    std::string line = head;
    if (raster) return line + ", " + count(stats.primaryRays) + " samples";
    char rate[64];
    std::snprintf(rate, sizeof rate, "%.1f Mrays/s", stats.megaRaysPerSecond());
    line += ", " + count(stats.totalRays()) + " rays (" + count(stats.primaryRays) +
            " primary, " + count(stats.secondaryRays) + " secondary";
    if (stats.totalInternalReflections > 0) {
        line += ", of which " + count(stats.totalInternalReflections) +
                " totally reflected";
    }
    return line + "), " + rate;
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
    if (!command.diagnosticsPath.empty()) checkNamedChannelsPath(command.diagnosticsPath);
    if (!command.idsPath.empty()) checkNamedChannelsPath(command.idsPath);
    bool raster = command.renderer == "raster";
    Scene scene = parseSceneFile(command.scenePath);
    applyOverrides(command, scene);
    for (const std::string& warning : scene.warnings) {
        std::cerr << "illum: warning: " << warning << "\n";
    }

    ProgressBar progressBar;
    RenderOptions options;
    options.threads = command.threads;
    options.diagnostics = !command.diagnosticsPath.empty() && !raster;
    options.ids = !command.idsPath.empty();
    options.progress = [&](int done, int total) { progressBar.update(done, total); };
    if (raster && scene.settings.transparency == TransparencyModel::Refract &&
        std::any_of(scene.materials.begin(), scene.materials.end(),
                    [](const Material& m) { return m.transparency > 0.0f; })) {
        std::cerr << "illum: warning: the raster path draws transparency with the basic "
                     "blend; refraction is the ray-cast path's\n";
    }
    RenderResult result =
        raster ? renderRaster(scene, RasterOptions{options, command.interpolation == "screen"
                                                                ? Interpolation::Screen
                                                                : Interpolation::Perspective})
               : renderRaycast(scene, options);
    progressBar.finish();

    WriteOptions writeOptions;
    writeOptions.bitsPerChannel = command.bitDepth;
    writeOptions.metadata = {{"illum:scene", scene.sourcePath},
                             {"illum:sceneHash", scene.sourceHash},
                             {"illum:settings",
                              settingsSummary(scene, command.bitDepth,
                                              raster ? "raster interpolation=" +
                                                           command.interpolation
                                                     : "raycast")}};
    writeImage(command.outputPath, result.image, writeOptions);
    if (options.diagnostics) writeDiagnostics(command.diagnosticsPath, result, writeOptions.metadata);
    if (raster && !command.diagnosticsPath.empty()) {
        std::cerr << "illum: warning: --diagnostics counts ray-cast secondary rays; the raster "
                     "path traces none, so none was written\n";
    }
    if (options.ids) writeIds(command.idsPath, result, writeOptions.metadata);

    if (!command.quiet) {
        std::fprintf(stderr, "illum: %s -> %s\n", summaryLine(result.stats, raster).c_str(),
                     command.outputPath.c_str());
    }
    const RenderStats& stats = result.stats;
    if (stats.nonFinitePixels > 0) {
        std::fprintf(stderr, "illum: warning: %llu non-finite pixels were set to 0\n",
                     static_cast<unsigned long long>(stats.nonFinitePixels));
    }
    return 0;
}

// Options both commands take: the scene, the output and the overrides of render.*.
void addSceneOptions(CLI::App* command, RenderCommand& values, const char* outputHelp) {
    command->add_option("scene", values.scenePath, "Scene file (JSON; docs/scene-format.md)")
        ->required();
    command->add_option("-o,--output", values.outputPath, outputHelp)->required();
    command->add_option("--width", values.width, "Image width in pixels (overrides camera.width)");
    command->add_option("--height", values.height,
                        "Image height in pixels (overrides camera.height)");
    command->add_option("--spp", values.samplesPerPixel,
                        "Samples per pixel, a square n*n for n x n stratified supersampling "
                        "(overrides render.spp)");
    command->add_option("--threads", values.threads,
                        "Worker threads; 0 uses every core. The image is the same for any count")
        ->check(CLI::Range(0, 1024));
    command->add_option("--shading", values.shading,
                        "Surface rendering method for meshes: flat (face normal), gouraud "
                        "(vertex intensities interpolated), fast-phong (N, V and each "
                        "light's L interpolated from the vertices), phong (normals and "
                        "positions interpolated, the model per pixel)")
        ->check(CLI::IsMember(names<ShadingMode>()));
    command->add_option("--specular", values.specular,
                        "Specular form for every material: phong (V.R)^n_s or halfway "
                        "(N.H)^n_s (default: each material's own)")
        ->check(CLI::IsMember(names<SpecularForm>()));
    command->add_option("--max-depth", values.maxDepth,
                        "Most transmission rays along one path, 0..100; at the limit a "
                        "transparent surface blends with what a ray leaving the scene "
                        "sees, the background or the fog (overrides render.maxDepth)");
    command->add_option("--bvh", values.bvh,
                        "Ray-cast path: fast (Embree's BVH with vertices in its leaves) or "
                        "compact (indices only: about 35 bytes less per triangle, a slower "
                        "trace); overrides render.bvh")
        ->check(CLI::IsMember(names<BvhLayout>()));
    command->add_option("--bit-depth", values.bitDepth,
                        "Bits per channel for PNG and TIFF: 8 or 16 (JPEG: 8; EXR is float)")
        ->check(CLI::IsMember({8, 16}));
    command->add_flag("-q,--quiet", values.quiet, "Do not print the summary line");
}

CLI::App* addRenderCommand(CLI::App& app, RenderCommand& command) {
    CLI::App* render = app.add_subcommand(
        "render", "Render a scene file to an image (ray-cast path: Embree primary and "
                  "transmission rays, Lecture 07 lighting, transparency and fog).");
    addSceneOptions(render, command,
                    "Output image: .png .tif .tiff .jpg (sRGB-encoded) or .exr "
                    "(linear float); written to a temporary, then renamed");
    render->add_option("--transparency", command.transparency,
                       "Transparency model: refract (Snell's law through T, total internal "
                       "reflection) or blend (the basic K_t blend, rays straight on); "
                       "overrides render.transparency")
        ->check(CLI::IsMember(names<TransparencyModel>()));
    render->add_option("--renderer", command.renderer,
                       "raycast (Embree rays: refraction, fog per segment) or raster (the "
                       "scanline rasterizer of Lecture 07 section IX, same shading core; "
                       "transparency as the basic blend)")
        ->check(CLI::IsMember({"raycast", "raster"}));
    render->add_option("--interpolation", command.interpolation,
                       "Raster path only: perspective (perspective-correct) or screen (the "
                       "chapter's linear interpolation in screen space)")
        ->check(CLI::IsMember({"perspective", "screen"}));
    render->add_option("--ids", command.idsPath,
                       "Also write an .exr with, per pixel centre, the visible triangle's id "
                       "(primitiveId, -1 for none) and its eye distance (depth)");
    render->add_option("--diagnostics", command.diagnosticsPath,
                       "Also write an .exr whose channels count, per pixel, secondary rays, "
                       "total internal reflections and depth cut-offs");
    return render;
}

CLI::App* addInfoCommand(CLI::App& app, RenderCommand& command) {
    CLI::App* info = app.add_subcommand(
        "info", "Print what a scene uses (features, lights by kind, triangles), and what the "
                "chosen settings will cost: rays per pixel and time, measured on a small "
                "probe render.");
    info->add_option("scene", command.scenePath, "Scene file (JSON; docs/scene-format.md)")
        ->required();
    info->add_option("--width", command.width, "Image width in pixels (overrides camera.width)");
    info->add_option("--height", command.height, "Image height (overrides camera.height)");
    info->add_option("--spp", command.samplesPerPixel, "Samples per pixel (overrides render.spp)");
    info->add_option("--shading", command.shading, nameList<ShadingMode>())
        ->check(CLI::IsMember(names<ShadingMode>()));
    info->add_option("--max-depth", command.maxDepth, "Transmission depth limit, 0..100");
    info->add_option("--bvh", command.bvh, "fast or compact (ray-cast BVH layout)")
        ->check(CLI::IsMember(names<BvhLayout>()));
    info->add_option("--renderer", command.renderer, "raycast or raster")
        ->check(CLI::IsMember({"raycast", "raster"}));
    return info;
}

// Two probe renders, a quarter and half the width (at most 160 and 320 pixels wide),
// give the secondary rays per sample and a time of the form a + b * samples (a: per
// triangle and per render, b: per sample), from which the full render's cost follows.
int runInfo(const RenderCommand& command) {
    Scene scene = parseSceneFile(command.scenePath);
    applyOverrides(command, scene);
    for (const std::string& warning : scene.warnings) {
        std::cerr << "illum: warning: " << warning << "\n";
    }
    SceneFeatures features = sceneFeatures(scene);
    bool raster = command.renderer == "raster";
    std::printf("scene: %s (%s)\n", scene.sourcePath.c_str(), scene.sourceHash.c_str());
    std::printf("geometry: %zu triangles in %zu meshes, %zu analytic spheres, %zu materials\n",
                features.triangles, features.meshes, features.spheres, features.materials);
    for (const std::string& line : features.describe()) std::printf("%s\n", line.c_str());
    std::printf("settings: %s\n", settingsSummary(scene, 8, raster ? "raster" : "raycast").c_str());

    std::unique_ptr<EmbreeScene> embree;  // one BVH for the probes and the figures below
    if (!raster) embree = std::make_unique<EmbreeScene>(scene);
    auto probe = [&](int width) {
        Scene small = scene;
        small.camera.width = std::max(1, width);
        small.camera.height = std::max(1, scene.camera.height * small.camera.width /
                                              scene.camera.width);
        RenderOptions options;
        return raster ? renderRaster(small, RasterOptions{options}).stats
                      : renderRaycast(small, *embree, options).stats;
    };
    int quarter = std::max(1, std::min(160, scene.camera.width / 4));
    RenderStats first = probe(quarter), second = probe(2 * quarter);
    double s1 = double(first.primaryRays), s2 = double(second.primaryRays);
    double perSample = s2 > s1 ? std::max(0.0, (second.renderSeconds - first.renderSeconds) / (s2 - s1))
                               : second.renderSeconds / std::max(s2, 1.0);
    double fixed = std::max(0.0, second.renderSeconds - perSample * s2);
    double fullSamples = double(scene.camera.width) * scene.camera.height *
                         double(second.samplesPerPixel);
    double secondaryPerSample = s2 > 0 ? double(second.secondaryRays) / s2 : 0.0;
    std::printf("rays per pixel: %d primary, %.2f secondary (measured on a %d-wide probe)\n",
                second.samplesPerPixel, secondaryPerSample * second.samplesPerPixel,
                2 * quarter);
    std::printf("expected cost at %dx%d: about %.0f ms for %.3g rays%s\n", scene.camera.width,
                scene.camera.height, (fixed + perSample * fullSamples) * 1e3,
                fullSamples * (1.0 + secondaryPerSample),
                raster ? "" : ", plus the BVH build");
    if (embree) {
        size_t meshBytes = 0;
        for (const TriangleMesh& mesh : scene.meshes) meshBytes += mesh.bytes();
        double imageBytes = double(scene.camera.width) * scene.camera.height * sizeof(Color);
        double total = double(meshBytes + embree->recordBytes() + embree->embreeBytes()) +
                       imageBytes;
        std::printf("BVH build: %.0f ms (Embree, medium quality, %s layout)\n",
                    embree->buildSeconds() * 1e3, std::string(name(scene.settings.bvh)).c_str());
        std::printf("memory: about %.1f MB: meshes %.1f, triangle records %.1f, Embree "
                    "(BVH, vertices) %.1f, the image %.1f%s\n",
                    total * 1e-6, double(meshBytes) * 1e-6, double(embree->recordBytes()) * 1e-6,
                    double(embree->embreeBytes()) * 1e-6, imageBytes * 1e-6,
                    scene.settings.bvh == BvhLayout::Fast && features.triangles > 0
                        ? "; --bvh compact would save about 35 bytes per triangle"
                        : "");
    }
    return 0;
}

CLI::App* addCompareCommand(CLI::App& app, RenderCommand& command) {
    CLI::App* compare = app.add_subcommand(
        "compare-transparency",
        "Render a scene with refraction and with the basic blend; write both side by side "
        "with an amplified difference, and print each render time and the RMSE/PSNR "
        "between them.");
    addSceneOptions(compare, command,
                    "Output image (.png .tif .jpg .exr): refract | blend | difference x8");
    return compare;
}

int runCompareTransparency(const RenderCommand& command) {
    checkOutputPath(command.outputPath, command.bitDepth);
    Scene scene = parseSceneFile(command.scenePath);
    applyOverrides(command, scene);
    for (const std::string& warning : scene.warnings) {
        std::cerr << "illum: warning: " << warning << "\n";
    }
    RenderOptions options;
    options.threads = command.threads;
    std::vector<LabelledPanel> panels;
    std::vector<RenderStats> stats;
    for (TransparencyModel model : {TransparencyModel::Refract, TransparencyModel::Blend}) {
        scene.settings.transparency = model;
        RenderResult result = renderRaycast(scene, options);
        stats.push_back(result.stats);
        panels.push_back({std::move(result.image), std::string(name(model))});
    }
    panels[0].label = "refract (Snell's law)";
    panels[1].label = "blend (rays straight on)";
    Image refractShown = encodeSrgb(panels[0].image), blendShown = encodeSrgb(panels[1].image);
    CompareResult comparison = compareImages(refractShown, blendShown);
    constexpr float kGain = 8.0f;
    panels.push_back({decodeSrgb(differenceImage(refractShown, blendShown, kGain)),
                      "|refract - blend| x8"});
    bool labelled = true;
    WriteOptions writeOptions;
    writeOptions.bitsPerChannel = command.bitDepth;
    writeOptions.metadata = {{"illum:scene", scene.sourcePath},
                             {"illum:sceneHash", scene.sourceHash},
                             {"illum:settings", "compare-transparency " +
                                                    settingsSummary(scene, command.bitDepth,
                                                                    "raycast")}};
    writeImage(command.outputPath, composePanels(panels, 8, &labelled), writeOptions);
    if (!labelled) std::cerr << "illum: warning: no font found; the panels are unlabelled\n";
    std::printf("refract: %.1f ms (%llu secondary rays)\nblend:   %.1f ms (%llu secondary rays)\n"
                "difference (sRGB-encoded values in [0, 1]): RMSE %.5f, PSNR %.2f dB, max %.4f\n",
                stats[0].renderSeconds * 1e3,
                static_cast<unsigned long long>(stats[0].secondaryRays),
                stats[1].renderSeconds * 1e3,
                static_cast<unsigned long long>(stats[1].secondaryRays), comparison.rmse,
                comparison.psnr, comparison.maxError);
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"illum: a ray-cast illumination engine for the lighting model of "
                 "Lecture 07 (point, directional and spot lights; ambient, diffuse, "
                 "Phong and halfway specular; emission; refraction and the K_t blend; "
                 "fog)."};
    app.require_subcommand(1);
    RenderCommand renderCommand, compareCommand, infoCommand;
    SweepCommand sweepCommand;
    CLI::App* render = addRenderCommand(app, renderCommand);
    CLI::App* compare = addCompareCommand(app, compareCommand);
    CLI::App* info = addInfoCommand(app, infoCommand);
    CLI::App* sweep = addSweepCommand(app, sweepCommand);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e);
    }
    try {
        if (render->parsed()) return runRender(renderCommand);
        if (compare->parsed()) return runCompareTransparency(compareCommand);
        if (info->parsed()) return runInfo(infoCommand);
        if (sweep->parsed()) return runSweep(sweepCommand);
    } catch (const std::exception& e) {
        std::cerr << "illum: error: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
