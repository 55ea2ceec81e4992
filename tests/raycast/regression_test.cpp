// Regression renders: scenes/<name>.json rendered small against
// tests/reference/<name>.png. Tolerance (OIIO testsuite style, on sRGB-encoded values in
// [0, 1]): at most 0.1% of the channel values may differ by more than 0.004 (one 8-bit
// step), and the RMSE must stay under 0.004. Silhouette pixels may flip between hit and
// miss under another CPU's floating point, hence no per-value hard limit; 0.1% still
// catches a 5% change of one light on a scene whose objects cover a tenth of the image.
// `illum_tests --update-references` rewrites the references.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <ostream>

#include "engine/image/compare.h"
#include "engine/image/image_io.h"
#include "engine/raycast/render_raycast.h"
#include "engine/scene/scene_file.h"
#include "tests/test_support.h"

namespace illum {
namespace {

struct RegressionCase {
    const char* scene;
    int width;
};

void PrintTo(const RegressionCase& c, std::ostream* out) {
    *out << c.scene << " at width " << c.width;
}

class Regression : public ::testing::TestWithParam<RegressionCase> {};

TEST_P(Regression, MatchesReferenceImage) {
    const RegressionCase& c = GetParam();
    Scene scene =
        parseSceneFile(testing::sourcePath(std::string("scenes/") + c.scene + ".json"));
    int height = std::max(1, scene.camera.height * c.width / scene.camera.width);
    scene.camera.width = c.width;
    scene.camera.height = height;
    RenderResult result = renderRaycast(scene);
    ASSERT_EQ(result.stats.nonFinitePixels, 0u);

    std::filesystem::create_directories(ILLUM_TEST_OUTPUT_DIR);
    std::string actualPath = testing::outputPath(std::string(c.scene) + ".actual.png");
    std::string referencePath =
        testing::sourcePath(std::string("tests/reference/") + c.scene + ".png");
    writeImage(actualPath, result.image, {});
    if (testing::updateReferences()) {
        std::filesystem::create_directories(
            std::filesystem::path(referencePath).parent_path());
        std::filesystem::copy_file(actualPath, referencePath,
                                   std::filesystem::copy_options::overwrite_existing);
        GTEST_SKIP() << "reference rewritten: " << referencePath;
    }
    ASSERT_TRUE(std::filesystem::exists(referencePath))
        << "no reference image " << referencePath
        << "; run illum_tests --update-references";

    Image actual = readImage(actualPath), expected = readImage(referencePath);
    CompareThresholds thresholds;
    thresholds.failPercent = 0.1f;
    thresholds.failRmse = 0.004f;
    CompareResult comparison = compareImages(actual, expected, thresholds);
    if (!comparison.passed()) {
        writeImage(testing::outputPath(std::string(c.scene) + ".diff.png"),
                   differenceImage(actual, expected), {});
    }
    EXPECT_TRUE(comparison.sameSize);
    EXPECT_TRUE(comparison.passed())
        << c.scene << ": RMSE " << comparison.rmse << ", max " << comparison.maxError
        << ", " << 100.0 * comparison.fractionOverFail << "% of values over 0.004; see "
        << actualPath << " and the .diff.png beside it";
}

INSTANTIATE_TEST_SUITE_P(
    Scenes, Regression,
    ::testing::Values(
        RegressionCase{"default", 240}, RegressionCase{"cornell-box", 128},
        RegressionCase{"spotlight-stage", 200}, RegressionCase{"attenuation-row", 240},
        RegressionCase{"glass-sphere-fog", 200}, RegressionCase{"glass-slab", 200},
        RegressionCase{"water-tank", 240}, RegressionCase{"glass-block-tir", 200},
        RegressionCase{"fog-density-0", 192}, RegressionCase{"fog-density-0.05", 192},
        RegressionCase{"fog-density-0.2", 192}, RegressionCase{"fog-density-1", 192},
        RegressionCase{"default-shadows", 240},
        RegressionCase{"glass-sphere-fog-shadows", 200},
        RegressionCase{"cornell-sphere", 128}, RegressionCase{"cornell-water", 128},
        RegressionCase{"neon-sign", 240}, RegressionCase{"strip-soft-shadow", 240}),
    [](const auto& info) {
        std::string name = info.param.scene;
        // Test names take letters, digits and '_' only.
        std::replace(name.begin(), name.end(), '-', '_');
        std::replace(name.begin(), name.end(), '.', '_');
        return name;
    });

}  // namespace
}  // namespace illum
