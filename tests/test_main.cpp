// The test runner: GoogleTest's main plus `--update-references`, which makes the
// regression tests rewrite tests/reference/*.png instead of comparing with them.

#include <gtest/gtest.h>

#include <cstring>

#include "tests/test_support.h"

int main(int argc, char** argv) {
    ::testing::InitGoogleTest(&argc, argv);
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "--update-references") == 0) {
            illum::testing::updateReferences() = true;
        }
    }
    return RUN_ALL_TESTS();
}
