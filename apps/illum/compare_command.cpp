// `illum compare-transparency`: refraction and the basic K_t blend side by side.

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "apps/illum/commands.h"
#include "engine/core/error.h"
#include "engine/image/compare.h"
#include "engine/image/image_io.h"
#include "engine/image/srgb.h"
#include "engine/raycast/render_raycast.h"
#include "engine/scene/settings.h"
#include "tools/compose.h"

namespace illum {

CLI::App* addCompareCommand(CLI::App& app, SceneCommand& command) {
    CLI::App* compare = app.add_subcommand(
        "compare-transparency",
        "Render a scene with refraction and with the basic blend; write both side by "
        "side with an amplified difference, and print each render time and the "
        "RMSE/PSNR between them.");
    addSceneOptions(
        compare, command,
        "Output image (.png .tif .jpg .exr): refract | blend | difference x8");
    addModelOptions(compare, command);
    return compare;
}

int runCompareTransparency(const SceneCommand& command) {
    checkOutputPath(command.outputPath, command.bitDepth);
    if (command.overrides.find("transparency"))
        throw Error("--transparency: compare-transparency renders both models");
    if (rasterRequested(command))
        throw Error(
            "--renderer raster: compare-transparency compares the ray-cast path's "
            "refraction with its blend; the raster path only blends");
    Scene scene = loadScene(command);
    if (std::none_of(scene.materials.begin(), scene.materials.end(),
                     [](const Material& m) { return m.transparency > 0.0f; })) {
        std::cerr << "illum: warning: " << command.scenePath
                  << " has no transparent material (transparency > 0): refraction and "
                     "the blend render the same image\n";
    }
    RenderOptions options;
    options.threads = command.threads;
    std::vector<LabelledPanel> panels;
    std::vector<RenderStats> stats;
    for (TransparencyModel model :
         {TransparencyModel::Refract, TransparencyModel::Blend}) {
        scene.settings.transparency = model;
        RenderResult result = renderScene(scene, options);
        stats.push_back(result.stats);
        panels.push_back({std::move(result.image), std::string(name(model))});
    }
    panels[0].label = "refract (Snell's law)";
    panels[1].label = "blend (rays straight on)";
    Image refractShown = encodeSrgb(panels[0].image),
          blendShown = encodeSrgb(panels[1].image);
    CompareResult comparison = compareImages(refractShown, blendShown);
    constexpr float kGain = 8.0f;
    panels.push_back({decodeSrgb(differenceImage(refractShown, blendShown, kGain)),
                      "|refract - blend| x8"});
    bool labelled = true;
    WriteOptions writeOptions = outputWriteOptions(
        command,
        imageMetadata(scene, "compare-transparency " +
                                 settingsSummary(scene, outputBitDepth(command))));
    writeImage(command.outputPath, composePanels(panels, 8, &labelled), writeOptions);
    if (!labelled)
        std::cerr << "illum: warning: no font found; the panels are unlabelled\n";
    std::printf(
        "refract: %.1f ms (%llu secondary rays)\nblend:   %.1f ms (%llu secondary rays)\n"
        "difference (sRGB-encoded values in [0, 1]): RMSE %.5f, PSNR %.2f dB, max %.4f\n",
        stats[0].renderSeconds * 1e3,
        static_cast<unsigned long long>(stats[0].secondaryRays),
        stats[1].renderSeconds * 1e3,
        static_cast<unsigned long long>(stats[1].secondaryRays), comparison.rmse,
        comparison.psnr, comparison.maxError);
    return 0;
}

}  // namespace illum
