// illum check's library: references made to differ by known amounts pass, warn or fail
// as the thresholds say; a missing, corrupt or wrongly sized reference and a bad scene
// each get their own status without stopping the others; --update is idempotent.

#include "tools/check/regression_check.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

#include "engine/core/error.h"
#include "engine/image/image_io.h"
#include "engine/image/srgb.h"
#include "tests/test_support.h"

namespace illum {
namespace {

namespace fs = std::filesystem;

std::string readBytes(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream bytes;
    bytes << in.rdbuf();
    return bytes.str();
}

void writeText(const fs::path& path, const std::string& text) {
    std::ofstream(path, std::ios::binary) << text;
}

// 100 `fraction` as exceededText prints a measure: 3 significant digits (against a
// limit that differs in them).
std::string percentText(double fraction) {
    char text[32];
    std::snprintf(text, sizeof text, "%.3g", 100.0 * fraction);
    return text;
}

// A folder of two scenes (copies of scenes/default.json and glass-slab.json, their
// meshes linked) and a
// reference folder whose manifest renders them 48 pixels wide.
class Check : public ::testing::Test {
  protected:
    void SetUp() override {
        root_ = testing::outputPath(
            std::string("check-") +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(root_);
        fs::create_directories(root_ / "scenes");
        fs::create_directories(root_ / "refs");
        for (const char* scene : {"default", "glass-slab"}) {
            fs::copy_file(testing::sourcePath(std::string("scenes/") + scene + ".json"),
                          root_ / "scenes" / (std::string(scene) + ".json"));
        }
        fs::create_directory_symlink(testing::sourcePath("scenes/meshes"),
                                     root_ / "scenes" / "meshes");
        writeManifest("");
        options_.referenceDir = (root_ / "refs").string();
    }

    void writeManifest(const std::string& extra, int defaultWidth = 48) {
        writeText(root_ / "refs" / "check.json",
                  R"({"scenes": {"default": {"width": )" + std::to_string(defaultWidth) +
                      extra + R"(}, "glass-slab": {"width": 40}}})");
    }

    std::vector<std::string> scenes() const {
        return collectScenes({(root_ / "scenes").string()});
    }

    std::vector<SceneCheck> update() {
        CheckOptions options = options_;
        options.update = true;
        return runCheck(scenes(), options);
    }

    // Moves `fraction` of the default reference's channel values by `codes` 8-bit steps
    // (away from the nearer end, so nothing clips), and sets one value off by
    // `hardCodes` if non-zero.
    void perturbReference(double fraction, int codes, int hardCodes = 0) {
        std::string path = (root_ / "refs" / "default.png").string();
        Image stored = readImage(path);
        Image linear(stored.width(), stored.height());
        size_t count = 3 * size_t(stored.width()) * size_t(stored.height());
        size_t changed = size_t(fraction * double(count) + 0.5), done = 0;
        for (int y = 0; y < stored.height(); ++y) {
            for (int x = 0; x < stored.width(); ++x) {
                Color c = stored.at(x, y);
                for (int k = 0; k < 3; ++k) {
                    int code = int(std::lround(c[k] * 255.0f));
                    int step = done < changed ? codes : 0;
                    if (x == 0 && y == 0 && k == 0 && hardCodes) step = hardCodes;
                    if (step) {
                        code += code < 128 ? step : -step;
                        ++done;
                    }
                    linear.at(x, y)[k] = srgbToLinear(float(code) / 255.0f);
                }
            }
        }
        writeImage(path, linear, {});
        // The codes written are the ones meant.
        Image check = readImage(path);
        ASSERT_EQ(check.width(), stored.width());
        for (int k = 0; k < 3; ++k)
            ASSERT_EQ(std::lround(check.at(0, 0)[k] * 255.0f),
                      std::lround(linearToSrgb(linear.at(0, 0)[k]) * 255.0f));
    }

    SceneCheck checkDefault(const CheckOptions& options) {
        std::vector<SceneCheck> checks =
            runCheck({(root_ / "scenes" / "default.json").string()}, options);
        EXPECT_EQ(checks.size(), 1u);
        return checks.at(0);
    }

    fs::path root_;
    CheckOptions options_;
};

TEST_F(Check, UpdateAddsThenPassesThenChangesNothing) {
    std::vector<SceneCheck> added = update();
    ASSERT_EQ(added.size(), 2u);
    for (const SceneCheck& check : added) EXPECT_EQ(check.status, CheckStatus::Added);
    EXPECT_EQ(readImage((root_ / "refs" / "default.png").string()).width(), 48);
    EXPECT_EQ(readImage((root_ / "refs" / "glass-slab.png").string()).width(), 40);

    for (const SceneCheck& check : runCheck(scenes(), options_)) {
        EXPECT_EQ(check.status, CheckStatus::Pass) << check.name;
        EXPECT_EQ(check.comparison.rmse, 0.0);
    }

    std::string before = readBytes(root_ / "refs" / "default.png");
    auto stamp = fs::last_write_time(root_ / "refs" / "default.png");
    for (const SceneCheck& check : update())
        EXPECT_EQ(check.status, CheckStatus::Unchanged) << check.name;
    EXPECT_EQ(readBytes(root_ / "refs" / "default.png"), before);
    EXPECT_EQ(fs::last_write_time(root_ / "refs" / "default.png"), stamp);
}

TEST_F(Check, KnownDifferencesPassWarnOrFail) {
    update();
    // 1% of values off by 3 steps (0.0118 > 0.004): under failpercent 2, over warnpercent
    // 0.
    perturbReference(0.01, 3);
    SceneCheck warned = checkDefault(options_);
    EXPECT_EQ(warned.status, CheckStatus::Warn);
    EXPECT_NEAR(warned.comparison.fractionOverFail, 0.01, 1e-3);
    EXPECT_NEAR(warned.comparison.maxError, 3.0 / 255.0, 1e-5);

    // The line names the warn limit, with the share of values over warn 0.004 as
    // measured.
    EXPECT_EQ(warned.message,
              "warnpercent: " + percentText(warned.comparison.fractionOverWarn) +
                  "% of values over warn 0.004 > 0%");
    EXPECT_NEAR(warned.comparison.fractionOverWarn, 0.01, 1e-3);

    CheckOptions lenient = options_;
    lenient.thresholds.warnPercent = 1.5f;
    lenient.thresholdsSet.warnPercent = true;
    EXPECT_EQ(checkDefault(lenient).status, CheckStatus::Pass);

    // One 8-bit step (0.0039) anywhere is within fail 0.004 and warn 0.004.
    update();
    perturbReference(0.5, 1);
    EXPECT_EQ(checkDefault(options_).status, CheckStatus::Pass);

    // 5% of values off by 3 steps: more than 2% fail.
    update();
    perturbReference(0.05, 3);
    SceneCheck failed = checkDefault(options_);
    EXPECT_EQ(failed.status, CheckStatus::Fail);
    EXPECT_NEAR(failed.comparison.fractionOverFail, 0.05, 1e-3);
    // Only failpercent tripped: the RMSE, sqrt(0.05) 3/255 = 0.0026, is under 0.01.
    EXPECT_EQ(failed.message,
              "failpercent: " + percentText(failed.comparison.fractionOverFail) +
                  "% of values over fail 0.004 > 2%");
}

TEST_F(Check, HardFailAndRmseLimits) {
    update();
    perturbReference(0.0, 0, 100);  // one value off by 100 steps
    SceneCheck one = checkDefault(options_);
    EXPECT_EQ(one.status, CheckStatus::Warn);  // no hard limit by default
    EXPECT_EQ(one.comparison.maxErrorX, 0);
    EXPECT_EQ(one.comparison.maxErrorY, 0);
    // One value in 3 48 27 over warn 0.004.
    EXPECT_EQ(one.message, "warnpercent: " + percentText(1.0 / (3 * 48 * 27)) +
                               "% of values over warn 0.004 > 0%");
    CheckOptions hard = options_;
    hard.thresholds.hardFail = 0.2f;
    hard.thresholdsSet.hardFail = true;
    SceneCheck overHard = checkDefault(hard);
    EXPECT_EQ(overHard.status, CheckStatus::Fail);
    EXPECT_EQ(overHard.message, "hardfail: max 0.392 > 0.2");  // 100 / 255
    // The hard warn limit, the percentage allowed.
    CheckOptions hardWarn = options_;
    hardWarn.thresholds.warnPercent = 50.0f;
    hardWarn.thresholdsSet.warnPercent = true;
    hardWarn.thresholds.hardWarn = 0.3f;
    hardWarn.thresholdsSet.hardWarn = true;
    SceneCheck warnedHard = checkDefault(hardWarn);
    EXPECT_EQ(warnedHard.status, CheckStatus::Warn);
    EXPECT_EQ(warnedHard.message, "hardwarn: max 0.392 > 0.3");
    // Two limits at once, in the order percent, hard, RMSE.
    hard.thresholds.failPercent = 0.0f;
    hard.thresholdsSet.failPercent = true;
    EXPECT_EQ(checkDefault(hard).message,
              "failpercent: " + percentText(1.0 / (3 * 48 * 27)) +
                  "% of values over fail 0.004 > 0%; hardfail: max 0.392 > 0.2");

    // Every value off by 2 steps: RMSE 2/255 = 0.0078.
    update();
    perturbReference(1.0, 2);
    CheckOptions rmse = options_;
    rmse.thresholds.fail = 1.0f;
    rmse.thresholdsSet.fail = true;
    rmse.thresholds.failRmse = 0.007f;
    rmse.thresholdsSet.failRmse = true;
    SceneCheck overRmse = checkDefault(rmse);
    EXPECT_NEAR(overRmse.comparison.rmse, 2.0 / 255.0, 1e-5);
    EXPECT_EQ(overRmse.status, CheckStatus::Fail);
    EXPECT_EQ(overRmse.message, "failrmse: RMSE 0.00784 > 0.007");
    rmse.thresholds.failRmse = 0.008f;
    SceneCheck underRmse = checkDefault(rmse);
    EXPECT_EQ(underRmse.status, CheckStatus::Warn);
    EXPECT_EQ(underRmse.message, "warnpercent: 100% of values over warn 0.004 > 0%");
}

TEST_F(Check, ManifestPerSceneThresholdsOverrideTheCommandLine) {
    update();
    perturbReference(0.05, 3);
    writeManifest(R"(, "thresholds": {"failpercent": 10})");
    CheckOptions strict = options_;
    strict.thresholds.failPercent = 0.0f;
    strict.thresholdsSet.failPercent = true;
    SceneCheck check = checkDefault(strict);
    EXPECT_EQ(check.thresholds.failPercent, 10.0f);
    EXPECT_EQ(check.status, CheckStatus::Warn);
}

TEST_F(Check, EachProblemHasItsOwnStatusAndTheRestAreChecked) {
    update();
    fs::copy_file(root_ / "scenes" / "default.json", root_ / "scenes" / "extra.json");
    writeText(root_ / "scenes" / "broken.json", "{ not json");
    writeText(root_ / "refs" / "glass-slab.png", "\x89PNG but not really");
    writeManifest("", 50);
    std::vector<SceneCheck> checks = runCheck(scenes(), options_);
    ASSERT_EQ(checks.size(), 4u);  // broken, default, extra, glass-slab: sorted
    EXPECT_EQ(checks[0].name, "broken");
    EXPECT_EQ(checks[0].status, CheckStatus::BadScene);
    EXPECT_NE(checks[0].message.find("broken.json"), std::string::npos)
        << checks[0].message;
    EXPECT_EQ(checks[1].status, CheckStatus::SizeMismatch);
    EXPECT_NE(checks[1].message.find("50x"), std::string::npos) << checks[1].message;
    EXPECT_EQ(checks[2].status, CheckStatus::MissingReference);
    EXPECT_EQ(checks[3].status, CheckStatus::BadReference);
    EXPECT_NE(checks[3].message.find("glass-slab.png"), std::string::npos)
        << checks[3].message;
    for (const SceneCheck& check : checks) EXPECT_TRUE(isFailure(check.status));

    // --update replaces the wrong-sized and the corrupt reference, adds the missing one.
    std::vector<SceneCheck> updated = update();
    EXPECT_EQ(updated[0].status, CheckStatus::BadScene);
    EXPECT_EQ(updated[1].status, CheckStatus::Replaced);
    EXPECT_EQ(updated[2].status, CheckStatus::Added);
    EXPECT_EQ(updated[3].status, CheckStatus::Replaced);
    EXPECT_NE(updated[3].message.find("unreadable"), std::string::npos);
}

TEST_F(Check, BothFormatsOfOneReferenceAreRefused) {
    update();
    writeImage((root_ / "refs" / "default.exr").string(), Image(48, 30), {});
    SceneCheck check = checkDefault(options_);
    EXPECT_EQ(check.status, CheckStatus::BadReference);
    EXPECT_NE(check.message.find("keep one"), std::string::npos) << check.message;
}

TEST_F(Check, ExrReferencesCompareLinearValues) {
    CheckOptions exr = options_;
    exr.update = true;
    exr.newReferenceExtension = ".exr";
    for (const SceneCheck& check : runCheck(scenes(), exr))
        EXPECT_EQ(check.status, CheckStatus::Added);
    SceneCheck check = checkDefault(options_);
    EXPECT_EQ(check.status, CheckStatus::Pass);
    EXPECT_TRUE(check.linear);
    EXPECT_EQ(check.comparison.maxError, 0.0);
    // The stored values are the render's floats: some exceed what 8 bits could hold.
    bool between = false;
    for (const Color& c : check.render.pixels())
        between = between || std::abs(c.r * 255.0f - std::round(c.r * 255.0f)) > 0.01f;
    EXPECT_TRUE(between);
}

TEST_F(Check, JobsDoNotChangeResults) {
    update();
    perturbReference(0.01, 3);
    CheckOptions two = options_;
    two.jobs = 2;
    two.threads = 2;
    std::vector<SceneCheck> a = runCheck(scenes(), options_), b = runCheck(scenes(), two);
    ASSERT_EQ(a.size(), b.size());
    for (size_t i = 0; i < a.size(); ++i) {
        EXPECT_EQ(a[i].name, b[i].name);
        EXPECT_EQ(a[i].status, b[i].status);
        EXPECT_EQ(a[i].comparison.rmse, b[i].comparison.rmse);
    }
}

TEST(CheckImageSize, WidthKeepsTheAspectAndScaleBothSidesRoundedToTheNearest) {
    // 540 * 100 / 960 = 56.25; 480 * 101 / 640 = 75.75; 3 * 2 / 4 = 1.5 rounds up.
    EXPECT_EQ(checkImageSize({960, 540}, 100, {}).height, 56);
    EXPECT_EQ(checkImageSize({640, 480}, 101, {}).height, 76);
    EXPECT_EQ(checkImageSize({4, 3}, 2, {}).height, 2);
    EXPECT_EQ(checkImageSize({4, 3}, 1, {}).height, 1);      // 0.75
    EXPECT_EQ(checkImageSize({1000, 1}, 10, {}).height, 1);  // 0.01: at least 1
    EXPECT_EQ(checkImageSize({960, 540}, 100, {}).width, 100);
    // Every width the project's check.json gives divides exactly: floor and nearest
    // agree, so its references keep their size.
    EXPECT_EQ(checkImageSize({960, 540}, 240, {}).height, 135);
    EXPECT_EQ(checkImageSize({640, 480}, 200, {}).height, 150);
    // --scale: both sides, rounded the same way.
    ImageSize scaled = checkImageSize({960, 540}, {}, 0.1);
    EXPECT_EQ(scaled.width, 96);
    EXPECT_EQ(scaled.height, 54);
    scaled = checkImageSize({5, 3}, {}, 0.5);  // 2.5 and 1.5, both up
    EXPECT_EQ(scaled.width, 3);
    EXPECT_EQ(scaled.height, 2);
    scaled = checkImageSize({960, 540}, {}, 1e-4);
    EXPECT_EQ(scaled.width, 1);
    EXPECT_EQ(scaled.height, 1);
    scaled = checkImageSize({960, 540}, {}, 1e12);  // past every limit, without wrapping
    EXPECT_GT(scaled.width, 16384);
    EXPECT_GT(scaled.height, 16384);
    ImageSize same = checkImageSize({960, 540}, {}, {});
    EXPECT_EQ(same.width, 960);
    EXPECT_EQ(same.height, 540);
}

TEST_F(Check, WidthAndScaleWinOverTheManifest) {
    // --width 40: 540 * 40 / 960 = 22.5, so 40 x 23; glass-slab 640 x 480 gives 40 x 30.
    CheckOptions narrow = options_;
    narrow.width = 40;
    narrow.update = true;
    std::vector<SceneCheck> made = runCheck(scenes(), narrow);
    ASSERT_EQ(made.size(), 2u);
    for (const SceneCheck& check : made) {
        EXPECT_EQ(check.status, CheckStatus::Added) << check.name;
        EXPECT_EQ(check.sizeFrom, "--width 40");
    }
    Image stored = readImage((root_ / "refs" / "default.png").string());
    EXPECT_EQ(stored.width(), 40);
    EXPECT_EQ(stored.height(), 23);
    narrow.update = false;
    for (const SceneCheck& check : runCheck(scenes(), narrow))
        EXPECT_EQ(check.status, CheckStatus::Pass) << check.name;

    // Without it, the manifest's 48 and 40: default no longer matches, naming both sizes
    // and where the render's came from; glass-slab's 40 still does.
    std::vector<SceneCheck> manifest = runCheck(scenes(), options_);
    EXPECT_EQ(manifest[0].status, CheckStatus::SizeMismatch);
    EXPECT_EQ(manifest[0].message,
              "render is 48x27 (check.json's width 48), reference 40x23");
    EXPECT_EQ(manifest[1].status, CheckStatus::Pass);

    // --scale 0.05: default at 48 x 27, the manifest's size, so the same bytes as a
    // reference the manifest made; glass-slab at 32 x 24.
    update();
    CheckOptions scaled = options_;
    scaled.scale = 0.05;
    std::vector<SceneCheck> checks = runCheck(scenes(), scaled);
    EXPECT_EQ(checks[0].status, CheckStatus::Pass);
    EXPECT_EQ(checks[0].comparison.maxError, 0.0);
    EXPECT_EQ(checks[0].sizeFrom, "--scale 0.05");
    EXPECT_EQ(checks[1].status, CheckStatus::SizeMismatch);
    EXPECT_EQ(checks[1].message, "render is 32x24 (--scale 0.05), reference 40x30");

    // Without a manifest width, the scene's own size.
    writeText(root_ / "refs" / "check.json", "{}");
    CheckOptions tiny = options_;
    tiny.scale = 0.01;  // 9.6 x 5.4: 10 x 5
    tiny.update = true;
    runCheck(scenes(), tiny);
    EXPECT_EQ(readImage((root_ / "refs" / "default.png").string()).width(), 10);
    EXPECT_EQ(readImage((root_ / "refs" / "default.png").string()).height(), 5);
    SceneCheck own = checkDefault(options_);
    EXPECT_EQ(own.status, CheckStatus::SizeMismatch);
    EXPECT_EQ(own.message, "render is 960x540 (the scene's camera), reference 10x5");
}

TEST_F(Check, SizesPastTheLimitsAndBadFlagsAreRefused) {
    update();
    CheckOptions huge = options_;
    huge.scale = 100.0;  // 96000 x 54000
    SceneCheck check = checkDefault(huge);
    EXPECT_EQ(check.status, CheckStatus::BadScene);
    EXPECT_NE(check.message.find("--scale 100 makes 96000x54000, over the limits"),
              std::string::npos)
        << check.message;
    CheckOptions both = options_;
    both.width = 40;
    both.scale = 0.5;
    EXPECT_THROW(runCheck(scenes(), both), Error);
    for (int width : {0, -3, 16385}) {
        CheckOptions bad = options_;
        bad.width = width;
        EXPECT_THROW(runCheck(scenes(), bad), Error) << width;
    }
    for (double scale : {0.0, -1.0, std::nan(""), HUGE_VAL}) {
        CheckOptions bad = options_;
        bad.scale = scale;
        EXPECT_THROW(runCheck(scenes(), bad), Error) << scale;
    }
    writeManifest("", 16385);
    try {
        runCheck(scenes(), options_);
        ADD_FAILURE() << "no error";
    } catch (const Error& e) {
        EXPECT_NE(
            std::string(e.what()).find("scenes.default.width: expected an integer in "
                                       "[1, 16384], got 16385"),
            std::string::npos)
            << e.what();
    }
}

// adjustScene sees each scene as parsed, once, before the size is set: doubling the
// camera's height makes the manifest's 48 across 54 high, not 27.
TEST_F(Check, AdjustSceneIsAppliedToEachSceneBeforeItsSize) {
    std::atomic<int> calls{0};
    CheckOptions adjusted = options_;
    adjusted.jobs = 2;
    adjusted.threads = 2;
    adjusted.adjustScene = [&calls](Scene& scene) {
        ++calls;
        scene.camera.height *= 2;
    };
    adjusted.update = true;
    std::vector<SceneCheck> checks = runCheck(scenes(), adjusted);
    EXPECT_EQ(calls.load(), 2);
    EXPECT_EQ(checks[0].render.width(), 48);
    EXPECT_EQ(checks[0].render.height(), 54);
    EXPECT_EQ(checks[1].render.height(), 60);  // 40 across a 640 x 960 camera

    // A change of the picture itself fails against references made without it.
    update();
    CheckOptions dark = options_;
    dark.adjustScene = [](Scene& scene) { scene.lights.clear(); };
    for (const SceneCheck& check : runCheck(scenes(), dark))
        EXPECT_EQ(check.status, CheckStatus::Fail) << check.name;
}

TEST_F(Check, BadManifestAndFoldersAreErrorsNamingThem) {
    writeText(root_ / "refs" / "check.json", R"({"scenes": {"default": {"widht": 4}}})");
    try {
        runCheck(scenes(), options_);
        ADD_FAILURE() << "no error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("check.json: scenes.default.widht"),
                  std::string::npos)
            << e.what();
    }
    writeText(root_ / "refs" / "check.json", R"({"thresholds": {"fail": -1}})");
    EXPECT_THROW(runCheck(scenes(), options_), Error);
    CheckOptions nowhere = options_;
    nowhere.referenceDir = (root_ / "no-such-folder").string();
    EXPECT_THROW(runCheck(scenes(), nowhere), Error);
    EXPECT_THROW(collectScenes({(root_ / "nothing.json").string()}), Error);
    // Two scenes with one stem would share a reference.
    fs::create_directories(root_ / "other");
    fs::copy_file(root_ / "scenes" / "default.json", root_ / "other" / "default.json");
    EXPECT_THROW(collectScenes({(root_ / "scenes").string(), (root_ / "other").string()}),
                 Error);
}

// exceededText on measures made by hand: each kind of limit, at both levels, with the
// digits that tell a measure from its limit.
TEST(ExceededText, NamesEachLimitWithItsMeasureAndBound) {
    CompareThresholds t;
    t.fail = 0.004f;
    t.failPercent = 2.0f;
    t.hardFail = 0.2f;
    t.failRmse = 0.01f;
    t.warn = 0.002f;
    t.warnPercent = 1.0f;
    t.hardWarn = 0.1f;
    t.warnRmse = 0.005f;
    CompareResult r;
    r.rmse = 0.0123;
    r.maxError = 0.31;
    r.fractionOverFail = 0.031;
    r.fractionOverWarn = 0.05;
    EXPECT_EQ(
        exceededText(r, t, CompareVerdict::Fail),
        "failpercent: 3.1% of values over fail 0.004 > 2%; hardfail: max 0.31 > 0.2; "
        "failrmse: RMSE 0.0123 > 0.01");
    EXPECT_EQ(exceededText(r, t, CompareVerdict::Warn),
              "warnpercent: 5% of values over warn 0.002 > 1%; hardwarn: max 0.31 > 0.1; "
              "warnrmse: RMSE 0.0123 > 0.005");
    EXPECT_EQ(exceededText(r, t, CompareVerdict::Pass), "");

    // Within every limit: nothing to name. At a limit is within it.
    CompareResult within;
    within.rmse = double(t.failRmse);
    within.maxError = double(t.hardFail);
    within.fractionOverFail = 0.02;
    EXPECT_EQ(exceededText(within, t, CompareVerdict::Fail), "");

    // Just over: as many digits as tell them apart.
    CompareResult close;
    close.rmse = 0.0100001;
    EXPECT_EQ(exceededText(close, t, CompareVerdict::Fail),
              "failrmse: RMSE 0.0100001 > 0.01");
    // A non-finite difference (compareImages counts it as the largest double).
    CompareResult nonFinite;
    nonFinite.maxError = std::numeric_limits<double>::max();
    EXPECT_EQ(exceededText(nonFinite, t, CompareVerdict::Fail),
              "hardfail: max non-finite > 0.2");
}

// The verdict and the limits named agree, on images compared for real.
TEST(ExceededText, AgreesWithTheVerdict) {
    Image reference(10, 10, Color(0.5f));
    std::set<CompareVerdict> seen;
    for (int changed = 0; changed <= 100; changed += 5) {
        Image render = reference;
        for (int i = 0; i < changed; ++i)
            render.at(i % 10, i / 10).g += 0.01f * float(i % 7);
        for (float hardFail : {0.03f, CompareThresholds::kNone}) {
            CompareThresholds t;
            t.hardFail = hardFail;
            t.hardWarn = 0.02f;
            CompareResult r = compareImages(render, reference, t);
            bool fails = !exceededText(r, t, CompareVerdict::Fail).empty();
            bool warns = !exceededText(r, t, CompareVerdict::Warn).empty();
            EXPECT_EQ(r.verdict, fails   ? CompareVerdict::Fail
                                 : warns ? CompareVerdict::Warn
                                         : CompareVerdict::Pass)
                << changed << " changed, hardfail " << hardFail;
            seen.insert(r.verdict);
        }
    }
    EXPECT_EQ(seen.size(), 3u);  // pass, warn and fail all met
}

}  // namespace
}  // namespace illum
