#include "apps/illum/scene_command.h"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

#include "engine/core/error.h"
#include "engine/core/isa.h"
#include "engine/raster/render_raster.h"
#include "engine/raycast/render_raycast.h"
#include "engine/scene/gltf_file.h"
#include "engine/scene/quick_look.h"
#include "engine/scene/scene_file.h"
#include "engine/scene/settings.h"
#include "engine/texture/texture_lookup.h"

namespace illum {

// Command-line values replace the scene's, and are checked once all are set.
void applyOverrides(const SceneCommand& command, Scene& scene) {
    command.overrides.applyTo(scene);
}

bool rasterRequested(const SceneCommand& command) {
    const SettingValue* renderer = command.overrides.find("renderer");
    return renderer && std::get<std::string>(*renderer) == "raster";
}

RenderResult renderScene(const Scene& scene, const RenderOptions& given,
                         const SceneFiles& files) {
    RenderOptions options = given;
    std::unique_ptr<TextureLookup> textures;
    if (!options.textures && !scene.textures.empty()) {  // untextured: nothing loaded
        textures = openTextures(scene, files, textureOptions(scene.settings));
        options.textures = textures.get();
    }
    const RenderSettings& settings = scene.settings;
    if (settings.renderer == Renderer::Raster) {
        RasterOptions raster{options, settings.interpolation};
        if (settings.sphereSegments > 0) raster.sphereSegments = settings.sphereSegments;
        return renderRaster(scene, raster);
    }
    if (settings.sphereSegments == 0) return renderRaycast(scene, options);
    Scene tessellated = scene;  // the analytic spheres as meshes of that many segments
    for (const AnalyticSphere& s : tessellated.spheres) {
        tessellated.meshes.push_back(
            tessellateSphere(s.center, s.radius, settings.sphereSegments, s.materialId,
                             scene.materials[s.materialId].textured()));
    }
    tessellated.spheres.clear();
    return renderRaycast(tessellated, options);
}

RenderResult renderScene(const Scene& scene, const RenderOptions& options) {
    return renderScene(scene, options, SceneFiles());
}

Scene readScene(const std::string& path, const SceneCommand& command,
                const SceneFiles& files, std::optional<double> turntableDegrees) {
    if (!isModelPath(path)) {
        if (command.gltfCamera) {
            throw Error("--camera: chooses a glTF file's camera; '" + path +
                        "' is a scene file, whose camera is its own");
        }
        for (const auto& [flag, given] :
             {std::pair<const char*, bool>{"--quick-look", command.quickLook},
              {"--azimuth", command.azimuth.has_value()},
              {"--elevation", command.elevation.has_value()},
              {"--distance", command.distance.has_value()}}) {
            if (given)
                throw Error(std::string(flag) +
                            ": for a model file's quick look (.obj, .obj.gz, .gltf, "
                            ".glb); '" +
                            path +
                            "' is a scene file (--eye, --look-at and --fov set "
                            "any camera)");
        }
        if (command.gltfVolume)
            throw Error("--gltf-volume: for a glTF file given as the scene; in '" + path +
                        "', a {\"type\": \"gltf\"} object's \"volume\" says it");
        return parseSceneFile(path, files);
    }
    if (command.gltfVolume && !isGltfPath(path))
        throw Error("--gltf-volume: for a glTF file (.gltf, .glb); '" + path +
                    "' is an OBJ");
    if (command.gltfCamera && !isGltfPath(path)) {
        throw Error("--camera: chooses a glTF file's camera; '" + path +
                    "' is an OBJ, which has none (its quick look frames one)");
    }
    QuickLookOptions options;
    options.gltfCamera = command.gltfCamera.value_or("");
    options.gltfVolume = command.gltfVolume.value_or(GltfVolume::Spec);
    options.force = command.quickLook;
    options.turntableDegrees = turntableDegrees;
    options.azimuth = command.azimuth;
    options.elevation = command.elevation;
    options.distance = command.distance;
    if (const SettingValue* lit = command.overrides.find("emissive-lights"))
        options.emissiveLights = std::get<bool>(*lit);
    // The quick look frames its camera for the image's shape and field of view, and
    // lights it from its eye: as applyOverrides will make them from the defaults (one
    // side alone keeps the default's aspect).
    Scene sized;
    sized.camera.width = options.width;
    sized.camera.height = options.height;
    SettingOverrides shape;
    for (const char* name : {"width", "height", "fov"}) {
        if (const SettingValue* value = command.overrides.find(name))
            shape.set(*findSetting(name), *value);
    }
    shape.applyTo(sized);
    options.width = sized.camera.width;
    options.height = sized.camera.height;
    if (command.overrides.find("fov")) options.fovYDegrees = sized.camera.fovYDegrees;
    if (const SettingValue* eye = command.overrides.find("eye"))
        options.eye = std::get<glm::dvec3>(*eye);
    if (const SettingValue* lookAt = command.overrides.find("look-at"))
        options.lookAt = std::get<glm::dvec3>(*lookAt);
    QuickLookContents contents;
    Scene scene = loadQuickLook(path, files, options, &contents);
    if (contents.framed) {  // as framed; applyOverrides then keeps the size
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

WriteOptions outputWriteOptions(const SceneCommand& command, ImageMetadata metadata,
                                const ToneSettings& tone) {
    WriteOptions options;
    options.tone = tone;
    options.bitsPerChannel = command.bitDepth;
    options.metadata = std::move(metadata);
    options.exrCompression = *parseName<ExrCompression>(command.exrCompression);
    options.pngLevel = command.pngLevel;
    options.threads = command.threads;
    options.halftone = halftoneSettings(command.halftone);
    return options;
}

void chooseExposure(Scene& scene, const Image& image, const std::string& output,
                    bool quiet) {
    ToneSettings& tone = scene.settings.tone;
    if (!tone.autoExposure) return;
    tone = tone.resolved(image);
    if (!quiet)
        std::fprintf(stderr,
                     "illum: %s: auto exposure %.3f stops (--exposure %.3f fixes it)\n",
                     output.c_str(), tone.exposure, tone.exposure);
}

std::string settingsSummary(const Scene& scene, int bitDepth,
                            const HalftoneSettings& halftone) {
    std::ostringstream text;
    text << settingsSummaryOf(scene) << " fogDensity=" << scene.fog.density
         << " bitDepth=" << bitDepth;
    if (scene.settings.renderer == Renderer::Raycast)
        text << " isa=" << name(activeIsa());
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

namespace {

// What --help shows after the flag: {flat,gouraud,...}, {on,off}, INT or NUMBER.
std::string typeName(const SettingDefinition& setting) {
    switch (setting.type) {
        case SettingType::Choice: {
            std::string list;
            for (const std::string& c : setting.choices)
                list += (list.empty() ? "" : ",") + c;
            return "{" + list + "}";
        }
        case SettingType::Switch:
            return "{on,off}";
        case SettingType::Integer:
            return setting.takesAuto ? "INT|auto" : "INT";
        case SettingType::Number:
            return setting.takesAuto ? "NUMBER|auto" : "NUMBER";
        case SettingType::Vector:
            return "X,Y,Z";
    }
    return "";
}

}  // namespace

CLI::Validator settingValidator(const SettingDefinition& setting) {
    return CLI::Validator(
        [&setting](std::string& text) {
            std::string problem;
            return parseSettingText(setting, text, problem) ? std::string() : problem;
        },
        "", "");
}

void addSettingOptions(CLI::App* command, SettingOverrides& overrides,
                       std::initializer_list<std::string_view> except) {
    for (const SettingDefinition& setting : settingsTable()) {
        if (std::find(except.begin(), except.end(), setting.name) != except.end())
            continue;
        std::string help(setting.help);
        if (setting.inSceneFile())
            help += " (overrides " + std::string(setting.section) + "." +
                    std::string(setting.jsonKey) + ")";
        CLI::Option* option =
            command
                ->add_option_function<std::string>(
                    setting.flag(),
                    [&overrides, &setting](const std::string& text) {
                        std::string problem;
                        overrides.set(setting, *parseSettingText(setting, text, problem));
                    },
                    help)
                ->check(settingValidator(setting))
                ->type_name(typeName(setting));
        if (!setting.autoFlag.empty()) {
            command
                ->add_flag_callback(
                    "--" + std::string(setting.autoFlag),
                    [&overrides, &setting] {
                        std::string problem;
                        overrides.set(setting,
                                      *parseSettingText(setting, "auto", problem));
                    },
                    setting.flag() + " auto")
                ->excludes(option);
        }
    }
}

void addThreadsOption(CLI::App* command, int& threads) {
    command
        ->add_option(
            "--threads", threads,
            "Worker threads; 0 uses every core. The image is the same for any count")
        ->check(CLI::Range(0, 1024));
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
    command
        ->add_option_function<std::string>(
            "--gltf-volume",
            [&values](const std::string& text) {
                values.gltfVolume = parseName<GltfVolume>(text);
            },
            "A glTF file's transmission without KHR_materials_volume: spec (default) "
            "reads it as glTF says, a thin sheet; closed reads every closed mesh of it "
            "as a medium of its ior, as Cycles renders Blender's glass "
            "(docs/scene-format.md, glTF)")
        ->check(CLI::Validator(
            [](std::string& text) {
                return parseName<GltfVolume>(text)
                           ? std::string()
                           : "expected " + nameList<GltfVolume>(" or ") + ", got '" +
                                 text + "'";
            },
            "", ""))
        ->type_name("{" + nameList<GltfVolume>(",") + "}");
    command
        ->add_option(
            "--azimuth", values.azimuth,
            "Quick look: the orbit camera's azimuth in degrees, about +y from +z "
            "towards +x (default: the probe's choice of 35, 80, ..., 350); "
            "frames an interior from outside too")
        ->check(CLI::Range(-3600.0, 3600.0));
    command
        ->add_option("--elevation", values.elevation,
                     "Quick look: the orbit camera's elevation in degrees above the "
                     "horizon, in -89..89 (default 20)")
        ->check(CLI::Range(-89.0, 89.0));
    command
        ->add_option("--distance", values.distance,
                     "Quick look: the orbit camera's distance from the model's centre as "
                     "a multiple of the framing distance, in 0.01..1000 (default 1)")
        ->check(CLI::Range(0.01, 1000.0));
}

void addSceneOptions(CLI::App* command, SceneCommand& values, const char* outputHelp) {
    command
        ->add_option("scene", values.scenePath,
                     "Scene file (JSON; docs/scene-format.md), or a model file (.obj, "
                     ".obj.gz, .gltf, .glb) for its quick look")
        ->required();
    command->add_option("-o,--output", values.outputPath, outputHelp)->required();
    addSettingOptions(command, values.overrides);
    addThreadsOption(command, values.threads);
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
