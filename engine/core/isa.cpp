#include "engine/core/isa.h"

#include <array>
#include <atomic>
#include <cstdlib>
#include <string>
#include <utility>

#include "engine/core/error.h"

#if defined(__x86_64__) && defined(__GNUC__)
#include <cpuid.h>
#endif

namespace illum {

namespace {

constexpr std::array<std::pair<std::string_view, Isa>, 3> kNames{
    {{"avx512", Isa::Avx512}, {"avx2", Isa::Avx2}, {"sse4", Isa::Sse4}}};
constexpr const char* kAllowed = "avx512, avx2 or sse4";

// What the CPU lacks for `isa`, in words for a message.
const char* requirement(Isa isa) {
    switch (isa) {
        case Isa::Avx512:
            return "AVX-512 F, DQ, CD, BW and VL";
        case Isa::Avx2:
            return "AVX2, FMA, F16C, BMI1, BMI2 and LZCNT";
        case Isa::Sse4:
            break;
    }
    return "SSE4.2 and POPCNT";
}

void requireSupported(Isa isa, const std::string& what) {
    if (supported(isa)) return;
    throw Error(what + ": this CPU lacks " + requirement(isa) + "; the best it has is " +
                std::string(name(hostIsa())));
}

#if defined(__x86_64__) && defined(__GNUC__)
// F16C and LZCNT by cpuid: clang's __builtin_cpu_supports knows neither name.
bool hasF16cAndLzcnt() {
    unsigned a = 0, b = 0, c = 0, d = 0;
    if (!__get_cpuid(1, &a, &b, &c, &d) || !(c & (1u << 29))) return false;  // F16C
    return __get_cpuid(0x80000001, &a, &b, &c, &d) && (c & (1u << 5));       // LZCNT
}
#endif

}  // namespace

std::string_view name(Isa isa) {
    for (const auto& [text, value] : kNames) {
        if (value == isa) return text;
    }
    return "sse4";
}

Isa parseIsa(std::string_view text) {
    for (const auto& [spelling, value] : kNames) {
        if (spelling == text) return value;
    }
    throw Error("unknown instruction set \"" + std::string(text) + "\": expected " +
                kAllowed);
}

bool supported(Isa isa) {
#if defined(__x86_64__) && defined(__GNUC__)
    __builtin_cpu_init();
    switch (isa) {
        case Isa::Avx512:
            return __builtin_cpu_supports("avx512f") &&
                   __builtin_cpu_supports("avx512dq") &&
                   __builtin_cpu_supports("avx512cd") &&
                   __builtin_cpu_supports("avx512bw") &&
                   __builtin_cpu_supports("avx512vl");
        case Isa::Avx2:
            return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") &&
                   __builtin_cpu_supports("bmi") && __builtin_cpu_supports("bmi2") &&
                   hasF16cAndLzcnt();
        case Isa::Sse4:
            return __builtin_cpu_supports("sse4.2") && __builtin_cpu_supports("popcnt");
    }
    return false;
#else
    return isa == Isa::Sse4;
#endif
}

Isa hostIsa() {
    if (supported(Isa::Avx512)) return Isa::Avx512;
    if (supported(Isa::Avx2)) return Isa::Avx2;
    return Isa::Sse4;  // every x86-64 CPU Embree's sse4.2 kernels run on (2008 on)
}

Isa isaFromEnvironment(const char* value) {
    if (!value) return hostIsa();
    std::string what = std::string("ILLUM_ISA=") + value;
    Isa isa = Isa::Sse4;
    try {
        isa = parseIsa(value);
    } catch (const Error&) {
        throw Error(what + ": unknown instruction set; expected " + kAllowed);
    }
    requireSupported(isa, what);
    return isa;
}

namespace detail {

std::atomic<int> activeIsaValue{kUnsetIsa};

Isa firstActiveIsa() {
    Isa isa = isaFromEnvironment(std::getenv("ILLUM_ISA"));  // throws: stays unset
    int expected = kUnsetIsa;                                // a setIsa() meanwhile wins
    activeIsaValue.compare_exchange_strong(expected, int(isa), std::memory_order_relaxed);
    return Isa(activeIsaValue.load(std::memory_order_relaxed));
}

}  // namespace detail

void setIsa(Isa isa) {
    requireSupported(isa, "instruction set " + std::string(name(isa)));
    detail::activeIsaValue.store(int(isa), std::memory_order_relaxed);
}

}  // namespace illum
