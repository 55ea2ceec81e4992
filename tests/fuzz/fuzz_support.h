#pragma once
// Shared by the libFuzzer targets: a private temporary directory, removed at exit, and
// the rule for which exceptions are expected (illum::Error and its SceneError).

#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

namespace illum::fuzz {

// A fresh directory under $TMPDIR (or /tmp), made once and removed when the fuzzer
// exits normally (libFuzzer calls exit() at -max_total_time / -runs). The path lives on
// the heap, never destroyed, so that it is still there when the atexit handler runs
// (a function-local static would be destroyed before it).
inline const std::filesystem::path& tempDir() {
    static const std::filesystem::path* dir = [] {
        std::string pattern =
            (std::filesystem::temp_directory_path() / "illum-fuzz-XXXXXX").string();
        if (!mkdtemp(pattern.data())) std::abort();
        auto* path = new std::filesystem::path(pattern);
        std::atexit([] {
            std::error_code ignored;
            std::filesystem::remove_all(tempDir(), ignored);
        });
        return path;
    }();
    return *dir;
}

inline void writeFile(const std::filesystem::path& path, std::string_view bytes) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), std::streamsize(bytes.size()));
    if (!out) std::abort();
}

}  // namespace illum::fuzz
