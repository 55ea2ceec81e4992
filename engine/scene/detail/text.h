#pragma once
// Private to engine/scene/: the path and string helpers the scene file and OBJ readers
// share.

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace illum {

namespace fs = std::filesystem;

// "camera" + "eye" -> "camera.eye"; the JSON path of a member.
inline std::string childPath(const std::string& path, std::string_view key) {
    return path.empty() ? std::string(key) : path + "." + std::string(key);
}

inline bool endsWith(std::string_view text, std::string_view suffix) {
    return text.size() >= suffix.size() &&
           text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

inline std::string lowerCase(std::string text) {
    for (char& c : text) c = char(std::tolower((unsigned char)c));
    return text;
}

inline std::string listWithLimit(const std::vector<std::string>& items, size_t limit) {
    std::string text;
    for (size_t i = 0; i < std::min(items.size(), limit); ++i) {
        text += (i ? ", " : "") + items[i];
    }
    if (items.size() > limit)
        text += " and " + std::to_string(items.size() - limit) + " more";
    return text;
}

}  // namespace illum
