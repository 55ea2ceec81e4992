#pragma once
// What the programs that make docs/ figures share: a contact sheet written as a PNG, and
// a main() that turns an exception into a message and exit status 1.

#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>
#include <vector>

#include "engine/image/image_io.h"
#include "tools/compose.h"

namespace illum::bench {

// `panels` in rows of `columns`, written to `path` (its folder made if missing).
inline void writeContactSheet(const std::string& path,
                              const std::vector<LabelledPanel>& panels, int columns,
                              int gap, int fontSize, int pngLevel = 2) {
    std::filesystem::path folder = std::filesystem::path(path).parent_path();
    if (!folder.empty()) std::filesystem::create_directories(folder);
    WriteOptions options;
    options.pngLevel = pngLevel;
    writeImage(path, composeGrid(panels, columns, gap, nullptr, fontSize), options);
}

// `run(argc, argv)`'s status, or 1 with "<program>: <what went wrong>" on stderr.
template <typename Run>
int runMain(const char* program, Run run, int argc, char** argv) {
    try {
        return run(argc, argv);
    } catch (const std::exception& error) {
        std::fprintf(stderr, "%s: %s\n", program, error.what());
        return 1;
    }
}

}  // namespace illum::bench
