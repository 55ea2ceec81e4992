#include "engine/scene/nearest_name.h"

#include <algorithm>

#include "engine/scene/detail/text.h"

namespace illum {

size_t editDistance(std::string_view a, std::string_view b) {
    std::vector<size_t> row(b.size() + 1);  // distances from a's prefix to b's prefixes
    for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (size_t i = 1; i <= a.size(); ++i) {
        size_t diagonal = row[0];
        row[0] = i;
        for (size_t j = 1; j <= b.size(); ++j) {
            size_t above = row[j];
            row[j] = std::min(
                {row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
            diagonal = above;
        }
    }
    return row[b.size()];
}

std::string_view nearestName(const std::string& name,
                             const std::vector<std::string_view>& names) {
    // Case does not count: "fovy" is one edit from nothing but "fovY".
    const std::string lower = lowerCase(name);
    const size_t most = lower.size() <= 4 ? 1 : 2;
    std::string_view nearest;
    size_t best = most + 1;
    for (std::string_view candidate : names) {
        size_t distance = editDistance(lower, lowerCase(std::string(candidate)));
        if (distance < best) {
            best = distance;
            nearest = candidate;
        }
    }
    return nearest;
}

}  // namespace illum
