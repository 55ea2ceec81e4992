#include "engine/cluster/test_fault.h"

#include <cstdlib>

namespace illum {

TestFault TestFault::fromEnvironment() {
    const char* value = std::getenv("ILLUM_TEST_FAULT");
    if (!value) return {};
    std::string text = value;
    size_t at = text.find('@');
    if (at == std::string::npos) return {};
    return TestFault{text.substr(0, at), std::atoi(text.c_str() + at + 1)};
}

}  // namespace illum
