#include "tools/plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>

#include "engine/core/error.h"

namespace illum {

namespace {

const char* kColours[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd",
                          "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};

std::string escaped(const std::string& text) {
    std::string out;
    for (char c : text) {
        if (c == '<')
            out += "&lt;";
        else if (c == '>')
            out += "&gt;";
        else if (c == '&')
            out += "&amp;";
        else
            out += c;
    }
    return out;
}

std::string number(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%.3g", value);
    return text;
}

void marker(std::ofstream& svg, int kind, double cx, double cy, const char* colour) {
    if (kind % 3 == 0) {
        svg << "<circle cx='" << cx << "' cy='" << cy << "' r='5' fill='" << colour
            << "'/>\n";
    } else if (kind % 3 == 1) {
        svg << "<rect x='" << cx - 5 << "' y='" << cy - 5
            << "' width='10' height='10' fill='" << colour << "'/>\n";
    } else {
        svg << "<polygon points='" << cx << "," << cy - 6 << " " << cx + 6 << "," << cy
            << " " << cx << "," << cy + 6 << " " << cx - 6 << "," << cy << "' fill='"
            << colour << "'/>\n";
    }
}

}  // namespace

std::vector<size_t> paretoFront(const std::vector<PlotPoint>& points) {
    std::vector<size_t> front;
    for (size_t i = 0; i < points.size(); ++i) {
        bool dominated = false;
        for (size_t j = 0; j < points.size() && !dominated; ++j) {
            dominated = j != i && points[j].x <= points[i].x &&
                        points[j].y <= points[i].y &&
                        (points[j].x < points[i].x || points[j].y < points[i].y);
        }
        if (!dominated) front.push_back(i);
    }
    return front;
}

void writeScatterSvg(const std::string& path, const std::vector<PlotPoint>& points,
                     const PlotAxes& axes) {
    const double width = 720, height = 460, left = 80, right = 190, top = 36, bottom = 56;
    auto xValue = [&](double x) {
        return axes.logX ? std::log10(std::max(x, 1e-12)) : x;
    };
    auto yValue = [&](double y) {
        return axes.logY ? std::log10(std::max(y, 1e-12)) : y;
    };
    double xMin = 1e300, xMax = -1e300, yMin = 1e300, yMax = axes.logY ? -1e300 : 0.0;
    for (const PlotPoint& p : points) {
        xMin = std::min(xMin, xValue(p.x));
        xMax = std::max(xMax, xValue(p.x));
        yMin = std::min(yMin, yValue(p.y));
        yMax = std::max(yMax, yValue(p.y));
    }
    if (points.empty()) xMin = 0, xMax = 1;
    if (!axes.logX) xMin = 0.0;
    if (xMax <= xMin) xMax = xMin + 1.0;
    double xPad = 0.05 * (xMax - xMin);
    xMin -= axes.logX ? xPad : 0.0;
    xMax += xPad;
    if (axes.logY) {  // a decade's margin is too much: a twentieth of the range
        if (points.empty() || yMax <= yMin) yMin = yMax - 1.0;
        double yPad = 0.05 * (yMax - yMin);
        yMin -= yPad;
        yMax += yPad;
    } else {
        yMin = 0.0;
        yMax = yMax > 0.0 ? 1.1 * yMax : 1.0;
    }
    auto sx = [&](double x) {
        return left + (xValue(x) - xMin) / (xMax - xMin) * (width - left - right);
    };
    auto sy = [&](double y) {
        return height - bottom -
               (yValue(y) - yMin) / (yMax - yMin) * (height - top - bottom);
    };

    std::ofstream svg(path);
    if (!svg) throw Error(path + ": cannot write the plot");
    svg << "<svg xmlns='http://www.w3.org/2000/svg' width='" << width << "' height='"
        << height
        << "' font-family='sans-serif' font-size='12'>\n<rect width='100%' height='100%' "
           "fill='white'/>\n"
        << "<text x='" << left << "' y='20' font-size='14'>" << escaped(axes.title)
        << "</text>\n"
        << "<line x1='" << left << "' y1='" << height - bottom << "' x2='"
        << width - right << "' y2='" << height - bottom
        << "' stroke='black'/>\n<line x1='" << left << "' y1='" << top << "' x2='" << left
        << "' y2='" << height - bottom << "' stroke='black'/>\n"
        << "<text x='" << (left + width - right) / 2 << "' y='" << height - 14
        << "' text-anchor='middle'>" << escaped(axes.xLabel) << "</text>\n"
        << "<text x='18' y='" << (top + height - bottom) / 2
        << "' transform='rotate(-90 18 " << (top + height - bottom) / 2
        << ")' text-anchor='middle'>" << escaped(axes.yLabel) << "</text>\n";
    for (int tick = 0; tick <= 4; ++tick) {
        double xv = xMin + (xMax - xMin) * tick / 4, yv = yMin + (yMax - yMin) * tick / 4;
        if (axes.logY) yv = std::pow(10.0, yv);
        double tx = left + (width - left - right) * tick / 4;
        svg << "<text x='" << tx << "' y='" << height - bottom + 16
            << "' text-anchor='middle'>" << number(axes.logX ? std::pow(10.0, xv) : xv)
            << "</text>\n"
            << "<text x='" << left - 6 << "' y='" << sy(yv) + 4 << "' text-anchor='end'>"
            << number(yv) << "</text>\n";
    }
    std::vector<size_t> front = paretoFront(points);
    std::vector<const PlotPoint*> frontPoints;
    for (size_t i : front) frontPoints.push_back(&points[i]);
    std::sort(frontPoints.begin(), frontPoints.end(),
              [](const PlotPoint* a, const PlotPoint* b) { return a->x < b->x; });
    if (axes.showFront && frontPoints.size() > 1) {
        svg << "<polyline fill='none' stroke='#999' stroke-dasharray='4 3' points='";
        for (const PlotPoint* p : frontPoints) svg << sx(p->x) << "," << sy(p->y) << " ";
        svg << "'/>\n";
    }
    for (const PlotPoint& p : points) {
        const char* colour = kColours[size_t(p.series) % 10];
        double cx = sx(p.x), cy = sy(p.y);
        if (p.highlighted) {
            svg << "<circle cx='" << cx << "' cy='" << cy
                << "' r='9' fill='none' stroke='black'/>\n";
        }
        marker(svg, p.marker, cx, cy, colour);
        if (!p.label.empty()) {
            svg << "<text x='" << cx + 8 << "' y='" << cy - 6 << "' font-size='10'>"
                << escaped(p.label) << "</text>\n";
        }
    }
    double legendY = top + 10, legendX = width - right + 16;
    for (size_t i = 0; i < axes.seriesNames.size(); ++i, legendY += 16) {
        svg << "<rect x='" << legendX << "' y='" << legendY - 9
            << "' width='10' height='10' fill='" << kColours[i % 10] << "'/><text x='"
            << legendX + 15 << "' y='" << legendY << "'>" << escaped(axes.seriesNames[i])
            << "</text>\n";
    }
    for (size_t i = 0; i < axes.markerNames.size(); ++i, legendY += 16) {
        marker(svg, int(i), legendX + 5, legendY - 4, "#444");
        svg << "<text x='" << legendX + 15 << "' y='" << legendY << "'>"
            << escaped(axes.markerNames[i]) << "</text>\n";
    }
    if (axes.showFront) {
        svg << "<text x='" << legendX << "' y='" << legendY + 4
            << "' font-size='10'>ringed, dashed: Pareto front</text>\n";
    }
    svg << "</svg>\n";
}

}  // namespace illum
