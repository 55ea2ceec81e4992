// What both of `illum check`'s reports are made of (tools/check/report_text.h).
#include "tools/check/report_text.h"

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "engine/core/error.h"

namespace illum::report {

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

}  // namespace

// ---- Text and numbers ----

std::string escaped(std::string_view text, bool attribute) {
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

void makeFolder(const std::string& folder) {
    std::error_code error;
    std::filesystem::create_directories(folder, error);
    if (error || !std::filesystem::is_directory(folder, error)) {
        throw Error(folder + ": cannot create the folder: " +
                    (error ? error.message() : std::string("not a folder")));
    }
}

bool isEmpty(const Image& image) { return image.width() <= 0 || image.height() <= 0; }

// ---- A scene's numbers ----

bool compared(const SceneCheck& check) {
    bool statusCompares =
        check.status == CheckStatus::Pass || check.status == CheckStatus::Warn ||
        check.status == CheckStatus::Fail || check.status == CheckStatus::Replaced ||
        check.status == CheckStatus::Unchanged;
    return statusCompares && check.comparison.sameSize && !isEmpty(check.render) &&
           !isEmpty(check.reference) && check.render.width() == check.reference.width() &&
           check.render.height() == check.reference.height();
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

}  // namespace illum::report
