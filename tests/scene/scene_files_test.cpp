// SceneFiles (scene/scene_files.h): a scene parsed from the file system keeps exactly the
// files it read; parsed again from those copies, and from their packed form, it is the
// same scene; a file missing from the copies, or damaged in them, fails as it would on
// disk; the file system and given bytes, each file's problem, size and bytes; pack and
// unpack round-trip, and unpack refuses every truncated or malformed input.

#include "engine/scene/scene_files.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <variant>

#include "engine/core/error.h"
#include "engine/scene/material.h"
#include "engine/scene/scene_file.h"

namespace illum {
namespace {

namespace fs = std::filesystem;

std::string sourcePath(const std::string& relative) {
    return std::string(ILLUM_SOURCE_DIR) + "/" + relative;
}

std::string dataPath(const std::string& name) {
    return sourcePath("tests/scene/data/" + name);
}

std::string fileBytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in),
                       std::istreambuf_iterator<char>());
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

// A gzip member holding `text` in stored (uncompressed) deflate blocks, made by hand from
// RFC 1952 and RFC 1951 §3.2.4, so that the test does not trust zlib to make what zlib
// reads.
std::string storedGzip(const std::string& text) {
    auto appendLittleEndian = [](std::string& out, uint32_t value, int bytes) {
        for (int i = 0; i < bytes; ++i) out += char(uint8_t(value >> (8 * i)));
    };
    uint32_t crc = 0xFFFFFFFFu;  // CRC-32, reflected polynomial 0xEDB88320
    for (unsigned char c : text) {
        crc ^= c;
        for (int bit = 0; bit < 8; ++bit)
            crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1)));
    }
    crc = ~crc;
    std::string gzip("\x1f\x8b\x08\x00\x00\x00\x00\x00\x00\xff", 10);
    size_t at = 0;
    do {
        size_t length = std::min<size_t>(text.size() - at, 65535);
        bool last = at + length == text.size();
        gzip += char(last ? 1 : 0);  // BFINAL, BTYPE 00: stored
        appendLittleEndian(gzip, uint32_t(length), 2);
        appendLittleEndian(gzip, uint32_t(~length & 0xFFFF), 2);
        gzip += text.substr(at, length);
        at += length;
    } while (at < text.size());
    appendLittleEndian(gzip, crc, 4);
    appendLittleEndian(gzip, uint32_t(text.size()), 4);
    return gzip;
}

// readInflated's text of `path` from `files`, or "problem: ..." / "GzipError: ...".
std::string inflated(const SceneFiles& files, const std::string& path,
                     uintmax_t maxBytes = uintmax_t(1) << 30) {
    std::string problem;
    try {
        std::optional<FileBytes> bytes = files.readInflated(path, maxBytes, problem);
        return bytes ? bytes->bytes() : "problem: " + problem;
    } catch (const GzipError& e) {
        return std::string(e.tooLarge() ? "GzipError (too large): " : "GzipError: ") +
               e.what();
    }
}

// tests/scene/data/scene_files.json: materials.obj with materials.mtl, tetra.obj.gz and
// the strip's strip_curves.obj.
const char* const kSceneFiles[] = {"scene_files.json", "materials.obj", "materials.mtl",
                                   "tetra.obj.gz", "strip_curves.obj"};

// The paths as the parser names them: the OBJs joined to the scene's directory, the MTL
// to the OBJ's.
std::set<std::string> expectedPaths(const std::string& directory) {
    std::set<std::string> paths;
    for (const char* name : kSceneFiles) paths.insert(directory + "/" + name);
    return paths;
}

std::set<std::string> keys(const std::map<std::string, std::string>& files) {
    std::set<std::string> names;
    for (const auto& [path, bytes] : files) names.insert(path);
    return names;
}

// --- comparing scenes ---

std::string hex(float x) {
    char text[32];
    std::snprintf(text, sizeof text, "%a", double(x));
    return text;
}

std::string hex(double x) {
    char text[32];
    std::snprintf(text, sizeof text, "%a", x);
    return text;
}

template <typename Vector>
std::string hexVector(const Vector& v) {
    std::string text = "(";
    for (int i = 0; i < Vector::length(); ++i) {
        if (i) text += " ";
        text += hex(v[i]);
    }
    return text + ")";
}

std::string optionalText(const std::optional<bool>& value) {
    return value ? (*value ? "true" : "false") : "unset";
}

std::string attenuationText(const Attenuation& a) {
    return hex(a.a0) + " " + hex(a.a1) + " " + hex(a.a2);
}

std::string lightText(const Light& light) {
    std::ostringstream out;
    out << "kind " << light.index() << ": ";
    if (const auto* point = std::get_if<PointLight>(&light)) {
        out << hexVector(point->intensity) << hexVector(point->position)
            << attenuationText(point->attenuation) << optionalText(point->castShadows);
    } else if (const auto* directional = std::get_if<DirectionalLight>(&light)) {
        out << hexVector(directional->intensity) << hexVector(directional->direction)
            << optionalText(directional->castShadows);
    } else if (const auto* spot = std::get_if<SpotLight>(&light)) {
        out << hexVector(spot->intensity) << hexVector(spot->position)
            << hexVector(spot->axis) << hex(spot->cosCutoff) << hex(spot->angularExponent)
            << attenuationText(spot->attenuation) << optionalText(spot->castShadows);
    } else if (const auto* strip = std::get_if<StripLight>(&light)) {
        for (const Vec3& p : strip->points) out << hexVector(p);
        out << " curve " << int(strip->curve) << " radius " << hex(strip->radius);
        for (const Color& c : strip->intensity) out << hexVector(c);
        out << attenuationText(strip->attenuation) << " samples " << strip->samples << " "
            << hex(strip->errorTarget) << optionalText(strip->castShadows);
    }
    return out.str();
}

std::string materialText(const Material& m) {
    std::ostringstream out;
    out << m.name << ": " << hexVector(m.ambient) << hexVector(m.diffuse)
        << hexVector(m.specular) << hex(m.shininess) << hexVector(m.emission)
        << int(m.specularForm) << hex(m.transparency) << hexVector(m.transmissionFilter)
        << hex(m.refractiveIndex) << optionalText(m.thin) << hexVector(m.reflectance)
        << int(m.fresnel);
    return out.str();
}

// Everything but the meshes' arrays, exactly (floats in hex).
std::string sceneText(const Scene& scene) {
    std::ostringstream out;
    out << scene.sourcePath << "\n" << scene.sourceHash << "\n";
    out << "origin " << hexVector(scene.worldOrigin) << "\n";
    const CameraSettings& camera = scene.camera;
    out << "camera " << hexVector(camera.eye) << hexVector(camera.lookAt)
        << hexVector(camera.up) << hex(camera.fovYDegrees) << " " << camera.width << "x"
        << camera.height << "\n";
    out << "ambient " << hexVector(scene.ambientIntensity) << " background "
        << hexVector(scene.background) << "\n";
    for (const Light& light : scene.lights) out << "light " << lightText(light) << "\n";
    for (const Material& m : scene.materials)
        out << "material " << materialText(m) << "\n";
    for (const TriangleMesh& mesh : scene.meshes) {
        out << "mesh " << mesh.name << " " << mesh.positions.size() << " positions, "
            << mesh.triangles.size() << " triangles, thin " << optionalText(mesh.thin)
            << "\n";
    }
    for (const AnalyticSphere& s : scene.spheres) {
        out << "sphere " << s.name << hexVector(s.center) << hex(s.radius) << " "
            << s.materialId << "\n";
    }
    const RenderSettings& render = scene.settings;
    out << "render " << render.samplesPerPixel << " " << int(render.shading) << " "
        << render.overrideSpecular << int(render.specular) << " "
        << int(render.transparency) << " " << render.maxDepth << " " << int(render.bvh)
        << " " << render.shadows << " " << (render.fresnel ? int(*render.fresnel) : -1)
        << " " << hex(render.adcBailout) << "\n";
    out << "fog " << hex(scene.fog.density) << hexVector(scene.fog.color)
        << scene.fog.background << "\n";
    for (const std::string& warning : scene.warnings)
        out << "warning " << warning << "\n";
    return out.str();
}

void expectSameScene(const Scene& actual, const Scene& expected) {
    EXPECT_EQ(sceneText(actual), sceneText(expected));
    ASSERT_EQ(actual.meshes.size(), expected.meshes.size());
    for (size_t i = 0; i < actual.meshes.size(); ++i) {
        const TriangleMesh& a = actual.meshes[i];
        const TriangleMesh& b = expected.meshes[i];
        EXPECT_TRUE(a.positions == b.positions) << "mesh " << i;
        EXPECT_TRUE(a.normals == b.normals) << "mesh " << i;
        EXPECT_TRUE(a.triangles == b.triangles) << "mesh " << i;
        EXPECT_TRUE(a.materialIds == b.materialIds) << "mesh " << i;
    }
}

// What parsing gives: the scene's text, or the error's what().
std::string outcome(const std::string& scenePath, const SceneFiles& files) {
    try {
        return sceneText(parseSceneFile(scenePath, files));
    } catch (const SceneError& error) {
        return std::string("SceneError: ") + error.what();
    }
}

// --- the scene's files ---

TEST(SceneFiles, KeepingCopiesKeepsExactlyTheFilesRead) {
    const std::string scenePath = dataPath("scene_files.json");
    SceneFiles files = SceneFiles::keepingCopies();
    Scene scene = parseSceneFile(scenePath, files);
    EXPECT_EQ(scene.meshes.size(), 2u);
    EXPECT_EQ(stripLightsOf(scene.lights).size(), 1u);
    EXPECT_EQ(keys(files.copies()), expectedPaths(sourcePath("tests/scene/data")));
    // The bytes as they are on disk: the .gz compressed.
    for (const auto& [path, bytes] : files.copies())
        EXPECT_TRUE(bytes == fileBytes(path)) << path;
}

TEST(SceneFiles, TheFileSystemKeepsNothing) {
    SceneFiles files;
    parseSceneFile(dataPath("scene_files.json"), files);
    EXPECT_TRUE(files.copies().empty());
}

TEST(SceneFiles, CopiesAndTheirPackedFormParseToTheSameScene) {
    const std::string scenePath = dataPath("scene_files.json");
    SceneFiles kept = SceneFiles::keepingCopies();
    const Scene fromDisk = parseSceneFile(scenePath, kept);
    const Scene fromCopies = parseSceneFile(scenePath, SceneFiles(kept.copies()));
    expectSameScene(fromCopies, fromDisk);
    const Scene fromPacked = parseSceneFile(
        scenePath, SceneFiles(SceneFiles::unpack(SceneFiles::pack(kept.copies()))));
    expectSameScene(fromPacked, fromDisk);
    // And the same as a parse that keeps nothing.
    expectSameScene(fromDisk, parseSceneFile(scenePath));
}

TEST(SceneFiles, TheExampleScenesParseAlikeFromTheirCopies) {
    for (const char* name : {"scenes/cornell-box.json", "scenes/bunny.json"}) {
        SCOPED_TRACE(name);
        const std::string scenePath = sourcePath(name);
        SceneFiles kept = SceneFiles::keepingCopies();
        const Scene fromDisk = parseSceneFile(scenePath, kept);
        EXPECT_GE(kept.copies().size(), 2u);
        const std::string packed = SceneFiles::pack(kept.copies());
        expectSameScene(parseSceneFile(scenePath, SceneFiles(SceneFiles::unpack(packed))),
                        fromDisk);
    }
}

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

// loadObjMesh reads through SceneFiles too. The MTL is the OBJ's directory joined to its
// name, also when the directory's name has a ':' (which tinyobj::MaterialFileReader took
// for a list separator).
TEST(SceneFiles, LoadObjMeshFindsTheMtlInADirectoryNamedWithAColon) {
    TempDir dir;
    fs::create_directory(dir.path("a:b"));
    for (const char* name : {"materials.obj", "materials.mtl"})
        fs::copy_file(dataPath(name), dir.path(std::string("a:b/") + name));
    Scene scene;
    scene.materials.push_back(Material{"default"});
    SceneFiles files = SceneFiles::keepingCopies();
    loadObjMesh(dir.path("a:b/materials.obj"), Mat4(1.0f), "objects[0]", scene, files);
    EXPECT_EQ(scene.materials.size(), 14u);
    EXPECT_EQ(keys(files.copies()),
              (std::set<std::string>{dir.path("a:b/materials.obj"),
                                     dir.path("a:b/materials.mtl")}));
}

// Each file of the scene left out of the copies fails, or warns for the MTL, as the file
// missing from disk does; so does the scene file itself.
TEST(SceneFiles, AFileMissingFromTheCopiesIsAsMissingOnDisk) {
    TempDir dir;
    for (const char* name : kSceneFiles) fs::copy_file(dataPath(name), dir.path(name));
    const std::string scenePath = dir.path("scene_files.json");
    SceneFiles kept = SceneFiles::keepingCopies();
    const std::string complete = outcome(scenePath, kept);
    ASSERT_EQ(kept.copies().size(), std::size(kSceneFiles));
    for (const char* name : kSceneFiles) {
        SCOPED_TRACE(name);
        std::map<std::string, std::string> copies = kept.copies();
        ASSERT_EQ(copies.erase(dir.path(name)), 1u);
        const std::string fromCopies = outcome(scenePath, SceneFiles(copies));
        fs::rename(dir.path(name), dir.path("moved"));
        const std::string fromDisk = outcome(scenePath, SceneFiles());
        fs::rename(dir.path("moved"), dir.path(name));
        EXPECT_EQ(fromCopies, fromDisk);
        EXPECT_NE(fromCopies, complete);
    }
    const std::string noScene =
        outcome(scenePath, SceneFiles(std::map<std::string, std::string>()));
    EXPECT_EQ(noScene,
              "SceneError: " + scenePath + ": cannot open the scene file: no such file");
}

// Damaged gzip bytes in the copies fail as the same bytes on disk do: a SceneError at the
// mesh, with zlib's message.
TEST(SceneFiles, DamagedGzipCopiesFailAsOnDisk) {
    TempDir dir;
    for (const char* name : kSceneFiles) fs::copy_file(dataPath(name), dir.path(name));
    const std::string scenePath = dir.path("scene_files.json");
    const std::string gzPath = dir.path("tetra.obj.gz");
    const std::string good = fileBytes(gzPath);
    SceneFiles kept = SceneFiles::keepingCopies();
    parseSceneFile(scenePath, kept);
    std::string flipped = good;
    flipped[flipped.size() / 2] = char(flipped[flipped.size() / 2] ^ 0x55);
    std::string badCrc = good;
    badCrc[badCrc.size() - 8] = char(badCrc[badCrc.size() - 8] ^ 1);
    for (const std::string& damaged :
         {good.substr(0, good.size() / 2), good.substr(0, 2), flipped, badCrc}) {
        std::map<std::string, std::string> copies = kept.copies();
        copies[gzPath] = damaged;
        const std::string fromCopies = outcome(scenePath, SceneFiles(copies));
        writeBytes(gzPath, damaged);
        const std::string fromDisk = outcome(scenePath, SceneFiles());
        EXPECT_EQ(fromCopies, fromDisk);
        EXPECT_NE(fromCopies.find(
                      ": objects[1].file: cannot decompress mesh file: " + gzPath + ": "),
                  std::string::npos)
            << fromCopies;
    }
    writeBytes(gzPath, good);
}

// --- gzip files ---

// A .gz is inflated alike from the disk and from given copies (the bytes an MPI rank
// receives): one member, several members, a long text over several stored blocks.
TEST(SceneFilesGzip, InflatesAlikeFromDiskAndFromCopies) {
    TempDir dir;
    const std::string one = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
    std::string longText;
    for (int i = 0; i < 20000; ++i) longText += "v " + std::to_string(i) + " 0 0\n";
    const std::map<std::string, std::pair<std::string, std::string>> cases = {
        {"one.obj.gz", {storedGzip(one), one}},
        {"two.obj.GZ", {storedGzip(one) + storedGzip("f 3 2 1\n"), one + "f 3 2 1\n"}},
        {"long.obj.gz", {storedGzip(longText), longText}},
        // bytes after a member that start no other one are ignored, as gzread does
        {"tail.obj.gz", {storedGzip(one) + "trailing", one}},
    };
    std::map<std::string, std::string> copies;
    for (const auto& [name, gzipAndText] : cases) {
        writeBytes(dir.path(name), gzipAndText.first);
        copies[dir.path(name)] = gzipAndText.first;
    }
    ASSERT_GT(longText.size(), 65535u);
    for (const auto& [name, gzipAndText] : cases) {
        SCOPED_TRACE(name);
        EXPECT_EQ(inflated(SceneFiles(), dir.path(name)), gzipAndText.second);
        EXPECT_EQ(inflated(SceneFiles(copies), dir.path(name)), gzipAndText.second);
        // read() stays the bytes as stored
        std::string problem;
        EXPECT_EQ(SceneFiles(copies).read(dir.path(name), problem)->bytes(),
                  gzipAndText.first);
    }
}

// Only a .gz that starts as gzip is inflated; other files are as read.
TEST(SceneFilesGzip, OnlyGzipBytesNamedGzAreInflated) {
    const std::string gzip = storedGzip("f 1 2 3\n");
    SceneFiles files({{"a.obj", gzip}, {"b.obj.gz", "v 0 0 0\n"}});
    EXPECT_EQ(inflated(files, "a.obj"), gzip);
    EXPECT_EQ(inflated(files, "b.obj.gz"), "v 0 0 0\n");
    EXPECT_EQ(inflated(files, "c.obj.gz"), "problem: no such file");
}

// Damage is a GzipError naming the path with zlib's message; a text past the limit is
// one that says so.
TEST(SceneFilesGzip, DamageAndTheLimitAreGzipErrors) {
    const std::string text(1000, 'v');
    std::string badCrc = storedGzip(text);
    badCrc[badCrc.size() - 8] = char(badCrc[badCrc.size() - 8] ^ 1);
    const std::string cut = storedGzip(text).substr(0, 500);
    SceneFiles files(
        {{"crc.obj.gz", badCrc}, {"cut.obj.gz", cut}, {"ok.obj.gz", storedGzip(text)}});
    EXPECT_EQ(inflated(files, "crc.obj.gz"),
              "GzipError: crc.obj.gz: incorrect data check");
    EXPECT_EQ(inflated(files, "cut.obj.gz"),
              "GzipError: cut.obj.gz: unexpected end of file");
    // The limit holds for the compressed bytes (here 1023: stored blocks grow the text)
    // and for the text (tetra.obj.gz's compresses).
    const std::string ok = storedGzip(text);
    ASSERT_EQ(ok.size(), 1023u);
    EXPECT_EQ(inflated(files, "ok.obj.gz", 1023), text);
    EXPECT_EQ(
        inflated(files, "ok.obj.gz", 1022).rfind("GzipError (too large): ok.obj.gz: ", 0),
        0u);
    const std::string tetra = dataPath("tetra.obj.gz");
    const size_t textSize = inflated(SceneFiles(), tetra).size();
    ASSERT_GT(textSize - 1, fileBytes(tetra).size());
    EXPECT_EQ(inflated(SceneFiles(), tetra, textSize).size(), textSize);
    EXPECT_EQ(inflated(SceneFiles(), tetra, textSize - 1)
                  .rfind("GzipError (too large): " + tetra + ": decompresses to more", 0),
              0u);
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
    SceneFiles kept = SceneFiles::keepingCopies();
    parseSceneFile(dataPath("scene_files.json"), kept);
    EXPECT_EQ(SceneFiles::unpack(SceneFiles::pack(kept.copies())), kept.copies());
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
