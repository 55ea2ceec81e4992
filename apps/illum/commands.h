#pragma once
// The illum command's subcommands: each adds its options to the app, and runs once
// parsed. One file per command: render_command.cpp, info_command.cpp,
// compare_command.cpp, sweep_command.cpp, check_command.cpp.

#include "apps/illum/scene_command.h"
#include "apps/illum/sweep_command.h"  // addSweepCommand, runSweep
#include "tools/regression_check.h"

namespace illum {

CLI::App* addRenderCommand(CLI::App& app, SceneCommand& command);
int runRender(const SceneCommand& command);

CLI::App* addInfoCommand(CLI::App& app, SceneCommand& command);
int runInfo(const SceneCommand& command);

CLI::App* addCompareCommand(CLI::App& app, SceneCommand& command);
int runCompareTransparency(const SceneCommand& command);

// `illum check`'s command line.
struct CheckCommand {
    std::vector<std::string> scenes;
    CheckOptions options;
    std::string referenceFormat = "png";
    std::string reportDir, junitPath;
};
CLI::App* addCheckCommand(CLI::App& app, CheckCommand& command);
int runCheckCommand(CheckCommand command);

}  // namespace illum
