// tinygltf's code, compiled here once (Debian ships it as a header and a shared library;
// compiled with the engine it is instrumented with it under the sanitizers and the
// fuzzers).
#define TINYGLTF_IMPLEMENTATION
#include "engine/scene/detail/tinygltf.h"
