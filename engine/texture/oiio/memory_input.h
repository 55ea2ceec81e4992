#pragma once
// An OpenImageIO ImageInput over an image's bytes in memory (the texture plugin only):
// the bytes SceneFiles read, so that every MPI rank and every lookup sees the same ones.
// The ImageCache creates it through add_file's creator and opens it with a configuration
// that carries the bytes as "oiio:ioproxy" (an IOMemReader); the reader of the image's
// format is chosen by its bytes, not its name. With "illum:srgb" set, colour codes are
// decoded to linear (half floats) as they are read, before any filtering or MIP-mapping,
// by the function in "illum:srgbToLinear"; alpha stays as stored.

#include <OpenImageIO/imageio.h>

namespace illum {

// The ImageInput::Creator the plugin passes to add_file.
OIIO::ImageInput* createMemoryInput();

// The configuration createMemoryInput's input opens with: `proxy` must outlive the cache.
OIIO::ImageSpec memoryInputConfig(OIIO::Filesystem::IOProxy* proxy, bool srgb,
                                  float (*srgbToLinear)(float));

}  // namespace illum
