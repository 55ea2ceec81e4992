#pragma once
// What the commands that take one scene (render, info, compare-transparency) share: their
// options, the overrides of the scene's settings, and the scene's warnings.

#include <chrono>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/image/image_io.h"
#include "engine/render/render.h"
#include "engine/scene/gltf_file.h"
#include "engine/scene/scene.h"
#include "engine/scene/scene_files.h"
#include "engine/scene/settings.h"

namespace CLI {
class App;
class Validator;
}  // namespace CLI

namespace illum {

// --halftone METHOD and its options as typed (render and halftone; halftone_command.cpp).
struct HalftoneOptions {
    std::string method;  // empty: off
    std::optional<std::string> levels, cell, angle, matrix;
    bool grey = false;
};

struct SceneCommand {
    std::string scenePath;            // empty with --frames
    std::string outputPath;           // with --frames or --camera-path, a pattern
    std::vector<std::string> frames;  // render --frames SPEC...
    std::string cameraPath;           // render --camera-path PATH.json
    // A model file's quick look (engine/scene/quick_look.h): --camera NAME|INDEX (glTF),
    // --quick-look, and render --turntable N with its --contact-sheet.
    std::optional<std::string> gltfCamera;
    bool quickLook = false;
    std::optional<GltfVolume> gltfVolume;  // --gltf-volume spec|closed (gltf_file.h)
    // --azimuth, --elevation, --distance: the quick look's orbit camera
    // (QuickLookOptions).
    std::optional<double> azimuth, elevation, distance;
    std::optional<int> turntable;
    std::string contactSheetPath;  // empty: contact-sheet.png beside the first frame
    // The settings table's flags (--width, --spp, --shading, ...; settings.h) as given.
    SettingOverrides overrides;
    int threads = 0;
    int bitDepth = 0;  // 0: the output format's default
    std::string exrCompression = "none";
    int pngLevel = 2;
    std::string diagnosticsPath;
    std::string idsPath;
    HalftoneOptions halftone;
    bool quiet = false;
};

// --halftone, --levels, --halftone-cell, --halftone-angle, --halftone-matrix and
// --halftone-grey (halftone_command.cpp).
void addHalftoneOptions(CLI::App* command, HalftoneOptions& values);

// The options as engine settings (engine/image/halftone.h), checked: an Error names the
// option and what it expects.
HalftoneSettings halftoneSettings(const HalftoneOptions& options);

// The most frames --turntable may ask for.
inline constexpr int kMaxTurntableFrames = 360;

// The scene at `path`: a scene file (JSON), or a model file's quick look with the
// command's --camera, --quick-look and image size, turned by `turntableDegrees` for a
// turntable frame. --camera and --quick-look are refused where they do not apply.
Scene readScene(const std::string& path, const SceneCommand& command,
                const SceneFiles& files,
                std::optional<double> turntableDegrees = std::nullopt);

// Reads the scene file (or model), applies the command line's overrides and prints the
// scene's warnings. Overrides are checked like the scene's own values (settings.h's
// validate()). The files come from `files` (scene_files.h): the disk, or bytes shared by
// MPI rank 0.
Scene loadScene(const SceneCommand& command, const SceneFiles& files = SceneFiles(),
                bool printSceneWarnings = true);

// The command line's overrides of the scene's settings (--width, --spp, ...), checked;
// an Error names the flag.
void applyOverrides(const SceneCommand& command, Scene& scene);

// The renderer the command line asks for, before any scene is read: every rank of a run
// decides alike from it.
bool rasterRequested(const SceneCommand& command);

// Renders `scene` as its settings say: the ray-cast or the raster path, the raster path's
// interpolation, and analytic spheres as meshes of render.sphereSegments. A scene with
// textures gets them opened through `files` (openTextures, once per call) unless
// options.textures is given; a scene without opens nothing.
RenderResult renderScene(const Scene& scene, const RenderOptions& options,
                         const SceneFiles& files);
// The same with the scene's own files read from disk.
RenderResult renderScene(const Scene& scene, const RenderOptions& options);

// Seconds since `start`, for the commands' summaries.
inline double secondsSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
        .count();
}

// Prints "illum: warning: ..." for each of the scene's warnings.
void printWarnings(const Scene& scene);

// The settings a render used, for the image's metadata and `illum info`: the settings
// table's (settings.h), the fog's density, the bits per channel, the instruction set and
// the halftone.
std::string settingsSummary(const Scene& scene, int bitDepth,
                            const HalftoneSettings& halftone = {});

// What every image illum writes carries: the scene's path and hash, and `settings`.
ImageMetadata imageMetadata(const Scene& scene, const std::string& settings);

// The bits per channel the output gets (the format's default when none was asked for).
int outputBitDepth(const SceneCommand& command);

// How to write the command's output image: its bit depth, compression, threads,
// halftone and exposure and tone curve (`tone`, resolved: chooseExposure), with
// `metadata`.
WriteOptions outputWriteOptions(const SceneCommand& command, ImageMetadata metadata,
                                const ToneSettings& tone = {});

// render.exposure auto (--exposure auto): the exposure chosen from the rendered `image`
// set on the scene's settings (so that the metadata records it) and printed, "illum:
// OUTPUT: auto exposure 1.234 stops (--exposure 1.234 fixes it)", unless `quiet`.
// Nothing otherwise.
void chooseExposure(Scene& scene, const Image& image, const std::string& output,
                    bool quiet);

// Options both render and compare-transparency take: the scene, the output, the
// settings' overrides, threads and the output's format options.
void addSceneOptions(CLI::App* command, SceneCommand& values, const char* outputHelp);

// One flag per entry of the settings table (settings.h): --width, --spp, --shading, ...,
// each checked as it is parsed, into `overrides`. Every command that renders takes them,
// but those in `except`, which it spells its own way (illum check's --width).
void addSettingOptions(CLI::App* command, SettingOverrides& overrides,
                       std::initializer_list<std::string_view> except = {});

// Checks a flag's text as the settings table's entry reads it; its message is
// parseSettingText's ("expected an integer in 1..16384, got 'abc'").
CLI::Validator settingValidator(const SettingDefinition& setting);

// --threads N (0: every core), which every command that renders takes.
void addThreadsOption(CLI::App* command, int& threads);

// --bit-depth 8|16|32, the output's bits per channel (render and halftone).
void addBitDepthOption(CLI::App* command, int& bitDepth);

// The options that say how a model file is loaded: --camera NAME|INDEX, --quick-look,
// --gltf-volume spec|closed, and the quick look's --azimuth, --elevation and --distance
// (every command that loads a scene).
void addModelOptions(CLI::App* command, SceneCommand& values);

}  // namespace illum
