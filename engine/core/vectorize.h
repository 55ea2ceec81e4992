#pragma once
// ILLUM_VECTOR_CLONES compiles a loop-heavy function for AVX-512, AVX2 and the x86-64
// baseline; the loader picks the best the CPU has (GCC's target_clones).

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define ILLUM_VECTOR_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define ILLUM_VECTOR_CLONES
#endif
