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
    EXPECT_EQ(html.find("<script>"), std::string::npos);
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

// The report as a browser draws it: headless Chromium's screenshot, its pixels counted.
TEST(HtmlReport, BrowserShowsTheImagesAndHeatMapFailuresFirst) {
    std::string chromium = onPath("chromium");
    if (chromium.empty()) {
        GTEST_SKIP() << "chromium is not installed (scripts/setup.sh installs it): the "
                        "HTML report is not opened in a browser";
    }
    const Codes passColour = {60, 180, 170}, referenceColour = {40, 90, 200},
                renderColour = {120, 150, 140}, squareColour = {230, 30, 140};
    Image passing(100, 60, fromCodes(passColour));
    Image reference(120, 80, fromCodes(referenceColour));
    Image render(120, 80, fromCodes(renderColour));
    for (int y = 25; y < 55; ++y)
        for (int x = 40; x < 70; ++x) render.at(x, y) = fromCodes(squareColour);
    CompareThresholds thresholds;
    thresholds.fail = 0.3f;  // the scale's top: the square's 190/255
    SceneCheck failing = compared("failing & <odd>", reference, render, thresholds);
    ASSERT_EQ(failing.status, CheckStatus::Fail);
    // Given after the passing scene, drawn before it.
    std::string dir = freshDir("check-report-browser");
    writeHtmlReport(dir, {compared("passing", passing, passing), failing}, reportInfo());

    std::string profile = freshDir("check-report-browser-profile");
    std::string screenshot = dir + "/screenshot.png", log = dir + "/chromium.log";
    std::string command =
        "timeout --kill-after=10 120 " + shellQuoted(chromium) +
        " --headless --no-sandbox --disable-gpu --force-color-profile=srgb"
        " --force-device-scale-factor=1 --hide-scrollbars --window-size=1280,1600"
        " --user-data-dir=" +
        shellQuoted(profile) +
        " --no-first-run --no-default-browser-check --disable-extensions"
        " --disable-background-networking --disable-component-update --disable-sync"
        " --disable-default-apps --disable-breakpad --disable-dev-shm-usage"
        " --no-proxy-server --mute-audio --screenshot=" +
        shellQuoted(screenshot) + " " +
        shellQuoted("file://" + fs::absolute(dir).string() + "/index.html") + " > " +
        shellQuoted(log) + " 2>&1";
    auto start = std::chrono::steady_clock::now();
    int status = std::system(command.c_str());
    double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    fs::remove_all(profile);
    std::printf("chromium took %.2f s\n", seconds);
    RecordProperty("chromium_seconds", std::to_string(seconds));
    ASSERT_EQ(status, 0) << command << "\n" << readText(log);
    Image shot = readImage(screenshot);
    ASSERT_EQ(shot.width(), 1280);
    ASSERT_EQ(shot.height(), 1600);

    // The heat map: the flat difference 80/255 (in R) of the top 190/255, the square
    // the brightest; the passing scene's all black.
    double top = heatMapScaleTop(0.3, 190.0 / 255.0);
    Codes flatHeat = toCodes(heatMapColor((80.0 / 255.0) / top));
    ColourArea referenceArea = findColour(shot, referenceColour);
    expectAbout(referenceArea, 120 * 80, "reference");
    EXPECT_EQ(referenceArea.right - referenceArea.left + 1, 120);  // native size
    EXPECT_EQ(referenceArea.bottom - referenceArea.top + 1, 80);
    expectAbout(findColour(shot, renderColour), 120 * 80 - 30 * 30, "render");
    ColourArea square = findColour(shot, squareColour);
    expectAbout(square, 30 * 30, "square");
    EXPECT_EQ(square.right - square.left + 1, 30);
    expectAbout(findColour(shot, flatHeat), 120 * 80 - 30 * 30, "heat map");
    expectAbout(findColour(shot, {255, 255, 255}), 30 * 30, "heat map's square");
    expectAbout(findColour(shot, {0, 0, 0}), 100 * 60, "passing heat map");
    ColourArea passArea = findColour(shot, passColour);
    expectAbout(passArea, 2 * 100 * 60, "passing scene");
    EXPECT_LT(referenceArea.bottom, passArea.top) << "the failing scene is drawn first";
}

}  // namespace
}  // namespace illum
