// `illum check`: regression renders of scene files against a folder of references
// (tools/check/regression_check.h), with idiff's thresholds, an HTML report and JUnit
// XML.

#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "apps/illum/commands.h"
#include "engine/core/isa.h"
#include "engine/image/image_io.h"
#include "engine/scene/settings.h"

namespace illum {
namespace {

// One line per scene: status, name, then the numbers and the limits exceeded, or the
// reason.
void printCheck(const SceneCheck& check, size_t nameWidth) {
    std::string status(name(check.status));
    std::printf("%-17s %-*s", status.c_str(), int(nameWidth), check.name.c_str());
    bool compared =
        check.status == CheckStatus::Pass || check.status == CheckStatus::Warn ||
        check.status == CheckStatus::Fail || check.status == CheckStatus::Unchanged;
    if (compared) {
        const CompareResult& c = check.comparison;
        std::printf("  RMSE %.5f  PSNR %6.2f dB  max %.4f  over fail %.3f%%  (%.2f s)",
                    c.rmse, c.psnr, c.maxError, 100.0 * c.fractionOverFail,
                    check.renderSeconds);
    }
    // FAIL and warn name the limits they went over after the numbers; the rest say why.
    bool overLimits =
        check.status == CheckStatus::Fail || check.status == CheckStatus::Warn;
    if (!check.message.empty())
        std::printf(overLimits ? "  (%s)" : "  %s", check.message.c_str());
    std::printf("\n");
}

}  // namespace

CLI::App* addCheckCommand(CLI::App& app, CheckCommand& command) {
    CLI::App* check = app.add_subcommand(
        "check",
        "Render scenes and compare each with its reference (<references>/<name>.exr or "
        ".png), with idiff's thresholds; exit 0 only if none fails. A folder means its "
        "*.json. <references>/check.json may set thresholds and widths per scene; "
        "--width and "
        "--scale win over its widths.");
    check->add_option("scenes", command.scenes, "Scene files or folders of them")
        ->required();
    check
        ->add_option("--references", command.options.referenceDir,
                     "Folder of reference images")
        ->required();
    check->add_flag("--update", command.options.update,
                    "Write references that are missing or differ, and list them");
    check
        ->add_option("--reference-format", command.referenceFormat,
                     "Format of references --update adds (png: 8-bit sRGB, exr: "
                     "linear float)")
        ->check(CLI::IsMember({"png", "exr"}));
    check->add_option("--report", command.reportDir,
                      "Write an HTML report (index.html and its images) to this folder");
    check->add_option("--junit", command.junitPath, "Write JUnit XML to this file");
    CompareThresholds& t = command.options.thresholds;
    auto& set = command.options.thresholdsSet;
    auto threshold = [&](const char* flag, float& value, bool& given, const char* help,
                         bool percent) {
        check
            ->add_option_function<float>(
                flag,
                [&value, &given](float v) {
                    value = v;
                    given = true;
                },
                help)
            ->check(CLI::Validator(
                [percent](std::string& text) -> std::string {
                    char* end = nullptr;
                    double v = std::strtod(text.c_str(), &end);
                    bool ok = end != text.c_str() && *end == '\0' && v >= 0.0 &&
                              (percent ? v <= 100.0 : std::isfinite(v));
                    if (ok) return "";
                    return std::string(percent ? "expected a percentage in [0, 100]"
                                               : "expected a finite number >= 0") +
                           ", got " + text;
                },
                percent ? "PERCENT" : "NUMBER>=0"));
    };
    threshold("--fail", t.fail, set.fail,
              "A value differing by more counts against --failpercent (default 0.004)",
              false);
    threshold("--failpercent", t.failPercent, set.failPercent,
              "Fail if more than this percent of channel values exceed --fail "
              "(default 2)",
              true);
    threshold("--hardfail", t.hardFail, set.hardFail,
              "Fail if any value differs by more (default: no limit)", false);
    threshold("--failrmse", t.failRmse, set.failRmse,
              "Fail if the RMSE exceeds this (default 0.01)", false);
    threshold("--warn", t.warn, set.warn,
              "A value differing by more counts against --warnpercent (default 0.004)",
              false);
    threshold("--warnpercent", t.warnPercent, set.warnPercent,
              "Warn if more than this percent of values exceed --warn (default 0)", true);
    threshold("--hardwarn", t.hardWarn, set.hardWarn,
              "Warn if any value differs by more (default: no limit)", false);
    CheckOptions& options = command.options;
    CLI::Option* width =
        check
            ->add_option_function<int>(
                "--width", [&options](int w) { options.width = w; },
                "Render every scene this many pixels across, the height keeping its "
                "aspect (over check.json's widths)")
            ->check(settingValidator(*findSetting("width")));
    check
        ->add_option_function<double>(
            "--scale", [&options](double s) { options.scale = s; },
            "Render every scene at its own size times this, both sides rounded (over "
            "check.json's widths)")
        ->check(CLI::Validator(
            [](std::string& text) -> std::string {
                char* end = nullptr;
                double v = std::strtod(text.c_str(), &end);
                if (end != text.c_str() && *end == '\0' && std::isfinite(v) && v > 0.0)
                    return "";
                return "expected a finite number > 0, got " + text;
            },
            "NUMBER>0"))
        ->excludes(width);
    check->add_option("--jobs,-j", command.options.jobs, "Scenes checked at once")
        ->check(CLI::Range(1, 256));
    check
        ->add_option("--threads", command.options.threads,
                     "Threads in all, shared by the jobs (0: every core)")
        ->check(CLI::Range(0, 4096));
    // The render overrides; check sizes its renders with its own --width and --scale.
    addSettingOptions(check, command.overrides, {"width", "height"});
    return check;
}

int runCheckCommand(CheckCommand command) {
    auto start = std::chrono::steady_clock::now();
    command.options.newReferenceExtension = "." + command.referenceFormat;
    if (!command.reportDir.empty()) checkOutputFolder(command.reportDir);
    if (!command.junitPath.empty()) {
        std::string folder =
            std::filesystem::path(command.junitPath).parent_path().string();
        checkOutputFolder(folder.empty() ? "." : folder);
    }
    if (!command.overrides.empty()) {
        command.options.adjustScene = [&overrides = command.overrides](Scene& scene) {
            overrides.applyTo(scene);
        };
    }
    command.options.render = [](const Scene& scene, const RenderOptions& options) {
        return renderScene(scene, options);
    };
    std::vector<std::string> scenes = collectScenes(command.scenes);
    std::vector<SceneCheck> checks = runCheck(scenes, command.options);
    double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    size_t nameWidth = 0;
    for (const SceneCheck& check : checks)
        nameWidth = std::max(nameWidth, check.name.size());
    std::map<CheckStatus, int> counts;
    int failures = 0;
    for (const SceneCheck& check : checks) {
        printCheck(check, nameWidth);
        ++counts[check.status];
        failures += isFailure(check.status);
    }
    std::string summary;
    for (const auto& [status, n] : counts)
        summary += (summary.empty() ? "" : ", ") + std::to_string(n) + " " +
                   std::string(name(status));
    std::printf("illum check: %zu scene%s: %s (%.1f s, %s)\n", checks.size(),
                checks.size() == 1 ? "" : "s", summary.c_str(), seconds,
                std::string(name(activeIsa())).c_str());
    CheckReportInfo info;
    info.referenceDir = command.options.referenceDir;
    info.isa = std::string(name(activeIsa()));
    info.seconds = seconds;
    if (!command.reportDir.empty()) {
        writeHtmlReport(command.reportDir, checks, info);
        std::printf("report: %s\n",
                    (std::filesystem::path(command.reportDir) / "index.html").c_str());
    }
    if (!command.junitPath.empty()) writeJunitReport(command.junitPath, checks, info);
    return failures > 0 ? 1 : 0;
}

}  // namespace illum
