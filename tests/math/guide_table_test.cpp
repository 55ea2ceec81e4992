#include "engine/math/guide_table.h"

#include <gtest/gtest.h>

#include <random>
#include <vector>

namespace illum {
namespace {

// The last k with cumulative[k] <= u, by looking at every entry.
template <typename Value>
size_t intervalByScan(const std::vector<Value>& cumulative, double u) {
    size_t k = 0;
    for (size_t i = 0; i + 1 < cumulative.size(); ++i)
        if (cumulative[i] <= Value(u)) k = i;
    return k;
}

// Tables of uneven widths, some of them 0 (a black cell), one far wider than the rest
// (a sun): the guided search finds what a scan finds, for doubles and floats.
template <typename Value>
void checkAgainstScan(uint32_t seed) {
    std::mt19937 random(seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (size_t n : {size_t(1), size_t(2), size_t(7), size_t(100), size_t(1000)}) {
        std::vector<double> widths(n);
        for (double& w : widths) w = unit(random) < 0.2 ? 0.0 : unit(random);
        widths[n / 2] += 1000.0;
        double total = 0.0;
        for (double w : widths) total += w;
        std::vector<Value> cumulative(n + 1);
        double sum = 0.0;
        for (size_t i = 0; i < n; ++i) {
            cumulative[i] = Value(sum / total);
            sum += widths[i];
        }
        cumulative[n] = Value(1.0);
        std::vector<uint32_t> guide = guideTable(cumulative.data(), n);
        ASSERT_EQ(guide.size(), n + 1);
        for (int i = 0; i < 20000; ++i) {
            double u = unit(random);
            EXPECT_EQ(findInterval(cumulative.data(), n, guide.data(), u),
                      intervalByScan(cumulative, u))
                << "n " << n << ", u " << u;
        }
        EXPECT_EQ(findInterval(cumulative.data(), n, guide.data(), 0.0),
                  intervalByScan(cumulative, 0.0));
    }
}

TEST(GuideTable, FindsWhatAScanFinds) {
    checkAgainstScan<double>(3);
    checkAgainstScan<float>(4);
}

}  // namespace
}  // namespace illum
