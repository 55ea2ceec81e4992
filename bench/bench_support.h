#pragma once
// What both benchmarks share: the median reporter and the common flags.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <initializer_list>
#include <map>
#include <string>
#include <vector>

namespace illum::bench {

// Keeps each benchmark's median (in its unit) so a summary can print ratios measured in
// the same run.
class MedianCollector : public benchmark::ConsoleReporter {
  public:
    std::map<std::string, double> medianMilliseconds;

    void ReportRuns(const std::vector<Run>& runs) override {
        for (const Run& run : runs) {
            if (run.aggregate_name == "median") {
                medianMilliseconds[run.run_name.function_name] =
                    run.GetAdjustedRealTime();
            }
        }
        ConsoleReporter::ReportRuns(runs);
    }
};

struct CommonOptions {
    std::string modelsDir;
    int width = 0, height = 0, threads = 0, repetitions = 5;
};

// Takes --models --width --height --threads --repetitions out of argv, and whatever
// `extra(flag, value)` accepts (returning true); leaves the rest for Google Benchmark.
template <typename Extra>
void parseCommonOptions(int& argc, char** argv, CommonOptions& options, Extra extra) {
    int kept = 1;
    for (int i = 1; i < argc; ++i) {
        const char* flag = argv[i];
        const char* value = i + 1 < argc ? argv[i + 1] : nullptr;
        bool taken = value != nullptr;
        if (!value) {
            taken = false;
        } else if (std::strcmp(flag, "--models") == 0) {
            options.modelsDir = value;
        } else if (std::strcmp(flag, "--width") == 0) {
            options.width = std::atoi(value);
        } else if (std::strcmp(flag, "--height") == 0) {
            options.height = std::atoi(value);
        } else if (std::strcmp(flag, "--threads") == 0) {
            options.threads = std::atoi(value);
        } else if (std::strcmp(flag, "--repetitions") == 0) {
            options.repetitions = std::max(1, std::atoi(value));
        } else {
            taken = extra(std::string(flag), std::string(value));
        }
        if (taken) {
            ++i;
        } else {
            argv[kept++] = argv[i];
        }
    }
    argc = kept;
}

// Before any work: whether every model the benchmark reads (paths relative to
// --models) is there. If one is not, prints one line naming it and --models, and
// returns false; the caller exits non-zero. The models are not in the repository
// (README.md, Benchmarks, says where they come from).
inline bool modelsPresent(const char* program, const CommonOptions& options,
                          std::initializer_list<const char*> relativePaths) {
    for (const char* relative : relativePaths) {
        std::string path = options.modelsDir + relative;
        std::error_code error;
        if (!std::filesystem::is_regular_file(path, error)) {
            std::fprintf(stderr,
                         "%s: model %s not found; pass --models DIR, the folder of the "
                         "benchmark models (README.md, Benchmarks)\n",
                         program, path.c_str());
            return false;
        }
    }
    return true;
}

// benchmark::Initialize with the repetitions of all benchmarks interleaved in random
// order (unless the command line says otherwise), so that a ratio between two of them is
// not skewed by the machine's speed drifting between their runs.
inline void initializeInterleaved(int& argc, char** argv) {
    static std::vector<char*> arguments;
    static char interleave[] = "--benchmark_enable_random_interleaving=true";
    arguments.assign(argv, argv + argc);
    bool given = false;
    for (int i = 1; i < argc; ++i) {
        given = given ||
                std::strncmp(argv[i], "--benchmark_enable_random_interleaving", 38) == 0;
    }
    if (!given) arguments.insert(arguments.begin() + 1, interleave);
    int count = int(arguments.size());
    arguments.push_back(nullptr);
    benchmark::Initialize(&count, arguments.data());
    argc = 1;  // what Google Benchmark leaves is reported by ReportUnrecognizedArguments
    for (int i = 1; i < count; ++i) argv[argc++] = arguments[size_t(i)];
}

}  // namespace illum::bench
