#include "tools/progress.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

namespace illum {
namespace {

TEST(Progress, ClockTime) {
    EXPECT_EQ(clockTime(0.0), "0:00");
    EXPECT_EQ(clockTime(59.4), "0:59");
    EXPECT_EQ(clockTime(59.6), "1:00");
    EXPECT_EQ(clockTime(65.0), "1:05");
    EXPECT_EQ(clockTime(3599.0), "59:59");
    EXPECT_EQ(clockTime(2 * 3600 + 3 * 60 + 7), "2:03:07");
    EXPECT_EQ(clockTime(-3.0), "0:00");
    EXPECT_EQ(clockTime(std::numeric_limits<double>::quiet_NaN()), "0:00");
}

// The bar is 40 wide, filled in proportion; the time left is the rate so far applied to
// what is left: 2 of 5 tiles in 6 s leaves 3 tiles, 9 s.
TEST(Progress, LineShowsElapsedAndTimeLeft) {
    EXPECT_EQ(progressLine(2, 5, 6.0), "[" + std::string(16, '#') + std::string(24, ' ') +
                                           "]  40%  0:06 elapsed, 0:09 left");
    EXPECT_EQ(progressLine(0, 8, 1.2),
              "[" + std::string(40, ' ') + "]   0%  0:01 elapsed, --:-- left");
    EXPECT_EQ(progressLine(8, 8, 90.0),
              "[" + std::string(40, '#') + "] 100%  1:30 elapsed, 0:00 left");
    // One tile of 1000 in 10 s: 999 more at that rate, 2:46:30.
    EXPECT_NE(progressLine(1, 1000, 10.0).find("0:10 elapsed, 2:46:30 left"),
              std::string::npos);
}

}  // namespace
}  // namespace illum
