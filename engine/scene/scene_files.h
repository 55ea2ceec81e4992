#pragma once
// The files a scene is read from: the scene file, its OBJ meshes (.obj, .obj.gz) and
// their MTL files, the OBJ files of strip light paths, and texture images (keep()); a .gz
// is inflated here (readInflated), whichever way its bytes came. The parser asks one
// SceneFiles for every byte it reads and whether each file can be read, so that a scene
// can be parsed from the file system, or from bytes read elsewhere (an MPI rank that read
// the files and sent their copies()). Paths are as the parser names them: the scene
// file's path as given, a mesh's joined to the scene file's directory, an MTL's to the
// OBJ's; they are not normalized.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>

#include "engine/core/error.h"

namespace illum {

// A file's bytes, read through SceneFiles: held by the reader alone, or a view of bytes
// the SceneFiles holds (given or kept), valid while that SceneFiles lives.
class FileBytes {
  public:
    explicit FileBytes(std::string bytes) : own_(std::move(bytes)) {}
    explicit FileBytes(const std::string* held) : held_(held) {}

    const std::string& bytes() const { return held_ ? *held_ : own_; }

  private:
    std::string own_;
    const std::string* held_ = nullptr;
};

// What SceneFiles::readInflated found wrong in a gzip file: what() is the path and zlib's
// message ("mesh.obj.gz: unexpected end of file"), as gzerror names them; or the text
// passed the limit (tooLarge()).
class GzipError : public Error {
  public:
    GzipError(const std::string& message, bool tooLarge)
        : Error(message), tooLarge_(tooLarge) {}
    bool tooLarge() const { return tooLarge_; }

  private:
    bool tooLarge_;
};

class SceneFiles {
  public:
    // The file system, keeping nothing.
    SceneFiles();
    // The file system, keeping each file's bytes as read (copies()); a file read again is
    // served from its copy, so every read of one path sees the same bytes.
    static SceneFiles keepingCopies();
    // Only these files: path, as the parser names it, -> bytes. Any other path is
    // "no such file".
    explicit SceneFiles(std::map<std::string, std::string> bytes);

    // Why `path` cannot be read as a file ("no such file", "not a regular file" or the
    // system's message), or "" if it can.
    std::string problem(const std::string& path) const;
    // The size of `path` in bytes, without reading it; or nullopt, `problem` saying why.
    std::optional<uintmax_t> size(const std::string& path, std::string& problem) const;
    // The bytes of `path`; or nullopt, `problem` saying why: problem(path), or the
    // system's message when reading fails.
    std::optional<FileBytes> read(const std::string& path, std::string& problem) const;
    // Whether `path` can be read, as problem() says, for a file read later through this
    // SceneFiles (a texture image, which the texture plugin reads): when keeping copies,
    // it is read now, so that copies() carries it to other ranks; otherwise only checked.
    // "" when it can, or why not.
    std::string keep(const std::string& path) const;
    // The text of `path` as its readers take it: read(), inflated when the name ends in
    // .gz (any case) and the bytes start a gzip member, member after member as zlib's
    // gzread reads the file (bytes after a member that start no other one are ignored;
    // a .gz that does not start as gzip is taken as it is). Whether the bytes came from
    // the disk or were given (copies sent to an MPI rank), they are inflated here alike.
    // Throws GzipError when the gzip data is damaged, or when the compressed bytes or
    // the text pass `maxBytes`.
    std::optional<FileBytes> readInflated(const std::string& path, uintmax_t maxBytes,
                                          std::string& problem) const;

    // The files held: what keepingCopies() kept so far, keyed by the path the parser
    // used, or the bytes given; empty for the plain file system.
    const std::map<std::string, std::string>& copies() const { return files_; }

    // `files` as one byte string, for sending over MPI: the file count, then per file its
    // path's length, the path, its bytes' length and the bytes; lengths and the count as
    // 64-bit little-endian integers. unpack throws Error on truncated or malformed input.
    static std::string pack(const std::map<std::string, std::string>& files);
    static std::map<std::string, std::string> unpack(const std::string& packed);

  private:
    enum class Source { Disk, DiskKeepingCopies, Given };
    explicit SceneFiles(Source source) : source_(source) {}

    Source source_ = Source::Disk;
    // Source::Given: the files given; Source::DiskKeepingCopies: the copies kept, added
    // to by the const reads (a parse reads from one thread).
    mutable std::map<std::string, std::string> files_;
};

}  // namespace illum
