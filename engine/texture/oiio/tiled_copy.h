#pragma once
// An untiled image (PNG, JPEG) copied once into a tiled file of its own (the texture
// plugin only). OpenImageIO's cache reads an untiled image in tiles of its own making
// (autotile), but a PNG or JPEG decodes only from its top: once the cache has let a
// band's tiles go, reading one of them again decodes the file from the start. For an
// image past the cache's bound a render is then quadratic in the image's height (a 16k
// PNG under a 16 MB bound: 160 s for a 320 x 240 render). The copy is written as
// maketx would: its rows decoded once, top to bottom, one band of tiles at a time.

#include <string>

namespace illum {

// Writes the image in `bytes` (as createMemoryInput reads it: with `srgb`, its colour
// codes decoded to linear by `srgbToLinear`, as half floats) to `stem` and its format's
// extension, set in `path`, tiled `tile` x `tile`: a TIFF for integer texels, an OpenEXR
// for halves and floats, each keeping the texels' type, so that every value is the one
// the cache reads from the original. Holds one band of `tile` rows at a time. "" on
// success, else the reason (and no file).
std::string writeTiledCopy(const std::string& bytes, const std::string& name, bool srgb,
                           float (*srgbToLinear)(float), const std::string& stem,
                           int tile, std::string& path);

}  // namespace illum
