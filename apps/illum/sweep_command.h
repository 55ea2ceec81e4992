#pragma once
// `illum sweep`: render every combination of the varied settings, and report each one's
// time and error against a reference render (table, CSV, contact sheet, plot).

#include <string>
#include <vector>

#include "engine/scene/settings.h"

namespace CLI {
class App;
}

namespace illum {

struct SweepCommand {
    std::string scenePath;
    std::string outputDir = "sweep";
    std::vector<std::string> vary;  // "KEY=V1,V2,..."
    std::string reference;          // "KEY=V,KEY=V,..."
    int runs = 3;                   // timed renders per combination; the median is kept
    SettingOverrides overrides;     // the settings table's flags, over the scene's
    int threads = 0;
};

CLI::App* addSweepCommand(CLI::App& app, SweepCommand& command);
class ClusterSession;
// With `cluster`, one rank of a sweep under mpirun: rank 0 deals the combinations, one at
// a time, and writes the reports.
int runSweep(const SweepCommand& command, ClusterSession* cluster = nullptr,
             double mpiTimeout = 60.0);

}  // namespace illum
