// `illum export SCENE -o OUT.gltf`: the scene as one self-contained glTF 2.0 file.

#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "apps/illum/commands.h"
#include "engine/core/atomic_file.h"
#include "engine/core/error.h"
#include "engine/scene/gltf_export.h"

namespace illum {

CLI::App* addExportCommand(CLI::App& app, ExportCommand& command) {
    CLI::App* exporter = app.add_subcommand(
        "export",
        "Write a scene as one self-contained glTF 2.0 file (.gltf or .glb): "
        "meshes, camera, lights, materials and their textures (the images' bytes inside "
        "the file), and illum's own values in extras.illum so "
        "that `illum render OUT.gltf` renders it as the scene renders "
        "(docs/scene-format.md, glTF)");
    exporter
        ->add_option("scene", command.scene.scenePath, "Scene file (JSON), .obj or .gltf")
        ->required();
    addModelOptions(exporter, command.scene);
    exporter->add_option("-o,--output", command.outputPath, "Output .gltf file")
        ->required();
    return exporter;
}

int runExport(const ExportCommand& command) {
    std::string extension =
        std::filesystem::path(command.outputPath).extension().string();
    if (extension != ".gltf" && extension != ".glb")
        throw Error(command.outputPath + ": expected a .gltf or .glb output file");
    SceneFiles files;  // the textures' images are read as the scene's files were
    Scene scene = loadScene(command.scene, files);
    GltfExport exported = exportGltf(
        scene, extension == ".glb" ? GltfContainer::Binary : GltfContainer::Text,
        kExportSphereSegments, files);
    for (const std::string& warning : exported.warnings)
        std::cerr << "illum: warning: " << warning << "\n";
    writeFileAtomically(command.outputPath, exported.bytes);
    std::string counts =
        countOf(scene.meshes.size() + scene.spheres.size(), "mesh", "meshes") + ", " +
        countOf(scene.lights.size(), "light", "lights") + ", " +
        countOf(scene.materials.size(), "material", "materials");
    if (!scene.textures.empty())
        counts +=
            ", " + countOf(scene.textures.size(), "texture image", "texture images");
    std::fprintf(stderr, "illum: %s -> %s\n", counts.c_str(), command.outputPath.c_str());
    return 0;
}

}  // namespace illum
