#pragma once
// A scatter plot written as plain SVG (no plotting library): benchmarks and sweeps plot
// time against error with it.

#include <string>
#include <vector>

namespace illum {

struct PlotPoint {
    double x, y;
    std::string label;         // drawn beside the point when non-empty
    int series = 0;            // colour
    int marker = 0;            // 0 circle, 1 square, 2 diamond
    bool highlighted = false;  // drawn with a ring (e.g. on the Pareto front)
};

struct PlotAxes {
    std::string title, xLabel, yLabel;
    std::vector<std::string> seriesNames, markerNames;  // legend entries
    bool logX = false;
    bool showFront = true;  // join the Pareto front's points and say so in the legend
    bool logY = false;
};

// Writes the plot; throws Error naming the path if it cannot be written.
void writeScatterSvg(const std::string& path, const std::vector<PlotPoint>& points,
                     const PlotAxes& axes);

// Indices of the points not dominated by another with x and y both no larger (and one
// smaller): the Pareto front of "faster and more accurate".
std::vector<size_t> paretoFront(const std::vector<PlotPoint>& points);

}  // namespace illum
