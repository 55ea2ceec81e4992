#include "tools/progress.h"

#include <cmath>
#include <cstdio>

namespace illum {

std::string clockTime(double seconds) {
    long long whole = std::isfinite(seconds) && seconds > 0.0 ? std::llround(seconds) : 0;
    char text[32];
    if (whole >= 3600) {
        std::snprintf(text, sizeof text, "%lld:%02lld:%02lld", whole / 3600,
                      whole / 60 % 60, whole % 60);
    } else {
        std::snprintf(text, sizeof text, "%lld:%02lld", whole / 60, whole % 60);
    }
    return text;
}

std::string progressLine(int done, int total, double elapsedSeconds) {
    constexpr int kWidth = 40;
    int filled = total > 0 ? int((long long)kWidth * done / total) : 0;
    int percent = total > 0 ? int(100LL * done / total) : 0;
    std::string left = done > 0 ? clockTime(elapsedSeconds * double(total - done) / done)
                                : std::string("--:--");
    char text[64];
    std::snprintf(text, sizeof text, "] %3d%%  ", percent);
    std::string line(1, '[');
    line.append(size_t(filled), '#').append(size_t(kWidth - filled), ' ').append(text);
    return line + clockTime(elapsedSeconds) + " elapsed, " + left + " left";
}

}  // namespace illum
