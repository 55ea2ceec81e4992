// illum: render a scene file to an image (`illum render --help`), describe it (`illum
// info`), compare its two transparency models (`illum compare-transparency`), or sweep
// its settings (`illum sweep`), or check renders against references (`illum check`). Each
// command is in its own *_command.cpp.

#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>
#include <optional>
#include <string>

#include "apps/illum/commands.h"
#include "engine/core/error.h"
#include "engine/core/isa.h"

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

}  // namespace

int main(int argc, char** argv) {
    using namespace illum;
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
    SceneCommand renderCommand, compareCommand, infoCommand;
    SweepCommand sweepCommand;
    CheckCommand checkCommand;
    CLI::App* render = addRenderCommand(app, renderCommand);
    CLI::App* compare = addCompareCommand(app, compareCommand);
    CLI::App* info = addInfoCommand(app, infoCommand);
    CLI::App* sweep = addSweepCommand(app, sweepCommand);
    CLI::App* check = addCheckCommand(app, checkCommand);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e);
    }
    try {
        applyIsa(isa);
        if (render->parsed()) return runRender(renderCommand);
        if (compare->parsed()) return runCompareTransparency(compareCommand);
        if (info->parsed()) return runInfo(infoCommand);
        if (sweep->parsed()) return runSweep(sweepCommand);
        if (check->parsed()) return runCheckCommand(checkCommand);
    } catch (const std::exception& e) {
        std::cerr << "illum: error: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
