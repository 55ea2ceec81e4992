// The instruction set: names, ILLUM_ISA's values, and setting it.

#include "engine/core/isa.h"

#include <gtest/gtest.h>

#include <string>

#include "engine/core/error.h"
#include "tests/test_support.h"

namespace illum {
namespace {

TEST(Isa, NamesRoundTrip) {
    EXPECT_EQ(name(Isa::Avx512), "avx512");
    EXPECT_EQ(name(Isa::Avx2), "avx2");
    EXPECT_EQ(name(Isa::Sse4), "sse4");
    for (Isa isa : {Isa::Avx512, Isa::Avx2, Isa::Sse4})
        EXPECT_EQ(parseIsa(name(isa)), isa);
}

TEST(Isa, UnknownNamesAreRefusedWithTheAllowedOnes) {
    for (const char* text : {"sse4.2", "AVX2", "avx", "avx512f", "sse2", ""}) {
        try {
            parseIsa(text);
            ADD_FAILURE() << "accepted \"" << text << "\"";
        } catch (const Error& e) {
            std::string message = e.what();
            EXPECT_NE(message.find(std::string("\"") + text + "\""), std::string::npos)
                << message;
            EXPECT_NE(message.find("avx512, avx2 or sse4"), std::string::npos) << message;
        }
    }
}

TEST(Isa, HostIsSupportedAndSupportIsOrdered) {
    EXPECT_TRUE(supported(hostIsa()));
    if (supported(Isa::Avx512)) {
        EXPECT_TRUE(supported(Isa::Avx2));
    }
#if defined(__x86_64__)
    EXPECT_TRUE(supported(Isa::Sse4));
#endif
}

TEST(Isa, EnvironmentValueSelectsOrIsRefusedNamingIllumIsa) {
    EXPECT_EQ(isaFromEnvironment(nullptr), hostIsa());
    EXPECT_EQ(isaFromEnvironment(std::string(name(hostIsa())).c_str()), hostIsa());
    for (const char* text : {"avx3", "sse4.2", ""}) {
        try {
            isaFromEnvironment(text);
            ADD_FAILURE() << "accepted ILLUM_ISA=" << text;
        } catch (const Error& e) {
            std::string message = e.what();
            EXPECT_NE(message.find(std::string("ILLUM_ISA=") + text + ":"),
                      std::string::npos)
                << message;
            EXPECT_NE(message.find("avx512, avx2 or sse4"), std::string::npos) << message;
        }
    }
}

TEST(Isa, SetChangesTheActiveOne) {
    testing::ActiveIsa restore;
    for (Isa isa : {Isa::Sse4, Isa::Avx2, Isa::Avx512}) {
        if (!supported(isa)) continue;
        setIsa(isa);
        EXPECT_EQ(activeIsa(), isa);
    }
}

// This machine's CPU may have every ISA (then nothing is left to refuse).
TEST(Isa, UnsupportedIsRefusedAndLeavesTheActiveOne) {
    testing::ActiveIsa restore;
    for (Isa isa : {Isa::Avx512, Isa::Avx2, Isa::Sse4}) {
        if (supported(isa)) continue;
        Isa before = activeIsa();
        try {
            setIsa(isa);
            ADD_FAILURE() << "set " << name(isa) << " on a CPU without it";
        } catch (const Error& e) {
            EXPECT_NE(std::string(e.what()).find("this CPU lacks"), std::string::npos);
        }
        EXPECT_EQ(activeIsa(), before);
        return;
    }
    GTEST_SKIP() << "this CPU supports every instruction set";
}

}  // namespace
}  // namespace illum
