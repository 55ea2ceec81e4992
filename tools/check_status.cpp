// name(CheckStatus) and isFailure(CheckStatus), declared in tools/regression_check.h.
// Standing in on the report branch until tools/regression_check.cpp defines them (then
// this file goes, or they move here).
#include "tools/regression_check.h"

namespace illum {

std::string_view name(CheckStatus status) {
    switch (status) {
        case CheckStatus::Pass:
            return "pass";
        case CheckStatus::Warn:
            return "warn";
        case CheckStatus::Fail:
            return "FAIL";
        case CheckStatus::SizeMismatch:
            return "size mismatch";
        case CheckStatus::MissingReference:
            return "missing reference";
        case CheckStatus::BadReference:
            return "bad reference";
        case CheckStatus::BadScene:
            return "bad scene";
        case CheckStatus::Added:
            return "added";
        case CheckStatus::Replaced:
            return "replaced";
        case CheckStatus::Unchanged:
            return "unchanged";
    }
    return "unknown";
}

bool isFailure(CheckStatus status) {
    switch (status) {
        case CheckStatus::Fail:
        case CheckStatus::SizeMismatch:
        case CheckStatus::MissingReference:
        case CheckStatus::BadReference:
        case CheckStatus::BadScene:
            return true;
        default:
            return false;
    }
}

}  // namespace illum
