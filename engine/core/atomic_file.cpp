#include "engine/core/atomic_file.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "engine/core/error.h"

namespace illum {

namespace {

// `message` with each mention of `temporary` replaced by the path the user gave.
std::string withShownPath(std::string message, const std::string& temporary,
                          const std::string& shownPath) {
    for (size_t at = message.find(temporary); at != std::string::npos;
         at = message.find(temporary, at + shownPath.size())) {
        message.replace(at, temporary.size(), shownPath);
    }
    return message.empty() ? "the writer failed" : message;
}

}  // namespace

std::string temporaryFor(const std::string& path) {
    std::filesystem::path target(path);
    std::string name = ".";  // appended piecewise: GCC 12 warns falsely on "." + string
    name += target.stem().string();
    name += ".partial-" + std::to_string(::getpid());
    name += target.extension().string();
    return (target.parent_path() / name).string();
}

void writeFileAtomically(const std::string& path,
                         const std::function<void(const std::string& temporary)>& write) {
    std::string temporary = temporaryFor(path);
    try {
        try {
            write(temporary);
        } catch (const std::exception& e) {
            throw Error(withShownPath(e.what(), temporary, path));
        }
        std::error_code error;
        std::filesystem::rename(temporary, path, error);
        if (error) throw Error("cannot rename into place: " + error.message());
    } catch (const std::exception& e) {
        std::error_code ignored;
        std::filesystem::remove(temporary, ignored);
        throw Error("writing " + path + " failed: " + e.what());
    }
}

void writeFileAtomically(const std::string& path, std::string_view bytes) {
    writeFileAtomically(path, [&](const std::string& temporary) {
        std::FILE* file = std::fopen(temporary.c_str(), "wb");
        if (!file) throw Error(temporary + ": cannot open: " + std::strerror(errno));
        bool written = std::fwrite(bytes.data(), 1, bytes.size(), file) == bytes.size();
        int error = errno;
        if (std::fclose(file) != 0 && written) {
            written = false;
            error = errno;
        }
        if (!written) throw Error(temporary + ": " + std::strerror(error));
    });
}

}  // namespace illum
