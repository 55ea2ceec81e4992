// `illum check`'s reports (tools/check/regression_check.h): a self-contained HTML page
// with each scene's images and heat map, and JUnit XML for CI. Both written to a
// temporary beside the target, then renamed.
#include "tools/check/check_report.h"

#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <regex>
#include <set>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

#include "engine/core/error.h"
#include "engine/image/image_io.h"
#include "tools/check/regression_check.h"

namespace illum {

namespace {

// ---- Text: UTF-8 checked, escaped for HTML and XML alike ----

void appendUtf8(std::string& out, uint32_t point) {
    if (point < 0x80) {
        out += char(point);
    } else if (point < 0x800) {
        out += char(0xC0 | (point >> 6));
        out += char(0x80 | (point & 0x3F));
    } else if (point < 0x10000) {
        out += char(0xE0 | (point >> 12));
        out += char(0x80 | ((point >> 6) & 0x3F));
        out += char(0x80 | (point & 0x3F));
    } else {
        out += char(0xF0 | (point >> 18));
        out += char(0x80 | ((point >> 12) & 0x3F));
        out += char(0x80 | ((point >> 6) & 0x3F));
        out += char(0x80 | (point & 0x3F));
    }
}

constexpr uint32_t kReplacement = 0xFFFD;

// The code point starting at text[at], advancing `at`; a byte that starts no valid
// sequence (stray continuation, overlong, surrogate, above U+10FFFF, cut short) is
// U+FFFD and one byte long.
uint32_t nextCodePoint(std::string_view text, size_t& at) {
    auto byte = [&](size_t i) { return uint32_t(uint8_t(text[i])); };
    uint32_t lead = byte(at);
    if (lead < 0x80) {
        ++at;
        return lead;
    }
    int length = lead >= 0xF0 ? 4 : lead >= 0xE0 ? 3 : lead >= 0xC0 ? 2 : 0;
    constexpr uint32_t kSmallest[5] = {0, 0, 0x80, 0x800, 0x10000};
    if (length == 0 || lead >= 0xF8 || at + size_t(length) > text.size()) {
        ++at;
        return kReplacement;
    }
    uint32_t point = lead & (0x7F >> length);
    for (int i = 1; i < length; ++i) {
        uint32_t next = byte(at + size_t(i));
        if ((next & 0xC0) != 0x80) {
            ++at;
            return kReplacement;
        }
        point = (point << 6) | (next & 0x3F);
    }
    if (point < kSmallest[length] || point > 0x10FFFF ||
        (point >= 0xD800 && point <= 0xDFFF)) {
        ++at;
        return kReplacement;
    }
    at += size_t(length);
    return point;
}

// Characters no report shows: the C0 controls but tab, LF and CR (XML 1.0 forbids
// them), DEL and the C1 controls, and the non-characters U+FFFE and U+FFFF (forbidden
// too).
bool unshowable(uint32_t point) {
    if (point < 0x20) return point != '\t' && point != '\n' && point != '\r';
    return (point >= 0x7F && point <= 0x9F) || point == 0xFFFE || point == 0xFFFF;
}

// The reference that stands for `point` in HTML and XML, or null where it stands for
// itself. CR always (parsers would turn it into LF), tab and LF in attributes (they
// would become spaces).
const char* reference(uint32_t point, bool attribute) {
    switch (point) {
        case '&':
            return "&amp;";
        case '<':
            return "&lt;";
        case '>':
            return "&gt;";
        case '"':
            return "&quot;";
        case '\'':
            return "&#39;";
        case '\r':
            return "&#13;";
        case '\t':
            return attribute ? "&#9;" : nullptr;
        case '\n':
            return attribute ? "&#10;" : nullptr;
        default:
            return nullptr;
    }
}

// `text` for HTML or XML content or a quoted attribute: markup characters as
// references, invalid UTF-8 and unshowable characters as U+FFFD.
std::string escaped(std::string_view text, bool attribute = false) {
    std::string out;
    out.reserve(text.size());
    for (size_t at = 0; at < text.size();) {
        uint32_t point = nextCodePoint(text, at);
        if (unshowable(point)) point = kReplacement;
        if (const char* entity = reference(point, attribute))
            out += entity;
        else
            appendUtf8(out, point);
    }
    return out;
}

std::string printed(const char* format, double value) {
    char text[64];
    std::snprintf(text, sizeof text, format, value);
    return text;
}

// A threshold or measure: 4 significant digits, "none" for an unset (infinite) limit.
std::string number(double value) {
    if (std::isinf(value) && value > 0) return "none";
    if (std::isnan(value)) return "not a number";
    return printed("%.4g", value);
}

std::string percent(double fraction) { return printed("%.3f", fraction * 100.0) + "%"; }
std::string seconds(double value) { return printed("%.3f", value) + " s"; }

std::string size(const Image& image) {
    if (image.width() == 0 || image.height() == 0) return "none";
    return std::to_string(image.width()) + " x " + std::to_string(image.height());
}

// ---- Files ----

// `text` into `path` through a temporary beside it, renamed into place; throws Error
// naming `path`, the temporary removed.
void writeTextAtomically(const std::string& path, const std::string& text) {
    std::filesystem::path target(path);
    std::string temporaryName = ".";
    temporaryName += target.filename().string();
    temporaryName += ".partial-" + std::to_string(::getpid());
    std::filesystem::path temporary = target.parent_path() / temporaryName;
    auto fail = [&](const std::string& reason) {
        std::error_code ignored;
        std::filesystem::remove(temporary, ignored);
        throw Error(path + ": cannot write: " + reason);
    };
    std::FILE* file = std::fopen(temporary.c_str(), "wb");
    if (!file) fail(std::strerror(errno));
    bool written = std::fwrite(text.data(), 1, text.size(), file) == text.size();
    int error = errno;
    if (std::fclose(file) != 0 && written) {
        written = false;
        error = errno;
    }
    if (!written) fail(std::strerror(error));
    std::error_code renameError;
    std::filesystem::rename(temporary, target, renameError);
    if (renameError) fail(renameError.message());
}

// Makes `folder` and its parents; throws Error naming it.
void makeFolder(const std::string& folder) {
    std::error_code error;
    std::filesystem::create_directories(folder, error);
    if (error || !std::filesystem::is_directory(folder, error)) {
        throw Error(folder + ": cannot create the folder: " +
                    (error ? error.message() : std::string("not a folder")));
    }
}

// ---- Images ----

bool isEmpty(const Image& image) { return image.width() <= 0 || image.height() <= 0; }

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

// ---- The numbers, shared by both reports ----

bool isUpdate(CheckStatus status) {
    return status == CheckStatus::Added || status == CheckStatus::Replaced ||
           status == CheckStatus::Unchanged;
}

// The comparison's numbers mean something: it ran (or, for an update, could have).
bool compared(const SceneCheck& check) {
    bool statusCompares =
        check.status == CheckStatus::Pass || check.status == CheckStatus::Warn ||
        check.status == CheckStatus::Fail || check.status == CheckStatus::Replaced ||
        check.status == CheckStatus::Unchanged;
    return statusCompares && check.comparison.sameSize && !isEmpty(check.render) &&
           !isEmpty(check.reference) && check.render.width() == check.reference.width() &&
           check.render.height() == check.reference.height();
}

using Lines = std::vector<std::pair<std::string, std::string>>;

Lines comparisonLines(const SceneCheck& check) {
    const CompareResult& r = check.comparison;
    const CompareThresholds& t = check.thresholds;
    std::string psnr = std::isinf(r.psnr) ? std::string("infinite (identical)")
                                          : printed("%.2f", r.psnr) + " dB";
    return {
        {"RMSE", number(r.rmse) + " (fails above " + number(t.failRmse) +
                     ", warns above " + number(t.warnRmse) + ")"},
        {"PSNR", psnr},
        {"max error", number(r.maxError) + " at (" + std::to_string(r.maxErrorX) + ", " +
                          std::to_string(r.maxErrorY) + ") (hard fail above " +
                          number(t.hardFail) + ", hard warn above " + number(t.hardWarn) +
                          ")"},
        {"over fail", percent(r.fractionOverFail) +
                          " of the values differ by more than " + number(t.fail) +
                          " (fails above " + number(t.failPercent) + "%)"},
        {"over warn", percent(r.fractionOverWarn) +
                          " of the values differ by more than " + number(t.warn) +
                          " (warns above " + number(t.warnPercent) + "%)"},
    };
}

std::string thresholdsLine(const CompareThresholds& t) {
    return "fail " + number(t.fail) + ", failpercent " + number(t.failPercent) +
           ", hardfail " + number(t.hardFail) + ", failrmse " + number(t.failRmse) +
           "; warn " + number(t.warn) + ", warnpercent " + number(t.warnPercent) +
           ", hardwarn " + number(t.hardWarn) + ", warnrmse " + number(t.warnRmse);
}

Lines numberLines(const SceneCheck& check) {
    Lines lines = {{"status", std::string(name(check.status))}};
    if (!check.message.empty()) lines.push_back({"message", check.message});
    if (compared(check)) {
        Lines comparison = comparisonLines(check);
        lines.insert(lines.end(), comparison.begin(), comparison.end());
    }
    lines.push_back({"thresholds", thresholdsLine(check.thresholds)});
    lines.push_back({"render time", seconds(check.renderSeconds)});
    lines.push_back({"render size", size(check.render)});
    lines.push_back({"reference size", size(check.reference)});
    lines.push_back({"values", check.linear ? "linear (EXR reference)"
                                            : "sRGB-encoded (8-bit codes / 255)"});
    lines.push_back({"scene", check.scenePath});
    lines.push_back({"reference", check.referencePath});
    return lines;
}

// ---- The HTML page ----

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
.images { display: flex; flex-wrap: wrap; gap: 16px; align-items: flex-start; }
figure { margin: 0; max-width: 100%; }
figcaption { font-size: 12px; color: #4a4740; margin-top: 4px; }
figure img { display: block; max-width: min(100%, 1280px); height: auto;
             image-rendering: crisp-edges; image-rendering: pixelated; }
.absent { display: flex; align-items: center; justify-content: center; width: 160px;
          height: 90px; border: 1px dashed #8c877d; color: #4a4740; font-size: 12px; }
.legend { width: 256px; margin-top: 8px; font-size: 11px; color: #4a4740; }
.legend img { display: block; width: 256px; height: 14px; image-rendering: pixelated; }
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

std::string row(const std::string& label, const std::string& value) {
    return "<tr><th>" + escaped(label) + "</th><td>" + escaped(value) + "</td></tr>\n";
}

std::string figure(const std::string& content, const std::string& caption,
                   const std::string& after = "") {
    return "<figure>" + content + "<figcaption>" + escaped(caption) + "</figcaption>" +
           after + "</figure>\n";
}

// A tick under the legend strip at `value` on a scale to `top`, its label centred
// under it (kept inside the strip at the ends) on row 0 or 1.
std::string tick(double value, double top, const std::string& label, int labelRow) {
    double at = std::clamp(value / top, 0.0, 1.0) * kLegendWidth;
    std::string left = printed("%.1f", std::min(at, kLegendWidth - 1.0)) + "px";
    std::string place = at < 30 ? "left:0"
                        : at > kLegendWidth - 30
                            ? "right:0"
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

    // Writes `values` as dir/file; returns an <img> for it.
    std::string image(const std::string& file, const Image& values, bool linear,
                      const std::string& alt) {
        writeImage(dir + "/" + file, forPng(values, linear), WriteOptions{});
        written.insert(file);
        return "<img src=\"" + escaped(file, true) + "\" width=\"" +
               std::to_string(values.width()) + "\" height=\"" +
               std::to_string(values.height()) + "\" alt=\"" + escaped(alt, true) + "\">";
    }

    std::string shown(const std::string& stem, const std::string& what,
                      const Image& values, bool linear) {
        if (isEmpty(values))
            return figure("<div class=\"absent\">no " + what + "</div>", what);
        return figure(image(stem + "-" + what + ".png", values, linear, what),
                      what + ", " + size(values));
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
        html += shown(stem, "reference", check.reference, check.linear);
        html += shown(stem, "render", check.render, check.linear);
        if (!isEmpty(check.render) && check.render.width() == check.reference.width() &&
            check.render.height() == check.reference.height()) {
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
        for (const auto& [label, value] : numberLines(check)) {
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
            "worst pixel is the brightest; the fail threshold is marked under it. Images "
            "are shown at their size in pixels.</p>\n";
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

// ---- JUnit ----

// The XML element for a failing status: failure for what compared badly, error for
// what could not be compared; none otherwise.
const char* junitElement(CheckStatus status) {
    switch (status) {
        case CheckStatus::Fail:
        case CheckStatus::SizeMismatch:
            return "failure";
        case CheckStatus::MissingReference:
        case CheckStatus::BadReference:
        case CheckStatus::BadScene:
            return "error";
        default:
            return nullptr;
    }
}

std::string attribute(const std::string& key, std::string_view value) {
    return " " + key + "=\"" + escaped(value, true) + "\"";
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
    makeFolder(dir);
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
    page.html += "</body>\n</html>\n";
    writeTextAtomically(dir + "/index.html", page.html);
    removeStaleImages(dir, page.written);
}

void writeJunitReport(const std::string& path, const std::vector<SceneCheck>& checks,
                      const CheckReportInfo& info) {
    std::filesystem::path parent = std::filesystem::path(path).parent_path();
    if (!parent.empty()) makeFolder(parent.string());
    size_t failures = 0, errors = 0;
    for (const SceneCheck& check : checks) {
        const char* element = junitElement(check.status);
        if (element && std::string_view(element) == "failure") ++failures;
        if (element && std::string_view(element) == "error") ++errors;
    }
    std::string totals = attribute("tests", std::to_string(checks.size())) +
                         attribute("failures", std::to_string(failures)) +
                         attribute("errors", std::to_string(errors)) +
                         attribute("skipped", "0") +
                         attribute("time", printed("%.3f", info.seconds));
    std::string xml = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites" +
                      attribute("name", info.title) + totals + ">\n";
    xml += "  <testsuite" + attribute("name", "illum check") + totals + ">\n";
    xml += "    <properties>\n      <property" + attribute("name", "referenceDir") +
           attribute("value", info.referenceDir) + "/>\n      <property" +
           attribute("name", "isa") + attribute("value", info.isa) +
           "/>\n    </properties>\n";
    for (const SceneCheck& check : checks) {
        xml += "    <testcase" + attribute("classname", "illum.check") +
               attribute("name", check.name) +
               attribute("time", printed("%.3f", check.renderSeconds)) + ">\n";
        // The failure's text, which GitLab shows, holds the message and the comparison;
        // system-out has every number.
        std::string numbers, failure;
        for (const auto& [label, value] : numberLines(check)) {
            numbers += label + ": " + value + "\n";
            if (label != "status" && label != "thresholds" && label != "render time" &&
                label != "values" && label != "scene" && label != "reference")
                failure += label + ": " + value + "\n";
        }
        if (const char* element = junitElement(check.status)) {
            std::string message =
                check.message.empty() ? std::string(name(check.status)) : check.message;
            xml += "      <" + std::string(element) + attribute("message", message) +
                   attribute("type", name(check.status)) + ">" + escaped(failure) + "</" +
                   element + ">\n";
        }
        std::string out =
            check.status == CheckStatus::Warn
                ? "warn: " +
                      (check.message.empty()
                           ? std::string("over a warn limit, within the fail limits")
                           : check.message) +
                      "\n"
                : std::string();
        xml += "      <system-out>" + escaped(out + numbers) + "</system-out>\n";
        xml += "    </testcase>\n";
    }
    xml += "  </testsuite>\n</testsuites>\n";
    writeTextAtomically(path, xml);
}

}  // namespace illum
