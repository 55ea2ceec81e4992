// illum: render a scene file to an image (`illum render --help`), describe it (`illum
// info`), compare its two transparency models (`illum compare-transparency`), sweep
// its settings (`illum sweep`), check renders against references (`illum check`), or
// halftone an image (`illum halftone`). Each
// command is in its own *_command.cpp.

#include <CLI/CLI.hpp>
#include <algorithm>
#include <exception>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "apps/illum/cluster_session.h"
#include "apps/illum/commands.h"
#include "engine/core/error.h"
#include "engine/core/isa.h"
#include "engine/scene/nearest_name.h"

namespace {

// --isa, before or after the subcommand: every command's Embree kernels and vectorized
// loops (engine/core/isa.h); without it ILLUM_ISA, else the CPU's best. Checked before
// any work, a bad ILLUM_ISA too.
void applyIsa(const std::optional<std::string>& isa) {
    using namespace illum;
    if (!isa) {
        activeIsa();
        return;
    }
    try {
        setIsa(parseIsa(*isa));
    } catch (const Error& e) {
        throw Error(std::string("--isa: ") + e.what());
    }
}

// " (did you mean 'render'?)" for a misspelt command, or for the first flag that neither
// the command nor the program knows; else "".
std::string didYouMean(const CLI::App& app, int argc, char** argv) {
    const CLI::App* command = nullptr;
    std::vector<std::string> names;  // the command's flags and the program's
    auto addFlags = [&](const CLI::App& from) {
        for (const CLI::Option* option : from.get_options())
            for (const std::string& name : option->get_lnames())
                names.push_back("--" + name);
    };
    addFlags(app);
    std::vector<std::string> commands;
    for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; }))
        commands.push_back(sub->get_name());
    for (int i = 1; i < argc; ++i) {
        std::string arg = argv[i];
        if (!command && !arg.empty() && arg[0] != '-') {
            for (const CLI::App* sub :
                 app.get_subcommands([](const CLI::App*) { return true; })) {
                if (sub->get_name() == arg) command = sub;
            }
            if (command) {
                addFlags(*command);
                continue;
            }
            std::vector<std::string_view> candidates(commands.begin(), commands.end());
            std::string_view near = illum::nearestName(arg, candidates);
            if (!near.empty()) return " (did you mean '" + std::string(near) + "'?)";
            continue;
        }
        if (arg.rfind("--", 0) != 0 || arg == "--") continue;
        std::string flag = arg.substr(0, arg.find('='));
        if (std::find(names.begin(), names.end(), flag) != names.end()) continue;
        std::vector<std::string_view> candidates(names.begin(), names.end());
        std::string_view near = illum::nearestName(flag, candidates);
        if (!near.empty()) return " (did you mean '" + std::string(near) + "'?)";
    }
    return "";
}

}  // namespace

int main(int argc, char** argv) {
    using namespace illum;
    // Under mpirun every rank runs this; only rank 0 speaks about the command line.
    std::unique_ptr<ClusterSession> cluster;
    try {
        cluster = ClusterSession::join(argc, argv);
    } catch (const std::exception& e) {
        if (ClusterSession::rankFromEnvironment() == 0)
            std::cerr << "illum: error: " << e.what() << "\n";
        return 1;
    }
    bool speaks = !cluster || cluster->rank() == 0;
    CLI::App app{
        "illum: a ray-cast illumination engine for the lighting model of "
        "Lecture 07 (point, directional and spot lights; ambient, diffuse, "
        "Phong and halfway specular; emission; refraction and the K_t blend; "
        "fog)."};
    app.require_subcommand(1);
    app.fallthrough();  // --isa after the subcommand too
    std::optional<std::string> isa;
    app.add_option("--isa", isa,
                   "Instruction set of Embree's kernels and of the shading loops, for "
                   "images alike across CPUs: avx512, avx2 or sse4 (overrides ILLUM_ISA; "
                   "default: the best this CPU has)");
    double mpiTimeout = 60.0;
    app.add_option(
           "--mpi-timeout", mpiTimeout,
           "Under mpirun: seconds of silence after which a rank counts as lost and "
           "the run ends with an error (docs/scaling.md)")
        ->check(CLI::Range(0.1, 86400.0));
    SceneCommand renderCommand, compareCommand, infoCommand;
    SweepCommand sweepCommand;
    CheckCommand checkCommand;
    ExportCommand exportCommand;
    HalftoneCommand halftoneCommand;
    CLI::App* render = addRenderCommand(app, renderCommand);
    CLI::App* compare = addCompareCommand(app, compareCommand);
    CLI::App* info = addInfoCommand(app, infoCommand);
    CLI::App* sweep = addSweepCommand(app, sweepCommand);
    CLI::App* check = addCheckCommand(app, checkCommand);
    CLI::App* exporter = addExportCommand(app, exportCommand);
    CLI::App* halftone = addHalftoneCommand(app, halftoneCommand);
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        if (speaks) return app.exit(e);
        return 0;
    } catch (const CLI::CallForAllHelp& e) {
        if (speaks) return app.exit(e);
        return 0;
    } catch (const CLI::ParseError& e) {
        // The command line's own errors read as every other error: one line, status 1.
        if (speaks)
            std::cerr << "illum: error: " << e.what() << didYouMean(app, argc, argv)
                      << "\n";
        return 1;
    }
    try {
        applyIsa(isa);
        if (render->parsed()) return runRender(renderCommand, cluster.get(), mpiTimeout);
        if (sweep->parsed()) return runSweep(sweepCommand, cluster.get(), mpiTimeout);
        if (!speaks) return 0;  // the other commands run on rank 0 alone
        if (compare->parsed()) return runCompareTransparency(compareCommand);
        if (info->parsed()) return runInfo(infoCommand);
        if (check->parsed()) return runCheckCommand(checkCommand);
        if (exporter->parsed()) return runExport(exportCommand);
        if (halftone->parsed()) return runHalftone(halftoneCommand);
    } catch (const std::exception& e) {
        if (speaks) std::cerr << "illum: error: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
