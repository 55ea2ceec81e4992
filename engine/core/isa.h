#pragma once
// The instruction set a render runs on: Embree's kernels (the device's isa=, fixed when
// an EmbreeScene is built) and the variant of each vectorized loop (core/vectorize.h,
// chosen per call). One per process; the same image on every x86-64 CPU that has it.
// Names as on the command line: "avx512", "avx2", "sse4".

#include <atomic>
#include <string_view>

namespace illum {

// Avx512: AVX-512 F, DQ, CD, BW and VL, the subset Embree's avx512 kernels need (the
// vectorized loops use F). Avx2: AVX2 with FMA, F16C, BMI1, BMI2 and LZCNT (Embree's
// avx2). Sse4: SSE4.2 and POPCNT for Embree's sse4.2 kernels; the vectorized loops run
// their x86-64 baseline (SSE2) variant.
enum class Isa { Sse4, Avx2, Avx512 };

// "avx512", "avx2" or "sse4".
std::string_view name(Isa isa);
// The inverse of name(); throws Error naming the text and the allowed names.
Isa parseIsa(std::string_view text);

// Whether this CPU can run `isa`; off x86-64 only Sse4 (the plain build) counts.
bool supported(Isa isa);
// The best instruction set this CPU supports.
Isa hostIsa();

// The ISA that ILLUM_ISA (the environment variable's value, or null if unset) selects:
// hostIsa() when unset; throws Error naming ILLUM_ISA and the allowed values when the
// value is none of them, or when this CPU lacks it.
Isa isaFromEnvironment(const char* value);

// The ISA in use: set by setIsa(), else, from the first call on, isaFromEnvironment of
// ILLUM_ISA (which throws then, and at every call until setIsa(), if the value is bad).
// A relaxed atomic read after that, inline: cheap enough to call per loop.
Isa activeIsa();

namespace detail {
inline constexpr int kUnsetIsa = -1;
extern std::atomic<int> activeIsaValue;  // an Isa, or kUnsetIsa before the first call
Isa firstActiveIsa();                    // activeIsa's first call: ILLUM_ISA's
}  // namespace detail

inline Isa activeIsa() {
    const int value = detail::activeIsaValue.load(std::memory_order_relaxed);
    if (value != detail::kUnsetIsa) [[likely]]
        return Isa(value);
    return detail::firstActiveIsa();
}
// Makes `isa` the active one (overriding ILLUM_ISA); throws Error if this CPU lacks it.
// Call it before building an EmbreeScene and rendering: a scene keeps the Embree kernels
// it was built with.
void setIsa(Isa isa);

}  // namespace illum
