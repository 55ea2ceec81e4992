// tinygltf's code, compiled here once (Debian ships it as a header and a shared library;
// compiled with the engine it is instrumented with it under the sanitizers and the
// fuzzers). No image decoding or writing: illum reads no textures.
#define TINYGLTF_IMPLEMENTATION
#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#include <tiny_gltf.h>
