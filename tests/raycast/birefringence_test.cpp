// Beyond the chapter (its §V.B-iv-a aside): a birefringent plate rendered. The doubled
// image's offset against t tan(rho), the isotropic limit against refractiveIndex, the
// split's halves against maxDepth and render.adcBailout, the object's turn of its axis.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <glm/gtc/matrix_transform.hpp>
#include <utility>
#include <vector>

#include "engine/raycast/render_raycast.h"
#include "engine/scene/scene_file.h"
#include "tests/test_support.h"

namespace illum {
namespace {

constexpr float kOrdinary = 1.658f, kExtraordinary = 1.486f;  // calcite
constexpr float kThickness = 1.0f;
constexpr float kEyeHeight = 60.0f;
constexpr int kWidth = 1024, kHeight = 16;
// The field at the floor: 1024 columns over 5.12 units, 0.005 a pixel.
constexpr double kPixelSize = 0.005;

Material plain(float ambient) {
    Material m;
    m.ambient = Color(ambient);
    m.diffuse = Color(0.0f);
    return m;
}

Material calcite(Vec3 axis, float ordinary = kOrdinary,
                 float extraordinary = kExtraordinary) {
    Material m = plain(0.0f);
    m.transparency = 1.0f;  // passes everything on
    m.refractiveIndex = ordinary;
    m.extraordinaryIndex = extraordinary;
    m.opticAxis = glm::normalize(axis);
    return m;
}

TriangleMesh translated(TriangleMesh mesh, Vec3 offset) {
    for (Vec3& p : mesh.positions) p += offset;
    return mesh;
}

// Looking straight down on a thin bright line (along z, at x = 0) on a black floor,
// through a plate of thickness 1 lying just above it. Only ambient light: the line's
// image is its k_a I_a times what the plate passes on.
Scene plateOverLine(const Material& plate) {
    Scene scene;
    scene.camera = CameraSettings{
        Vec3(0, kEyeHeight, 0),
        Vec3(0.0f),
        Vec3(0, 0, -1),
        float(2.0 * std::atan(0.5 * kHeight * kPixelSize / kEyeHeight) * 180.0 / M_PI),
        kWidth,
        kHeight};
    scene.ambientIntensity = Color(1.0f);
    scene.materials = {plain(0.0f), plain(1.0f), plate};
    scene.settings.transparency = TransparencyModel::Refract;
    scene.meshes.push_back(makeQuad(Vec2(20.0f), 0));
    scene.meshes.push_back(
        translated(makeQuad(Vec2(0.04f, 6.0f), 1), Vec3(0, 0.001f, 0)));
    scene.meshes.push_back(translated(makeBox(Vec3(8.0f, kThickness, 8.0f), 2),
                                      Vec3(0, 0.002f + 0.5f * kThickness, 0)));
    return scene;
}

// The line's images along the middle row: each run of bright pixels, by its centroid
// (in pixels) and its total.
struct LineImage {
    double centre, total;
};

std::vector<LineImage> lineImages(const Image& image) {
    std::vector<LineImage> images;
    const int row = image.height() / 2;
    bool inside = false;
    for (int x = 0; x < image.width(); ++x) {
        Color c = image.pixels()[size_t(row) * image.width() + x];
        double value = (c.r + c.g + c.b) / 3.0;
        if (value > 1e-4) {  // the floor is black: 0
            if (!inside) images.push_back({0.0, 0.0});
            inside = true;
            images.back().centre += value * (x + 0.5);
            images.back().total += value;
        } else {
            inside = false;
        }
    }
    for (LineImage& seen : images) seen.centre /= seen.total;
    return images;
}

TEST(Birefringence, PlateDoublesALineByThicknessTimesTanRho) {
    // The optic axis 45 degrees from the plate's normal, in the xy-plane: at normal
    // incidence the extraordinary ray walks off along x by rho, and leaves the plate
    // parallel to the ordinary one, t tan(rho) from it.
    // 8 x 8 samples a pixel: the images' edges, and so their centroids, to 1/8 pixel.
    Scene scene = plateOverLine(calcite(Vec3(1, 1, 0)));
    scene.settings.samplesPerPixel = 64;
    Image doubled = renderRaycast(scene).image;
    std::vector<LineImage> images = lineImages(doubled);
    ASSERT_EQ(images.size(), 2u);
    double no2 = kOrdinary * kOrdinary, ne2 = kExtraordinary * kExtraordinary;
    double tanRho = (no2 - ne2) * 0.5 / (0.5 * ne2 + 0.5 * no2);  // theta = 45 degrees
    // Pixels are kPixelSize apart at the floor through air; through the plate a ray's
    // tilt shrinks to about 1/n of it, so the view magnifies by D / (D - t + t / n), n
    // between n_e and n_o for the extraordinary ray: 0.55% to 0.66% here.
    double offset = (images[1].centre - images[0].centre) * kPixelSize;
    double depthInAir = kEyeHeight - kThickness - 0.001;  // to the line, less the plate
    auto seenThrough = [&](double index) {
        return kThickness * tanRho * kEyeHeight / (depthInAir + kThickness / index);
    };
    EXPECT_GT(offset, seenThrough(kExtraordinary) * (1.0 - 1e-3));
    EXPECT_LT(offset, seenThrough(kOrdinary) * (1.0 + 1e-3));
    // Each image carries half of K_t: the two together are the one the isotropic plate
    // shows, and that one sits where the line is.
    EXPECT_NEAR(images[0].total, images[1].total, 0.01 * images[0].total);
    scene.materials[2].extraordinaryIndex = kOrdinary;
    Image single = renderRaycast(scene).image;
    std::vector<LineImage> one = lineImages(single);
    ASSERT_EQ(one.size(), 1u);
    EXPECT_NEAR(one[0].centre, 0.5 * kWidth, 0.05);
    EXPECT_NEAR(images[0].total + images[1].total, one[0].total, 0.01 * one[0].total);
    // The ordinary image stays on the line; the extraordinary one moved off it.
    double ordinaryCentre = std::abs(images[0].centre - 0.5 * kWidth) <
                                    std::abs(images[1].centre - 0.5 * kWidth)
                                ? images[0].centre
                                : images[1].centre;
    EXPECT_NEAR(ordinaryCentre, 0.5 * kWidth, 0.05);
}

TEST(Birefringence, AxisAlongTheNormalOrTheLineShowsOneImage) {
    // Along the normal: no walk-off at normal incidence. Across it along z: the walk-off
    // is along the line, which hides it.
    for (Vec3 axis : {Vec3(0, 1, 0), Vec3(0, 1, 1)}) {
        EXPECT_EQ(lineImages(renderRaycast(plateOverLine(calcite(axis))).image).size(),
                  1u);
    }
}

TEST(Birefringence, TheObjectTurnsItsAxis) {
    // Turned 90 degrees about y, the axis (1, 1, 0) becomes (0, 1, -1): along the line.
    Scene turned = plateOverLine(calcite(Vec3(1, 1, 0)));
    turned.meshes.back().orientation =
        Mat3(glm::rotate(Mat4(1.0f), glm::radians(90.0f), Vec3(0, 1, 0)));
    EXPECT_EQ(lineImages(renderRaycast(turned).image).size(), 1u);
    // And the scene file gives an object's mesh its transform's turn.
    Scene parsed = parseSceneText(R"({
        "camera": {"eye": [0, 1, 5], "lookAt": [0, 0, 0]},
        "materials": {"calcite": {"transparency": 1, "ordinaryIndex": 1.658,
                                  "extraordinaryIndex": 1.486, "opticAxis": [2, 2, 0]}},
        "objects": [{"type": "box", "material": "calcite",
                     "transform": {"rotate": [0, 90, 0], "scale": 2}}]})",
                                  "turned.json");
    const Material& material = parsed.materials[1];
    EXPECT_NEAR(glm::distance(material.opticAxis, glm::normalize(Vec3(1, 1, 0))), 0.0f,
                1e-6f);
    Vec3 axis = sceneOpticAxis(material, parsed.meshes[0].orientation);
    EXPECT_NEAR(glm::distance(axis, glm::normalize(Vec3(0, 1, -1))), 0.0f, 1e-6f);
}

// Without a birefringent material's split, the same plate, n = n_o.
Scene isotropicTwin(Scene scene) {
    scene.materials[2].extraordinaryIndex = 0.0f;
    return scene;
}

TEST(Birefringence, EqualIndicesRenderAsRefractiveIndex) {
    // A turned block and a ball over the line and a lit floor, seen obliquely: every
    // ray refracts, reflects totally and meets the faces at every angle.
    Scene scene = plateOverLine(calcite(Vec3(0.3f, 1, -0.5f), 1.5f, 1.5f));
    scene.camera = CameraSettings{Vec3(3, 5, 6), Vec3(0.0f), Vec3(0, 1, 0), 40, 160, 120};
    scene.materials[0] = plain(0.2f);
    scene.materials[0].diffuse = Color(0.6f);
    scene.lights = {PointLight{Color(0.8f), Vec3(3, 8, 2), Attenuation{}}};
    scene.meshes.back() =
        translated(makeBox(Vec3(1.5f, 1.0f, 2.0f), 2), Vec3(0, 0.6f, 0));
    scene.meshes.back().orientation =
        Mat3(glm::rotate(Mat4(1.0f), glm::radians(30.0f), Vec3(1, 0, 0)));
    scene.spheres = {AnalyticSphere{"ball", Vec3(-1.6f, 0.8f, 0.5f), 0.8f, 2}};
    scene.settings.maxDepth = 6;
    RenderResult crystal = renderRaycast(scene);
    RenderResult isotropic = renderRaycast(isotropicTwin(scene));
    // Each split traces both halves; the isotropic material one ray.
    EXPECT_GT(crystal.stats.secondaryRays, isotropic.stats.secondaryRays);
    size_t differing = 0;
    double largest = 0.0;
    for (size_t i = 0; i < crystal.image.pixels().size(); ++i) {
        Vec3 d = glm::abs(crystal.image.pixels()[i] - isotropic.image.pixels()[i]);
        double worst = std::max({d.x, d.y, d.z});
        largest = std::max(largest, worst);
        differing += worst > 1e-5;
    }
    // Two computations of one direction agree to rounding; a ray grazing an edge may
    // still fall on the other side of it, in a few pixels.
    EXPECT_LE(differing, crystal.image.pixels().size() / 500) << "largest " << largest;
}

TEST(Birefringence, BothHalvesCountAgainstTheDepthLimit) {
    Scene scene = plateOverLine(calcite(Vec3(1, 1, 0)));
    scene.settings.maxDepth = 1;
    RenderResult crystal = renderRaycast(scene);
    RenderResult isotropic = renderRaycast(isotropicTwin(scene));
    // Every pixel sees the plate: one transmitted ray each, two where it splits, none
    // past the depth limit at the plate's bottom face.
    const uint64_t pixels = uint64_t(kWidth) * kHeight;
    EXPECT_EQ(isotropic.stats.secondaryRays, pixels);
    EXPECT_EQ(crystal.stats.secondaryRays, 2 * pixels);
    EXPECT_EQ(crystal.stats.depthCutoffs, 2 * isotropic.stats.depthCutoffs);
}

TEST(Birefringence, EachHalfMeetsTheBailoutWithHalfTheWeight) {
    Scene scene = plateOverLine(calcite(Vec3(1, 1, 0)));
    scene.settings.adcBailout = 0.6f;  // above each half's 0.5, below K_t = 1
    RenderResult crystal = renderRaycast(scene);
    RenderResult isotropic = renderRaycast(isotropicTwin(scene));
    const uint64_t pixels = uint64_t(kWidth) * kHeight;
    EXPECT_EQ(crystal.stats.secondaryRays, 0u);
    EXPECT_EQ(crystal.stats.bailouts, 2 * pixels);
    EXPECT_EQ(isotropic.stats.bailouts, 0u);
    EXPECT_EQ(isotropic.stats.secondaryRays, 2 * pixels);  // in and out
}

TEST(Birefringence, TheBlendModelIgnoresIt) {
    Scene scene = plateOverLine(calcite(Vec3(1, 1, 0)));
    scene.settings.transparency = TransparencyModel::Blend;
    RenderResult crystal = renderRaycast(scene);
    RenderResult isotropic = renderRaycast(isotropicTwin(scene));
    EXPECT_EQ(crystal.stats.secondaryRays, isotropic.stats.secondaryRays);
    ASSERT_EQ(crystal.image.pixels().size(), isotropic.image.pixels().size());
    EXPECT_EQ(0,
              std::memcmp(crystal.image.pixels().data(), isotropic.image.pixels().data(),
                          crystal.image.pixels().size() * sizeof(Color)));
}

TEST(Birefringence, ExtremeIndicesStayFinite) {
    // Indices 1000 times apart, either way, and an axis almost along the face: waves
    // near grazing, total internal reflection at most faces.
    for (auto [ordinary, extraordinary] : {std::pair{0.05f, 50.0f}, {50.0f, 0.05f}}) {
        Scene scene =
            plateOverLine(calcite(Vec3(1, 1e-3f, 0.3f), ordinary, extraordinary));
        scene.camera =
            CameraSettings{Vec3(3, 5, 6), Vec3(0.0f), Vec3(0, 1, 0), 40, 64, 48};
        scene.settings.maxDepth = 12;
        RenderResult result = renderRaycast(scene);
        EXPECT_EQ(result.stats.nonFinitePixels, 0u);
        EXPECT_TRUE(testing::allFinite(result.image));
        EXPECT_GT(result.stats.totalInternalReflections, 0u);
    }
}

}  // namespace
}  // namespace illum
