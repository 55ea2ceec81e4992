#pragma once
// The illum command's subcommands: each adds its options to the app, and runs once
// parsed. One file per command: render_command.cpp, info_command.cpp,
// compare_command.cpp, sweep_command.cpp, check_command.cpp, export_command.cpp,
// halftone_command.cpp.

#include <memory>
#include <string>
#include <string_view>

#include "apps/illum/cluster_session.h"
#include "apps/illum/scene_command.h"
#include "apps/illum/sweep_command.h"  // addSweepCommand, runSweep
#include "engine/cluster/distributed_render.h"
#include "engine/texture/texture_lookup.h"
#include "tools/check/regression_check.h"

namespace illum {

// "1 sphere", "0 spheres", "554 triangles": a count with its noun in number.
inline std::string countOf(size_t n, std::string_view singular, std::string_view plural) {
    return std::to_string(n) + " " + std::string(n == 1 ? singular : plural);
}

CLI::App* addRenderCommand(CLI::App& app, SceneCommand& command);
// With `cluster`, one rank of a run under mpirun (distributed_command.cpp).
int runRender(const SceneCommand& command, ClusterSession* cluster = nullptr,
              double mpiTimeout = 60.0);

// `illum render --frames SPEC...` or `illum render SCENE --camera-path PATH.json`: one
// image per frame, one frame after another; under mpirun, whole frames dealt to the ranks
// (frames_command.cpp).
int runFrames(const SceneCommand& command, ClusterSession* cluster, double mpiTimeout);

// What `illum render` warns about on the raster path, for `scene`.
std::vector<std::string> rasterWarnings(const Scene& scene);

// Under mpirun, rank 0: reads the scene and shares its files' bytes with every rank
// (telling them to stop if it cannot); then renders across the ranks, ending every rank
// at once if one is lost.
Scene shareScene(const SceneCommand& command, Link& link, double& shareSeconds,
                 std::unique_ptr<TextureLookup>& textures);
RenderResult renderAcrossRanks(Link& link, const Scene& scene,
                               const RenderOptions& options, double shareSeconds,
                               DistributedStats& stats, ClusterSession& session);
// Every other rank: parses the shared bytes and renders the tiles rank 0 deals it.
int renderAsRank(const SceneCommand& command, ClusterSession& session, double mpiTimeout);

CLI::App* addInfoCommand(CLI::App& app, SceneCommand& command);
int runInfo(const SceneCommand& command);

CLI::App* addCompareCommand(CLI::App& app, SceneCommand& command);
int runCompareTransparency(const SceneCommand& command);

// `illum check`'s command line.
struct CheckCommand {
    std::vector<std::string> scenes;
    CheckOptions options;
    SettingOverrides overrides;  // the settings table's flags but --width and --height
    std::string referenceFormat = "png";
    std::string reportDir, junitPath;
};
CLI::App* addCheckCommand(CLI::App& app, CheckCommand& command);
int runCheckCommand(CheckCommand command);

// `illum export SCENE -o OUT.gltf` (export_command.cpp).
struct ExportCommand {
    SceneCommand scene;  // the scene and how a model file is loaded (addModelOptions)
    std::string outputPath;
};
CLI::App* addExportCommand(CLI::App& app, ExportCommand& command);
int runExport(const ExportCommand& command);

// `illum halftone IN OUT --halftone METHOD ...`: any image halftoned as `illum render
// --halftone` would write it (halftone_command.cpp).
struct HalftoneCommand {
    std::string inputPath, outputPath;
    HalftoneOptions halftone;
    int bitDepth = 0;  // 0: the output format's default
    int threads = 0;
    bool quiet = false;
};
CLI::App* addHalftoneCommand(CLI::App& app, HalftoneCommand& command);
int runHalftone(const HalftoneCommand& command);

}  // namespace illum
