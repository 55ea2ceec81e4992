#pragma once
// Picking one of n intervals of a cumulative table (n + 1 ascending values, 0 to 1) by
// u in [0, 1), each with the chance of its width, in constant time: a guide table (Chen
// and Asau's) says where u's slot of n starts and ends, and only that stretch is
// searched. A mesh light's triangles (scene/mesh_lights.h) and an environment image's
// rows and cells (scene/environment_map.h) are picked this way.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace illum {

// For the n intervals of `cumulative`: entry g of n + 1 is the interval holding g / n
// (the last with cumulative[k] <= g / n), the last entry n - 1.
template <typename Value>
std::vector<uint32_t> guideTable(const Value* cumulative, size_t n) {
    std::vector<uint32_t> guide(n + 1);
    size_t k = 0;
    for (size_t g = 0; g <= n; ++g) {
        double u = double(g) / double(n);
        while (k + 1 < n && !(double(cumulative[k + 1]) > u)) ++k;
        guide[g] = uint32_t(k);
    }
    guide[n] = uint32_t(n - 1);
    return guide;
}

// The interval k holding u (the last with cumulative[k] <= u), in [0, n): from the
// guide's entry for u's slot, stepping forward (about once on average) no further than
// one past the next slot's entry.
template <typename Value>
size_t findInterval(const Value* cumulative, size_t n, const uint32_t* guide, double u) {
    size_t slot = std::min(n - 1, size_t(u * double(n)));
    size_t k = guide[slot];
    size_t last = std::min<size_t>(n - 1, guide[slot + 1] + 1);
    Value at = Value(u);
    while (k < last && cumulative[k + 1] <= at) ++k;
    return k;
}

}  // namespace illum
