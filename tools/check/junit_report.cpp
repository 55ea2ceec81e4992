// `illum check`'s JUnit XML (writeJunitReport, tools/check/regression_check.h), for CI:
// written to a temporary beside the target, then renamed.
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "engine/core/atomic_file.h"
#include "tools/check/regression_check.h"
#include "tools/check/report_text.h"

namespace illum {

namespace {

using report::escaped;
using report::printed;

// The XML element for a failing status: failure for what compared badly, error for
// what could not be compared; none otherwise.
const char* junitElement(CheckStatus status) {
    switch (status) {
        case CheckStatus::Fail:
        case CheckStatus::SizeMismatch:
            return "failure";
        case CheckStatus::MissingReference:
        case CheckStatus::BadReference:
        case CheckStatus::BadScene:
            return "error";
        default:
            return nullptr;
    }
}

std::string attribute(const std::string& key, std::string_view value) {
    return " " + key + "=\"" + escaped(value, true) + "\"";
}

}  // namespace

void writeJunitReport(const std::string& path, const std::vector<SceneCheck>& checks,
                      const CheckReportInfo& info) {
    std::filesystem::path parent = std::filesystem::path(path).parent_path();
    if (!parent.empty()) report::makeFolder(parent.string());
    size_t failures = 0, errors = 0;
    for (const SceneCheck& check : checks) {
        const char* element = junitElement(check.status);
        if (element && std::string_view(element) == "failure") ++failures;
        if (element && std::string_view(element) == "error") ++errors;
    }
    std::string totals = attribute("tests", std::to_string(checks.size())) +
                         attribute("failures", std::to_string(failures)) +
                         attribute("errors", std::to_string(errors)) +
                         attribute("skipped", "0") +
                         attribute("time", printed("%.3f", info.seconds));
    std::string xml = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites" +
                      attribute("name", info.title) + totals + ">\n";
    xml += "  <testsuite" + attribute("name", "illum check") + totals + ">\n";
    xml += "    <properties>\n      <property" + attribute("name", "referenceDir") +
           attribute("value", info.referenceDir) + "/>\n      <property" +
           attribute("name", "isa") + attribute("value", info.isa) +
           "/>\n    </properties>\n";
    for (const SceneCheck& check : checks) {
        xml += "    <testcase" + attribute("classname", "illum.check") +
               attribute("name", check.name) +
               attribute("time", printed("%.3f", check.renderSeconds)) + ">\n";
        // The failure's text, which GitLab shows, holds the message and the comparison;
        // system-out has every number.
        std::string numbers, failure;
        for (const auto& [label, value] : report::numberLines(check)) {
            numbers += label + ": " + value + "\n";
            if (label != "status" && label != "thresholds" && label != "render time" &&
                label != "values" && label != "scene" && label != "reference")
                failure += label + ": " + value + "\n";
        }
        if (const char* element = junitElement(check.status)) {
            std::string message =
                check.message.empty() ? std::string(name(check.status)) : check.message;
            xml += "      <" + std::string(element) + attribute("message", message) +
                   attribute("type", name(check.status)) + ">" + escaped(failure) + "</" +
                   element + ">\n";
        }
        std::string out =
            check.status == CheckStatus::Warn
                ? "warn: " +
                      (check.message.empty()
                           ? std::string("over a warn limit, within the fail limits")
                           : check.message) +
                      "\n"
                : std::string();
        xml += "      <system-out>" + escaped(out + numbers) + "</system-out>\n";
        xml += "    </testcase>\n";
    }
    xml += "  </testsuite>\n</testsuites>\n";
    writeFileAtomically(path, xml);
}

}  // namespace illum
