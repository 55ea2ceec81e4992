// Regression renders: every scenes/*.json against tests/reference/<name>.png through
// illum check's library (tools/check/regression_check.h), with the thresholds and widths
// of tests/reference/check.json; the same check CI runs with `illum check scenes
// --references tests/reference`. `illum_tests --update-references` rewrites the
// references that changed.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "engine/core/isa.h"
#include "tests/test_support.h"
#include "tools/check/regression_check.h"

namespace illum {
namespace {

std::vector<std::string> sceneFiles() {
    return collectScenes({testing::sourcePath("scenes")});
}

class Regression : public ::testing::TestWithParam<std::string> {};

TEST_P(Regression, MatchesReferenceImage) {
    CheckOptions options;
    options.referenceDir = testing::sourcePath("tests/reference");
    options.update = testing::updateReferences();
    std::vector<SceneCheck> checks = runCheck({GetParam()}, options);
    ASSERT_EQ(checks.size(), 1u);
    const SceneCheck& check = checks[0];
    if (check.status == CheckStatus::Added || check.status == CheckStatus::Replaced)
        GTEST_SKIP() << check.referencePath << " " << name(check.status) << ": "
                     << check.message;
    if (isFailure(check.status)) {
        std::filesystem::path report =
            std::filesystem::path(testing::outputPath("regression-report")) / check.name;
        CheckReportInfo info;
        info.referenceDir = options.referenceDir;
        info.isa = std::string(name(activeIsa()));
        writeHtmlReport(report.string(), checks, info);
        ADD_FAILURE() << check.name << ": " << name(check.status) << ": " << check.message
                      << "; see " << (report / "index.html").string();
    }
}

INSTANTIATE_TEST_SUITE_P(Scenes, Regression, ::testing::ValuesIn(sceneFiles()),
                         [](const auto& info) {
                             std::string name =
                                 std::filesystem::path(info.param).stem().string();
                             // Test names take letters, digits and '_' only.
                             std::replace(name.begin(), name.end(), '-', '_');
                             std::replace(name.begin(), name.end(), '.', '_');
                             return name;
                         });

}  // namespace
}  // namespace illum
