#pragma once
// Private to engine/scene/: tinygltf as illum builds it, the same in every file that
// includes it. No image decoding or writing: illum reads no textures.

#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#include <tiny_gltf.h>
