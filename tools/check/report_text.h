#pragma once
// What both of `illum check`'s reports (check_report.cpp: the HTML page;
// junit_report.cpp: JUnit XML) are made of: text escaped for HTML and XML alike, numbers
// as they show them, a scene's numbers as labelled lines, and files written through a
// temporary.

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "engine/image/image.h"
#include "tools/check/regression_check.h"

namespace illum::report {

// `text` for HTML or XML content or a quoted attribute: markup characters as
// references, invalid UTF-8 and the characters XML 1.0 forbids as U+FFFD.
std::string escaped(std::string_view text, bool attribute = false);

// `value` through a printf `format`.
std::string printed(const char* format, double value);
// A threshold or measure: 4 significant digits, "none" for an unset (infinite) limit.
std::string number(double value);
std::string percent(double fraction);  // "12.500%"
std::string seconds(double value);     // "0.250 s"
std::string size(const Image& image);  // "48 x 27", "none"
bool isEmpty(const Image& image);

// Makes `folder` and its parents; throws Error naming it.
void makeFolder(const std::string& folder);

// The comparison's numbers mean something: it ran (or, for an update, could have).
bool compared(const SceneCheck& check);

// A scene's status, message, numbers, thresholds, sizes and files as (label, value).
using Lines = std::vector<std::pair<std::string, std::string>>;
Lines numberLines(const SceneCheck& check);

}  // namespace illum::report
