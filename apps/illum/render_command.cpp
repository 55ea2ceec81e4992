// `illum render`: one scene to one image, with optional ids and diagnostics images.

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <mutex>
#include <string>
#include <vector>

#include "apps/illum/commands.h"
#include "engine/cluster/distributed_render.h"
#include "engine/cluster/jobs.h"
#include "engine/core/error.h"
#include "engine/image/image_io.h"
#include "engine/raster/render_raster.h"
#include "engine/raycast/render_raycast.h"
#include "engine/scene/quick_look.h"
#include "engine/scene/settings.h"
#include "engine/texture/texture_lookup.h"
#include "tools/progress.h"

namespace illum {
namespace {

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

// The --diagnostics image's channels, in writeDiagnostics' order (docs/scene-format.md,
// Diagnostics, says what each counts).
const std::vector<std::string> kDiagnosticsChannels = {
    "secondaryRays", "totalInternalReflections",
    "depthCutoffs",  "mirrorRays",
    "shadowRays",    "bailouts",
    "lightSamples"};

// Per pixel: secondary rays, total internal reflections, depth cut-offs, mirror rays,
// shadow rays, adc bailouts and samples of lights with a shape, summed over its
// samples.
void writeDiagnostics(const std::string& path, const RenderResult& result,
                      const ImageMetadata& metadata) {
    std::vector<float> values;
    values.reserve(result.diagnostics.size() * kDiagnosticsChannels.size());
    for (const PathCounters& counters : result.diagnostics) {
        values.push_back(float(counters.secondaryRays));
        values.push_back(float(counters.totalInternalReflections));
        values.push_back(float(counters.depthCutoffs));
        values.push_back(float(counters.mirrorRays));
        values.push_back(float(counters.shadowRays));
        values.push_back(float(counters.bailouts));
        values.push_back(float(counters.lightSamples));
    }
    writeNamedChannels(path, result.image.width(), result.image.height(),
                       kDiagnosticsChannels, values, metadata);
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

// The render's one summary line. Ray-cast: the BVH's build, every ray traced, primary
// and secondary apart, and their rate over the render; raster (no BVH): the pixel
// samples shaded.
std::string summaryLine(const RenderStats& stats, bool raster) {
    char size[96], times[96];
    std::snprintf(size, sizeof size, "%s, %dx%d, %d spp, ", raster ? "raster" : "raycast",
                  stats.width, stats.height, stats.samplesPerPixel);
    if (raster) {
        std::snprintf(times, sizeof times, ", render %.1f ms", stats.renderSeconds * 1e3);
    } else {
        std::snprintf(times, sizeof times, ", BVH %.1f ms, render %.1f ms",
                      stats.buildSeconds * 1e3, stats.renderSeconds * 1e3);
    }
    std::string line = size + countOf(stats.triangles, "triangle", "triangles") + ", " +
                       countOf(stats.spheres, "sphere", "spheres") + times;
    if (raster) return line + ", " + count(stats.primaryRays) + " samples";
    char rate[64];
    std::snprintf(rate, sizeof rate, "%.1f Mrays/s", stats.megaRaysPerSecond());
    line += ", " + count(stats.totalRays()) + " rays (" + count(stats.primaryRays) +
            " primary, " + count(stats.secondaryRays) + " secondary";
    if (stats.totalInternalReflections > 0 || stats.mirrorRays > 0) {
        std::string parts;
        if (stats.totalInternalReflections > 0)
            parts = count(stats.totalInternalReflections) + " totally reflected";
        if (stats.mirrorRays > 0)
            parts += (parts.empty() ? "" : ", ") + count(stats.mirrorRays) + " mirror";
        line += ", of which " + parts;
    }
    if (stats.shadowRays > 0) line += ", " + count(stats.shadowRays) + " shadow";
    if (stats.bailouts > 0)
        line += "; " + count(stats.bailouts) + " left out by the adc bailout";
    return line + "), " + rate;
}

// The rest of the process's work, for the summary: reading the scene and its meshes,
// and writing the image.
std::string wholeProcessPart(double loadSeconds, double writeSeconds) {
    char text[96];
    std::snprintf(text, sizeof text, "; scene %.1f ms, image %.1f ms", loadSeconds * 1e3,
                  writeSeconds * 1e3);
    return text;
}

// A progress bar on stderr, drawn only on a terminal and once the render passes 1 s,
// with the time elapsed and an estimate of the time left.
class ProgressBar {
  public:
    ProgressBar() : enabled_(::isatty(STDERR_FILENO)), start_(Clock::now()) {}

    void update(int done, int total) {
        if (!enabled_) return;
        std::lock_guard lock(mutex_);
        auto now = Clock::now();
        if (now - start_ < std::chrono::seconds(1) || now - lastDrawn_ < kInterval)
            return;
        lastDrawn_ = now;
        std::string line = progressLine(
            done, total, std::chrono::duration<double>(now - start_).count());
        // Padded to the longest line drawn, so that a shorter one leaves nothing behind.
        width_ = std::max(width_, line.size());
        std::fprintf(stderr, "\r%-*s", int(width_), line.c_str());
    }

    void finish() {
        if (width_ > 0) std::fprintf(stderr, "\r%*s\r", int(width_), "");
    }

  private:
    using Clock = std::chrono::steady_clock;
    static constexpr auto kInterval = std::chrono::milliseconds(100);
    bool enabled_;
    size_t width_ = 0;  // of the longest line drawn; 0: none drawn
    Clock::time_point start_, lastDrawn_{};
    std::mutex mutex_;
};

}  // namespace

std::vector<std::string> rasterWarnings(const Scene& scene) {
    std::vector<std::string> warnings;
    if (scene.settings.transparency == TransparencyModel::Refract &&
        std::any_of(scene.materials.begin(), scene.materials.end(),
                    [](const Material& m) { return m.transparency > 0.0f; })) {
        warnings.push_back(
            "the raster path draws transparency with the basic blend; refraction is the "
            "ray-cast path's");
    }
    if (std::any_of(scene.materials.begin(), scene.materials.end(),
                    [](const Material& m) { return m.reflectance != Color(0.0f); })) {
        warnings.push_back(
            "the raster path draws no mirror reflection (reflectance); it is the "
            "ray-cast path's");
    }
    return warnings;
}

namespace {

// A scene file, or --frames; --camera-path with a scene; no --ids or --diagnostics with
// frames. The command line alone decides, so every rank finds the same.
void checkSceneArguments(const SceneCommand& command) {
    bool frames = !command.frames.empty(), path = !command.cameraPath.empty();
    if (frames && path) {
        throw Error(
            "--camera-path: not with --frames (the camera path takes the scene file as "
            "the argument)");
    }
    if (frames && !command.scenePath.empty()) {
        throw Error("give either a scene file or --frames, not both (got '" +
                    command.scenePath + "' and --frames)");
    }
    if (path && command.scenePath.empty())
        throw Error("--camera-path: needs the scene file as the argument");
    if (!frames && command.scenePath.empty())
        throw Error("render: give a scene file, or --frames SPEC...");
    bool turntable = command.turntable.has_value();
    if (turntable) {
        if (*command.turntable < 1 || *command.turntable > kMaxTurntableFrames) {
            throw Error("--turntable: expected a frame count in 1.." +
                        std::to_string(kMaxTurntableFrames) + ", got " +
                        std::to_string(*command.turntable));
        }
        if (frames || path) {
            throw Error(std::string("--turntable: not with ") +
                        (frames ? "--frames" : "--camera-path") +
                        " (the turntable's frames are its own)");
        }
        if (!isModelPath(command.scenePath)) {
            throw Error(
                "--turntable: needs a model file (.obj, .obj.gz, .gltf, .glb); '" +
                command.scenePath + "' is a scene file");
        }
    } else if (!command.contactSheetPath.empty()) {
        throw Error("--contact-sheet: only with --turntable");
    }
    if (path && isModelPath(command.scenePath)) {
        throw Error(
            "--camera-path: needs a scene file (JSON); for a model file use "
            "--turntable N");
    }
    if (frames || path || turntable) {
        const char* form = frames ? "--frames" : path ? "--camera-path" : "--turntable";
        if (!command.idsPath.empty())
            throw Error(std::string("--ids: not with ") + form +
                        " (one image per frame)");
        if (!command.diagnosticsPath.empty()) {
            throw Error(std::string("--diagnostics: not with ") + form +
                        " (one image per frame)");
        }
    }
}

}  // namespace

int runRender(const SceneCommand& command, ClusterSession* cluster, double mpiTimeout) {
    checkSceneArguments(command);        // every rank: each returns, rank 0 reports
    halftoneSettings(command.halftone);  // checked before any work
    if (!command.frames.empty() || !command.cameraPath.empty() || command.turntable)
        return runFrames(command, cluster, mpiTimeout);
    if (cluster && cluster->rank() != 0)
        return renderAsRank(command, *cluster, mpiTimeout);
    std::optional<Link> link;
    if (cluster) link.emplace(cluster->link(mpiTimeout));
    bool raster = rasterRequested(command);
    auto loadStart = std::chrono::steady_clock::now();
    Scene scene;
    double shareSeconds = 0.0;
    try {
        checkOutputPath(command.outputPath, command.bitDepth);
        if (!command.diagnosticsPath.empty())
            checkNamedChannelsPath(command.diagnosticsPath);
        if (!command.idsPath.empty()) checkNamedChannelsPath(command.idsPath);
        if (cluster && raster)
            throw Error(
                "--renderer raster does not run across ranks; run it without mpirun");
    } catch (...) {
        if (link)
            shareBytes(*link, std::nullopt);  // the other ranks stop; rank 0 reports
        throw;
    }
    std::unique_ptr<TextureLookup> textures;  // under MPI: opened by shareScene
    scene =
        link ? shareScene(command, *link, shareSeconds, textures) : loadScene(command);
    double loadSeconds = secondsSince(loadStart);

    ProgressBar progressBar;
    RenderOptions options;
    options.threads = command.threads;
    options.diagnostics = !command.diagnosticsPath.empty() && !raster;
    options.ids = !command.idsPath.empty();
    options.textures = textures.get();
    options.progress = [&](int done, int total) { progressBar.update(done, total); };
    if (raster) {
        for (const std::string& warning : rasterWarnings(scene))
            std::cerr << "illum: warning: " << warning << "\n";
    }
    DistributedStats distributed;
    RenderResult result;
    if (link) {
        result =
            renderAcrossRanks(*link, scene, options, shareSeconds, distributed, *cluster);
    } else {
        result = renderScene(scene, options);
    }
    progressBar.finish();

    chooseExposure(scene, result.image, command.outputPath, command.quiet);
    WriteOptions writeOptions = outputWriteOptions(
        command,
        imageMetadata(scene, settingsSummary(scene, outputBitDepth(command),
                                             halftoneSettings(command.halftone))),
        scene.settings.tone);
    auto writeStart = std::chrono::steady_clock::now();
    writeImage(command.outputPath, result.image, writeOptions);
    double writeSeconds = secondsSince(writeStart);
    if (options.diagnostics)
        writeDiagnostics(command.diagnosticsPath, result, writeOptions.metadata);
    if (raster && !command.diagnosticsPath.empty()) {
        std::cerr
            << "illum: warning: --diagnostics counts ray-cast secondary rays; the raster "
               "path traces none, so none was written\n";
    }
    if (options.ids) writeIds(command.idsPath, result, writeOptions.metadata);

    if (!command.quiet) {
        std::string line = summaryLine(result.stats, raster) +
                           wholeProcessPart(loadSeconds, writeSeconds);
        if (link) line += "; " + distributedSummary(distributed);
        std::fprintf(stderr, "illum: %s -> %s\n", line.c_str(),
                     command.outputPath.c_str());
    }
    const RenderStats& stats = result.stats;
    if (stats.nonFinitePixels > 0) {
        std::fprintf(stderr, "illum: warning: %llu non-finite pixels were set to 0\n",
                     static_cast<unsigned long long>(stats.nonFinitePixels));
    }
    return 0;
}

CLI::App* addRenderCommand(CLI::App& app, SceneCommand& command) {
    CLI::App* render = app.add_subcommand(
        "render",
        "Render a scene file to an image (ray-cast path: Embree primary and "
        "transmission rays, Lecture 07 lighting, transparency and fog).");
    addSceneOptions(render, command,
                    "Output image: .png .tif .tiff .jpg (sRGB-encoded) or .exr "
                    "(linear float); written to a temporary, then renamed. With --frames "
                    "or --camera-path, a pattern with the frame number as %d or %0Nd "
                    "(out/f%04d.png; %% for a literal %)");
    render->get_option("scene")->required(false)->description(
        "Scene file (JSON; docs/scene-format.md), or a model file (.obj, .obj.gz, .gltf, "
        ".glb) for its quick look: a camera framing it, three lights and a floor "
        "(docs/scene-format.md, Quick look); not with --frames");
    addModelOptions(render, command);
    addHalftoneOptions(render, command.halftone);
    render->add_option(
        "--turntable", command.turntable,
        "Render N frames (1..360) of a model file's quick look, the camera and its "
        "lights turned 360/N degrees about the model's vertical axis from one to the "
        "next; -o is a pattern (turn/t%03d.png), and a contact sheet of the frames is "
        "written too");
    render->add_option(
        "--contact-sheet", command.contactSheetPath,
        "With --turntable: the contact sheet's image (default: contact-sheet.png beside "
        "the first frame)");
    render->add_option(
        "--frames", command.frames,
        "Render several frames instead of the scene argument: each SPEC a scene file "
        "(frame number: its place in the list) or a numbered pattern of scene files, "
        "shots/f%04d.json:1..48 (%d or %0Nd, FIRST..LAST inclusive); -o is then a "
        "pattern such as out/f%04d.png. Under mpirun, ranks render whole frames");
    render->add_option(
        "--camera-path", command.cameraPath,
        "Render frames of the scene seen along a camera path, PATH.json: {\"frames\": N, "
        "\"keys\": [{\"eye\", \"lookAt\", \"up\", \"fovY\"}, ...]}, keys spaced evenly "
        "and interpolated linearly (docs/scene-format.md, Frames); -o is a pattern");
    render->add_option(
        "--ids", command.idsPath,
        "Also write an .exr with, per pixel centre, the visible triangle's id "
        "(primitiveId, -1 for none) and its eye distance (depth)");
    std::string channels;
    for (const std::string& channel : kDiagnosticsChannels)
        channels += (channels.empty() ? "" : ", ") + channel;
    render->add_option("--diagnostics", command.diagnosticsPath,
                       "Also write an .exr whose channels count, per pixel and summed "
                       "over its samples: " +
                           channels + " (docs/scene-format.md, Diagnostics)");
    return render;
}

}  // namespace illum
