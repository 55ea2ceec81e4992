// Strip light paths from OBJ line elements (obj_file.h's readObjLinePath, through the
// scene file): chained in file order, equal to the inline points, relative indices, `g`
// groups and `usemtl`, and the errors, each naming the OBJ file and the JSON path.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/core/error.h"
#include "engine/scene/scene_file.h"

namespace illum {
namespace {

namespace fs = std::filesystem;

// A private directory under the system temporary directory, removed at the end.
class TempDir {
  public:
    TempDir() {
        std::string pattern = (fs::temp_directory_path() / "illum-strip-XXXXXX").string();
        if (!mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp failed");
        path_ = pattern;
    }
    ~TempDir() {
        std::error_code ignored;
        fs::remove_all(path_, ignored);
    }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;

    // Writes `text` to `name` in the directory; returns its path.
    std::string write(const std::string& name, const std::string& text) const {
        std::string path = (path_ / name).string();
        std::ofstream(path, std::ios::binary) << text;
        return path;
    }
    std::string path(const std::string& name) const { return (path_ / name).string(); }

  private:
    fs::path path_;
};

// Two curves as a modelling tool exports them: "letter-i" as edges, "letter-l" as an edge
// with texture coordinates, then one element of three vertices. The coordinates are
// floats, so the OBJ's (read in float) equal the scene file's (read in double).
const char* const kCurves = R"(# two strips' paths
v 0 0 0
v 0 0.5 0
v 0 1.25 0
vt 0 0
o letter-i
l 1 2
l 2 3
o letter-l
v 1 1 0
v 1 0 0
v 1.75 0 0
v 2.5 0 0.5
l 4/1 5/1
l 5 6 7
)";

// The same curves with relative indices, and letter-l's edge ends at a copy of vertex 5:
// elements chain by position too.
const char* const kRelativeCurves = R"(v 0 0 0
v 0 0.5 0
v 0 1.25 0
vt 0 0
o letter-i
l -3 -2
l -2 -1
o letter-l
v 1 1 0
v 1 0 0
l -2/-1 -1/-1
v 1 0 0
v 1.75 0 0
v 2.5 0 0.5
l -3 -2 -1
)";

const std::vector<Vec3> kLetterI = {{0, 0, 0}, {0, 0.5f, 0}, {0, 1.25f, 0}};
const std::vector<Vec3> kLetterL = {{1, 1, 0}, {1, 0, 0}, {1.75f, 0, 0}, {2.5f, 0, 0.5f}};

// The scene's eye, which every stored position is relative to.
const Vec3 kEye(0.5f, 2, 6);

std::string sceneWithLights(const std::string& lights) {
    return R"({"camera": {"eye": [0.5, 2, 6], "lookAt": [0, 0, 0]}, "lights": [)" +
           lights + "]}";
}

std::vector<Vec3> stored(const std::vector<Vec3>& world) {
    std::vector<Vec3> points;
    for (const Vec3& p : world) points.push_back(p - kEye);
    return points;
}

struct StripObjTest : ::testing::Test {
    TempDir dir;

    Scene parse(const std::string& lights) const {
        return parseSceneText(sceneWithLights(lights), dir.path("scene.json"));
    }

    SceneError error(const std::string& lights) const {
        try {
            parse(lights);
        } catch (const SceneError& error) {
            return error;
        }
        ADD_FAILURE() << "no SceneError for: " << lights;
        return SceneError("", "", "");
    }

    // The error of a strip whose points are `object` of an OBJ holding `obj`.
    SceneError objError(const std::string& obj, const std::string& object = "") const {
        dir.write("bad.obj", obj);
        std::string name = object.empty() ? "" : R"(, "object": ")" + object + "\"";
        return error(R"({"type": "strip", "points": {"file": "bad.obj")" + name + "}}");
    }
};

TEST_F(StripObjTest, TwoStripsShareOneFileAndEqualTheInlineForm) {
    dir.write("curves.obj", kCurves);
    Scene scene = parse(R"(
        {"type": "strip", "points": {"file": "curves.obj", "object": "letter-i"},
         "intensity": [[1, 0, 0], [0, 1, 0], [0, 0, 1]]},
        {"type": "point", "position": [0, 3, 0]},
        {"type": "strip", "points": {"file": "curves.obj", "object": "letter-l"},
         "curve": "smooth"},
        {"type": "strip", "points": [[0, 0, 0], [0, 0.5, 0], [0, 1.25, 0]]},
        {"type": "strip", "points": [[1, 1, 0], [1, 0, 0], [1.75, 0, 0], [2.5, 0, 0.5]]})");
    std::vector<const StripLight*> strips = stripLightsOf(scene.lights);
    ASSERT_EQ(strips.size(), 4u);
    EXPECT_EQ(scene.lights.size(), 5u);
    EXPECT_EQ(strips[0]->points, stored(kLetterI));
    EXPECT_EQ(strips[1]->points, stored(kLetterL));
    EXPECT_EQ(strips[0]->points, strips[2]->points);
    EXPECT_EQ(strips[1]->points, strips[3]->points);
    EXPECT_EQ(strips[0]->intensity.size(), 3u);  // one per chained point
    EXPECT_EQ(strips[1]->curve, StripCurve::Smooth);
    ASSERT_TRUE(strips[0]->path);
    EXPECT_DOUBLE_EQ(strips[0]->path->length(), 1.25);
    EXPECT_TRUE(scene.warnings.empty());
}

TEST_F(StripObjTest, RelativeIndicesAndTexcoordsReadAsAbsoluteOnes) {
    dir.write("relative.obj", kRelativeCurves);
    Scene scene = parse(R"(
        {"type": "strip", "points": {"file": "relative.obj", "object": "letter-i"}},
        {"type": "strip", "points": {"file": "relative.obj", "object": "letter-l"}})");
    std::vector<const StripLight*> strips = stripLightsOf(scene.lights);
    ASSERT_EQ(strips.size(), 2u);
    EXPECT_EQ(strips[0]->points, stored(kLetterI));
    EXPECT_EQ(strips[1]->points, stored(kLetterL));
}

// tinyobj rc10 drops a group with lines but no faces unless it is the last; the path
// reader keeps it, and `usemtl` between its elements neither splits nor repeats them.
TEST_F(StripObjTest, GroupsAndMaterialsNeitherLoseNorRepeatElements) {
    dir.write("materials.mtl", "newmtl red\nKd 1 0 0\nnewmtl blue\nKd 0 0 1\n");
    dir.write("groups.obj", R"(mtllib materials.mtl
v 0 0 0
v 0 0.5 0
v 0 1.25 0
g letter-i
usemtl red
l 1 2
usemtl blue
l 2 3
usemtl red
g   tail  
l 3 1
)");
    Scene scene = parse(R"(
        {"type": "strip", "points": {"file": "groups.obj", "object": "letter-i"}},
        {"type": "strip", "points": {"file": "groups.obj", "object": "tail"}})");
    std::vector<const StripLight*> strips = stripLightsOf(scene.lights);
    ASSERT_EQ(strips.size(), 2u);
    EXPECT_EQ(strips[0]->points, stored(kLetterI));
    EXPECT_EQ(strips[1]->points, stored({kLetterI[2], kLetterI[0]}));
}

// With faces and lines in one file, a mesh takes the faces and a strip the lines.
TEST_F(StripObjTest, WithoutAnObjectTheFilesOnlyCurveIsTakenAndMeshesKeepTheirFaces) {
    dir.write("mixed.obj", R"(v 0 0 0
v 1 0 0
v 0 1 0
o floor
f 1 2 3
l 1 2
o curve
l 3 2 1
)");
    std::string text = R"({"camera": {"eye": [0.5, 2, 6], "lookAt": [0, 0, 0]},
        "lights": [{"type": "strip", "points": {"file": "mixed.obj", "object": "curve"}}],
        "objects": [{"type": "mesh", "file": "mixed.obj"}]})";
    Scene scene = parseSceneText(text, dir.path("scene.json"));
    ASSERT_EQ(scene.meshes.size(), 1u);
    EXPECT_EQ(scene.meshes[0].triangleCount(), 1u);
    EXPECT_EQ(stripLightsOf(scene.lights).at(0)->points,
              stored({{0, 1, 0}, {1, 0, 0}, {0, 0, 0}}));

    dir.write("one.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\no floor\nf 1 2 3\no curve\nl 3 2\n");
    Scene one = parse(R"({"type": "strip", "points": {"file": "one.obj"}})");
    EXPECT_EQ(stripLightsOf(one.lights).at(0)->points, stored({{0, 1, 0}, {1, 0, 0}}));
}

TEST_F(StripObjTest, UnorderedOrBranchingElementsAreRejected) {
    SceneError unordered =
        objError("v 0 0 0\nv 1 0 0\nv 2 0 0\no c\nl 2 3\nl 1 2\n", "c");
    EXPECT_EQ(unordered.key(), "lights[0].points.object");
    EXPECT_EQ(unordered.message(),
              "object 'c': expected its line elements to form one chain, each starting "
              "where the one before ends (l 1 2, l 2 3, ...), but the l on line 6 starts "
              "at vertex 1 and the one before (line 5) ends at vertex 3");
    SceneError branching =
        objError("v 0 0 0\nv 1 0 0\nv 2 0 0\nv 1 1 0\no c\nl 1 2\nl 2 3\nl 2 4\n", "c");
    EXPECT_EQ(branching.key(), "lights[0].points.object");
    EXPECT_NE(
        branching.message().find(
            "the l on line 8 starts at vertex 2 and the one before (line 7) ends at "
            "vertex 3"),
        std::string::npos)
        << branching.message();
    // Without "object", the key is the points themselves.
    SceneError unnamed = objError("v 0 0 0\nv 1 0 0\nv 2 0 0\nl 2 3\nl 1 2\n");
    EXPECT_EQ(unnamed.key(), "lights[0].points");
    EXPECT_NE(unnamed.message().find("the lines before any o or g: expected"),
              std::string::npos)
        << unnamed.message();
}

TEST_F(StripObjTest, AMissingObjectOrOneWithoutLinesIsRejected) {
    dir.write("curves.obj", std::string(kCurves) + "o box\nf 1 2 4\n");
    SceneError missing = error(
        R"({"type": "strip", "points": {"file": "curves.obj", "object": "letter-x"}})");
    EXPECT_EQ(missing.key(), "lights[0].points.object");
    EXPECT_EQ(missing.message(),
              "expected the name of an object or group (o or g) in the file, got "
              "'letter-x'; objects with line elements (l): letter-i, letter-l");
    SceneError withoutLines =
        error(R"({"type": "strip", "points": {"file": "curves.obj", "object": "box"}})");
    EXPECT_EQ(withoutLines.message(),
              "expected an object with line elements (l), but object 'box' has none; "
              "objects with line elements (l): letter-i, letter-l");
    SceneError ambiguous =
        error(R"({"type": "strip", "points": {"file": "curves.obj"}})");
    EXPECT_EQ(ambiguous.key(), "lights[0].points");
    EXPECT_EQ(ambiguous.message(),
              "expected \"object\" naming one of the file's 2 objects with line elements "
              "(l): letter-i, letter-l");
    SceneError none = objError("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    EXPECT_EQ(none.key(), "lights[0].points");
    EXPECT_EQ(none.message(),
              "expected line elements (l) for the strip's path; the file has none");
}

TEST_F(StripObjTest, ErrorsNameTheObjFileAndTheJsonPath) {
    const std::string obj = dir.write("curves.obj", kCurves);
    SceneError missing = error(R"(
        {"type": "point", "position": [0, 3, 0]},
        {"type": "strip", "points": [[0, 0, 0], [1, 0, 0]]},
        {"type": "strip", "points": {"file": "curves.obj", "object": "letter-x"}})");
    EXPECT_EQ(missing.file(), obj);
    EXPECT_EQ(missing.key(), "lights[2].points.object");
    EXPECT_EQ(std::string(missing.what()),
              obj + ": lights[2].points.object: " + missing.message());
    // Problems of the file itself are at "file", as a mesh's.
    SceneError badIndex = objError("v 0 0 0\nv 1 0 0\nv 2 0 0\no c\nl 1 2\nl 2 9\n", "c");
    EXPECT_EQ(badIndex.file(), dir.path("bad.obj"));
    EXPECT_EQ(badIndex.key(), "lights[0].points.file");
    EXPECT_EQ(badIndex.message(),
              "the l on line 6 refers to vertex 9 but the file has 3 vertices");
    SceneError before = objError("v 0 0 0\no c\nl 1 -2\n", "c");
    EXPECT_EQ(before.message(),
              "the l on line 3 refers to a vertex before the first one but the file has "
              "1 vertices");
    SceneError zero = objError("v 0 0 0\nv 1 0 0\nl 0 1\n");
    EXPECT_EQ(zero.key(), "lights[0].points.file");
    EXPECT_NE(zero.message().find("cannot parse the OBJ"), std::string::npos);
    SceneError noFile = error(R"({"type": "strip", "points": {"file": "none.obj"}})");
    EXPECT_EQ(noFile.file(), dir.path("scene.json"));
    EXPECT_EQ(noFile.key(), "lights[0].points.file");
    EXPECT_NE(noFile.message().find("cannot open mesh file"), std::string::npos);
    SceneError unknownKey =
        error(R"({"type": "strip", "points": {"file": "curves.obj", "name": "c"}})");
    EXPECT_EQ(unknownKey.key(), "lights[0].points.name");
    SceneError notPoints = error(R"({"type": "strip", "points": 5})");
    EXPECT_EQ(notPoints.message(),
              R"(expected an array of at least 2 points [x, y, z], or {"file": "x.obj", )"
              R"("object": "name"}, got 5)");
}

// Fewer than 2 points and zero length apply to an OBJ's points as to inline ones.
TEST_F(StripObjTest, TheInlineChecksApplyToObjPoints) {
    SceneError onePoint = objError("v 0 0 0\nv 1 0 0\no c\nl 1\n", "c");
    EXPECT_EQ(onePoint.file(), dir.path("bad.obj"));
    EXPECT_EQ(onePoint.key(), "lights[0].points.object");
    EXPECT_EQ(onePoint.message(),
              "expected line elements giving at least 2 points, got 1");
    SceneError zeroLength = objError("v 0 0 0\nv 0 0 0\no c\nl 1 2\nl 2 1\n", "c");
    EXPECT_EQ(zeroLength.key(), "lights[0].points.object");
    EXPECT_EQ(zeroLength.message(), "the strip has zero length: every point is the same");
    dir.write("curves.obj", kCurves);
    SceneError count = error(R"({"type": "strip", "intensity": [[1, 0, 0], [0, 1, 0]],
        "points": {"file": "curves.obj", "object": "letter-l"}})");
    EXPECT_EQ(count.key(), "lights[0].intensity");
    EXPECT_EQ(count.message(),
              "expected one colour, or one per point (4), got 2 colours");
}

}  // namespace
}  // namespace illum
