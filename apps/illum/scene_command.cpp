#include "apps/illum/scene_command.h"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <iostream>
#include <sstream>

#include "engine/core/error.h"
#include "engine/core/isa.h"
#include "engine/scene/gltf_file.h"
#include "engine/scene/quick_look.h"
#include "engine/scene/scene_file.h"
#include "engine/scene/settings.h"

namespace illum {

// Command-line values replace the scene's, and are checked once all are set.
void applyOverrides(const SceneCommand& command, Scene& scene) {
    if (command.width) scene.camera.width = *command.width;
    if (command.height) scene.camera.height = *command.height;
    if (command.samplesPerPixel)
        scene.settings.samplesPerPixel = *command.samplesPerPixel;
    if (command.shading)
        scene.settings.shading = *parseName<ShadingMode>(*command.shading);
    if (command.specular) {
        scene.settings.overrideSpecular = true;
        scene.settings.specular = *parseName<SpecularForm>(*command.specular);
    }
    if (command.transparency) {
        scene.settings.transparency =
            *parseName<TransparencyModel>(*command.transparency);
    }
    if (command.maxDepth) scene.settings.maxDepth = *command.maxDepth;
    if (command.bvh) scene.settings.bvh = *parseName<BvhLayout>(*command.bvh);
    if (command.shadows) scene.settings.shadows = *command.shadows == "on";
    if (command.fresnel)
        scene.settings.fresnel = *parseName<FresnelMode>(*command.fresnel);
    if (command.adcBailout) scene.settings.adcBailout = *command.adcBailout;
    if (std::optional<SettingsProblem> problem = validate(scene.camera, scene.settings)) {
        constexpr SettingsFieldNames kFlags{"--width", "--height", "--width/--height",
                                            "--spp", "--max-depth"};
        throw Error(std::string(fieldName(problem->field, kFlags)) + ": " +
                    problem->message);
    }
}

std::string rendererSettings(const SceneCommand& command) {
    if (command.renderer == "raster")
        return "raster interpolation=" + command.interpolation;
    return "raycast";
}

Scene readScene(const std::string& path, const SceneCommand& command,
                const SceneFiles& files, std::optional<double> turntableDegrees) {
    if (!isModelPath(path)) {
        if (command.gltfCamera) {
            throw Error("--camera: chooses a glTF file's camera; '" + path +
                        "' is a scene file, whose camera is its own");
        }
        if (command.quickLook)
            throw Error("--quick-look: for a model file (.obj, .obj.gz, .gltf, .glb); '" +
                        path + "' is a scene file");
        return parseSceneFile(path, files);
    }
    if (command.gltfCamera && !isGltfPath(path)) {
        throw Error("--camera: chooses a glTF file's camera; '" + path +
                    "' is an OBJ, which has none (its quick look frames one)");
    }
    QuickLookOptions options;
    options.gltfCamera = command.gltfCamera.value_or("");
    options.force = command.quickLook;
    options.turntableDegrees = turntableDegrees;
    // One of --width and --height alone keeps the default 4:3 shape.
    if (command.width) options.width = *command.width;
    if (command.height) options.height = *command.height;
    if (command.width && !command.height)
        options.height = std::max(1, int(std::lround(*command.width * 0.75)));
    if (command.height && !command.width)
        options.width = std::max(1, int(std::lround(*command.height / 0.75)));
    QuickLookContents contents;
    Scene scene = loadQuickLook(path, files, options, &contents);
    if (contents.framed) {  // as framed; applyOverrides sets the side given
        scene.camera.width = options.width;
        scene.camera.height = options.height;
    }
    return scene;
}

Scene loadScene(const SceneCommand& command, const SceneFiles& files,
                bool printSceneWarnings) {
    Scene scene = readScene(command.scenePath, command, files);
    applyOverrides(command, scene);
    if (printSceneWarnings) printWarnings(scene);
    return scene;
}

void printWarnings(const Scene& scene) {
    for (const std::string& warning : scene.warnings) {
        std::cerr << "illum: warning: " << warning << "\n";
    }
}

ImageMetadata imageMetadata(const Scene& scene, const std::string& settings) {
    return {{"illum:scene", scene.sourcePath},
            {"illum:sceneHash", scene.sourceHash},
            {"illum:settings", settings}};
}

int outputBitDepth(const SceneCommand& command) {
    return bitsPerChannelFor(command.outputPath, command.bitDepth);
}

WriteOptions outputWriteOptions(const SceneCommand& command, ImageMetadata metadata) {
    WriteOptions options;
    options.bitsPerChannel = command.bitDepth;
    options.metadata = std::move(metadata);
    options.exrCompression = *parseName<ExrCompression>(command.exrCompression);
    options.pngLevel = command.pngLevel;
    options.threads = command.threads;
    options.halftone = halftoneSettings(command.halftone);
    return options;
}

std::string settingsSummary(const Scene& scene, int bitDepth, const std::string& renderer,
                            const HalftoneSettings& halftone) {
    std::ostringstream text;
    text << "renderer=" << renderer << " width=" << scene.camera.width
         << " height=" << scene.camera.height << " spp=" << scene.settings.samplesPerPixel
         << " shading=" << name(scene.settings.shading) << " specular="
         << (scene.settings.overrideSpecular ? name(scene.settings.specular)
                                             : "per-material")
         << " transparency=" << name(scene.settings.transparency)
         << " maxDepth=" << scene.settings.maxDepth << " fogDensity=" << scene.fog.density
         << " bitDepth=" << bitDepth;
    if (renderer == "raycast") {
        text << " bvh=" << name(scene.settings.bvh) << " isa=" << name(activeIsa());
    }
    if (scene.settings.shadows) text << " shadows=on";  // absent before shadows existed
    if (scene.settings.fresnel) text << " fresnel=" << name(*scene.settings.fresnel);
    if (scene.settings.adcBailout > 0.0f)
        text << " adcBailout=" << scene.settings.adcBailout;
    if (halftone.method != HalftoneMethod::Off) text << " " << halftoneSummary(halftone);
    return text.str();
}

void addBitDepthOption(CLI::App* command, int& bitDepth) {
    command
        ->add_option("--bit-depth", bitDepth,
                     "Bits per channel: 8 (default) or 16 for PNG and TIFF, 8 for JPEG; "
                     "32 (float, default) or 16 (half) for EXR")
        ->check(CLI::IsMember({8, 16, 32}));
}

void addShadowsOption(CLI::App* command, SceneCommand& values) {
    command
        ->add_option("--shadows", values.shadows,
                     "Ray-cast path: trace shadow rays to every light (on) or to none "
                     "(off); overrides render.shadows, and each light's castShadows "
                     "still decides for that light")
        ->check(CLI::IsMember({"on", "off"}));
}

void addModelOptions(CLI::App* command, SceneCommand& values) {
    command->add_option(
        "--camera", values.gltfCamera,
        "A glTF model's camera, by name or index (default: its first); not for an OBJ "
        "or a scene file");
    command->add_flag(
        "--quick-look", values.quickLook,
        "For a glTF model with its own camera or lights: frame it with the quick look's "
        "camera and light it with its rig and floor instead (docs/scene-format.md, Quick "
        "look); an OBJ always gets them");
}

void addSceneOptions(CLI::App* command, SceneCommand& values, const char* outputHelp) {
    command
        ->add_option("scene", values.scenePath,
                     "Scene file (JSON; docs/scene-format.md), or a model file (.obj, "
                     ".obj.gz, .gltf, .glb) for its quick look")
        ->required();
    command->add_option("-o,--output", values.outputPath, outputHelp)->required();
    command->add_option("--width", values.width,
                        "Image width in pixels (overrides camera.width)");
    command->add_option("--height", values.height,
                        "Image height in pixels (overrides camera.height)");
    command->add_option(
        "--spp", values.samplesPerPixel,
        "Samples per pixel, a square n*n for n x n stratified supersampling "
        "(overrides render.spp)");
    command
        ->add_option(
            "--threads", values.threads,
            "Worker threads; 0 uses every core. The image is the same for any count")
        ->check(CLI::Range(0, 1024));
    command
        ->add_option("--shading", values.shading,
                     "Surface rendering method for meshes: flat (face normal), gouraud "
                     "(vertex intensities interpolated), fast-phong (N, V and each "
                     "light's L interpolated from the vertices), phong (normals and "
                     "positions interpolated, the model per pixel)")
        ->check(CLI::IsMember(names<ShadingMode>()));
    command
        ->add_option("--specular", values.specular,
                     "Specular form for every material: phong (V.R)^n_s or halfway "
                     "(N.H)^n_s (default: each material's own)")
        ->check(CLI::IsMember(names<SpecularForm>()));
    command->add_option("--max-depth", values.maxDepth,
                        "Most transmission rays along one path, 0..100; at the limit a "
                        "transparent surface blends with what a ray leaving the scene "
                        "sees, the background or the fog (overrides render.maxDepth)");
    command
        ->add_option("--bvh", values.bvh,
                     "Ray-cast path: fast (Embree's BVH with vertices in its leaves) or "
                     "compact (indices only: about 35 bytes less per triangle, a slower "
                     "trace); overrides render.bvh")
        ->check(CLI::IsMember(names<BvhLayout>()));
    addShadowsOption(command, values);
    command
        ->add_option("--fresnel", values.fresnel,
                     "Ray-cast path, for every material: off (the chapter's constant "
                     "K_t and k_r), schlick or exact (Fresnel's reflectance splits K_t "
                     "between the mirror and the transmitted ray; k_r follows Schlick's "
                     "curve); overrides each material's fresnel")
        ->check(CLI::IsMember(names<FresnelMode>()));
    command
        ->add_option("--adc-bailout", values.adcBailout,
                     "Ray-cast path: leave out secondary rays whose weight in the pixel "
                     "(the product of K_t, Tf, F and k_r along the path) is below this, "
                     "in [0, 1) (POV-Ray's adc_bailout; 0 traces all up to the depth "
                     "limit); overrides render.adcBailout")
        ->check(CLI::Range(0.0f, 0.999999f));
    addBitDepthOption(command, values.bitDepth);
    command
        ->add_option("--exr-compression", values.exrCompression,
                     "EXR compression: none (default: the fastest to write), rle, zips, "
                     "zip or piz (lossless and smaller, slower to write), dwaa or dwab "
                     "(lossy); docs/performance.md measures each")
        ->check(CLI::IsMember(names<ExrCompression>()));
    command
        ->add_option("--png-level", values.pngLevel,
                     "PNG's zlib compression level, 0 (none) to 9 (smallest, slowest); "
                     "default 2")
        ->check(CLI::Range(0, 9));
    command->add_flag("-q,--quiet", values.quiet, "Do not print the summary line");
}

}  // namespace illum
