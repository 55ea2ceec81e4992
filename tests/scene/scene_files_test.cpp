// SceneFiles (scene/scene_files.h): the file system and given bytes, each file's
// problem, size and bytes; pack and unpack round-trip, and unpack refuses every truncated
// or malformed input.

#include "engine/scene/scene_files.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>

#include "engine/core/error.h"

namespace illum {
namespace {

namespace fs = std::filesystem;

std::string sourcePath(const std::string& relative) {
    return std::string(ILLUM_SOURCE_DIR) + "/" + relative;
}

std::string dataPath(const std::string& name) {
    return sourcePath("tests/scene/data/" + name);
}

void writeBytes(const std::string& path, const std::string& bytes) {
    std::ofstream(path, std::ios::binary) << bytes;
}

// A private directory under the system temporary directory, removed at the end.
class TempDir {
  public:
    TempDir() {
        std::string pattern = (fs::temp_directory_path() / "illum-files-XXXXXX").string();
        if (!mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp failed");
        path_ = pattern;
    }
    ~TempDir() {
        std::error_code ignored;
        fs::remove_all(path_, ignored);
    }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;

    std::string path(const std::string& name) const { return (path_ / name).string(); }

  private:
    fs::path path_;
};

// --- the file system and given files ---

TEST(SceneFiles, AFileReadTwiceIsKeptOnceAndServedFromItsCopy) {
    TempDir dir;
    const std::string path = dir.path("a.obj");
    writeBytes(path, "v 0 0 0\n");
    SceneFiles files = SceneFiles::keepingCopies();
    std::string problem;
    ASSERT_TRUE(files.read(path, problem));
    writeBytes(path, "v 1 1 1\nv 2 2 2\n");
    std::optional<FileBytes> again = files.read(path, problem);
    ASSERT_TRUE(again);
    EXPECT_EQ(again->bytes(), "v 0 0 0\n");
    EXPECT_EQ(files.size(path, problem), 8u);
    EXPECT_EQ(files.copies().size(), 1u);
}

TEST(SceneFiles, ProblemsOfTheFileSystemAndOfGivenFiles) {
    TempDir dir;
    SceneFiles disk;
    EXPECT_EQ(disk.problem(dir.path("none.obj")), "no such file");
    EXPECT_EQ(disk.problem(dir.path("")), "not a regular file");
    EXPECT_EQ(disk.problem(dataPath("tetra.obj")), "");
    std::string problem;
    EXPECT_FALSE(disk.read(dir.path("none.obj"), problem));
    EXPECT_EQ(problem, "no such file");
    EXPECT_EQ(disk.size(dataPath("tetra.obj"), problem),
              fs::file_size(dataPath("tetra.obj")));

    const std::map<std::string, std::string> bytes = {{"a.obj", "v 0 0 0\n"}};
    SceneFiles given(bytes);
    EXPECT_EQ(given.problem("a.obj"), "");
    EXPECT_EQ(given.problem("./a.obj"), "no such file");  // paths are not normalized
    EXPECT_EQ(given.size("a.obj", problem), 8u);
    problem.clear();
    EXPECT_FALSE(given.size("b.obj", problem));
    EXPECT_EQ(problem, "no such file");
    problem.clear();
    EXPECT_FALSE(given.read("b.obj", problem));
    EXPECT_EQ(problem, "no such file");
    std::optional<FileBytes> read = given.read("a.obj", problem);
    ASSERT_TRUE(read);
    EXPECT_EQ(read->bytes(), "v 0 0 0\n");
    // Nothing on disk is read: a path that exists there is still missing.
    EXPECT_EQ(given.problem(dataPath("tetra.obj")), "no such file");
}

// --- pack and unpack ---

TEST(SceneFilesPack, StatesCountsAndLengthsAsLittleEndian64BitIntegers) {
    const std::string packed = SceneFiles::pack({{"a", "xyz"}});
    const std::string expected = std::string("\x01\0\0\0\0\0\0\0", 8) +
                                 std::string("\x01\0\0\0\0\0\0\0", 8) + "a" +
                                 std::string("\x03\0\0\0\0\0\0\0", 8) + "xyz";
    EXPECT_EQ(packed, expected);
    EXPECT_EQ(SceneFiles::pack({}), std::string(8, '\0'));
}

TEST(SceneFilesPack, RoundTrips) {
    const std::map<std::string, std::string> files = {
        {"", ""},
        {"scenes/a.json", "{}"},
        {std::string("with\0nuls", 9), std::string("\0\x1f\x8b\xff\n", 5)},
        {"big.obj", std::string(100000, 'v')}};
    EXPECT_EQ(SceneFiles::unpack(SceneFiles::pack(files)), files);
    EXPECT_TRUE(SceneFiles::unpack(SceneFiles::pack({})).empty());
}

TEST(SceneFilesPack, EveryTruncatedPrefixIsAnError) {
    const std::string packed =
        SceneFiles::pack({{"a.json", "{\"camera\": {}}"}, {"b/c.obj", "v 0 0 0\n"}});
    for (size_t size = 0; size < packed.size(); ++size) {
        EXPECT_THROW(SceneFiles::unpack(packed.substr(0, size)), Error) << size;
    }
    try {
        SceneFiles::unpack(packed.substr(0, packed.size() - 1));
        FAIL() << "no error";
    } catch (const Error& error) {
        EXPECT_EQ(std::string(error.what()),
                  "cannot unpack scene files: file 2 of 2 ('b/c.obj') needs 8 bytes, but "
                  "only 7 remain");
    }
}

TEST(SceneFilesPack, MalformedInputIsAnError) {
    auto length = [](uint64_t n) {
        std::string bytes;
        for (int i = 0; i < 8; ++i) bytes += char(uint8_t(n >> (8 * i)));
        return bytes;
    };
    const std::string packed = SceneFiles::pack({{"a", "b"}});
    // Bytes after the last file.
    EXPECT_THROW(SceneFiles::unpack(packed + "x"), Error);
    // Huge counts and lengths: refused, nothing of their size allocated.
    EXPECT_THROW(SceneFiles::unpack(length(~uint64_t(0))), Error);
    EXPECT_THROW(SceneFiles::unpack(length(1) + length(~uint64_t(0)) + "a"), Error);
    EXPECT_THROW(
        SceneFiles::unpack(length(1) + length(1) + "a" + length(uint64_t(1) << 62)),
        Error);
    // The same path twice.
    const std::string file = length(1) + "a" + length(1) + "b";
    try {
        SceneFiles::unpack(length(2) + file + file);
        FAIL() << "no error";
    } catch (const Error& error) {
        EXPECT_EQ(std::string(error.what()),
                  "cannot unpack scene files: file 2 of 2 ('a') is named twice");
    }
}

}  // namespace
}  // namespace illum
