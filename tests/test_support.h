#pragma once
// Helpers shared by the tests.

#include <cmath>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "engine/core/isa.h"
#include "engine/image/image.h"

namespace illum::testing {

// Set by `illum_tests --update-references`.
inline bool& updateReferences() {
    static bool update = false;
    return update;
}

// Every channel of every pixel finite.
inline bool allFinite(const Image& image) {
    for (const Color& c : image.pixels())
        if (!(std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b)))
            return false;
    return true;
}

// The same size and the same bytes in every channel of every pixel.
inline bool sameBytes(const Image& a, const Image& b) {
    return a.width() == b.width() && a.height() == b.height() &&
           std::memcmp(a.pixels().data(), b.pixels().data(),
                       a.pixels().size() * sizeof(a.pixels()[0])) == 0;
}

inline std::string sourcePath(const std::string& relative) {
    return std::string(ILLUM_SOURCE_DIR) + "/" + relative;
}

inline std::string outputPath(const std::string& name) {
    return std::string(ILLUM_TEST_OUTPUT_DIR) + "/" + name;
}

// outputPath(name), its folder made and any file left there by an earlier run removed.
inline std::string freshOutputPath(const std::string& name) {
    std::filesystem::create_directories(ILLUM_TEST_OUTPUT_DIR);
    std::string path = outputPath(name);
    std::filesystem::remove(path);
    return path;
}

// Restores the active instruction set (core/isa.h) when it goes out of scope.
class ActiveIsa {
  public:
    ActiveIsa() : saved_(activeIsa()) {}
    ~ActiveIsa() { setIsa(saved_); }
    ActiveIsa(const ActiveIsa&) = delete;
    ActiveIsa& operator=(const ActiveIsa&) = delete;

  private:
    Isa saved_;
};

// The instruction sets this CPU supports, best first.
inline std::vector<Isa> supportedIsas() {
    std::vector<Isa> isas;
    for (Isa isa : {Isa::Avx512, Isa::Avx2, Isa::Sse4}) {
        if (supported(isa)) isas.push_back(isa);
    }
    return isas;
}

}  // namespace illum::testing
