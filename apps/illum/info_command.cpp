// `illum info`: what a scene uses, and what its settings will cost.

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <memory>
#include <string>
#include <thread>

#include "apps/illum/commands.h"
#include "engine/raster/render_raster.h"
#include "engine/raycast/embree_scene.h"
#include "engine/raycast/render_raycast.h"
#include "engine/scene/settings.h"
#include "engine/shading/lights.h"
#include "tools/scene_features.h"

namespace illum {

CLI::App* addInfoCommand(CLI::App& app, SceneCommand& command) {
    CLI::App* info = app.add_subcommand(
        "info",
        "Print what a scene uses (features, lights by kind, triangles), and what the "
        "chosen settings will cost: rays per pixel and time, measured on a small "
        "probe render.");
    info->add_option("scene", command.scenePath,
                     "Scene file (JSON; docs/scene-format.md), or a model file (.obj, "
                     ".obj.gz, .gltf, .glb) for its quick look")
        ->required();
    addModelOptions(info, command);
    addSettingOptions(info, command.overrides);
    addThreadsOption(info, command.threads);
    return info;
}

namespace {

// "2 threads (every core)" or "1 thread": what the probes ran on.
std::string threadsText(int threads) {
    int count = threads > 0 ? threads : int(std::thread::hardware_concurrency());
    std::string text = std::to_string(count) + (count == 1 ? " thread" : " threads");
    return threads > 0 ? text : text + " (every core)";
}

}  // namespace

// Two probe renders, a quarter and half the width (at most 160 and 320 pixels wide),
// give the secondary rays per sample and a time of the form a + b * samples (a: per
// triangle and per render, b: per sample), from which the full render's cost follows.
int runInfo(const SceneCommand& command) {
    Scene scene = loadScene(command);
    SceneFeatures features = sceneFeatures(scene);
    bool raster = scene.settings.renderer == Renderer::Raster;
    std::printf("scene: %s (%s)\n", scene.sourcePath.c_str(), scene.sourceHash.c_str());
    std::printf(
        "geometry: %zu triangles in %zu meshes, %zu analytic spheres, %zu materials\n",
        features.triangles, features.meshes, features.spheres, features.materials);
    for (const std::string& line : features.describe()) std::printf("%s\n", line.c_str());
    std::printf("settings: %s\n", settingsSummary(scene, 8).c_str());

    std::unique_ptr<EmbreeScene> embree;  // one BVH for the probes and the figures below
    if (!raster) embree = std::make_unique<EmbreeScene>(scene);
    auto probe = [&](int width) {
        Scene small = scene;
        small.camera.width = std::max(1, width);
        small.camera.height =
            std::max(1, scene.camera.height * small.camera.width / scene.camera.width);
        RenderOptions options;
        options.threads = command.threads;
        if (raster || small.settings.sphereSegments > 0)
            return renderScene(small, options).stats;
        return renderRaycast(small, *embree, options).stats;
    };
    int quarter = std::max(1, std::min(160, scene.camera.width / 4));
    RenderStats first = probe(quarter), second = probe(2 * quarter);
    double s1 = double(first.primaryRays), s2 = double(second.primaryRays);
    double perSample =
        s2 > s1 ? std::max(0.0, (second.renderSeconds - first.renderSeconds) / (s2 - s1))
                : second.renderSeconds / std::max(s2, 1.0);
    double fixed = std::max(0.0, second.renderSeconds - perSample * s2);
    double fullSamples =
        double(scene.camera.width) * scene.camera.height * double(second.samplesPerPixel);
    double secondaryPerSample = s2 > 0 ? double(second.secondaryRays) / s2 : 0.0;
    double shadowPerSample = s2 > 0 ? double(second.shadowRays) / s2 : 0.0;
    std::string shadowRays;
    if (shadowPerSample > 0.0) {
        char text[64];
        std::snprintf(text, sizeof text, ", %.2f shadow",
                      shadowPerSample * second.samplesPerPixel);
        shadowRays = text;
    }
    std::printf(
        "rays per pixel: %d primary, %.2f secondary%s (measured on a %d-wide probe)\n",
        second.samplesPerPixel, secondaryPerSample * second.samplesPerPixel,
        shadowRays.c_str(), 2 * quarter);
    if (!std::all_of(scene.lights.begin(), scene.lights.end(),
                     [](const Light& light) { return hasOneSample(light); })) {
        double perPixel =
            s2 > 0 ? double(second.lightSamples) / s2 * second.samplesPerPixel : 0.0;
        std::printf(
            "light samples per pixel: %.2f (of lights with a shape, measured on "
            "the same probe)\n",
            perPixel);
    }
    std::printf("expected cost at %dx%d on %s: about %.0f ms for %.3g rays%s\n",
                scene.camera.width, scene.camera.height,
                threadsText(command.threads).c_str(),
                (fixed + perSample * fullSamples) * 1e3,
                fullSamples * (1.0 + secondaryPerSample + shadowPerSample),
                raster ? "" : ", plus the BVH build");
    if (embree) {
        size_t meshBytes = 0;
        for (const TriangleMesh& mesh : scene.meshes) meshBytes += mesh.bytes();
        double imageBytes =
            double(scene.camera.width) * scene.camera.height * sizeof(Color);
        double total = double(meshBytes + embree->recordBytes() + embree->embreeBytes()) +
                       imageBytes;
        std::printf("BVH build: %.0f ms (Embree, medium quality, %s layout)\n",
                    embree->buildSeconds() * 1e3,
                    std::string(name(scene.settings.bvh)).c_str());
        std::printf(
            "memory: about %.1f MB: meshes %.1f, triangle records %.1f, Embree "
            "(BVH, vertices) %.1f, the image %.1f%s\n",
            total * 1e-6, double(meshBytes) * 1e-6, double(embree->recordBytes()) * 1e-6,
            double(embree->embreeBytes()) * 1e-6, imageBytes * 1e-6,
            scene.settings.bvh == BvhLayout::Fast && features.triangles > 0
                ? "; --bvh compact would save about 35 bytes per triangle"
                : "");
    }
    return 0;
}

}  // namespace illum
