#include "engine/scene/scene_files.h"

#include <zlib.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string_view>
#include <system_error>

#include "engine/core/error.h"
#include "engine/scene/detail/text.h"

namespace illum {
namespace {

const char* const kNoSuchFile = "no such file";

// Why `path` cannot be read as a file, or "" if it can.
std::string fileProblem(const std::string& path) {
    std::error_code error;
    fs::file_status status = fs::status(path, error);
    if (status.type() == fs::file_type::not_found) return kNoSuchFile;
    if (error) return error.message();
    return fs::is_regular_file(status) ? "" : "not a regular file";
}

// The whole file; or nullopt, `problem` saying why.
std::optional<std::string> readFromDisk(const std::string& path, std::string& problem) {
    if (problem = fileProblem(path); !problem.empty()) return std::nullopt;
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        problem = std::strerror(errno);
        return std::nullopt;
    }
    // In place, into room for the stated size; then whatever follows it (a file that
    // grew, or one whose size is not known).
    std::string bytes;
    std::error_code error;
    if (uintmax_t size = fs::file_size(path, error); !error) {
        bytes.resize(size_t(size));
        in.read(bytes.data(), std::streamsize(size));
        bytes.resize(size_t(in.gcount()));
    }
    if (in)
        bytes.append(std::istreambuf_iterator<char>(in),
                     std::istreambuf_iterator<char>());
    if (in.bad()) {
        problem = std::strerror(errno);
        return std::nullopt;
    }
    return bytes;
}

// Whether `bytes` start a gzip member: its two magic bytes, as zlib's gzread decides.
bool startsGzipMember(std::string_view bytes) {
    return bytes.size() > 1 && (unsigned char)bytes[0] == 0x1f &&
           (unsigned char)bytes[1] == 0x8b;
}

// The uncompressed size a gzip file states in its last four bytes (modulo 2^32; only a
// hint for reserving).
size_t statedGzipSize(std::string_view compressed) {
    if (compressed.size() < 18) return 0;
    const auto* trailer =
        reinterpret_cast<const unsigned char*>(compressed.data() + compressed.size() - 4);
    return size_t(trailer[0]) | size_t(trailer[1]) << 8 | size_t(trailer[2]) << 16 |
           size_t(trailer[3]) << 24;
}

// The gzip file's text, inflated in memory as zlib's gzread reads the file: member after
// member, ignoring bytes after a member that start no other one; zlib's messages, after
// the path as gzerror names it.
std::string gunzip(const std::string& path, std::string_view compressed,
                   uintmax_t maxBytes) {
    auto fail = [&](const char* message) {
        throw GzipError(path + ": " + message, false);
    };
    if (compressed.size() > maxBytes || compressed.size() > UINT32_MAX)
        throw GzipError(path + ": more than " + std::to_string(maxBytes) + " bytes",
                        true);
    z_stream stream{};
    if (inflateInit2(&stream, 16 + MAX_WBITS) != Z_OK) fail("out of memory");
    struct End {
        z_stream& stream;
        ~End() { inflateEnd(&stream); }
    } end{stream};
    // zlib reads its input through a non-const pointer but does not write it.
    stream.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(compressed.data()));
    stream.avail_in = uInt(compressed.size());  // checked above
    std::string text;
    // Inflate in place, into room reserved for the stated size and one chunk more: no
    // copies. The trailer is the file's word only: the room is capped at 64 times the
    // compressed size (OBJ text compresses 4-10 times); beyond, the string grows.
    constexpr size_t kChunk = size_t(1) << 20;
    constexpr uintmax_t kMostReserved = 64;
    size_t stated = std::min<uintmax_t>(statedGzipSize(compressed),
                                        kMostReserved * compressed.size());
    text.reserve(size_t(std::min<uintmax_t>(stated + kChunk, maxBytes)));
    for (;;) {
        size_t used = text.size();
        text.resize(used + kChunk);
        stream.next_out = reinterpret_cast<Bytef*>(text.data() + used);
        stream.avail_out = uInt(kChunk);
        int status = inflate(&stream, Z_NO_FLUSH);
        text.resize(used + kChunk - stream.avail_out);
        if (text.size() > maxBytes)
            throw GzipError(path + ": decompresses to more than " +
                                std::to_string(maxBytes) + " bytes",
                            true);
        if (status == Z_STREAM_END) {
            std::string_view rest(reinterpret_cast<const char*>(stream.next_in),
                                  stream.avail_in);
            if (!startsGzipMember(rest)) break;
            inflateReset(&stream);
        } else if (status == Z_BUF_ERROR) {
            fail("unexpected end of file");  // the input ended inside a member
        } else if (status == Z_DATA_ERROR) {
            fail(stream.msg ? stream.msg : "compressed data error");
        } else if (status == Z_MEM_ERROR) {
            fail("out of memory");
        } else if (status != Z_OK) {
            fail("internal error: inflate stream corrupt");
        }
    }
    return text;
}

void appendLength(std::string& packed, uint64_t length) {
    for (int i = 0; i < 8; ++i) packed += char(uint8_t(length >> (8 * i)));
}

// Reads packed files front to back; each read checks that its bytes are there.
class PackedReader {
  public:
    explicit PackedReader(std::string_view packed) : rest_(packed) {}

    uint64_t length(const std::string& what) {
        std::string_view bytes = take(8, what);
        uint64_t length = 0;
        for (int i = 7; i >= 0; --i) length = length << 8 | uint8_t(bytes[size_t(i)]);
        return length;
    }

    std::string_view take(uint64_t count, const std::string& what) {
        if (count > rest_.size()) {
            throw Error("cannot unpack scene files: " + what + " needs " +
                        std::to_string(count) + " bytes, but only " +
                        std::to_string(rest_.size()) + " remain");
        }
        std::string_view bytes = rest_.substr(0, size_t(count));
        rest_.remove_prefix(size_t(count));
        return bytes;
    }

    size_t remaining() const { return rest_.size(); }

  private:
    std::string_view rest_;
};

}  // namespace

SceneFiles::SceneFiles() = default;

SceneFiles SceneFiles::keepingCopies() { return SceneFiles(Source::DiskKeepingCopies); }

SceneFiles::SceneFiles(std::map<std::string, std::string> bytes)
    : source_(Source::Given), files_(std::move(bytes)) {}

std::string SceneFiles::problem(const std::string& path) const {
    if (source_ != Source::Disk && files_.count(path)) return "";
    return source_ == Source::Given ? kNoSuchFile : fileProblem(path);
}

std::optional<uintmax_t> SceneFiles::size(const std::string& path,
                                          std::string& problem) const {
    if (source_ != Source::Disk) {
        if (auto it = files_.find(path); it != files_.end()) return it->second.size();
    }
    if (source_ == Source::Given) {
        problem = kNoSuchFile;
        return std::nullopt;
    }
    std::error_code error;
    uintmax_t size = fs::file_size(path, error);
    if (error) {
        problem = error.message();
        return std::nullopt;
    }
    return size;
}

std::optional<FileBytes> SceneFiles::read(const std::string& path,
                                          std::string& problem) const {
    if (source_ != Source::Disk) {
        if (auto it = files_.find(path); it != files_.end())
            return FileBytes(&it->second);
    }
    if (source_ == Source::Given) {
        problem = kNoSuchFile;
        return std::nullopt;
    }
    std::optional<std::string> bytes = readFromDisk(path, problem);
    if (!bytes) return std::nullopt;
    if (source_ == Source::Disk) return FileBytes(std::move(*bytes));
    return FileBytes(&files_.emplace(path, std::move(*bytes)).first->second);
}

std::string SceneFiles::keep(const std::string& path) const {
    if (source_ != Source::DiskKeepingCopies) return problem(path);
    std::string problem;
    return read(path, problem) ? "" : problem;
}

std::optional<FileBytes> SceneFiles::readInflated(const std::string& path,
                                                  uintmax_t maxBytes,
                                                  std::string& problem) const {
    std::optional<FileBytes> file = read(path, problem);
    if (!file || !endsWith(lowerCase(path), ".gz") || !startsGzipMember(file->bytes()))
        return file;
    return FileBytes(gunzip(path, file->bytes(), maxBytes));
}

std::string SceneFiles::pack(const std::map<std::string, std::string>& files) {
    size_t total = 8;
    for (const auto& [path, bytes] : files) total += 16 + path.size() + bytes.size();
    std::string packed;
    packed.reserve(total);
    appendLength(packed, files.size());
    for (const auto& [path, bytes] : files) {
        appendLength(packed, path.size());
        packed += path;
        appendLength(packed, bytes.size());
        packed += bytes;
    }
    return packed;
}

std::map<std::string, std::string> SceneFiles::unpack(const std::string& packed) {
    PackedReader reader(packed);
    const uint64_t count = reader.length("the file count");
    std::map<std::string, std::string> files;
    for (uint64_t i = 1; i <= count; ++i) {
        const std::string file =
            "file " + std::to_string(i) + " of " + std::to_string(count);
        std::string path(
            reader.take(reader.length(file + "'s path length"), file + "'s path"));
        const std::string named = file + " ('" + path + "')";
        std::string_view bytes = reader.take(reader.length(named + "'s length"), named);
        if (!files.emplace(path, bytes).second)
            throw Error("cannot unpack scene files: " + named + " is named twice");
    }
    if (reader.remaining() != 0) {
        throw Error("cannot unpack scene files: " + std::to_string(reader.remaining()) +
                    " bytes follow the last file");
    }
    return files;
}

}  // namespace illum
