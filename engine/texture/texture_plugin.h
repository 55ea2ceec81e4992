#pragma once
// Between openTextures (texture_lookup.cpp, in the engine) and the texture plugin
// (libillum_textures.so, texture/oiio/): what the engine hands it and the one function
// it exports. No OpenImageIO type here; the plugin is built with the engine's compiler
// and headers, so these C++ types pass as they are.

#include <string>
#include <vector>

#include "engine/core/isa.h"
#include "engine/texture/texture_lookup.h"

namespace illum {

// One of Scene::textures for the plugin, in the same order: its bytes as SceneFiles read
// them (the plugin keeps them as long as the lookup lives) and how its codes decode.
struct TexturePluginImage {
    std::string name;   // TextureImage::path, for messages and the first format guess
    std::string bytes;  // the whole file
    bool srgb = true;   // TextureColorSpace::Srgb: decoded to linear before filtering
};

struct TexturePluginInput {
    std::vector<TexturePluginImage> images;
    TextureOptions options;
    // The engine's sRGB decoder (image/srgb.h), so that the plugin has no copy of it.
    float (*srgbToLinear)(float) = nullptr;
    // The engine's instruction set now (core/isa.h, --isa), which the held images'
    // 16-lane reads follow as the engine's loops do.
    Isa (*activeIsa)() = nullptr;
};

// Why the plugin gave no lookup: an image it cannot read (its index into
// TexturePluginInput::images) or, with image -1, the texture system itself.
struct TexturePluginFailure {
    int image = -1;
    std::string message;
};

// extern "C" illum::TextureLookup* illumOpenTextures(TexturePluginInput&, failure&):
// the lookup over every image, each opened and checked before it returns; or null and
// `failure` filled. It takes the images' bytes out of `input`. Exceptions do not cross.
using OpenTexturesEntry = TextureLookup* (*)(TexturePluginInput& input,
                                             TexturePluginFailure& failure);
inline constexpr const char* kOpenTexturesSymbol = "illumOpenTextures";
inline constexpr const char* kTexturePluginName = "libillum_textures.so";
// Where openTextures looks first: a path to the plugin.
inline constexpr const char* kTexturePluginVariable = "ILLUM_TEXTURE_PLUGIN";

}  // namespace illum
