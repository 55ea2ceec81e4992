#include "tools/check/check_report.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "engine/core/error.h"
#include "engine/image/compare.h"
#include "engine/image/image_io.h"
#include "engine/image/srgb.h"
#include "tests/test_support.h"
#include "tools/check/regression_check.h"

namespace illum {
namespace {

namespace fs = std::filesystem;

using Codes = std::array<int, 3>;

Color fromCodes(const Codes& codes) {
    return Color(float(codes[0]), float(codes[1]), float(codes[2])) / 255.0f;
}

Codes toCodes(const Color& encoded) {
    return {int(std::lround(encoded.r * 255.0f)), int(std::lround(encoded.g * 255.0f)),
            int(std::lround(encoded.b * 255.0f))};
}

// CIE L* of an sRGB-encoded colour.
double lightness(const Color& encoded) {
    double y = 0.2126 * srgbToLinear(encoded.r) + 0.7152 * srgbToLinear(encoded.g) +
               0.0722 * srgbToLinear(encoded.b);
    return y > 216.0 / 24389.0 ? 116.0 * std::cbrt(y) - 16.0 : y * 24389.0 / 27.0;
}

// A scene checked as runCheck would: the verdict of compareImages at `thresholds`
// (PNG values: 8-bit codes / 255).
SceneCheck compared(const std::string& name, const Image& reference, const Image& render,
                    const CompareThresholds& thresholds = {}) {
    SceneCheck check;
    check.name = name;
    check.scenePath = "scenes/" + name + ".json";
    check.referencePath = "refs/" + name + ".png";
    check.thresholds = thresholds;
    check.reference = reference;
    check.render = render;
    check.comparison = compareImages(render, reference, thresholds);
    check.status = check.comparison.verdict == CompareVerdict::Fail   ? CheckStatus::Fail
                   : check.comparison.verdict == CompareVerdict::Warn ? CheckStatus::Warn
                                                                      : CheckStatus::Pass;
    check.message = exceededText(check.comparison, thresholds, check.comparison.verdict);
    check.renderSeconds = 0.25;
    return check;
}

SceneCheck uncompared(const std::string& name, CheckStatus status, Image render,
                      Image reference, const std::string& message) {
    SceneCheck check;
    check.name = name;
    check.scenePath = "scenes/" + name + ".json";
    check.referencePath = "refs/" + name + ".png";
    check.status = status;
    check.message = message;
    check.render = std::move(render);
    check.reference = std::move(reference);
    check.comparison.sameSize = false;
    return check;
}

CheckReportInfo reportInfo() {
    CheckReportInfo info;
    info.referenceDir = "refs";
    info.isa = "AVX2";
    info.seconds = 1.5;
    return info;
}

// A report folder under the test output, emptied.
std::string freshDir(const std::string& name) {
    std::string dir = testing::outputPath(name);
    fs::remove_all(dir);
    return dir;
}

std::string readText(const std::string& path) {
    std::ifstream file(path, std::ios::binary);
    std::stringstream text;
    text << file.rdbuf();
    return text.str();
}

// The src of every <img> in `html`, in order.
std::vector<std::string> imageSources(const std::string& html) {
    std::vector<std::string> sources;
    std::regex source("<img src=\"([^\"]*)\"");
    for (auto it = std::sregex_iterator(html.begin(), html.end(), source);
         it != std::sregex_iterator(); ++it) {
        sources.push_back((*it)[1]);
    }
    return sources;
}

// The report's file whose name ends with `suffix` (one only).
std::string reportFile(const std::string& dir, const std::string& suffix) {
    std::vector<std::string> found;
    for (const auto& entry : fs::directory_iterator(dir)) {
        std::string name = entry.path().filename().string();
        if (name.size() >= suffix.size() &&
            name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0)
            found.push_back(entry.path().string());
    }
    EXPECT_EQ(found.size(), 1u) << suffix;
    return found.empty() ? std::string() : found[0];
}

std::string shellQuoted(const std::string& text) {
    std::string quoted = "'";
    for (char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return quoted + "'";
}

// The full path of `program` on PATH, or empty.
std::string onPath(const std::string& program) {
    const char* path = std::getenv("PATH");
    std::stringstream folders(path ? path : "");
    std::string folder;
    while (std::getline(folders, folder, ':')) {
        fs::path candidate = fs::path(folder.empty() ? "." : folder) / program;
        std::error_code error;
        if (fs::is_regular_file(candidate, error) &&
            (fs::status(candidate, error).permissions() & fs::perms::owner_exec) !=
                fs::perms::none)
            return candidate.string();
    }
    return {};
}

TEST(HeatMapColors, RunFromBlackToWhiteWithLightnessRisingEvenly) {
    EXPECT_EQ(toCodes(heatMapColor(0.0)), (Codes{0, 0, 0}));
    EXPECT_EQ(toCodes(heatMapColor(1.0)), (Codes{255, 255, 255}));
    EXPECT_EQ(toCodes(heatMapColor(-1.0)), (Codes{0, 0, 0}));
    EXPECT_EQ(toCodes(heatMapColor(7.0)), (Codes{255, 255, 255}));
    EXPECT_EQ(toCodes(heatMapColor(std::nan(""))), (Codes{255, 255, 255}));
    double previous = -1.0;
    for (int i = 0; i <= 1000; ++i) {
        double t = i / 1000.0, l = lightness(heatMapColor(t));
        EXPECT_GE(l, previous - 1e-6) << "at " << t;
        EXPECT_NEAR(l, 100.0 * t, 3.0) << "at " << t;
        previous = l;
    }
    // Through the stops' hues: purple, then magenta, orange, yellow.
    Codes purple = toCodes(heatMapColor(0.175));
    EXPECT_GT(purple[2], purple[0]);
    Codes orange = toCodes(heatMapColor(0.568));
    EXPECT_GT(orange[0], orange[1]);
    EXPECT_GT(orange[1], orange[2]);
}

TEST(HeatMapColors, ScaleTopIsTwiceFailOrTheLargestError) {
    EXPECT_DOUBLE_EQ(heatMapScaleTop(0.004, 0.001), 0.008);
    EXPECT_DOUBLE_EQ(heatMapScaleTop(0.004, 0.5), 0.5);
    EXPECT_DOUBLE_EQ(heatMapScaleTop(CompareThresholds::kNone, 0.25), 0.25);
    EXPECT_DOUBLE_EQ(heatMapScaleTop(0.01, HUGE_VAL), 0.02);
    EXPECT_DOUBLE_EQ(heatMapScaleTop(0.0, 0.0), 1.0);
}

TEST(HtmlReport, ImagesKeepEveryEightBitCodeAndShowLinearValuesEncoded) {
    std::string dir = freshDir("check-report-codes");
    Image codes(256, 2);
    for (int x = 0; x < 256; ++x) {
        codes.at(x, 0) = Color(float(x) / 255.0f, float(255 - x) / 255.0f, 0.5f);
        codes.at(x, 1) = Color(float((x * 7) % 256) / 255.0f);
    }
    SceneCheck check = compared("codes", codes, codes);
    writeHtmlReport(dir, {check}, reportInfo());
    Image stored = readImage(reportFile(dir, "-reference.png"));
    ASSERT_EQ(stored.width(), 256);
    ASSERT_EQ(stored.height(), 2);
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 256; ++x)
            ASSERT_EQ(toCodes(stored.at(x, y)), toCodes(codes.at(x, y)))
                << x << ", " << y;

    std::string linearDir = freshDir("check-report-linear");
    Image linear(4, 1, Color(0.5f, 0.0f, 3.0f));  // shown encoded, clipped
    SceneCheck exr = compared("linear", linear, linear);
    exr.linear = true;
    writeHtmlReport(linearDir, {exr}, reportInfo());
    Image shown = readImage(reportFile(linearDir, "-render.png"));
    EXPECT_EQ(toCodes(shown.at(0, 0)), (Codes{188, 0, 255}));
    EXPECT_NE(readText(linearDir + "/index.html").find("clipped"), std::string::npos);
}

TEST(HtmlReport, HeatMapAndLegendAreTheColourMap) {
    std::string dir = freshDir("check-report-heat");
    Image reference(8, 4, Color(0.2f)), render = reference;
    render.at(1, 1) = Color(0.2f, 0.6f, 0.2f);           // the largest difference: 0.4
    render.at(2, 1) = Color(0.3f, 0.2f, 0.2f);           // 0.1
    render.at(3, 3) = Color(0.2f, std::nanf(""), 0.2f);  // drawn as the top
    CompareThresholds thresholds;
    thresholds.fail = 0.05f;  // top: max(0.1, 0.4)
    writeHtmlReport(dir, {compared("heat", reference, render, thresholds)}, reportInfo());
    Image heat = readImage(reportFile(dir, "-difference.png"));
    EXPECT_EQ(toCodes(heat.at(1, 1)), (Codes{255, 255, 255}));
    EXPECT_EQ(toCodes(heat.at(2, 1)), toCodes(heatMapColor(0.1 / 0.4)));
    EXPECT_EQ(toCodes(heat.at(0, 0)), (Codes{0, 0, 0}));
    EXPECT_EQ(toCodes(heat.at(3, 3)), (Codes{255, 255, 255}));
    Image legend = readImage(dir + "/heat-map-scale.png");
    ASSERT_EQ(legend.width(), 256);
    for (int x = 0; x < 256; ++x)
        EXPECT_EQ(toCodes(legend.at(x, 0)), toCodes(heatMapColor((x + 0.5) / 256.0)));
    std::string html = readText(dir + "/index.html");
    EXPECT_NE(html.find("fail 0.05"), std::string::npos);
    EXPECT_NE(html.find(">0.4<"), std::string::npos);  // the scale's top
}

TEST(HtmlReport, UncomparedStatusesShowWhatExistsWithTheirMessages) {
    std::string dir = freshDir("check-report-uncompared");
    std::vector<SceneCheck> checks = {
        uncompared("no reference", CheckStatus::MissingReference,
                   Image(6, 4, Color(0.5f)), Image(),
                   "neither refs/no reference.exr nor .png"),
        uncompared("unreadable", CheckStatus::BadReference, Image(6, 4), Image(),
                   "refs/unreadable.png: not a PNG"),
        uncompared("broken", CheckStatus::BadScene, Image(), Image(),
                   "broken.json: camera: missing"),
        uncompared("resized", CheckStatus::SizeMismatch, Image(6, 4), Image(3, 2),
                   "render 6 x 4, reference 3 x 2"),
        uncompared("new", CheckStatus::Added, Image(2, 2), Image(), "reference written"),
    };
    writeHtmlReport(dir, checks, reportInfo());
    std::string html = readText(dir + "/index.html");
    for (const SceneCheck& check : checks)
        EXPECT_NE(html.find(check.message), std::string::npos) << check.name;
    std::vector<std::string> sources = imageSources(html);
    EXPECT_EQ(sources.size(), 1u + 1 + 0 + 2 + 1);  // no heat map, so no legend
    for (const std::string& source : sources)
        EXPECT_TRUE(fs::exists(dir + "/" + source)) << source;
    EXPECT_EQ(std::count(sources.begin(), sources.end(), "heat-map-scale.png"), 0);
    writeJunitReport(dir + "/junit.xml", checks, reportInfo());
}

// The limit that tripped, as the command's line names it, in both reports.
TEST(CheckReports, NameTheLimitThatTripped) {
#ifndef ILLUM_PYTHON3
    GTEST_SKIP() << "CMake found no python3 to read the XML back with";
#else
    std::string dir = freshDir("check-report-limits");
    Image grey(4, 4, Color(0.5f)), dark(4, 4, Color(0.25f));
    CompareThresholds hard;  // every value 0.25 off: over hardfail 0.2 alone
    hard.failPercent = 100.0f;
    hard.failRmse = CompareThresholds::kNone;
    hard.hardFail = 0.2f;
    SceneCheck failing = compared("hard", grey, dark, hard);
    ASSERT_EQ(failing.message, "hardfail: max 0.25 > 0.2");
    CompareThresholds rmse;  // RMSE 0.25 over 0.1
    rmse.failPercent = 100.0f;
    rmse.failRmse = 0.1f;
    SceneCheck overRmse = compared("rmse", grey, dark, rmse);
    ASSERT_EQ(overRmse.message, "failrmse: RMSE 0.25 > 0.1");
    std::vector<SceneCheck> checks = {failing, overRmse};
    writeHtmlReport(dir, checks, reportInfo());
    std::string html = readText(dir + "/index.html");
    for (const SceneCheck& check : checks) {
        std::string shown = std::regex_replace(check.message, std::regex(">"), "&gt;");
        EXPECT_NE(html.find("<p class=\"message\">" + shown + "</p>"), std::string::npos)
            << shown;
    }
    std::string xml = dir + "/junit.xml", out = dir + "/parsed.txt";
    writeJunitReport(xml, checks, reportInfo());
    std::string command = shellQuoted(ILLUM_PYTHON3) + " " +
                          shellQuoted(testing::sourcePath("tests/tools/junit_check.py")) +
                          " " + shellQuoted(xml) + " > " + shellQuoted(out) + " 2>&1";
    ASSERT_EQ(std::system(command.c_str()), 0) << readText(out);
    std::string parsed = readText(out);
    EXPECT_NE(
        parsed.find("result=failure type=\"FAIL\" message=\"hardfail: max 0.25 > 0.2\""),
        std::string::npos)
        << parsed;
    EXPECT_NE(
        parsed.find("result=failure type=\"FAIL\" message=\"failrmse: RMSE 0.25 > 0.1\""),
        std::string::npos)
        << parsed;
#endif
}

TEST(HtmlReport, NamesAreEscapedAndFilesSafe) {
    std::string dir = freshDir("check-report-names");
    Image image(2, 2, Color(0.5f));
    SceneCheck check = compared("a & <b> \"c\"/..\x01", image, image);
    check.message = "<script>alert(1)</script>";
    check.status = CheckStatus::Warn;
    writeHtmlReport(dir, {check}, reportInfo());
    std::string html = readText(dir + "/index.html");
    EXPECT_NE(html.find("a &amp; &lt;b&gt; &quot;c&quot;/..\xEF\xBF\xBD"),
              std::string::npos);
    EXPECT_EQ(html.find("<b>"), std::string::npos);
    EXPECT_EQ(html.find("<script>alert"), std::string::npos);
    EXPECT_NE(html.find("&lt;script&gt;alert(1)&lt;/script&gt;"), std::string::npos);
    // The report's own script, once, and nothing it loads.
    EXPECT_EQ(std::regex_search(html, std::regex("<script[^>]*src")), false);
    size_t first = html.find("<script>");
    EXPECT_NE(first, std::string::npos);
    EXPECT_EQ(html.find("<script>", first + 1), std::string::npos);
    EXPECT_EQ(html.find('\x01'), std::string::npos);
    for (const std::string& source : imageSources(html)) {
        EXPECT_TRUE(std::regex_match(source, std::regex("[A-Za-z0-9._-]+"))) << source;
        EXPECT_TRUE(fs::exists(dir + "/" + source)) << source;
    }
}

TEST(HtmlReport, RewritingAReportDropsTheStaleImages) {
    std::string dir = freshDir("check-report-rewrite");
    Image grey(4, 4, Color(0.5f)), dark(4, 4, Color(0.25f));
    writeHtmlReport(dir, {compared("first", grey, grey), compared("second", grey, dark)},
                    reportInfo());
    size_t firstImages = imageSources(readText(dir + "/index.html")).size();
    EXPECT_EQ(firstImages, 2u * 3 + 2);
    Image light(4, 4, Color(0.75f));
    writeHtmlReport(dir, {compared("second", light, light)}, reportInfo());
    std::vector<std::string> sources = imageSources(readText(dir + "/index.html"));
    ASSERT_EQ(sources.size(), 3u + 1);
    for (const std::string& source : sources) ASSERT_TRUE(fs::exists(dir + "/" + source));
    Image render = readImage(dir + "/" + sources[1]);
    EXPECT_EQ(toCodes(render.at(0, 0)), toCodes(Color(0.75f)));
    size_t pngs = 0;
    for (const auto& entry : fs::directory_iterator(dir))
        pngs += entry.path().extension() == ".png";
    EXPECT_EQ(pngs, 4u);  // the first report's other scene is gone
}

TEST(CheckReports, UnwritablePlacesThrowNamingThePath) {
    std::string dir = freshDir("check-report-blocked");
    fs::create_directories(dir);
    std::ofstream(dir + "/file") << "not a folder";
    std::string underFile = dir + "/file/report";
    try {
        writeHtmlReport(underFile, {}, reportInfo());
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find(underFile), std::string::npos) << e.what();
    }
    try {
        writeJunitReport(dir, {}, reportInfo());  // a folder
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find(dir), std::string::npos) << e.what();
    }
    std::vector<std::string> left;
    for (const auto& entry : fs::directory_iterator(dir))
        left.push_back(entry.path().filename().string());
    EXPECT_EQ(left, std::vector<std::string>{"file"});  // no temporary left behind
}

TEST(JunitReport, ParsesBackWithItsCountsAndNames) {
#ifndef ILLUM_PYTHON3
    GTEST_SKIP() << "CMake found no python3 to read the XML back with";
#else
    std::string dir = freshDir("check-report-junit");
    Image grey(4, 4, Color(0.5f)), dark(4, 4, Color(0.25f));
    CompareThresholds lenient;
    lenient.fail = 0.5f;
    lenient.failRmse = CompareThresholds::kNone;
    std::vector<SceneCheck> checks = {
        compared("same", grey, grey),
        compared("a & <b>\x01\"q\"", grey, dark),
        compared("close", grey, dark, lenient),
        uncompared("lost", CheckStatus::MissingReference, grey, Image(), "no refs/lost"),
        uncompared("big", CheckStatus::SizeMismatch, grey, Image(2, 2),
                   "4 x 4 against 2 x 2"),
        uncompared("kept", CheckStatus::Unchanged, grey, grey, ""),
    };
    checks[1].message = "over <fail>\x1f & more";
    std::string xml = dir + "/reports/junit.xml";
    writeJunitReport(xml, checks, reportInfo());
    std::string out = dir + "/parsed.txt";
    std::string command = shellQuoted(ILLUM_PYTHON3) + " " +
                          shellQuoted(testing::sourcePath("tests/tools/junit_check.py")) +
                          " " + shellQuoted(xml) + " > " + shellQuoted(out) + " 2>&1";
    int status = std::system(command.c_str());
    ASSERT_EQ(status, 0) << readText(out);
    EXPECT_EQ(readText(out),
              "suites 1 tests=6 failures=2 errors=1 skipped=0\n"
              "suite name=\"illum check\" tests=6 failures=2 errors=1 skipped=0 "
              "time=1.500\n"
              "case classname=\"illum.check\" name=\"same\" time=0.250 result=pass "
              "out=\"status: pass\"\n"
              "case classname=\"illum.check\" name=\"a & <b>\\ufffd\\\"q\\\"\" "
              "time=0.250 result=failure type=\"FAIL\" message=\"over <fail>\\ufffd & "
              "more\" out=\"status: FAIL\"\n"
              "case classname=\"illum.check\" name=\"close\" time=0.250 result=pass "
              "out=\"warn: warnpercent: 100% of values over warn 0.004 > 0%\"\n"
              "case classname=\"illum.check\" name=\"lost\" time=0.000 result=error "
              "type=\"missing reference\" message=\"no refs/lost\" "
              "out=\"status: missing reference\"\n"
              "case classname=\"illum.check\" name=\"big\" time=0.000 result=failure "
              "type=\"size mismatch\" message=\"4 x 4 against 2 x 2\" "
              "out=\"status: size mismatch\"\n"
              "case classname=\"illum.check\" name=\"kept\" time=0.000 result=pass "
              "out=\"status: unchanged\"\n");
    std::vector<std::string> left;
    for (const auto& entry : fs::directory_iterator(dir + "/reports"))
        left.push_back(entry.path().filename().string());
    EXPECT_EQ(left, std::vector<std::string>{"junit.xml"});
#endif
}

// Pixels of `image` (8-bit codes / 255) within `tolerance` codes of `codes` in every
// channel: how many, the first row and the bounding box.
struct ColourArea {
    long count = 0;
    int top = -1, left = 1 << 30, right = -1, bottom = -1;
};

ColourArea findColour(const Image& image, const Codes& codes, int tolerance = 2) {
    ColourArea area;
    for (int y = 0; y < image.height(); ++y) {
        for (int x = 0; x < image.width(); ++x) {
            Codes c = toCodes(image.at(x, y));
            bool near = true;
            for (int i = 0; i < 3; ++i)
                near = near && std::abs(c[size_t(i)] - codes[size_t(i)]) <= tolerance;
            if (!near) continue;
            ++area.count;
            if (area.top < 0) area.top = y;
            area.bottom = y;
            area.left = std::min(area.left, x);
            area.right = std::max(area.right, x);
        }
    }
    return area;
}

void expectAbout(const ColourArea& area, long expected, const std::string& what) {
    EXPECT_GE(area.count, expected * 98 / 100) << what;
    EXPECT_LE(area.count, expected * 105 / 100 + 150) << what;
}

// Headless Chromium on `page`: `mode` is "--screenshot=FILE" or "--dump-dom" (the DOM
// after the page's scripts ran, into `out`). The exit status; the log in `log`.
int runChromium(const std::string& chromium, const std::string& page,
                const std::string& mode, const std::string& out, const std::string& log) {
    // A profile of this test's own: ctest runs the browser tests side by side, and two
    // Chromiums refuse to share one (its SingletonLock).
    std::string profile =
        freshDir(std::string("check-report-browser-profile-") +
                 ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::string command =
        "timeout --kill-after=10 120 " + shellQuoted(chromium) +
        " --headless --no-sandbox --disable-gpu --force-color-profile=srgb"
        " --force-device-scale-factor=1 --hide-scrollbars --window-size=1280,1600"
        " --user-data-dir=" +
        shellQuoted(profile) +
        " --no-first-run --no-default-browser-check --disable-extensions"
        " --disable-background-networking --disable-component-update --disable-sync"
        " --disable-default-apps --disable-breakpad --disable-dev-shm-usage"
        " --no-proxy-server --mute-audio " +
        mode + " " + shellQuoted("file://" + fs::absolute(page).string()) + " > " +
        shellQuoted(out) + " 2> " + shellQuoted(log);
    auto start = std::chrono::steady_clock::now();
    int status = std::system(command.c_str());
    double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    fs::remove_all(profile);
    std::printf("chromium took %.2f s\n", seconds);
    return status;
}

// The report as a browser draws it: headless Chromium's screenshot, its pixels counted.
// A failing scene of 1920 x 1080 images still shows reference, render and heat map side
// by side, each scaled to a third of the page, the heat map in the right third.
TEST(HtmlReport, BrowserShowsTheThreeImagesSideBySideFailuresFirst) {
    std::string chromium = onPath("chromium");
    if (chromium.empty()) {
        GTEST_SKIP() << "chromium is not installed (scripts/setup.sh installs it): the "
                        "HTML report is not opened in a browser";
    }
    const Codes passColour = {60, 180, 170}, referenceColour = {40, 90, 200},
                renderColour = {120, 150, 140}, squareColour = {230, 30, 140};
    Image passing(100, 60, fromCodes(passColour));
    Image reference(1920, 1080, fromCodes(referenceColour));
    Image render(1920, 1080, fromCodes(renderColour));
    for (int y = 300; y < 780; ++y)
        for (int x = 640; x < 1280; ++x) render.at(x, y) = fromCodes(squareColour);
    CompareThresholds thresholds;
    thresholds.fail = 0.3f;  // the scale's top: the square's 190/255
    SceneCheck failing = compared("failing & <odd>", reference, render, thresholds);
    ASSERT_EQ(failing.status, CheckStatus::Fail);
    // Given after the passing scene, drawn before it.
    std::string dir = freshDir("check-report-browser");
    writeHtmlReport(dir, {compared("passing", passing, passing), failing}, reportInfo());

    std::string screenshot = dir + "/screenshot.png", log = dir + "/chromium.log";
    int status = runChromium(chromium, dir + "/index.html", "--screenshot=" + screenshot,
                             "/dev/null", log);
    ASSERT_EQ(status, 0) << readText(log);
    Image shot = readImage(screenshot);
    ASSERT_EQ(shot.width(), 1280);
    ASSERT_EQ(shot.height(), 1600);

    // The heat map: the flat difference 80/255 (in R) of the top 190/255, the square
    // the brightest; the passing scene's all black.
    double top = heatMapScaleTop(0.3, 190.0 / 255.0);
    Codes flatHeat = toCodes(heatMapColor((80.0 / 255.0) / top));
    ColourArea ref = findColour(shot, referenceColour);
    ColourArea ren = findColour(shot, renderColour);
    ColourArea heat = findColour(shot, flatHeat);
    ColourArea square = findColour(shot, squareColour);
    ColourArea white = findColour(shot, {255, 255, 255});
    int panel = ref.right - ref.left + 1;
    // Three panels of one width across the page, scaled down from 1920, in order.
    EXPECT_GT(panel, 1280 / 4);
    EXPECT_LT(panel, 1280 / 3);
    for (const ColourArea* area : {&ren, &heat}) {
        EXPECT_NEAR(area->right - area->left + 1, panel, 2);
        EXPECT_NEAR(area->top, ref.top, 1);
    }
    EXPECT_LT(ref.right, ren.left);
    EXPECT_LT(ren.right, heat.left);
    EXPECT_LT(heat.right, 1280);
    EXPECT_GT((heat.left + heat.right) / 2, 2 * 1280 / 3);  // the right third
    EXPECT_LT((ref.left + ref.right) / 2, 1280 / 3);
    // Each keeps its aspect: 1080 / 1920 of its width high.
    EXPECT_NEAR(ref.bottom - ref.top + 1, panel * 1080.0 / 1920.0, 2);
    // Colours and areas as drawn: the square a third of the width, a quarter of the area
    // of its panel less the square's ninth... counted against the scaled panel.
    double scale = panel / 1920.0;
    long panelArea = long(std::lround(1920 * scale) * std::lround(1080 * scale));
    long squareArea = long(std::lround(640 * scale) * std::lround(480 * scale));
    expectAbout(ref, panelArea, "reference");
    expectAbout(ren, panelArea - squareArea, "render");
    expectAbout(square, squareArea, "square");
    expectAbout(heat, panelArea - squareArea, "heat map");
    expectAbout(white, squareArea, "heat map's square");
    EXPECT_GT(white.left, heat.left);
    EXPECT_LT(white.right, heat.right);
    EXPECT_GT(square.left, ren.left);
    EXPECT_LT(square.right, ren.right);
    // The passing scene below: 100 x 60 scaled up to the same panel width.
    ColourArea passArea = findColour(shot, passColour);
    EXPECT_LT(ref.bottom, passArea.top) << "the failing scene is drawn first";
    EXPECT_NEAR(passArea.right - passArea.left + 1, 2 * panel + 12, 3);  // two panels
}

// A click on the reference shows the render in its place, caption too; a second click
// the reference again; the heat map does not flip. A copy of the report whose last
// script clicks, read back as Chromium's DOM after it ran.
TEST(HtmlReport, ClickFlipsBetweenReferenceAndRenderInPlace) {
    std::string chromium = onPath("chromium");
    if (chromium.empty()) {
        GTEST_SKIP() << "chromium is not installed (scripts/setup.sh installs it): the "
                        "HTML report is not opened in a browser";
    }
    std::string dir = freshDir("check-report-flip");
    Image grey(8, 6, Color(0.5f)), dark(8, 6, Color(0.25f));
    writeHtmlReport(dir,
                    {compared("flip", grey, dark),
                     uncompared("resized", CheckStatus::SizeMismatch, Image(6, 4),
                                Image(3, 2), "render 6 x 4, reference 3 x 2")},
                    reportInfo());
    std::string html = readText(dir + "/index.html");
    // Only the same-sized pair flips.
    std::regex flips("class=\"flips\"");
    EXPECT_EQ(std::distance(std::sregex_iterator(html.begin(), html.end(), flips),
                            std::sregex_iterator()),
              2);
    auto page = [&](const std::string& name, const std::string& clicks) {
        std::string copy = html;
        size_t end = copy.rfind("</body>");
        copy.insert(end, "<script>var shown = document.querySelectorAll('img.flips');" +
                             clicks + "</script>\n");
        std::ofstream(dir + "/" + name) << copy;
        std::string dom = dir + "/" + name + ".dom", log = dir + "/" + name + ".log";
        EXPECT_EQ(runChromium(chromium, dir + "/" + name, "--dump-dom", dom, log), 0)
            << readText(log);
        return readText(dom);
    };
    std::string once = page("once.html", "shown[0].click();");
    std::string twice = page("twice.html", "shown[0].click(); shown[0].click();");
    std::string renderClicked = page("render.html", "shown[1].click();");
    // The figure of the first flipping image: its src and caption.
    auto firstFlip = [](const std::string& dom) {
        std::smatch m;
        std::regex figure(
            "<figure( class=\"[^\"]*\")?><img src=\"([^\"]*)\"[^>]*class=\"flips\"[^>]*>"
            "<figcaption>([^<]*)</figcaption>");
        EXPECT_TRUE(std::regex_search(dom, m, figure)) << dom;
        return std::array<std::string, 3>{m[1], m[2], m[3]};
    };
    auto before = firstFlip(html);
    EXPECT_EQ(before[1], "001-flip-reference.png");
    EXPECT_EQ(before[2], "reference, 8 x 6 (click: render)");
    auto after = firstFlip(once);
    EXPECT_EQ(after[0], " class=\"flipped\"");
    EXPECT_EQ(after[1], "001-flip-render.png");
    EXPECT_EQ(after[2],
              "render, 8 x 6, shown in place of the reference (click: reference)");
    auto back = firstFlip(twice);
    EXPECT_EQ(back[0].find("flipped"), std::string::npos);
    EXPECT_EQ(back[1], "001-flip-reference.png");
    EXPECT_EQ(back[2], before[2]);
    // The render flips to the reference; the reference stays.
    EXPECT_NE(renderClicked.find("<img src=\"001-flip-reference.png\" width=\"8\" "
                                 "height=\"6\" alt=\"render\""),
              std::string::npos)
        << renderClicked;
    EXPECT_EQ(firstFlip(renderClicked)[1], "001-flip-reference.png");
    // The heat map is where it was, in every one.
    for (const std::string* dom : {&once, &twice, &renderClicked})
        EXPECT_NE(dom->find("<img src=\"001-flip-difference.png\""), std::string::npos);
}

}  // namespace
}  // namespace illum
