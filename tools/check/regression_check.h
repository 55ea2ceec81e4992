#pragma once
// `illum check`: renders scenes and compares each with a stored reference image, with
// idiff's thresholds (engine/image/compare.h). References are `<dir>/<name>.exr` or
// `<dir>/<name>.png`, <name> the scene file's stem; an optional manifest,
// `<dir>/check.json`, sets thresholds and render widths for all scenes or per scene;
// CheckOptions' width or scale win over those widths. The project's own regression tests
// go through runCheck (tests/reference/).

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/image/compare.h"
#include "engine/image/image.h"
#include "engine/render/render.h"
#include "engine/scene/scene.h"

namespace illum {

enum class CheckStatus {
    Pass,
    Warn,
    Fail,
    SizeMismatch,      // the render and the reference differ in size
    MissingReference,  // neither <name>.exr nor <name>.png
    BadReference,      // the reference file could not be read
    BadScene,          // the scene could not be read or rendered
    Added,             // --update: a reference written where there was none
    Replaced,          // --update: a reference rewritten, the render having changed
    Unchanged,         // --update: the render equals the reference; file untouched
};

// "pass", "warn", "FAIL", "size mismatch", "missing reference", "bad reference",
// "bad scene", "added", "replaced", "unchanged".
std::string_view name(CheckStatus status);
// Fail and the four that could not be compared.
bool isFailure(CheckStatus status);

struct SceneCheck {
    std::string name;           // the scene file's stem
    std::string scenePath;      // as given
    std::string referencePath;  // the reference found, or the one --update writes
    CheckStatus status = CheckStatus::Fail;
    // Why, for every status but pass and unchanged; for FAIL and warn, exceededText.
    std::string message;
    CompareThresholds thresholds;  // as applied to this scene, after the manifest
    // What set the render's size: "--width 96", "--scale 0.25", "check.json's width 240"
    // or "the scene's camera".
    std::string sizeFrom;
    CompareResult comparison;  // when both images were there and the same size
    // Values as compared: as the reference's format stores them (8-bit sRGB codes / 255
    // for PNG, linear float for EXR). Empty when absent.
    Image render, reference;
    bool linear = false;         // the values are linear (EXR): shown sRGB-encoded
    double renderSeconds = 0.0;  // reading the scene and rendering it
};

struct CheckOptions {
    std::string referenceDir;
    // Built-in defaults < the manifest's "thresholds" < these, where `thresholdsSet`
    // says so (the command line) < the manifest's per-scene "thresholds".
    CompareThresholds thresholds;
    struct {
        bool fail = false, failPercent = false, hardFail = false, failRmse = false,
             warn = false, warnPercent = false, hardWarn = false;
    } thresholdsSet;
    // The render size, over check.json's per-scene width: `width` pixels across, or the
    // scene's own size times `scale`; at most one of them (checkImageSize).
    std::optional<int> width;
    std::optional<double> scale;
    // Applied to each scene as parsed, before the size above is set and it renders: the
    // command line's render overrides. Called from `jobs` threads at once.
    std::function<void(Scene&)> adjustScene;
    // How a scene renders (the command's renderScene: either path, as its settings say);
    // empty: the ray-cast path.
    std::function<RenderResult(const Scene&, const RenderOptions&)> render;
    bool update = false;
    std::string newReferenceExtension = ".png";  // for --update where there is none
    int jobs = 1;                                // scenes checked at once
    int threads = 0;  // in all, shared between the jobs; 0: every core
};

struct ImageSize {
    int width = 0, height = 0;
};

// The size a check renders a `camera`-sized image at: `width` across with the height
// keeping the camera's aspect, or each side times `scale`, or (neither given) the
// camera's. A computed side is rounded to the nearest integer, halves up, and is at
// least 1. check.json's width, --width and --scale all go through here.
ImageSize checkImageSize(ImageSize camera, std::optional<int> width,
                         std::optional<double> scale);

// Why a comparison failed (`level` Fail) or warned (Warn), each limit of that level it
// went over named as its flag is: "failpercent: 3.1% of values over fail 0.004 > 2%",
// "hardfail: max 0.31 > 0.2", "failrmse: RMSE 0.0123 > 0.01", joined by "; ". Each pair
// is printed with enough digits to differ. Empty when no limit of `level` is exceeded.
std::string exceededText(const CompareResult& result, const CompareThresholds& thresholds,
                         CompareVerdict level);

// The scene files named: a file as given, a folder's *.json sorted by name. Throws
// Error for a path that does not exist or two scenes with the same stem.
std::vector<std::string> collectScenes(const std::vector<std::string>& paths);

// Checks (or with `update`, updates) every scene; one scene's failure never stops the
// others. Results are in the order of `scenePaths`. Throws Error only for a bad
// manifest, reference folder, width or scale (both given, or out of range). A scene
// whose size would pass the image limits (engine/scene/settings.h) is a bad scene.
std::vector<SceneCheck> runCheck(const std::vector<std::string>& scenePaths,
                                 const CheckOptions& options);

struct CheckReportInfo {
    std::string title = "illum check";
    std::string referenceDir;
    std::string isa;  // the instruction set the renders used
    double seconds = 0.0;
};

// `dir`/index.html: for each scene (failures first) the reference, the render and a
// heat map of the largest channel difference per pixel with its legend, and the
// numbers; the images beside it as PNG. Self-contained: opens in any browser offline.
void writeHtmlReport(const std::string& dir, const std::vector<SceneCheck>& checks,
                     const CheckReportInfo& info);

// JUnit XML: one testsuite "illum check", one testcase per scene; a failure element
// for failing statuses, skipped for none, system-out with the numbers.
void writeJunitReport(const std::string& path, const std::vector<SceneCheck>& checks,
                      const CheckReportInfo& info);

}  // namespace illum
