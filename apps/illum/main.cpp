// illum: render a scene file to an image (`illum render --help`), describe it (`illum
// info`), compare its two transparency models (`illum compare-transparency`), or sweep
// its settings (`illum sweep`), or check renders against references (`illum check`). Each
// command is in its own *_command.cpp.

#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>

#include "apps/illum/commands.h"

int main(int argc, char** argv) {
    using namespace illum;
    CLI::App app{
        "illum: a ray-cast illumination engine for the lighting model of "
        "Lecture 07 (point, directional and spot lights; ambient, diffuse, "
        "Phong and halfway specular; emission; refraction and the K_t blend; "
        "fog)."};
    app.require_subcommand(1);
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
