#pragma once
// The renderers' one way to read a texture: filtered lookups over a point's footprint,
// served by the texture plugin (libillum_textures.so, OpenImageIO's TextureSystem), which
// openTextures() loads only for a scene with textures. No OpenImageIO type here.

#include <cstdint>
#include <memory>

#include "engine/scene/texture.h"

namespace illum {

struct Scene;
struct RenderSettings;
class SceneFiles;

// Where a lookup reads, and its footprint: the derivatives of (s, t) along the image's x
// and y (a primary ray's differentials, carried through mirrors and refraction; the
// raster path's screen-space differences). All zero: the texel under (s, t) alone.
struct TextureQuery {
    float s = 0.0f, t = 0.0f;
    float dsdx = 0.0f, dtdx = 0.0f, dsdy = 0.0f, dtdy = 0.0f;
};

// A packet's 16 queries, lane l at [l] of each field.
struct alignas(64) QueryLanes {
    float s[16], t[16], dsdx[16], dtdx[16], dsdy[16], dtdy[16];
    TextureQuery at(int lane) const {
        return {s[lane], t[lane], dsdx[lane], dtdx[lane], dsdy[lane], dtdy[lane]};
    }
    void set(int lane, const TextureQuery& q) {
        s[lane] = q.s, t[lane] = q.t, dsdx[lane] = q.dsdx, dtdx[lane] = q.dtdx;
        dsdy[lane] = q.dsdy, dtdy[lane] = q.dtdy;
    }
};

struct TextureOptions {
    TextureFilter filter = TextureFilter::Trilinear;  // render.textureFilter
    // render.textureCacheMB: for closest, bilinear and trilinear the images held whole
    // (TexelPyramid) while they fit, and OpenImageIO's tile cache the rest of it.
    int cacheMegabytes = 256;
};

// Thread-safe: every render thread calls it at once. The values are linear: colour maps
// decoded from sRGB, data maps as stored.
class TextureLookup {
  public:
    virtual ~TextureLookup() = default;
    // `channels` (1 to 4) values of `binding`'s image at `query`, starting at
    // binding.channel, wrapped by its wrap modes and filtered by its own filter (a
    // glTF sampler's), else the options' filter.
    // uvTransform and factor are the caller's: `query` is already (s, t).
    virtual void lookup(const TextureBinding& binding, const TextureQuery& query,
                        int channels, float* values) const = 0;
    // The same for up to 16 points at once (a packet's lanes where `active` is set):
    // values[c * 16 + lane]; inactive lanes' values are left as they are. By default
    // each active lane's own lookup (inline: the plugin, which links no engine code, has
    // this class's vtable of its own).
    virtual void lookup16(const TextureBinding& binding, const QueryLanes& queries,
                          uint16_t active, int channels, float* values) const {
        float one[4];
        for (int lane = 0; lane < 16; ++lane) {
            if (!(active >> lane & 1)) continue;
            lookup(binding, queries.at(lane), channels, one);
            for (int c = 0; c < channels; ++c) values[c * 16 + lane] = one[c];
        }
    }
};

// The options render.textureFilter and render.textureCacheMB give.
TextureOptions textureOptions(const RenderSettings& settings);

// The scene's images opened through the plugin, their bytes read through `files` (so a
// scene packed for MPI reads them alike on every rank). Null when the scene has no
// texture: then the plugin, and OpenImageIO, are never loaded. Throws SceneError naming
// the image's `where` for an image that is missing, corrupt or not an image, and Error
// with one clear message when the plugin cannot be loaded.
std::unique_ptr<TextureLookup> openTextures(const Scene& scene, const SceneFiles& files,
                                            const TextureOptions& options);

}  // namespace illum
