// The quick look (scene/quick_look.h): the framing camera sees every corner of the
// bounds, near-degenerate, huge and far-off ones too, with a valid camera; the floor lies
// under the bounds; a turntable frame's eye is at its azimuth and the first frame's
// distance, the rig turned with it; the rig lights a grey diffuse sphere and box neither
// clipped nor dark; an OBJ read from a file gets the camera, rig, floor and hash, and
// reads alike from the bytes MPI ranks share.

#include "engine/scene/quick_look.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <glm/gtc/matrix_transform.hpp>
#include <iterator>
#include <string>
#include <variant>
#include <vector>

#include "engine/core/error.h"
#include "engine/raycast/render_raycast.h"
#include "engine/scene/camera.h"
#include "engine/scene/scene_file.h"
#include "engine/scene/settings.h"

namespace illum {
namespace {

namespace fs = std::filesystem;

// A scene holding one box mesh with the given world-space corners (a flat or point-like
// box when they coincide along some axis), as a model reads before the quick look.
Scene boxScene(const glm::dvec3& lower, const glm::dvec3& upper) {
    Scene scene;
    scene.materials.push_back(Material{"default"});
    TriangleMesh box = makeBox(Vec3(1.0f), 0);
    for (Vec3& p : box.positions) {
        glm::dvec3 t = glm::dvec3(p) + 0.5;  // 0..1
        p = Vec3(lower + t * (upper - lower));
    }
    scene.meshes.push_back(box);
    return scene;
}

std::vector<glm::dvec3> corners(const Bounds& bounds) {
    std::vector<glm::dvec3> all;
    for (int i = 0; i < 8; ++i) {
        all.push_back({i & 1 ? bounds.upper.x : bounds.lower.x,
                       i & 2 ? bounds.upper.y : bounds.lower.y,
                       i & 4 ? bounds.upper.z : bounds.lower.z});
    }
    return all;
}

// Where the camera sees scene-space point `p`: film position (x, y) in pixels, and
// whether it is in front of the eye.
struct Projection {
    double x = 0.0, y = 0.0;
    bool inFront = false;
};

Projection project(const Camera& camera, const glm::dvec3& p) {
    // filmOrigin + x filmRight + y filmDown = s (p - eye): solve for x, y and s.
    glm::dvec3 d = p - glm::dvec3(camera.eye());
    glm::dmat3 m(glm::dvec3(camera.filmRight()), glm::dvec3(camera.filmDown()), -d);
    glm::dvec3 xys = glm::inverse(m) * -glm::dvec3(camera.filmOrigin());
    return {xys.x, xys.y, xys.z > 0.0};
}

void expectValidCamera(const Scene& scene) {
    const CameraSettings& c = scene.camera;
    for (int i = 0; i < 3; ++i) {
        EXPECT_TRUE(std::isfinite(c.lookAt[i]));
        EXPECT_TRUE(std::isfinite(c.up[i]));
        EXPECT_TRUE(std::isfinite(scene.worldOrigin[i]));
    }
    EXPECT_EQ(c.eye, Vec3(0.0f));
    EXPECT_GT(glm::length(c.lookAt - c.eye), 0.0f);
    EXPECT_GT(glm::length(glm::cross(glm::normalize(c.lookAt - c.eye), c.up)), 1e-3f);
    EXPECT_FALSE(validate(c, scene.settings).has_value());
}

struct BoundsCase {
    const char* name;
    glm::dvec3 lower, upper;
    bool degenerate;  // too small to fill the image
};

const BoundsCase kBoundsCases[] = {
    {"unit cube", {-0.5, -0.5, -0.5}, {0.5, 0.5, 0.5}, false},
    {"flat quad in xz", {-1, 0, -1}, {1, 0, 1}, false},
    {"flat quad in xy", {-1, -1, 0}, {1, 1, 0}, false},
    {"thin rod", {-2, 0, 0}, {2, 0, 0}, false},
    {"tall pole", {0, 0, 0}, {0.1, 10, 0.1}, false},
    {"point at the origin", {0, 0, 0}, {0, 0, 0}, true},
    {"point far away", {3e5, -2e5, 1e5}, {3e5, -2e5, 1e5}, true},
    {"tiny far away", {1e5, 1e5, 1e5}, {1e5 + 1e-3, 1e5 + 1e-3, 1e5 + 1e-3}, true},
    {"huge", {-1e20, -1e20, -1e20}, {1e20, 2e20, 1e20}, false},
    {"far from the origin", {1e6, 2e6, -3e6}, {1e6 + 4, 2e6 + 1, -3e6 + 2}, false},
    {"tiny near the origin", {1e-6, 1e-6, 1e-6}, {2e-6, 3e-6, 2e-6}, false},
};

TEST(QuickLookCamera, SeesEveryCornerOfTheBounds) {
    for (const BoundsCase& c : kBoundsCases) {
        for (glm::ivec2 size :
             {glm::ivec2(640, 480), glm::ivec2(160, 480), glm::ivec2(1000, 100)}) {
            SCOPED_TRACE(std::string(c.name) + " at " + std::to_string(size.x) + "x" +
                         std::to_string(size.y));
            Scene scene = boxScene(c.lower, c.upper);
            const Bounds bounds = worldBounds(scene);
            scene.camera.width = size.x;
            scene.camera.height = size.y;
            placeCamera(scene, framingCamera(bounds, 0.0, size.x, size.y));
            expectValidCamera(scene);
            Camera camera(scene.camera, size.x, size.y);
            double minX = 1e300, maxX = -1e300, minY = 1e300, maxY = -1e300;
            for (const glm::dvec3& corner : corners(bounds)) {
                Projection p = project(camera, corner - scene.worldOrigin);
                EXPECT_TRUE(p.inFront);
                EXPECT_GE(p.x, 0.0);
                EXPECT_LE(p.x, double(size.x));
                EXPECT_GE(p.y, 0.0);
                EXPECT_LE(p.y, double(size.y));
                minX = std::min(minX, p.x), maxX = std::max(maxX, p.x);
                minY = std::min(minY, p.y), maxY = std::max(maxY, p.y);
            }
            // Framed, not lost in the middle: its longer projected extent is a good part
            // of the image's narrower side (the bounding sphere fits that side).
            if (!c.degenerate) {
                EXPECT_GT(std::max(maxX - minX, maxY - minY) / std::min(size.x, size.y),
                          0.3);
            }
            // The mesh, stored relative to the eye, is where the bounds say.
            const Bounds moved = worldBounds(scene);
            double tolerance = 1e-5 * bounds.radius() + 1e-6 * glm::length(bounds.upper);
            for (int i = 0; i < 3; ++i) {
                EXPECT_NEAR(moved.lower[i], bounds.lower[i], tolerance);
                EXPECT_NEAR(moved.upper[i], bounds.upper[i], tolerance);
            }
        }
    }
}

TEST(QuickLookCamera, FromTheDocumentedDirection) {
    const Bounds bounds = worldBounds(boxScene({-1, 0, -1}, {1, 2, 1}));
    const WorldCamera camera = framingCamera(bounds, 0.0, 640, 480);
    const glm::dvec3 toEye = glm::normalize(camera.eye - bounds.center());
    EXPECT_NEAR(std::asin(toEye.y) * 180.0 / M_PI, kQuickLookElevation, 1e-9);
    EXPECT_NEAR(std::atan2(toEye.x, toEye.z) * 180.0 / M_PI, kQuickLookAzimuth, 1e-9);
    EXPECT_GT(toEye.x, 0.0);  // from the right of the front (+z), and above
    EXPECT_GT(toEye.z, 0.0);
    EXPECT_EQ(camera.lookAt, bounds.center());
}

TEST(QuickLookCamera, EmptyModelStillGetsAValidCamera) {
    Scene scene;
    scene.materials.push_back(Material{"default"});
    const Bounds bounds = worldBounds(scene);
    EXPECT_TRUE(bounds.empty());
    placeCamera(scene, framingCamera(bounds, 0.0, 640, 480));
    addLightRig(scene, bounds);
    expectValidCamera(scene);
    ASSERT_EQ(scene.meshes.size(), 1u);  // the floor
}

TEST(QuickLookTurntable, FrameEyeAtItsAzimuthAndTheSameDistance) {
    const Bounds bounds = worldBounds(boxScene({2, -1, 5}, {3, 4, 6}));
    const glm::dvec3 center = bounds.center();
    const WorldCamera first = framingCamera(bounds, 0.0, 640, 480);
    const double distance = glm::length(first.eye - center);
    const int frames = 7;
    for (int k = 0; k < frames; ++k) {
        double offset = 360.0 * k / frames;
        const WorldCamera camera = framingCamera(bounds, offset, 640, 480);
        glm::dvec3 toEye = camera.eye - center;
        EXPECT_NEAR(glm::length(toEye), distance, 1e-9 * distance);
        EXPECT_NEAR(toEye.y, first.eye.y - center.y, 1e-9 * distance);  // same height
        double azimuth = std::atan2(toEye.x, toEye.z) * 180.0 / M_PI;
        double expected = std::remainder(kQuickLookAzimuth + offset, 360.0);
        EXPECT_NEAR(std::remainder(azimuth - expected, 360.0), 0.0, 1e-9) << k;
        EXPECT_EQ(camera.lookAt, center);
    }
}

TEST(QuickLookTurntable, RigTurnsWithTheCamera) {
    auto lit = [](double offset) {
        Scene scene = boxScene({-1, 0, -1}, {1, 1, 1});
        const Bounds bounds = worldBounds(scene);
        placeCamera(scene, framingCamera(bounds, offset, 640, 480));
        addLightRig(scene, bounds);
        return scene;
    };
    Scene a = lit(0.0), b = lit(90.0);
    ASSERT_EQ(a.lights.size(), 3u);
    ASSERT_EQ(b.lights.size(), 3u);
    glm::dmat3 turn = glm::dmat3(glm::rotate(glm::dmat4(1.0), M_PI / 2, {0.0, 1.0, 0.0}));
    for (size_t i = 0; i < 3; ++i) {
        glm::dvec3 da(std::get<DirectionalLight>(a.lights[i]).direction);
        glm::dvec3 db(std::get<DirectionalLight>(b.lights[i]).direction);
        EXPECT_NEAR(glm::length(turn * da - db), 0.0, 1e-6) << i;
    }
}

TEST(QuickLookFloor, UnderTheBoundsAndLargerThanThem) {
    for (const BoundsCase& c : kBoundsCases) {
        SCOPED_TRACE(c.name);
        Scene scene = boxScene(c.lower, c.upper);
        const Bounds bounds = worldBounds(scene);
        placeCamera(scene, framingCamera(bounds, 0.0, 640, 480));
        addLightRig(scene, bounds);
        ASSERT_EQ(scene.meshes.size(), 2u);
        const TriangleMesh& floor = scene.meshes[1];
        EXPECT_EQ(floor.name, kQuickLookFloorName);
        ASSERT_FALSE(floor.materialIds.empty());
        const Material& material = scene.materials.at(floor.materialIds[0]);
        EXPECT_EQ(material.name, kQuickLookFloorName);
        EXPECT_EQ(material.specular, Color(0.0f));
        Bounds floorBounds;
        floorBounds.lower = floorBounds.upper =
            scene.worldOrigin + glm::dvec3(floor.positions[0]);
        for (const Vec3& p : floor.positions) {
            glm::dvec3 world = scene.worldOrigin + glm::dvec3(p);
            floorBounds.lower = glm::min(floorBounds.lower, world);
            floorBounds.upper = glm::max(floorBounds.upper, world);
        }
        EXPECT_LT(floorBounds.upper.y, bounds.lower.y);
        EXPECT_GT(floorBounds.upper.y, bounds.lower.y - 0.1 * bounds.radius());
        EXPECT_LT(floorBounds.lower.x, bounds.lower.x);
        EXPECT_GT(floorBounds.upper.x, bounds.upper.x);
        EXPECT_LT(floorBounds.lower.z, bounds.lower.z);
        EXPECT_GT(floorBounds.upper.z, bounds.upper.z);
        EXPECT_EQ(floor.normals[0], Vec3(0.0f, 1.0f, 0.0f));
    }
}

// The pixels whose centre sees primitive ids [first, last), sRGB-free linear values.
std::vector<float> pixelsOf(const RenderResult& result, uint32_t first, uint32_t last) {
    std::vector<float> values;
    for (size_t i = 0; i < result.primitiveIds.size(); ++i) {
        uint32_t id = result.primitiveIds[i];
        if (id == kNoPrimitive || id < first || id >= last) continue;
        const Color& c = result.image.pixels()[i];
        values.push_back((c.r + c.g + c.b) / 3.0f);
    }
    std::sort(values.begin(), values.end());
    return values;
}

// A grey diffuse model in the rig: its visible pixels are lit, none clipped, none black.
void expectWellExposed(Scene scene, uint32_t first, uint32_t last) {
    const Bounds bounds = worldBounds(scene);
    scene.camera.width = 160;
    scene.camera.height = 120;
    placeCamera(scene, framingCamera(bounds, 0.0, 160, 120));
    addLightRig(scene, bounds);
    RenderOptions options;
    options.ids = true;
    RenderResult result = renderRaycast(scene, options);
    std::vector<float> model = pixelsOf(result, first, last);
    ASSERT_GT(model.size(), 160u * 120u / 10u);  // it fills a good part of the image
    float darkest = model.front(), brightest = model.back();
    float median = model[model.size() / 2];
    EXPECT_LT(brightest, 0.95f);  // not clipped white
    EXPECT_GT(brightest, 0.5f);   // the key light's side is bright
    EXPECT_GT(median, 0.2f);      // mostly well lit
    EXPECT_GT(darkest, 0.0f);     // the ambient leaves nothing pure black
    // The floor is lit too, with the model's shadow somewhere on it.
    uint32_t floorFirst = uint32_t(scene.triangleCount() - 2);
    std::vector<float> floor = pixelsOf(result, floorFirst, floorFirst + 2);
    ASSERT_FALSE(floor.empty());
    EXPECT_GT(floor[floor.size() / 2], 0.1f);
    EXPECT_LT(floor.back(), 0.95f);
    EXPECT_LT(floor.front(), 0.5f * floor[floor.size() / 2]);  // the key's shadow
}

TEST(QuickLookRig, GreyDiffuseSphereWellExposed) {
    Scene scene;
    scene.materials.push_back(Material{"default"});  // k_d 0.8, grey, no specular
    scene.spheres.push_back(AnalyticSphere{"ball", Vec3(1.0f, 2.0f, -3.0f), 1.5f, 0});
    // The sphere's id follows every triangle: the floor's two.
    expectWellExposed(scene, 2, 3);
}

TEST(QuickLookRig, GreyDiffuseBoxWellExposed) {
    expectWellExposed(boxScene({-1, 0, -1}, {1, 1.5, 1}), 0, 12);
}

class QuickLookFile : public ::testing::Test {
  protected:
    void SetUp() override {
        directory_ = fs::temp_directory_path() /
                     ("illum-quick-look-" + std::to_string(::getpid()));
        fs::create_directories(directory_);
        obj_ = (directory_ / "Tri.OBJ").string();
        std::ofstream(obj_) << "mtllib tri.mtl\nv 10 0 0\nv 12 0 0\nv 10 1 0\n"
                               "v 10 0 -1\nusemtl red\nf 1 2 3\nf 1 3 4\n";
        std::ofstream((directory_ / "tri.mtl").string())
            << "newmtl red\nKd 0.8 0.1 0.1\n";
    }
    void TearDown() override { fs::remove_all(directory_); }

    fs::path directory_;
    std::string obj_;
};

TEST_F(QuickLookFile, ObjGetsCameraRigFloorAndHash) {
    EXPECT_TRUE(isModelPath(obj_));
    QuickLookContents contents;
    Scene scene = loadQuickLook(obj_, SceneFiles(), {}, &contents);
    EXPECT_TRUE(contents.framed);
    EXPECT_TRUE(contents.rig);
    EXPECT_EQ(scene.sourcePath, obj_);
    std::ifstream in(obj_, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), {});
    EXPECT_EQ(scene.sourceHash, sourceHashOf(bytes));
    expectValidCamera(scene);
    EXPECT_EQ(scene.camera.width, 640);
    EXPECT_EQ(scene.camera.height, 480);
    EXPECT_EQ(scene.lights.size(), 3u);
    EXPECT_EQ(scene.ambientIntensity, Color(kQuickLookAmbient));
    ASSERT_EQ(scene.meshes.size(), 2u);  // the model and the floor
    ASSERT_EQ(scene.materials.size(), 3u);
    EXPECT_EQ(scene.materials[0].name, "default");
    EXPECT_EQ(scene.materials[1].name, "Tri.OBJ:red");
    EXPECT_EQ(scene.materials[2].name, kQuickLookFloorName);
    EXPECT_TRUE(scene.warnings.empty());
    // The eye is the world origin, the model around x = 11 in front of it.
    Camera camera(scene.camera, 640, 480);
    Projection p = project(camera, glm::dvec3(12, 0, 0) - scene.worldOrigin);
    EXPECT_TRUE(p.inFront);
}

TEST_F(QuickLookFile, TurntableFrameTurnsAboutTheModel) {
    Scene first = loadQuickLook(obj_);
    QuickLookOptions options;
    options.turntableDegrees = 90.0;
    Scene turned = loadQuickLook(obj_, SceneFiles(), options);
    glm::dvec3 center = glm::dvec3(first.camera.lookAt) + first.worldOrigin;
    glm::dvec3 a = first.worldOrigin - center, b = turned.worldOrigin - center;
    EXPECT_NEAR(glm::length(a), glm::length(b), 1e-6 * glm::length(a));
    EXPECT_NEAR(a.y, b.y, 1e-6 * glm::length(a));
    // A quarter turn about +y takes (x, z) to (z, -x).
    EXPECT_NEAR(b.x, a.z, 1e-6 * glm::length(a));
    EXPECT_NEAR(b.z, -a.x, 1e-6 * glm::length(a));
}

TEST_F(QuickLookFile, SameSceneFromSharedBytes) {
    SceneFiles disk = SceneFiles::keepingCopies();
    Scene scene = loadQuickLook(obj_, disk);
    SceneFiles given(SceneFiles::unpack(SceneFiles::pack(disk.copies())));
    Scene again = loadQuickLook(obj_, given);
    EXPECT_EQ(again.sourceHash, scene.sourceHash);
    EXPECT_EQ(again.worldOrigin, scene.worldOrigin);
    EXPECT_EQ(again.camera.lookAt, scene.camera.lookAt);
    ASSERT_EQ(again.meshes.size(), scene.meshes.size());
    for (size_t i = 0; i < scene.meshes.size(); ++i)
        EXPECT_EQ(again.meshes[i].positions, scene.meshes[i].positions);
}

TEST_F(QuickLookFile, RefusesACameraChoiceAndAMissingFile) {
    QuickLookOptions options;
    options.gltfCamera = "0";
    EXPECT_THROW(loadQuickLook(obj_, SceneFiles(), options), SceneError);
    try {
        loadQuickLook((directory_ / "none.obj").string());
        FAIL() << "a missing model loaded";
    } catch (const SceneError& e) {
        EXPECT_NE(std::string(e.what()).find("none.obj"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("cannot open the model file"),
                  std::string::npos)
            << e.what();
    }
}

TEST(QuickLookPaths, ModelExtensionsInAnyCase) {
    for (const char* path :
         {"a.obj", "b/c.OBJ", "d.obj.gz", "e.Obj.GZ", "f.gltf", "g.GLB"})
        EXPECT_TRUE(isModelPath(path)) << path;
    for (const char* path : {"a.json", "b.obj.json", "c.gz", "d.objx", "e.mtl", "obj"})
        EXPECT_FALSE(isModelPath(path)) << path;
}

}  // namespace
}  // namespace illum
