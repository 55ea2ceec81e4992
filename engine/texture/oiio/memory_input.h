#pragma once
// An OpenImageIO ImageInput over an image's bytes in memory (the texture plugin only):
// the bytes SceneFiles read, so that every MPI rank and every lookup sees the same ones.
// The ImageCache creates it through add_file's creator and opens it with a configuration
// that carries the bytes as "oiio:ioproxy" (an IOMemReader); the reader of the image's
// format is chosen by its bytes, not its name. With "illum:srgb" set, colour codes are
// decoded to linear (half floats) as they are read, before any filtering or MIP-mapping,
// by the function in "illum:srgbToLinear"; alpha stays as stored.

#include <OpenImageIO/imageio.h>

#include <string>

namespace illum {

// The ImageInput::Creator the plugin passes to add_file.
OIIO::ImageInput* createMemoryInput();

// The configuration createMemoryInput's input opens with: `proxy` must outlive the cache.
OIIO::ImageSpec memoryInputConfig(OIIO::Filesystem::IOProxy* proxy, bool srgb,
                                  float (*srgbToLinear)(float));

// Whether the image in `bytes` stores MIP levels of its own (a tiled TIFF or OpenEXR
// made for textures does; a PNG or JPEG never): without them OpenImageIO makes them
// (automip) through its cache. `name` is the first guess of its format.
bool storesMipLevels(const std::string& name, const std::string& bytes);

}  // namespace illum
