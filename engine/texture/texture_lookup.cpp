#include "engine/texture/texture_lookup.h"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "engine/core/error.h"
#include "engine/core/isa.h"
#include "engine/image/srgb.h"
#include "engine/scene/scene.h"
#include "engine/scene/scene_files.h"
#include "engine/texture/texture_plugin.h"

namespace illum {
namespace {

// Where the plugin may be, in order. ILLUM_TEXTURE_PLUGIN, when set, alone. Else
// lib/illum/ beside the running executable's bin/, as the MPI plugin is found (an
// installed or built illum command; ILLUM_PLUGIN_DIR is that folder relative to bin/);
// then where the build tree put it (ILLUM_TEXTURE_PLUGIN_BUILT), for illum_tests, the
// benchmarks and whatever else links the engine from elsewhere.
std::vector<std::string> pluginCandidates() {
    if (const char* given = std::getenv(kTexturePluginVariable); given && *given)
        return {given};
    std::vector<std::string> candidates;
    std::error_code error;
    std::filesystem::path program =
        std::filesystem::read_symlink("/proc/self/exe", error);
    if (!error)
        candidates.push_back(
            (program.parent_path() / ILLUM_PLUGIN_DIR / kTexturePluginName).string());
#ifdef ILLUM_TEXTURE_PLUGIN_BUILT
    if (candidates.empty() || candidates[0] != ILLUM_TEXTURE_PLUGIN_BUILT)
        candidates.push_back(ILLUM_TEXTURE_PLUGIN_BUILT);
#endif
    return candidates;
}

// The plugin's entry point. A loaded plugin stays loaded (dlopen counts: loading it again
// costs nothing), since OpenImageIO's libraries keep threads and statics.
OpenTexturesEntry loadPlugin(const Scene& scene) {
    std::vector<std::string> candidates = pluginCandidates();
    std::string reason, tried;
    for (const std::string& path : candidates) {
        tried += (tried.empty() ? "" : ", ") + path;
        void* plugin = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
        if (!plugin) {
            const char* why = dlerror();
            // The reason of the first that exists, or of the first tried.
            if (reason.empty() || std::filesystem::exists(path)) reason = why ? why : "";
            continue;
        }
        auto entry =
            reinterpret_cast<OpenTexturesEntry>(dlsym(plugin, kOpenTexturesSymbol));
        if (!entry)
            throw Error(path + ": not illum's texture plugin (no " +
                        std::string(kOpenTexturesSymbol) + ")");
        return entry;
    }
    throw Error("this scene uses textures (" + std::to_string(scene.textures.size()) +
                (scene.textures.size() == 1 ? " image" : " images") +
                ", first: " + scene.textures[0].where +
                "), but illum cannot load its "
                "texture plugin " +
                kTexturePluginName + " (tried " + tried + "): " + reason);
}

SceneError imageError(const TextureImage& image, const std::string& problem) {
    return SceneError(image.where, "", "texture " + image.path + ": " + problem);
}

}  // namespace

TextureOptions textureOptions(const RenderSettings& settings) {
    return {settings.textureFilter, settings.textureCacheMegabytes};
}

std::unique_ptr<TextureLookup> openTextures(const Scene& scene, const SceneFiles& files,
                                            const TextureOptions& options) {
    if (scene.textures.empty()) return nullptr;
    // The bytes first, through SceneFiles: a missing file is named before any library
    // is loaded, and every MPI rank hands the plugin the same bytes.
    TexturePluginInput input;
    input.options = options;
    input.srgbToLinear = &srgbToLinear;
    input.activeIsa = &activeIsa;
    for (const TextureImage& image : scene.textures) {
        const bool srgb = image.colorSpace == TextureColorSpace::Srgb;
        if (image.bytes) {  // inside its model (a .glb's buffer view, a data URI)
            input.images.push_back({image.path,
                                    std::string(image.bytes->begin(), image.bytes->end()),
                                    srgb});
            continue;
        }
        std::string problem;
        std::optional<FileBytes> bytes = files.read(image.path, problem);
        if (!bytes) throw imageError(image, problem);
        input.images.push_back({image.path, bytes->bytes(), srgb});
    }
    OpenTexturesEntry open = loadPlugin(scene);
    TexturePluginFailure failure;
    TextureLookup* lookup = open(input, failure);
    if (lookup) return std::unique_ptr<TextureLookup>(lookup);
    if (failure.image >= 0 && size_t(failure.image) < scene.textures.size())
        throw imageError(scene.textures[size_t(failure.image)], failure.message);
    throw Error("the texture plugin failed: " + failure.message);
}

}  // namespace illum
