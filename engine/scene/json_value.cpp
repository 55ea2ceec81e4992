#include "engine/scene/detail/json_value.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "engine/scene/nearest_name.h"

namespace illum::detail {
namespace {

std::string describeType(const Json& json) {
    switch (json.type()) {
        case Json::value_t::null:
            return "null";
        case Json::value_t::object:
            return "an object";
        case Json::value_t::array:
            return "an array";
        case Json::value_t::string:
            return "a string";
        case Json::value_t::boolean:
            return "a boolean";
        case Json::value_t::discarded:
            return "nothing";
        default:
            return "a number";
    }
}

std::string formatNumber(double x) {
    bool integral = x == std::floor(x) && std::abs(x) < 1e15;
    return integral ? std::to_string((long long)x) : Json(x).dump();
}

// nlohmann keeps one of two equal keys silently; this parser callback refuses them.
class DuplicateKeyCheck {
  public:
    explicit DuplicateKeyCheck(const std::string& file) : file_(&file) {}

    bool operator()(int /*depth*/, Json::parse_event_t event, Json& parsed) {
        using Event = Json::parse_event_t;
        if (event == Event::object_start || event == Event::array_start) {
            countArrayElement();
            frames_.push_back(Frame{event == Event::object_start, {}, {}, -1});
        } else if (event == Event::object_end || event == Event::array_end) {
            frames_.pop_back();
        } else if (event == Event::key) {
            std::string key = parsed.get<std::string>();
            if (!frames_.back().keys.insert(key).second) {
                throw SceneError(*file_, childPath(path(), key),
                                 "duplicate key '" + key + "'");
            }
            frames_.back().key = key;
        } else if (event == Event::value) {
            countArrayElement();
        }
        return true;
    }

  private:
    struct Frame {
        bool isObject;
        std::set<std::string> keys;
        std::string key;  // the member being read, in an object
        long index;       // the element being read, in an array
    };

    void countArrayElement() {
        if (!frames_.empty() && !frames_.back().isObject) ++frames_.back().index;
    }

    // The path of the innermost object.
    std::string path() const {
        std::string text;
        for (size_t i = 0; i + 1 < frames_.size(); ++i) {
            const Frame& frame = frames_[i];
            text = frame.isObject ? childPath(text, frame.key)
                                  : text + "[" + std::to_string(frame.index) + "]";
        }
        return text;
    }

    const std::string* file_;
    std::vector<Frame> frames_;
};

// Where nlohmann stopped: its SAX parser is told the place of every error, where the
// exception of a number overflow (406) carries none. Accepts everything else.
class ErrorPlace : public nlohmann::json_sax<Json> {
  public:
    bool null() override { return true; }
    bool boolean(bool) override { return true; }
    bool number_integer(number_integer_t) override { return true; }
    bool number_unsigned(number_unsigned_t) override { return true; }
    bool number_float(number_float_t, const string_t&) override { return true; }
    bool string(string_t&) override { return true; }
    bool binary(binary_t&) override { return true; }
    bool start_object(std::size_t) override { return true; }
    bool key(string_t&) override { return true; }
    bool end_object() override { return true; }
    bool start_array(std::size_t) override { return true; }
    bool end_array() override { return true; }
    bool parse_error(std::size_t position, const std::string& token,
                     const nlohmann::detail::exception&) override {
        end = position;
        lastToken = token;
        return false;
    }

    std::size_t end = 0;    // bytes read when the error was found
    std::string lastToken;  // the token read last, ending there
};

// "line 3, column 69": where the token ending `end` bytes into `text` starts, counted
// from 1 as nlohmann's parse errors count.
std::string linePlace(const std::string& text, std::size_t end, std::size_t tokenSize) {
    std::size_t start = std::min(text.size(), end >= tokenSize ? end - tokenSize : 0);
    std::size_t line = 1 + std::count(text.begin(), text.begin() + long(start), '\n');
    std::size_t lineStart = text.rfind('\n', start == 0 ? 0 : start - 1);
    std::size_t column =
        start - (lineStart == std::string::npos || start == 0 ? 0 : lineStart + 1) + 1;
    return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

}  // namespace

std::string shortText(const Json& json) {
    std::string text = json.dump();
    return text.size() <= 60 ? text : text.substr(0, 57) + "...";
}

void failType(const Value& value, const std::string& expected) {
    value.fail("expected " + expected + ", got " + describeType(value.json()));
}

std::string joinNames(const std::vector<std::string_view>& names) {
    std::string text;
    for (std::string_view name : names)
        text += (text.empty() ? "" : ", ") + std::string(name);
    return text;
}

ObjectReader::ObjectReader(const Value& value, std::vector<std::string_view> keys)
    : value_(value), keys_(std::move(keys)) {
    if (!value.json().is_object()) failType(value, "an object");
    keys_.push_back("comment");
    for (const auto& item : value.json().items()) checkKey(item.key());
}

std::optional<Value> ObjectReader::find(const std::string& key) const {
    if (!value_.json().contains(key)) return std::nullopt;
    return value_.member(key);
}

Value ObjectReader::require(const std::string& key) const {
    if (!value_.json().contains(key)) {
        throw SceneError(value_.file(), childPath(value_.path(), key),
                         "missing required field");
    }
    return value_.member(key);
}

void ObjectReader::checkKey(const std::string& key) const {
    Value member = value_.member(key);
    if (key == "comment") {
        if (!member.json().is_string()) failType(member, "a string");
        return;
    }
    if (std::find(keys_.begin(), keys_.end(), key) == keys_.end()) {
        std::string_view near = nearestName(key, keys_);
        member.fail("unknown key '" + key + "'; expected one of: " + joinNames(keys_) +
                    (near.empty() ? "" : "; did you mean '" + std::string(near) + "'?"));
    }
}

std::string Interval::describe() const {
    if (std::isinf(max)) return (minOpen ? "> " : ">= ") + formatNumber(min);
    return std::string(minOpen ? "in (" : "in [") + formatNumber(min) + ", " +
           formatNumber(max) + (maxOpen ? ")" : "]");
}

bool isFiniteFloat(double x) {
    return std::isfinite(x) && std::abs(x) <= double(std::numeric_limits<float>::max());
}

bool isNumberIn(const Json& json, const Interval& interval) {
    return json.is_number() && isFiniteFloat(json.get<double>()) &&
           interval.contains(json.get<double>());
}

bool isNumberArray(const Json& json, size_t size, const Interval& interval) {
    if (!json.is_array() || json.size() != size) return false;
    return std::all_of(json.begin(), json.end(),
                       [&](const Json& x) { return isNumberIn(x, interval); });
}

Vec3 toVec3(const Json& json) {
    return {json[0].get<float>(), json[1].get<float>(), json[2].get<float>()};
}

float readNumber(const Value& value, const Interval& interval) {
    if (!value.json().is_number()) failType(value, "a number");
    double x = value.json().get<double>();
    if (!isFiniteFloat(x))
        value.fail("expected a finite number, got " + shortText(value.json()));
    if (!interval.contains(x)) {
        value.fail("expected a number " + interval.describe() + ", got " +
                   shortText(value.json()));
    }
    return float(x);
}

int readInteger(const Value& value, int min, int max) {
    if (!value.json().is_number()) failType(value, "an integer");
    double x = value.json().get<double>();
    if (!std::isfinite(x) || x != std::floor(x) || x < min || x > max) {
        value.fail("expected an integer in " + std::to_string(min) + ".." +
                   std::to_string(max) + ", got " + shortText(value.json()));
    }
    return int(x);
}

bool readBool(const Value& value) {
    if (!value.json().is_boolean()) failType(value, "a boolean");
    return value.json().get<bool>();
}

std::string readString(const Value& value) {
    if (!value.json().is_string()) failType(value, "a string");
    return value.json().get<std::string>();
}

glm::dvec3 readDVec3(const Value& value) {
    if (!isNumberArray(value.json(), 3, kAnyFinite)) {
        value.fail("expected [x, y, z] of finite numbers, got " +
                   shortText(value.json()));
    }
    const Json& json = value.json();
    return {json[0].get<double>(), json[1].get<double>(), json[2].get<double>()};
}

Vec3 readVec3(const Value& value) { return Vec3(readDVec3(value)); }

std::optional<Vec3> scenePosition(const glm::dvec3& world,
                                  const glm::dvec3& worldOrigin) {
    glm::dvec3 relative = world - worldOrigin;
    if (!isFiniteFloat(relative.x) || !isFiniteFloat(relative.y) ||
        !isFiniteFloat(relative.z)) {
        return std::nullopt;
    }
    return Vec3(relative);
}

Vec3 readPosition(const Value& value, const glm::dvec3& worldOrigin) {
    std::optional<Vec3> position = scenePosition(readDVec3(value), worldOrigin);
    if (!position) {
        value.fail("expected a position within about 3.4e38 of the camera eye, got " +
                   shortText(value.json()));
    }
    return *position;
}

Vec3 readDirection(const Value& value) {
    Vec3 direction = readVec3(value);
    float length = glm::length(direction);
    if (!(length > 0.0f) || !std::isfinite(length)) {
        value.fail("expected a non-zero direction [x, y, z], got " +
                   shortText(value.json()));
    }
    return direction / length;
}

Color readColor(const Value& value, const Interval& interval) {
    const Json& json = value.json();
    if (isNumberIn(json, interval)) return Color(json.get<float>());
    if (isNumberArray(json, 3, interval)) return toVec3(json);
    value.fail("expected a colour: [r, g, b] or one number, each " + interval.describe() +
               "; got " + shortText(json));
}

Json parseJson(const std::string& text, const std::string& file) {
    try {
        return Json::parse(text, DuplicateKeyCheck(file));
    } catch (const Json::out_of_range& error) {  // a number overflow (406), placed
        ErrorPlace place;
        Json::sax_parse(text, &place);
        throw SceneError(file, "",
                         "parse error at " +
                             linePlace(text, place.end, place.lastToken.size()) + ": " +
                             error.what() + " (a number must be at most about 1.8e308)");
    } catch (const Json::exception& error) {  // syntax errors, with their place
        throw SceneError(file, "", error.what());
    }
}

}  // namespace illum::detail
