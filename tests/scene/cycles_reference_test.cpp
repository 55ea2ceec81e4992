// Blender's exports against Cycles' own renders of the same scenes (tests/data/blender,
// its README.md): each folder's scene.glb, rendered by the illum command line at the
// reference's size with the file's own camera and lights and the folder's compare.json
// options, has the mean luminance of each cell of a grid within a tolerance of Cycles'.
// Every folder with a compare.json is a case.

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/image/image_io.h"
#include "tests/test_support.h"

#ifdef ILLUM_CLI

namespace illum {
namespace {

namespace fs = std::filesystem;

// Below this mean luminance (W/(m^2 sr), about 1% of the scenes' lit floor) a Cycles
// cell counts as dark, ~0: a relative error there says nothing, so it is skipped.
constexpr double kDarkCell = 0.003;

std::vector<std::string> referenceFolders() {
    std::vector<std::string> folders;
    fs::path root = testing::sourcePath("tests/data/blender");
    if (!fs::is_directory(root)) return folders;
    for (const fs::directory_entry& entry : fs::directory_iterator(root)) {
        if (fs::exists(entry.path() / "compare.json"))
            folders.push_back(entry.path().filename().string());
    }
    std::sort(folders.begin(), folders.end());
    return folders;
}

std::string quoted(const std::string& text) {
    std::string out = "'";
    for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}

// Rec. 709 luminance of linear RGB.
double luminance(const Color& c) {
    return 0.2126 * double(c.r) + 0.7152 * double(c.g) + 0.0722 * double(c.b);
}

// Cell (column, row) of a columns x rows grid: its pixels' mean luminance.
double cellMean(const Image& image, int column, int row, int columns, int rows) {
    int x0 = column * image.width() / columns,
        x1 = (column + 1) * image.width() / columns;
    int y0 = row * image.height() / rows, y1 = (row + 1) * image.height() / rows;
    double sum = 0.0;
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) sum += luminance(image.at(x, y));
    return sum / double((x1 - x0) * (y1 - y0));
}

class CyclesReference : public ::testing::TestWithParam<std::string> {};

TEST_P(CyclesReference, CellsWithinToleranceOfCycles) {
    const std::string folder = testing::sourcePath("tests/data/blender/" + GetParam());
    nlohmann::json compare;
    std::ifstream(folder + "/compare.json") >> compare;
    const int columns = compare.at("grid").at(0), rows = compare.at("grid").at(1);
    const double tolerance = compare.at("tolerance");
    std::vector<std::pair<int, int>> skipped;
    for (const auto& cell : compare.value("skip", nlohmann::json::array()))
        skipped.emplace_back(cell.at(0), cell.at(1));

    Image cycles = readImage(folder + "/cycles.exr");
    // The folder's scene.glb, or compare.json's "scenes": each against the same render.
    std::vector<std::string> scenes;
    for (const auto& scene :
         compare.value("scenes", nlohmann::json::array({"scene.glb"})))
        scenes.push_back(scene.get<std::string>());
    for (const std::string& scene : scenes) {
        const std::string output =
            testing::freshOutputPath("cycles-" + GetParam() + "-" + scene + ".exr");
        std::string command = quoted(ILLUM_CLI) + " render " +
                              quoted(folder + "/" + scene) + " --width " +
                              std::to_string(cycles.width()) + " --height " +
                              std::to_string(cycles.height());
        for (const auto& option : compare.value("options", nlohmann::json::array()))
            command += " " + quoted(option.get<std::string>());
        command += " -o " + quoted(output) + " > /dev/null";
        ASSERT_EQ(std::system(command.c_str()), 0) << command;
        Image illum = readImage(output);
        ASSERT_EQ(illum.width(), cycles.width());
        ASSERT_EQ(illum.height(), cycles.height());

        double worst = 0.0;
        int compared = 0;
        std::printf("%s/%s: illum / Cycles, mean luminance per cell (row 0 at the top)\n",
                    GetParam().c_str(), scene.c_str());
        for (int row = 0; row < rows; ++row) {
            for (int column = 0; column < columns; ++column) {
                double reference = cellMean(cycles, column, row, columns, rows);
                double ours = cellMean(illum, column, row, columns, rows);
                bool skip = reference < kDarkCell ||
                            std::find(skipped.begin(), skipped.end(),
                                      std::pair{column, row}) != skipped.end();
                std::printf("  %7.4f/%7.4f%s", ours, reference, skip ? "-" : " ");
                if (skip) continue;
                double error = std::abs(ours - reference) / reference;
                worst = std::max(worst, error);
                ++compared;
                EXPECT_LE(error, tolerance)
                    << GetParam() << "/" << scene << ": cell (" << column << ", " << row
                    << "): illum " << ours << ", Cycles " << reference;
            }
            std::printf("\n");
        }
        std::printf("%s/%s: worst cell %.1f%% over %d cells (tolerance %.0f%%)\n",
                    GetParam().c_str(), scene.c_str(), 100.0 * worst, compared,
                    100.0 * tolerance);
        EXPECT_GE(compared, columns * rows / 2) << "most cells must be compared";
    }
}

std::string caseName(const ::testing::TestParamInfo<std::string>& info) {
    std::string name = info.param;
    std::replace_if(
        name.begin(), name.end(), [](char c) { return !std::isalnum((unsigned char)c); },
        '_');
    return name;
}

INSTANTIATE_TEST_SUITE_P(Blender, CyclesReference,
                         ::testing::ValuesIn(referenceFolders()), caseName);

}  // namespace
}  // namespace illum

#endif  // ILLUM_CLI
