// `illum check`'s HTML report (writeHtmlReport, tools/check/regression_check.h): a
// self-contained page with each scene's images and heat map, written to a temporary
// beside the target, then renamed.
#include "tools/check/check_report.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <regex>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "engine/core/atomic_file.h"
#include "engine/image/image_io.h"
#include "engine/image/srgb.h"
#include "tools/check/regression_check.h"
#include "tools/check/report_text.h"

namespace illum {

namespace {

using report::escaped;
using report::isEmpty;
using report::number;
using report::printed;
using report::seconds;
using report::size;

// ---- Images ----

// What writeImage must be given for the PNG to hold `values`' display codes: linear
// values as they are (writeImage encodes and clips them); encoded values each rounded
// to its 8-bit code and decoded, so that writeImage's encoding gives that code back.
Image forPng(const Image& values, bool linear) {
    if (linear) return values;
    Image codes(values.width(), values.height());
    for (int y = 0; y < values.height(); ++y) {
        for (int x = 0; x < values.width(); ++x) {
            Color c = values.at(x, y);
            for (int i = 0; i < 3; ++i) {
                float v = c[i] == c[i] ? std::clamp(c[i], 0.0f, 1.0f) : 0.0f;
                codes.at(x, y)[i] = std::round(v * 255.0f) / 255.0f;
            }
        }
    }
    return decodeSrgb(codes);
}

// CIE L* of 8-bit sRGB codes.
double lightness(const std::array<int, 3>& codes) {
    double luminance = 0.0;
    const double weights[3] = {0.2126, 0.7152, 0.0722};
    for (int i = 0; i < 3; ++i)
        luminance += weights[i] * double(srgbToLinear(float(codes[size_t(i)]) / 255.0f));
    constexpr double kEpsilon = 216.0 / 24389.0, kKappa = 24389.0 / 27.0;
    return luminance > kEpsilon ? 116.0 * std::cbrt(luminance) - 16.0
                                : kKappa * luminance;
}

struct MapStop {
    double at;  // the fraction of the scale: L* / 100
    Color color;
};

const std::vector<MapStop>& mapStops() {
    static const std::vector<MapStop> stops = [] {
        const std::array<int, 3> codes[] = {
            {0, 0, 0},      {60, 14, 110},   {170, 40, 120}, {232, 90, 50},
            {250, 170, 30}, {252, 235, 120}, {255, 255, 255}};
        std::vector<MapStop> made;
        for (const auto& c : codes) {
            made.push_back({lightness(c) / 100.0,
                            Color(float(c[0]), float(c[1]), float(c[2])) / 255.0f});
        }
        return made;
    }();
    return stops;
}

constexpr int kLegendWidth = 256, kLegendHeight = 14;
constexpr const char* kLegendFile = "heat-map-scale.png";

// The legend strip: column i takes the map's colour at (i + 0.5) / kLegendWidth.
Image legendStrip() {
    Image strip(kLegendWidth, kLegendHeight);
    for (int x = 0; x < kLegendWidth; ++x) {
        Color c = heatMapColor((x + 0.5) / kLegendWidth);
        for (int y = 0; y < kLegendHeight; ++y) strip.at(x, y) = c;
    }
    return strip;
}

struct HeatMap {
    Image image;  // sRGB-encoded
    double top = 1.0;
    double maxError = 0.0;  // the largest finite difference
    bool nonFinite = false;
};

HeatMap heatMap(const Image& render, const Image& reference, double fail) {
    int width = render.width(), height = render.height();
    std::vector<double> differences(size_t(width) * size_t(height));
    HeatMap map;
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            Color a = render.at(x, y), b = reference.at(x, y);
            double largest = 0.0;
            for (int i = 0; i < 3; ++i) {
                double d = std::abs(double(a[i]) - double(b[i]));
                largest = std::isfinite(d) ? std::max(largest, d) : HUGE_VAL;
            }
            differences[size_t(y) * size_t(width) + size_t(x)] = largest;
            if (std::isfinite(largest))
                map.maxError = std::max(map.maxError, largest);
            else
                map.nonFinite = true;
        }
    }
    map.top = heatMapScaleTop(fail, map.maxError);
    map.image = Image(width, height);
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            double d = differences[size_t(y) * size_t(width) + size_t(x)];
            map.image.at(x, y) = heatMapColor(d / map.top);
        }
    }
    return map;
}

// ---- The HTML page ----

bool isUpdate(CheckStatus status) {
    return status == CheckStatus::Added || status == CheckStatus::Replaced ||
           status == CheckStatus::Unchanged;
}

// Failures, then warnings, then the rest, each in the order given.
std::vector<const SceneCheck*> reportOrder(const std::vector<SceneCheck>& checks) {
    std::vector<const SceneCheck*> ordered;
    for (const SceneCheck& check : checks)
        if (isFailure(check.status)) ordered.push_back(&check);
    for (const SceneCheck& check : checks)
        if (check.status == CheckStatus::Warn) ordered.push_back(&check);
    for (const SceneCheck& check : checks)
        if (!isFailure(check.status) && check.status != CheckStatus::Warn)
            ordered.push_back(&check);
    return ordered;
}

const char* statusClass(CheckStatus status) {
    if (isFailure(status)) return "failed";
    if (status == CheckStatus::Warn) return "warned";
    if (isUpdate(status)) return "updated";
    return "passed";
}

// A file name for any scene name: the position in the report, then the name's ASCII
// letters, digits, '-', '_' and '.' (others as '_', at most 40).
std::string fileStem(size_t position, const std::string& sceneName) {
    char number[32];
    std::snprintf(number, sizeof number, "%03zu-", position);
    std::string stem = number;
    for (char c : sceneName.substr(0, 40)) {
        bool plain = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') ||
                     (c >= '0' && c <= '9') || c == '-' || c == '_' || c == '.';
        stem += plain ? c : '_';
    }
    return stem;
}

// The files a report writes per scene end so; a previous report's that this one does
// not write again are removed.
const std::regex& sceneImagePattern() {
    static const std::regex pattern("[0-9]{3,}-.*-(reference|render|difference)\\.png");
    return pattern;
}

const char* kStyle = R"(
:root { color-scheme: light; }
body { margin: 0; padding: 16px 24px 48px; background: #eceae6; color: #1a1a1a;
       font: 14px/1.45 "DejaVu Sans", sans-serif; }
h1 { font-size: 22px; margin: 0 0 8px; }
h2 { font-size: 17px; margin: 0 0 8px; overflow-wrap: anywhere; }
.summary, .scene { background: #f7f5f1; border: 1px solid #c9c5bd; border-radius: 6px;
                   padding: 12px 16px; margin: 0 0 16px; }
.scene.failed { border-left: 6px solid #b3261e; }
.scene.warned { border-left: 6px solid #9a6700; }
.scene.passed { border-left: 6px solid #2b6e35; }
.scene.updated { border-left: 6px solid #3b5b92; }
.badge { display: inline-block; padding: 1px 8px; border-radius: 10px; color: #f7f5f1;
         font-weight: bold; font-size: 13px; margin-right: 6px; }
.badge.failed { background: #b3261e; } .badge.warned { background: #9a6700; }
.badge.passed { background: #2b6e35; } .badge.updated { background: #3b5b92; }
.counts { margin: 4px 0 8px; }
.counts .badge { margin-bottom: 4px; }
.message { white-space: pre-wrap; overflow-wrap: anywhere; background: #f3e9e7;
           border: 1px solid #d9b8b2; padding: 6px 10px; margin: 0 0 10px; }
.images { display: grid; grid-template-columns: repeat(3, minmax(0, 1fr)); gap: 12px;
          align-items: start; }
figure { margin: 0; min-width: 0; }
figcaption { font-size: 12px; color: #4a4740; margin-top: 4px; overflow-wrap: anywhere; }
figure img { display: block; width: 100%; height: auto;
             image-rendering: crisp-edges; image-rendering: pixelated; }
figure img.flips { cursor: pointer; }
figure.flipped figcaption { font-weight: bold; }
.absent { display: flex; align-items: center; justify-content: center; width: 100%;
          aspect-ratio: 16 / 9; border: 1px dashed #8c877d; color: #4a4740;
          font-size: 12px; box-sizing: border-box; }
.legend { width: 100%; max-width: 256px; margin-top: 8px; font-size: 11px;
          color: #4a4740; }
.legend img { display: block; width: 100%; height: 14px; image-rendering: pixelated; }
.ticks { position: relative; height: 36px; }
.tick { position: absolute; top: 0; width: 1px; background: #1a1a1a; }
.tick.row0 { height: 5px; } .tick.row1 { height: 19px; }
.label { position: absolute; white-space: nowrap; line-height: 13px; }
.label.row0 { top: 5px; } .label.row1 { top: 19px; }
table { border-collapse: collapse; margin-top: 12px; }
th, td { text-align: left; vertical-align: top; padding: 2px 12px 2px 0;
         overflow-wrap: anywhere; }
th { font-weight: normal; color: #4a4740; white-space: nowrap; }
.note { font-size: 12px; color: #4a4740; margin: 6px 0 0; }
ol.contents { margin: 8px 0 0; padding-left: 24px; columns: 3 240px; }
a { color: #24487a; }
)";

// A click on a reference or a render (img.flips) swaps it with the other of the two, in
// place, and its caption with it; a second click swaps back. Inline: the page stays one
// file of its own, without network.
const char* kFlipScript = R"(
function flipImage(img) {
  var caption = img.parentNode.querySelector('figcaption');
  var src = img.getAttribute('src');
  img.setAttribute('src', img.dataset.other);
  img.dataset.other = src;
  var text = caption.textContent;
  caption.textContent = img.dataset.otherCaption;
  img.dataset.otherCaption = text;
  img.parentNode.classList.toggle('flipped');
}
document.querySelectorAll('img.flips').forEach(function (img) {
  img.addEventListener('click', function () { flipImage(img); });
});
)";

std::string row(const std::string& label, const std::string& value) {
    return "<tr><th>" + escaped(label) + "</th><td>" + escaped(value) + "</td></tr>\n";
}

std::string figure(const std::string& content, const std::string& caption,
                   const std::string& after = "") {
    return "<figure>" + content + "<figcaption>" + escaped(caption) + "</figcaption>" +
           after + "</figure>\n";
}

// A tick under the legend strip at `value` on a scale to `top`, its label centred
// under it (kept inside the strip at the ends) on row 0 or 1; placed in percent of the
// strip, which takes the width it is given.
std::string tick(double value, double top, const std::string& label, int labelRow) {
    double at = std::clamp(value / top, 0.0, 1.0) * 100.0;
    std::string left = printed("%.2f", std::min(at, 99.6)) + "%";
    std::string place = at < 12   ? "left:0"
                        : at > 88 ? "right:0"
                                  : "left:" + left + ";transform:translateX(-50%)";
    return "<span class=\"tick row" + std::to_string(labelRow) +
           "\" style=\"left:" + left + "\"></span><span class=\"label row" +
           std::to_string(labelRow) + "\" style=\"" + place + "\">" + escaped(label) +
           "</span>";
}

// The strip (the map sampled at kLegendWidth points) with 0, the top and fail marked.
std::string legend(const HeatMap& map, const CompareThresholds& thresholds) {
    std::string html = "<div class=\"legend\"><img src=\"" + std::string(kLegendFile) +
                       "\" width=\"" + std::to_string(kLegendWidth) + "\" height=\"" +
                       std::to_string(kLegendHeight) +
                       "\" alt=\"heat map scale\"><div class=\"ticks\">";
    html += tick(0.0, map.top, "0", 0);
    html += tick(map.top, map.top, number(map.top), 0);
    if (std::isfinite(thresholds.fail))
        html += tick(thresholds.fail, map.top, "fail " + number(thresholds.fail), 1);
    return html + "</div></div>";
}

struct PageWriter {
    std::string dir;
    std::string html;
    std::set<std::string> written;  // the images' file names

    // Writes `values` as dir/file; returns an <img> for it, with `extra` attributes.
    std::string image(const std::string& file, const Image& values, bool linear,
                      const std::string& alt, const std::string& extra = "") {
        writeImage(dir + "/" + file, forPng(values, linear), WriteOptions{});
        written.insert(file);
        return "<img src=\"" + escaped(file, true) + "\" width=\"" +
               std::to_string(values.width()) + "\" height=\"" +
               std::to_string(values.height()) + "\" alt=\"" + escaped(alt, true) + "\"" +
               extra + ">";
    }

    // The reference or the render (`what`), as dir/<stem>-<what>.png. With `other` (the
    // other one's what), a click shows the other in its place (kFlipScript).
    std::string shown(const std::string& stem, const std::string& what,
                      const Image& values, bool linear, const std::string& other = "") {
        if (isEmpty(values))
            return figure("<div class=\"absent\">no " + what + "</div>", what);
        std::string caption = what + ", " + size(values);
        std::string flip;
        if (!other.empty()) {
            caption += " (click: " + other + ")";
            flip = " class=\"flips\" data-other=\"" +
                   escaped(stem + "-" + other + ".png", true) +
                   "\" data-other-caption=\"" +
                   escaped(other + ", " + size(values) + ", shown in place of the " +
                               what + " (click: " + what + ")",
                           true) +
                   "\" title=\"click: " + other + "\"";
        }
        return figure(image(stem + "-" + what + ".png", values, linear, what, flip),
                      caption);
    }

    void scene(size_t position, const SceneCheck& check) {
        std::string stem = fileStem(position, check.name);
        std::string kind = statusClass(check.status);
        html += "<section class=\"scene " + kind + "\" id=\"scene-" +
                std::to_string(position) + "\">\n<h2><span class=\"badge " + kind +
                "\">" + escaped(name(check.status)) + "</span>" + escaped(check.name) +
                "</h2>\n";
        if (!check.message.empty())
            html += "<p class=\"message\">" + escaped(check.message) + "</p>\n";
        html += "<div class=\"images\">\n";
        bool sameSize = !isEmpty(check.render) &&
                        check.render.width() == check.reference.width() &&
                        check.render.height() == check.reference.height();
        html += shown(stem, "reference", check.reference, check.linear,
                      sameSize ? "render" : "");
        html += shown(stem, "render", check.render, check.linear,
                      sameSize ? "reference" : "");
        if (sameSize) {
            HeatMap map = heatMap(check.render, check.reference, check.thresholds.fail);
            if (!written.count(kLegendFile)) {
                writeImage(dir + "/" + kLegendFile, forPng(legendStrip(), false),
                           WriteOptions{});
                written.insert(kLegendFile);
            }
            html +=
                figure(image(stem + "-difference.png", map.image, false,
                             "largest channel difference"),
                       "largest channel difference |render - reference| over R, G, B" +
                           std::string(map.nonFinite ? "; non-finite as the top" : ""),
                       legend(map, check.thresholds));
        }
        html += "</div>\n";
        if (check.linear) {
            html +=
                "<p class=\"note\">Linear values (EXR): the images are shown "
                "sRGB-encoded and clipped to [0, 1]; the differences are in linear "
                "values.</p>\n";
        }
        html += "<table>\n";
        for (const auto& [label, value] : report::numberLines(check)) {
            if (label != "status" && label != "message") html += row(label, value);
        }
        html += "</table>\n</section>\n";
    }

    void summary(const std::vector<const SceneCheck*>& ordered,
                 const CheckReportInfo& info) {
        html += "<section class=\"summary\">\n<h1>" + escaped(info.title) + "</h1>\n";
        html += "<div class=\"counts\">" + std::to_string(ordered.size()) + " scenes: ";
        // Each status with its count, in the order of the report.
        std::vector<std::pair<CheckStatus, int>> counts;
        for (const SceneCheck* check : ordered) {
            auto counted = std::find_if(counts.begin(), counts.end(), [&](const auto& c) {
                return c.first == check->status;
            });
            if (counted == counts.end())
                counts.push_back({check->status, 1});
            else
                ++counted->second;
        }
        for (const auto& [status, count] : counts) {
            html += "<span class=\"badge " + std::string(statusClass(status)) + "\">" +
                    std::to_string(count) + " " + escaped(name(status)) + "</span>";
        }
        html += "</div>\n<table>\n" + row("reference folder", info.referenceDir) +
                row("instruction set", info.isa) +
                row("total time", seconds(info.seconds)) + "</table>\n";
        html +=
            "<p class=\"note\">Heat maps: each pixel's largest channel difference "
            "|render - reference| over R, G and B, in the values compared, through a "
            "colour map from black through purple, magenta, orange, amber and yellow to "
            "white, its stops placed at their lightness (CIE L*) so that brightness "
            "rises evenly with the difference. Each scene's scale runs from 0 to the "
            "larger of twice its fail threshold and its largest difference, so that its "
            "worst pixel is the brightest; the fail threshold is marked under it. The "
            "three "
            "images of a scene share the page's width, each scaled to a third of it; a "
            "click on the reference or the render shows the other in its place.</p>\n";
        html += "<ol class=\"contents\">\n";
        for (size_t i = 0; i < ordered.size(); ++i) {
            html += "<li><a href=\"#scene-" + std::to_string(i + 1) + "\">" +
                    escaped(ordered[i]->name) + "</a> " +
                    escaped(name(ordered[i]->status)) + "</li>\n";
        }
        html += "</ol>\n</section>\n";
    }
};

// Images a previous report left in `dir` that this one did not write.
void removeStaleImages(const std::string& dir, const std::set<std::string>& written) {
    std::error_code error;
    for (const auto& entry : std::filesystem::directory_iterator(dir, error)) {
        std::string file = entry.path().filename().string();
        if (entry.is_regular_file(error) && !written.count(file) &&
            std::regex_match(file, sceneImagePattern())) {
            std::filesystem::remove(entry.path(), error);
        }
    }
}

}  // namespace

Color heatMapColor(double fraction) {
    double t = fraction == fraction ? std::clamp(fraction, 0.0, 1.0) : 1.0;
    const std::vector<MapStop>& stops = mapStops();
    size_t k = 1;
    while (k + 1 < stops.size() && t > stops[k].at) ++k;
    const MapStop &low = stops[k - 1], &high = stops[k];
    float u = float(std::clamp((t - low.at) / (high.at - low.at), 0.0, 1.0));
    return low.color + (high.color - low.color) * u;
}

double heatMapScaleTop(double fail, double maxError) {
    double top = 0.0;
    if (std::isfinite(fail)) top = 2.0 * fail;
    if (std::isfinite(maxError)) top = std::max(top, maxError);
    return top > 0.0 ? top : 1.0;
}

void writeHtmlReport(const std::string& dir, const std::vector<SceneCheck>& checks,
                     const CheckReportInfo& info) {
    report::makeFolder(dir);
    std::vector<const SceneCheck*> ordered = reportOrder(checks);
    PageWriter page{dir, "", {}};
    page.html =
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
        "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
        "<title>" +
        escaped(info.title) + "</title>\n<style>" + kStyle +
        "</style>\n</head>\n<body>\n";
    page.summary(ordered, info);
    for (size_t i = 0; i < ordered.size(); ++i) page.scene(i + 1, *ordered[i]);
    page.html += "<script>" + std::string(kFlipScript) + "</script>\n</body>\n</html>\n";
    writeFileAtomically(dir + "/index.html", page.html);
    removeStaleImages(dir, page.written);
}

}  // namespace illum
