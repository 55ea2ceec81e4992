#pragma once
// Private to engine/scene/: JSON values that know their place in the scene file, and the
// readers of single values. Every reader either returns a checked value or throws a
// SceneError naming the file, the JSON path and what was expected.

#include <initializer_list>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "engine/core/error.h"
#include "engine/math/types.h"
#include "engine/scene/detail/text.h"
#include "engine/scene/settings.h"

namespace illum::detail {

using Json = nlohmann::ordered_json;  // keeps "materials" in file order

// A JSON value with its path ("lights[2].attenuation") and the file it came from.
class Value {
  public:
    Value(const Json& json, std::string path, const std::string& file)
        : json_(&json), path_(std::move(path)), file_(&file) {}

    const Json& json() const { return *json_; }
    const std::string& path() const { return path_; }
    const std::string& file() const { return *file_; }

    Value member(const std::string& key) const {
        return {json_->at(key), childPath(path_, key), *file_};
    }
    Value element(size_t index) const {
        return {(*json_)[index], path_ + "[" + std::to_string(index) + "]", *file_};
    }

    [[noreturn]] void fail(const std::string& message) const {
        throw SceneError(*file_, path_, message);
    }

  private:
    const Json* json_;
    std::string path_;
    const std::string* file_;
};

// The value as written, shortened for messages.
std::string shortText(const Json& json);
// "expected <expected>, got an array".
[[noreturn]] void failType(const Value& value, const std::string& expected);
std::string joinNames(const std::vector<std::string_view>& names);

// A JSON object whose keys are checked against the allowed ones ("comment" always
// allowed).
class ObjectReader {
  public:
    ObjectReader(const Value& value, std::vector<std::string_view> keys);

    std::optional<Value> find(const std::string& key) const;
    Value require(const std::string& key) const;  // "missing required field" if absent

  private:
    void checkKey(const std::string& key) const;

    Value value_;
    std::vector<std::string_view> keys_;
};

// Numbers are checked as doubles, against an Interval, before any conversion.
struct Interval {
    double min = -std::numeric_limits<double>::infinity();
    double max = std::numeric_limits<double>::infinity();
    bool minOpen = false;
    bool maxOpen = false;

    bool contains(double x) const {
        return (minOpen ? x > min : x >= min) && (maxOpen ? x < max : x <= max);
    }
    std::string describe() const;  // "in (0, 180)" or ">= 0"
};

inline const Interval kAnyFinite{};
inline const Interval kNonNegative{0.0};
inline const Interval kPositive{0.0, std::numeric_limits<double>::infinity(), true};
inline const Interval kUnit{0.0, 1.0};

// Finite and representable as a float.
bool isFiniteFloat(double x);
bool isNumberIn(const Json& json, const Interval& interval);
bool isNumberArray(const Json& json, size_t size, const Interval& interval);
Vec3 toVec3(const Json& json);  // of an array that isNumberArray(json, 3, ...) accepted

float readNumber(const Value& value, const Interval& interval = kAnyFinite);
int readInteger(const Value& value, int min, int max);
bool readBool(const Value& value);
std::string readString(const Value& value);
glm::dvec3 readDVec3(const Value& value);
Vec3 readVec3(const Value& value);
// A position in the file (world space), stored relative to `worldOrigin` (scene space):
// subtracted in double, rounded to float once.
Vec3 readPosition(const Value& value, const glm::dvec3& worldOrigin);
// The same for a world position read elsewhere (an OBJ's line elements); empty when the
// result does not fit in a float.
std::optional<Vec3> scenePosition(const glm::dvec3& world, const glm::dvec3& worldOrigin);
Vec3 readDirection(const Value& value);  // normalized; zero is refused
// A colour is [r, g, b] or one number (grey), each component in `interval`.
Color readColor(const Value& value, const Interval& interval = kNonNegative);

// One of `choices` by name; `what` ("light type") names the list in the message.
template <typename Enum>
Enum readChoice(const Value& value, const char* what,
                std::initializer_list<std::pair<std::string_view, Enum>> choices) {
    std::string text = readString(value);
    std::vector<std::string_view> names;
    for (const auto& [name, choice] : choices) {
        if (name == text) return choice;
        names.push_back(name);
    }
    value.fail("unknown " + std::string(what) + " '" + text +
               "'; expected one of: " + joinNames(names));
}

// A name from settings.h's table for Enum.
template <typename Enum>
Enum readNamed(const Value& value) {
    std::string text = readString(value);
    if (std::optional<Enum> parsed = parseName<Enum>(text)) return *parsed;
    value.fail("unknown " + std::string(EnumNames<Enum>::kWhat) + " '" + text +
               "'; expected one of: " + nameList<Enum>());
}

// The whole text as JSON; syntax errors and duplicate keys are SceneErrors in `file`.
Json parseJson(const std::string& text, const std::string& file);

}  // namespace illum::detail
