#include "engine/core/atomic_file.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/core/error.h"
#include "tests/test_support.h"

namespace illum {
namespace {

namespace fs = std::filesystem;

// An empty folder of its own under the test output folder.
std::string freshFolder(const std::string& name) {
    std::string folder = testing::outputPath(name);
    fs::remove_all(folder);
    fs::create_directories(folder);
    return folder;
}

std::string contents(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

std::vector<std::string> namesIn(const std::string& folder) {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(folder))
        names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

TEST(AtomicFile, WritesTheBytesAndLeavesNothingElse) {
    std::string folder = freshFolder("atomic-bytes");
    std::string bytes("first line\n\0binary\xff", 19);
    writeFileAtomically(folder + "/out.txt", bytes);
    EXPECT_EQ(contents(folder + "/out.txt"), bytes);
    EXPECT_EQ(namesIn(folder), std::vector<std::string>{"out.txt"});
}

TEST(AtomicFile, ReplacesAnOldFileWhole) {
    std::string folder = freshFolder("atomic-replace");
    std::string path = folder + "/out.gltf";
    writeFileAtomically(path, std::string(10000, 'a'));
    writeFileAtomically(path, "short");
    EXPECT_EQ(contents(path), "short");
    EXPECT_EQ(namesIn(folder), std::vector<std::string>{"out.gltf"});
}

TEST(AtomicFile, TheWriterFillsATemporaryBesideTheTargetWithItsExtension) {
    std::string folder = freshFolder("atomic-temporary");
    std::string path = folder + "/image.png";
    std::string seen;
    writeFileAtomically(path, [&](const std::string& temporary) {
        seen = temporary;
        EXPECT_FALSE(fs::exists(path));  // nothing at the target while it is written
        std::ofstream(temporary) << "pixels";
    });
    EXPECT_EQ(seen, temporaryFor(path));
    EXPECT_NE(fs::path(seen), fs::path(path));
    EXPECT_EQ(fs::path(seen).parent_path(), fs::path(path).parent_path());
    EXPECT_EQ(fs::path(seen).extension(), ".png");
    EXPECT_EQ(contents(path), "pixels");
    EXPECT_FALSE(fs::exists(seen));
}

TEST(AtomicFile, AFailedWriterKeepsTheOldFileAndRemovesItsPart) {
    std::string folder = freshFolder("atomic-failure");
    std::string path = folder + "/report.html";
    writeFileAtomically(path, "old");
    try {
        writeFileAtomically(path, [&](const std::string& temporary) {
            std::ofstream(temporary) << "half a pa";
            throw Error(temporary + ": the disk is full");
        });
        FAIL() << "no error";
    } catch (const Error& e) {
        // The message names the target, never the temporary.
        EXPECT_EQ(std::string(e.what()),
                  "writing " + path + " failed: " + path + ": the disk is full");
    }
    EXPECT_EQ(contents(path), "old");
    EXPECT_EQ(namesIn(folder), std::vector<std::string>{"report.html"});
}

TEST(AtomicFile, AMissingFolderOrAFolderInTheWayIsAnErrorNamingThePath) {
    std::string folder = freshFolder("atomic-refused");
    std::string missing = folder + "/no-such-folder/out.txt";
    try {
        writeFileAtomically(missing, "bytes");
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_EQ(std::string(e.what()).rfind("writing " + missing + " failed: ", 0), 0u)
            << e.what();
    }
    std::string aFolder = folder + "/taken";
    fs::create_directories(aFolder + "/inside");
    try {
        writeFileAtomically(aFolder, "bytes");  // the rename onto a folder fails
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("writing " + aFolder + " failed"),
                  std::string::npos)
            << e.what();
    }
    EXPECT_TRUE(fs::is_directory(aFolder + "/inside"));
    EXPECT_EQ(namesIn(folder), std::vector<std::string>{"taken"});
}

}  // namespace
}  // namespace illum
