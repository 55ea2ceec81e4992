#pragma once
// Private to engine/scene/: tinygltf as illum builds it, the same in every file that
// includes it. No image decoding or writing: images stay bytes (or files) for the texture
// plugin (engine/texture/) to decode.

#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#include <tiny_gltf.h>
