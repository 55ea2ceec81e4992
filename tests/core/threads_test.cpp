#include "engine/core/threads.h"

#include <gtest/gtest.h>

namespace illum {
namespace {

// 0 stays automatic; a count is never raised, and is cut to the cores TBB may use, a
// count that is then kept as it is.
TEST(Threads, ArenaThreadsClampsToTheCores) {
    EXPECT_EQ(arenaThreads(0), 0);
    EXPECT_EQ(arenaThreads(-3), 0);
    EXPECT_EQ(arenaThreads(1), 1);
    const int cores = arenaThreads(1 << 20);
    EXPECT_GE(cores, 1);
    EXPECT_LT(cores, 1 << 20);
    EXPECT_EQ(arenaThreads(cores), cores);
    EXPECT_EQ(arenaThreads(cores + 1), cores);
    for (int n = 1; n <= 2 * cores; ++n)
        EXPECT_EQ(arenaThreads(n), n < cores ? n : cores);
}

}  // namespace
}  // namespace illum
