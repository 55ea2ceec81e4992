#pragma once
// The model features (model_features.h) the render path is compiled with: all of them,
// except in a bench-only build (CMake's ILLUM_BENCH_LEAVE_OUT, bench/feature_cost.py),
// which measures what a feature's code costs a scene that does not use it. Such a build
// renders a scene that uses a left-out feature wrongly, so it builds no command and no
// tests. Included only by the render path's own files, the ones engine/CMakeLists.txt
// gives ILLUM_COMPILED_FEATURES to; internal linkage, so that no other file could see
// another value.

#include <cstdint>

#include "engine/core/model_features.h"

#ifndef ILLUM_COMPILED_FEATURES
#define ILLUM_COMPILED_FEATURES kAllModelFeatures
#endif

namespace illum {

static constexpr uint32_t kCompiledFeatures = ILLUM_COMPILED_FEATURES;

static constexpr bool compiledWith(ModelFeature feature) {
    return (kCompiledFeatures & feature) != 0;
}

}  // namespace illum
