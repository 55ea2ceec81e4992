#pragma once
// What the commands that take one scene (render, info, compare-transparency) share: their
// options, the overrides of the scene's settings, and the scene's warnings.

#include <optional>
#include <string>
#include <vector>

#include "engine/image/image_io.h"
#include "engine/scene/scene.h"
#include "engine/scene/scene_files.h"

namespace CLI {
class App;
}

namespace illum {

struct SceneCommand {
    std::string scenePath;            // empty with --frames
    std::string outputPath;           // with --frames or --camera-path, a pattern
    std::vector<std::string> frames;  // render --frames SPEC...
    std::string cameraPath;           // render --camera-path PATH.json
    std::optional<int> width, height, samplesPerPixel;
    int threads = 0;
    int bitDepth = 0;  // 0: the output format's default
    std::string exrCompression = "none";
    int pngLevel = 2;
    std::optional<std::string> shading, specular, transparency, bvh, shadows, fresnel;
    std::optional<int> maxDepth;
    std::optional<float> adcBailout;
    std::string diagnosticsPath;
    std::string idsPath;
    std::string renderer = "raycast";
    std::string interpolation = "perspective";
    bool quiet = false;
};

// Reads the scene file, applies the command line's overrides and prints the scene's
// warnings. Overrides are checked like the scene's own values (settings.h's validate()).
// The files come from `files` (scene_files.h): the disk, or bytes shared by MPI rank 0.
Scene loadScene(const SceneCommand& command, const SceneFiles& files = SceneFiles(),
                bool printSceneWarnings = true);

// The command line's overrides of the scene's settings (--width, --spp, ...), checked.
void applyOverrides(const SceneCommand& command, Scene& scene);

// "raycast", or "raster interpolation=perspective": the renderer as the image's
// metadata names it.
std::string rendererSettings(const SceneCommand& command);

// Prints "illum: warning: ..." for each of the scene's warnings.
void printWarnings(const Scene& scene);

// The settings a render used, for the image's metadata and `illum info`.
std::string settingsSummary(const Scene& scene, int bitDepth,
                            const std::string& renderer);

// What every image illum writes carries: the scene's path and hash, and `settings`.
ImageMetadata imageMetadata(const Scene& scene, const std::string& settings);

// The bits per channel the output gets (the format's default when none was asked for).
int outputBitDepth(const SceneCommand& command);

// How to write the command's output image: its bit depth, compression and threads,
// with `metadata`.
WriteOptions outputWriteOptions(const SceneCommand& command, ImageMetadata metadata);

// Options both render and compare-transparency take: the scene, the output and the
// overrides of render.*.
void addSceneOptions(CLI::App* command, SceneCommand& values, const char* outputHelp);

// --shadows on|off (render.shadows), which `illum info` takes too.
void addShadowsOption(CLI::App* command, SceneCommand& values);

}  // namespace illum
