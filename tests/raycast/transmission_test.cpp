// Lecture 07 §V-VI rendered: the K_t blend, refraction against the basic model, the
// depth limit and fog, through invariants and closed forms.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <optional>

#include "engine/math/transform.h"
#include "engine/raycast/render_raycast.h"
#include "tests/test_scenes.h"

namespace illum {
namespace {

Material matte(Color diffuse) {
    Material m;
    m.ambient = diffuse;
    m.diffuse = diffuse;
    return m;
}

TriangleMesh placed(TriangleMesh mesh, const Transform& transform) {
    Mat4 m = worldFromObject(transform);
    Mat3 n = glm::transpose(glm::inverse(Mat3(m)));
    for (Vec3& p : mesh.positions) p = transformPoint(m, p);
    for (Vec3& v : mesh.normals) v = glm::normalize(n * v);
    return mesh;
}

// A striped back wall and floor behind a glass sphere and a tilted glass slab.
Scene glassScene(float kt, float index) {
    Scene scene;
    scene.camera =
        CameraSettings{Vec3(0, 1.5f, 6), Vec3(0, 0.8f, 0), Vec3(0, 1, 0), 40.0f, 96, 64};
    scene.ambientIntensity = Color(0.3f);
    scene.background = Color(0.2f, 0.3f, 0.5f);
    scene.materials = {matte(Color(0.8f)), matte(Color(0.8f, 0.1f, 0.1f)),
                       testing::glassMaterial(kt, index)};
    scene.lights = {PointLight{Color(0.8f), Vec3(3, 5, 4), Attenuation{}}};
    scene.meshes.push_back(placed(makeQuad(Vec2(10, 10), 0), Transform{}));
    for (int i = -3; i <= 3; ++i) {
        scene.meshes.push_back(
            placed(makeBox(Vec3(0.3f, 3, 0.1f), 1),
                   Transform{Vec3(0.8f * float(i), 1.5f, -2), Vec3(0.0f), Vec3(1.0f)}));
    }
    scene.spheres = {AnalyticSphere{"ball", Vec3(-0.8f, 1, 0), 0.9f, 2}};
    scene.meshes.push_back(
        placed(makeBox(Vec3(1.2f, 1.6f, 0.4f), 2),
               Transform{Vec3(1.3f, 0.9f, 0.5f), Vec3(0, 35, 0), Vec3(1.0f)}));
    return scene;
}

double rmse(const Image& a, const Image& b) {
    double sum = 0.0;
    for (size_t i = 0; i < a.pixels().size(); ++i) {
        Vec3 d = a.pixels()[i] - b.pixels()[i];
        sum += glm::dot(d, d) / 3.0;
    }
    return std::sqrt(sum / double(a.pixels().size()));
}

TEST(Transmission, EtaOneMakesRefractAndBlendAlike) {
    Scene scene = glassScene(0.9f, 1.0f);
    scene.settings.transparency = TransparencyModel::Refract;
    RenderResult refract = renderRaycast(scene);
    scene.settings.transparency = TransparencyModel::Blend;
    RenderResult blend = renderRaycast(scene);
    EXPECT_GT(refract.stats.secondaryRays, 0u);
    EXPECT_EQ(refract.stats.secondaryRays, blend.stats.secondaryRays);
    EXPECT_LT(rmse(refract.image, blend.image), 1e-5);
    // With glass, the two models differ clearly.
    Scene glassy = glassScene(0.9f, 1.5f);
    Image bent = renderRaycast(glassy).image;
    glassy.settings.transparency = TransparencyModel::Blend;
    EXPECT_GT(rmse(bent, renderRaycast(glassy).image), 0.01);
}

TEST(Transmission, ZeroKtIsTheOpaqueImageAndTracesNoSecondaryRay) {
    Scene clear = glassScene(0.0f, 1.5f);
    RenderResult result = renderRaycast(clear);
    EXPECT_EQ(result.stats.secondaryRays, 0u);
    Scene opaque = clear;
    opaque.materials[2].refractiveIndex = 1.0f;  // nothing transparent left to tell apart
    Image expected = renderRaycast(opaque).image;
    EXPECT_EQ(0, std::memcmp(result.image.pixels().data(), expected.pixels().data(),
                             expected.pixels().size() * sizeof(Color)));
}

TEST(Transmission, ClearSlabWithEtaOneIsInvisible) {
    // K_t = 1, k_s = 0 and nothing of its own: the slab only passes light on.
    Scene with = glassScene(1.0f, 1.0f);
    with.spheres.clear();
    with.materials[2] = Material{};
    with.materials[2].ambient = with.materials[2].diffuse = Color(0.0f);
    with.materials[2].transparency = 1.0f;
    Scene without = with;
    without.meshes.pop_back();
    RenderResult seen = renderRaycast(with);
    EXPECT_GT(seen.stats.secondaryRays, 0u);
    EXPECT_LT(rmse(seen.image, renderRaycast(without).image), 1e-4);
}

TEST(Transmission, DepthLimitSeesTheBackgroundNeverBlack) {
    Scene scene = glassScene(0.9f, 1.5f);
    scene.settings.maxDepth = 0;
    RenderOptions options;
    options.ids = true;
    RenderResult limited = renderRaycast(scene, options);
    EXPECT_EQ(limited.stats.secondaryRays, 0u);
    EXPECT_GT(limited.stats.depthCutoffs, 0u);
    // Where glass is seen: (1 - K_t) I_refl + K_t Tf background, I_refl the opaque
    // shading.
    Scene opaque = scene;
    opaque.materials[2].transparency = 0.0f;
    Image reflected = renderRaycast(opaque).image;
    uint32_t glassFirst =
        uint32_t(scene.triangleCount() - scene.meshes.back().triangleCount());
    int glassPixels = 0;
    for (size_t i = 0; i < limited.primitiveIds.size(); ++i) {
        uint32_t id = limited.primitiveIds[i];
        if (id == kNoPrimitive || id < glassFirst) {
            EXPECT_EQ(limited.image.pixels()[i],
                      reflected.pixels()[i]);  // opaque: untouched
            continue;
        }
        Color expected = 0.1f * reflected.pixels()[i] + 0.9f * scene.background;
        EXPECT_NEAR(glm::length(limited.image.pixels()[i] - expected), 0.0f, 1e-5f);
        ++glassPixels;
    }
    EXPECT_GT(glassPixels, 100);
    // Deep limits stay finite and trace more.
    scene.settings.maxDepth = 100;
    RenderResult deep = renderRaycast(scene);
    EXPECT_EQ(deep.stats.nonFinitePixels, 0u);
    EXPECT_GT(deep.stats.secondaryRays, limited.stats.secondaryRays);
}

TEST(Transmission, DenseGlassAtGrazingAnglesReflectsTotally) {
    Scene scene = glassScene(0.9f, 2.4f);  // diamond: critical angle 24.6 degrees
    RenderOptions options;
    options.diagnostics = true;
    RenderResult result = renderRaycast(scene, options);
    EXPECT_GT(result.stats.totalInternalReflections, 0u);
    EXPECT_EQ(result.stats.nonFinitePixels, 0u);
    uint64_t secondary = 0, reflections = 0;
    for (const PathCounters& c : result.diagnostics) {
        secondary += c.secondaryRays;
        reflections += c.totalInternalReflections;
    }
    EXPECT_EQ(secondary, result.stats.secondaryRays);
    EXPECT_EQ(reflections, result.stats.totalInternalReflections);
}

TEST(Transmission, SameBytesAtAnyThreadCount) {
    Scene scene = glassScene(0.8f, 1.33f);
    scene.settings.samplesPerPixel = 4;
    scene.fog = Fog{0.1f, Color(0.7f), true};
    RenderOptions one, two;
    one.threads = 1;
    two.threads = 2;
    Image a = renderRaycast(scene, one).image, b = renderRaycast(scene, two).image;
    EXPECT_EQ(0, std::memcmp(a.pixels().data(), b.pixels().data(),
                             a.pixels().size() * sizeof(Color)));
}

// An emissive wall facing the camera at distance d: only the fog formula is left.
Scene wallScene(float distance) {
    Scene scene;
    scene.camera =
        CameraSettings{Vec3(0.0f), Vec3(0, 0, -1), Vec3(0, 1, 0), 30.0f, 33, 33};
    Material glow;
    glow.ambient = glow.diffuse = glow.specular = Color(0.0f);
    glow.emission = Color(0.9f, 0.5f, 0.1f);
    scene.materials = {glow};
    scene.meshes = {placed(makeQuad(Vec2(100, 100), 0),
                           Transform{Vec3(0, 0, -distance), Vec3(90, 0, 0), Vec3(1.0f)})};
    scene.background = Color(0.0f, 0.0f, 1.0f);
    return scene;
}

TEST(Fog, ZeroDensityEqualsNoFog) {
    Scene scene = glassScene(0.9f, 1.5f);
    Image clear = renderRaycast(scene).image;
    scene.fog = Fog{0.0f, Color(1, 0, 1), true};
    Image zero = renderRaycast(scene).image;
    EXPECT_EQ(0, std::memcmp(clear.pixels().data(), zero.pixels().data(),
                             clear.pixels().size() * sizeof(Color)));
}

TEST(Fog, WallAtKnownDistanceHasTheFormulasValue) {
    float distance = 7.0f, density = 0.15f;
    Scene scene = wallScene(distance);
    scene.fog = Fog{density, Color(0.3f, 0.6f, 0.9f), true};
    Image image = renderRaycast(scene).image;
    float f = std::exp(-density * distance);
    Color expected = f * scene.materials[0].emission + (1.0f - f) * scene.fog.color;
    Color centre = image.at(16, 16);  // the ray along the axis: d exactly
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(centre[c], expected[c], 1e-5f);
    // Off-axis pixels are farther, so foggier.
    EXPECT_LT(glm::length(image.at(0, 0) - scene.fog.color),
              glm::length(centre - scene.fog.color));
}

TEST(Fog, VeryDenseFogIsTheFogColour) {
    Scene scene = wallScene(5.0f);
    scene.fog = Fog{1e6f, Color(0.3f, 0.6f, 0.9f), true};
    Image image = renderRaycast(scene).image;
    EXPECT_NEAR(glm::length(image.at(16, 16) - scene.fog.color), 0.0f, 1e-6f);
}

TEST(Fog, MissedRaysFollowTheBackgroundRule) {
    Scene scene = wallScene(5.0f);
    scene.meshes.clear();
    scene.fog = Fog{0.01f, Color(0.3f, 0.6f, 0.9f), true};
    EXPECT_EQ(renderRaycast(scene).image.at(3, 3), scene.fog.color);
    scene.fog.background = false;
    EXPECT_EQ(renderRaycast(scene).image.at(3, 3), scene.background);
}

TEST(Fog, SegmentsInsideGlassAreNotFogged) {
    // A thick clear slab (eta 1, K_t 1) in front of the wall: the ray's path in air is
    // shorter by the slab's thickness, so the wall looks as if it were nearer.
    float distance = 8.0f, thickness = 3.0f, density = 0.2f;
    Scene scene = wallScene(distance);
    Material clear;
    clear.ambient = clear.diffuse = Color(0.0f);
    clear.transparency = 1.0f;
    scene.materials.push_back(clear);
    scene.meshes.push_back(placed(makeBox(Vec3(20, 20, thickness), 1),
                                  Transform{Vec3(0, 0, -4), Vec3(0.0f), Vec3(1.0f)}));
    scene.fog = Fog{density, Color(0.3f, 0.6f, 0.9f), true};
    Image image = renderRaycast(scene).image;
    float f = std::exp(-density * (distance - thickness));
    Color expected = f * scene.materials[0].emission + (1.0f - f) * scene.fog.color;
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(image.at(16, 16)[c], expected[c], 2e-4f);
}

// Lecture 07 §V.B: inside a glass sphere a ray just past the critical angle meets the
// surface at the same angle at every bounce, so it stays totally reflected until the
// depth limit. The eye sits inside, at distance b from the centre, looking across: the
// one pixel's ray has sin(theta_i) = b / R at every hit. (Rays far from the eye carry
// the float rounding of their coordinates, a few ulps of the distance, into b.)
TEST(TotalInternalReflection, ARayJustPastTheCriticalAngleStaysTrapped) {
    const float index = 1.5f;
    const int maxDepth = 100;
    // The eye at the origin, as parsed scenes put it (Scene::worldOrigin).
    for (float radius : {1e-3f, 1.0f, 1e3f}) {
        for (double margin : {1e-5, 1e-4, 1e-3, -1e-4}) {
            double sinTheta = (1.0 / index) * (1.0 + margin);  // past the critical angle
            Scene scene;
            scene.camera =
                CameraSettings{Vec3(0.0f), Vec3(1, 0, 0), Vec3(0, 1, 0), 10.0f, 1, 1};
            scene.materials = {testing::glassMaterial(0.9f, index)};
            Vec3 centre(0.0f, -float(sinTheta * radius), 0.0f);
            scene.spheres = {AnalyticSphere{"glass", centre, radius, 0}};
            scene.settings.maxDepth = maxDepth;
            RenderOptions options;
            options.diagnostics = true;
            PathCounters path = renderRaycast(scene, options).diagnostics.at(0);
            SCOPED_TRACE(::testing::Message()
                         << "radius " << radius << " margin " << margin);
            if (margin > 0) {
                EXPECT_EQ(path.totalInternalReflections, uint32_t(maxDepth));
                EXPECT_EQ(path.secondaryRays, uint32_t(maxDepth));
                EXPECT_EQ(path.depthCutoffs, 1u);
            } else {  // short of it: out through the first surface, into empty space
                EXPECT_EQ(path.totalInternalReflections, 0u);
                EXPECT_EQ(path.secondaryRays, 1u);
            }
        }
    }
}

// With Fresnel on, total internal reflection is F = 1: each bounce traces the mirror ray
// alone, and is counted as a total internal reflection as without Fresnel.
TEST(TotalInternalReflection, WithFresnelOnlyTheMirrorRayIsTracedAndCounted) {
    const float index = 1.5f;
    const int maxDepth = 50;
    for (FresnelMode fresnel : {FresnelMode::Schlick, FresnelMode::Exact}) {
        double sinTheta = (1.0 / index) * (1.0 + 1e-3);
        Scene scene;
        scene.camera =
            CameraSettings{Vec3(0.0f), Vec3(1, 0, 0), Vec3(0, 1, 0), 10.0f, 1, 1};
        scene.materials = {testing::glassMaterial(0.9f, index)};
        scene.materials[0].fresnel = fresnel;
        scene.spheres = {
            AnalyticSphere{"glass", Vec3(0.0f, -float(sinTheta), 0.0f), 1.0f, 0}};
        scene.settings.maxDepth = maxDepth;
        RenderOptions options;
        options.diagnostics = true;
        RenderResult result = renderRaycast(scene, options);
        PathCounters path = result.diagnostics.at(0);
        SCOPED_TRACE(::testing::Message() << "fresnel " << int(fresnel));
        EXPECT_EQ(path.totalInternalReflections, uint32_t(maxDepth));
        EXPECT_EQ(path.mirrorRays, uint32_t(maxDepth));
        EXPECT_EQ(path.secondaryRays, uint32_t(maxDepth));
        EXPECT_EQ(result.stats.totalInternalReflections, uint64_t(maxDepth));
    }
}

// Thin sheets: a transparent quad standing in fog between the camera and a lit wall.
// The pane is open, so it is no medium: what is seen through it is fogged as if the
// pane were not there, and it bends nothing whatever its refractive index.
Scene paneInFog(std::optional<float> paneKt) {
    Scene scene;
    scene.camera =
        CameraSettings{Vec3(0, 1, 6), Vec3(0, 1, 0), Vec3(0, 1, 0), 50.0f, 64, 48};
    scene.ambientIntensity = Color(0.2f);
    scene.background = Color(0.1f, 0.1f, 0.3f);
    scene.lights = {PointLight{Color(0.9f), Vec3(2, 4, 5), Attenuation{}}};
    Material pane = testing::glassMaterial(paneKt.value_or(0.0f), 1.5f);
    pane.ambient = Color(0.3f, 0.1f, 0.1f);
    pane.diffuse = Color(0.4f, 0.2f, 0.2f);
    scene.materials = {matte(Color(0.7f)), matte(Color(0.2f, 0.6f, 0.2f)), pane};
    scene.meshes.push_back(
        placed(makeCheckerboard(Vec2(12, 12), glm::ivec2(6, 6), 0, 1), Transform{}));
    scene.meshes.push_back(placed(makeBox(Vec3(6, 3, 0.2f), 1),
                                  Transform{Vec3(0, 1.5f, -3), Vec3(0.0f), Vec3(1.0f)}));
    if (paneKt) {  // upright, facing the camera, covering part of the view
        scene.meshes.push_back(
            placed(makeQuad(Vec2(2.5f, 1.6f), 2),
                   Transform{Vec3(0.4f, 1.2f, 2), Vec3(80, 10, 0), Vec3(1.0f)}));
    }
    scene.fog = Fog{0.15f, Color(0.6f, 0.6f, 0.65f), true};
    return scene;
}

float maxDifference(const Image& a, const Image& b) {
    float worst = 0.0f;
    for (size_t i = 0; i < a.pixels().size(); ++i) {
        Vec3 d = glm::abs(a.pixels()[i] - b.pixels()[i]);
        worst = std::max({worst, d.x, d.y, d.z});
    }
    return worst;
}

TEST(ThinSheets, AClearPaneInFogIsInvisible) {
    Image without = renderRaycast(paneInFog(std::nullopt)).image;
    RenderResult clear = renderRaycast(paneInFog(1.0f));
    EXPECT_GT(clear.stats.secondaryRays, 500u);  // the pane covers part of the view
    EXPECT_LT(maxDifference(clear.image, without), 1e-4f);
}

TEST(ThinSheets, APaneBlendsItsOwnShadingWithTheFoggedViewBehindIt) {
    // Per pixel, fog over the two segments composes to fog over their sum, so a pane
    // with K_t = 1/2 shows exactly the mean of an opaque pane and no pane.
    Image without = renderRaycast(paneInFog(std::nullopt)).image;
    Image opaque = renderRaycast(paneInFog(0.0f)).image;
    Image half = renderRaycast(paneInFog(0.5f)).image;
    Image mean(half.width(), half.height());
    for (int y = 0; y < mean.height(); ++y) {
        for (int x = 0; x < mean.width(); ++x) {
            mean.at(x, y) = 0.5f * (opaque.at(x, y) + without.at(x, y));
        }
    }
    EXPECT_LT(maxDifference(half, mean), 1e-4f);
    EXPECT_GT(maxDifference(half, without), 0.05f);  // the pane is seen
}

TEST(ThinSheets, ThinFalseMakesThePaneAMediumAgain) {
    Image without = renderRaycast(paneInFog(std::nullopt)).image;
    Scene medium = paneInFog(1.0f);
    medium.meshes.back().thin = false;  // the object's override
    // Seen through a "medium" that is never left, the wall is unfogged: far off.
    EXPECT_GT(maxDifference(renderRaycast(medium).image, without), 0.05f);
}

TEST(ThinSheets, AMaterialMakesAClosedSlabThin) {
    Scene slab = paneInFog(std::nullopt);
    Material glass = testing::glassMaterial(1.0f, 1.5f);
    slab.materials.push_back(glass);
    slab.meshes.push_back(
        placed(makeBox(Vec3(2.5f, 1.6f, 0.3f), 3),
               Transform{Vec3(0.4f, 1.2f, 2), Vec3(0, 10, 0), Vec3(1.0f)}));
    Image without = renderRaycast(paneInFog(std::nullopt)).image;
    // A closed slab is a medium: it refracts, and its inside is unfogged.
    EXPECT_GT(maxDifference(renderRaycast(slab).image, without), 0.01f);
    slab.materials.back().thin = true;
    EXPECT_LT(maxDifference(renderRaycast(slab).image, without), 1e-4f);
}

}  // namespace
}  // namespace illum
