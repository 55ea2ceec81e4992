#pragma once
// Helpers shared by the tests.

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

}  // namespace illum::testing
