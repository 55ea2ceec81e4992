// Temporary: openTextures until the texture plugin (libillum_textures.so) lands, which
// replaces this file. A scene without textures gets null, as the contract says.
#include "engine/texture/texture_lookup.h"

#include "engine/core/error.h"
#include "engine/scene/scene.h"

namespace illum {

std::unique_ptr<TextureLookup> openTextures(const Scene& scene, const SceneFiles&,
                                            const TextureOptions&) {
    if (scene.textures.empty()) return nullptr;
    throw Error("textures need the texture plugin (not built yet)");
}

}  // namespace illum
