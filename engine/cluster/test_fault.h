#pragma once
// Faults for the tests of distributed runs, set by ILLUM_TEST_FAULT=KIND@RANK: one rank
// cannot read the shared scene (unreadable-scene; with --frames too), cannot build its
// BVH (no-bvh), is killed (kill) after its first tile, or its render hangs there (stall).
// Unset: none.

#include <string>

namespace illum {

struct TestFault {
    std::string kind;
    int rank = -1;

    bool is(const char* what, int atRank) const { return kind == what && rank == atRank; }
    static TestFault fromEnvironment();
};

}  // namespace illum
