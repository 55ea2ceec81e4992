#pragma once
// Helpers shared by the tests.

#include <filesystem>
#include <string>

namespace illum::testing {

// Set by `illum_tests --update-references`.
inline bool& updateReferences() {
    static bool update = false;
    return update;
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

}  // namespace illum::testing
