#pragma once
// Errors the library throws; it never exits. The CLI prints what() and returns 1.

#include <stdexcept>
#include <string>

namespace illum {

// Any failure that is not a scene-input error (I/O, Embree, OIIO).
class Error : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

// Bad scene input: what() reads "file: key: message", e.g.
// "room.json: lights[1].cutoff: must be in (0, 90], got 120".
class SceneError : public Error {
  public:
    SceneError(std::string file, std::string key, std::string message)
        : Error(format(file, key, message)),
          file_(std::move(file)),
          key_(std::move(key)),
          message_(std::move(message)) {}

    const std::string& file() const { return file_; }
    const std::string& key() const {
        return key_;
    }  // JSON path, or "" for the whole file
    const std::string& message() const { return message_; }

  private:
    static std::string format(const std::string& file, const std::string& key,
                              const std::string& message) {
        std::string text = file;
        if (!key.empty()) text += (text.empty() ? "" : ": ") + key;
        return text + (text.empty() ? "" : ": ") + message;
    }

    std::string file_, key_, message_;
};

}  // namespace illum
