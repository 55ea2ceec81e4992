#pragma once
// The loop-heavy functions (the lane core's light loops, shadow and primary rays,
// shading points, recomputed hits) are each written once, as an ILLUM_VECTOR_BODY
// function, and called through vectorized<&body>(arguments...): GCC compiles the body
// into three variants, for AVX-512 (target "avx512f", as the target_clones before), AVX2
// and the x86-64 baseline, and each call runs the one activeIsa() names (core/isa.h), so
// that --isa and ILLUM_ISA fix it. Isa::Sse4 runs the baseline (SSE2) variant: the loops
// gain nothing from SSE4. The body is always inlined, and GCC inlines a default-target
// callee into a target-specific caller and vectorizes it with the caller's ISA
// (tests/vectorization/check_vectorized.sh checks zmm and ymm). With -ffp-contract=off
// (engine/CMakeLists.txt) the variants round alike: no FMA in any of them.
// Elsewhere (clang, other CPUs) vectorized<> calls the body itself.

#include <utility>

#include "engine/core/isa.h"

#define ILLUM_VECTOR_BODY __attribute__((always_inline)) inline

namespace illum {

template <auto Body>
struct VectorVariants;

// A variant's parameter: the body's, with every pointer and reference __restrict. GCC
// keeps no __restrict of an inlined body's parameters, and without it most loops here
// are not vectorized (out may overlap an input). No caller passes one object twice.
template <typename T>
struct RestrictParam {
    using type = T;
};
template <typename T>
struct RestrictParam<T*> {
    using type = T* __restrict;
};
template <typename T>
struct RestrictParam<T&> {
    using type = T& __restrict;
};
template <typename T>
using Restrict = typename RestrictParam<T>::type;

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)

template <typename... Params, void (*Body)(Params...)>
struct VectorVariants<Body> {
    __attribute__((target("avx512f"), noinline)) static void avx512(
        Restrict<Params>... args) {
        Body(args...);
    }
    __attribute__((target("avx2"), noinline)) static void avx2(Restrict<Params>... args) {
        Body(args...);
    }
    __attribute__((noinline)) static void baseline(Restrict<Params>... args) {
        Body(args...);
    }
    static void run(Params... args) {
        switch (activeIsa()) {
            case Isa::Avx512:
                return avx512(std::forward<Params>(args)...);
            case Isa::Avx2:
                return avx2(std::forward<Params>(args)...);
            case Isa::Sse4:
                break;
        }
        baseline(std::forward<Params>(args)...);
    }
};

#else

template <typename... Params, void (*Body)(Params...)>
struct VectorVariants<Body> {
    static void run(Params... args) { Body(std::forward<Params>(args)...); }
};

#endif

// Runs `Body` in the variant of activeIsa().
template <auto Body, typename... Args>
inline void vectorized(Args&&... args) {
    VectorVariants<Body>::run(std::forward<Args>(args)...);
}

}  // namespace illum
