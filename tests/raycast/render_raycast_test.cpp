// End to end: a one-sphere scene rendered small, chosen pixels against the formula
// written out here, independently of the shading core.

#include "engine/raycast/render_raycast.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <optional>

#include "engine/scene/camera.h"

namespace illum {
namespace {

constexpr int kSize = 65;  // odd: the centre pixel's ray runs along the view axis

Scene oneSphereScene() {
    Scene scene;
    scene.camera =
        CameraSettings{Vec3(0, 0, 5), Vec3(0.0f), Vec3(0, 1, 0), 30.0f, kSize, kSize};
    scene.ambientIntensity = Color(0.2f, 0.3f, 0.4f);
    scene.background = Color(0.05f, 0.1f, 0.15f);
    Material material;
    material.name = "plastic";
    material.ambient = Color(0.2f);
    material.diffuse = Color(0.7f, 0.5f, 0.3f);
    material.specular = Color(0.5f);
    material.shininess = 20.0f;
    scene.materials = {material};
    scene.spheres = {AnalyticSphere{"ball", Vec3(0.0f), 1.0f, 0}};
    return scene;
}

// Where the ray through pixel (x, y)'s centre meets the unit sphere at the origin.
std::optional<Vec3> sphereHit(const Scene& scene, int x, int y) {
    Camera camera(scene.camera, scene.camera.width, scene.camera.height);
    Ray ray = camera.primaryRay(x + 0.5f, y + 0.5f);
    float b = glm::dot(ray.origin, ray.direction);
    float c = glm::dot(ray.origin, ray.origin) - 1.0f;
    float discriminant = b * b - c;
    if (discriminant < 0.0f) return std::nullopt;
    return ray.at(-b - std::sqrt(discriminant));
}

void expectNear(const Color& actual, const Color& expected, float relative = 2e-4f) {
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(actual[c], expected[c], relative * std::max(1.0f, expected[c]))
            << "channel " << c;
    }
}

TEST(RaycastRender, PixelWhereNormalPointsAtThePointLight) {
    Scene scene = oneSphereScene();
    PointLight light{Color(4.0f, 3.0f, 2.0f), Vec3(0, 0, 10),
                     Attenuation{1.0f, 0.1f, 0.01f}};
    scene.lights = {light};
    RenderResult result = renderRaycast(scene);
    // The centre ray meets (0, 0, 1): N = L = V = +z, R = +z, distance 9.
    const Material& m = scene.materials[0];
    float fRad = 1.0f / (1.0f + 0.1f * 9.0f + 0.01f * 81.0f);
    Color expected = m.ambient * scene.ambientIntensity +
                     fRad * light.intensity * (m.diffuse * 1.0f + m.specular * 1.0f);
    expectNear(result.image.at(kSize / 2, kSize / 2), expected);
    EXPECT_EQ(result.stats.nonFinitePixels, 0u);
    EXPECT_EQ(result.stats.primaryRays, uint64_t(kSize * kSize));
}

TEST(RaycastRender, PixelInsideASpotConeNearItsEdge) {
    Scene scene = oneSphereScene();
    SpotLight spot{Color(2.0f),    Vec3(0, 0, 6),
                   Vec3(0, 0, -1), std::cos(radians(8.0f)),
                   3.0f,           Attenuation{1.0f, 0.0f, 0.02f}};
    scene.lights = {spot};
    RenderResult result = renderRaycast(scene);
    const Material& m = scene.materials[0];
    int litInside = 0, darkOutside = 0;
    for (int x = kSize / 2; x < kSize; ++x) {
        std::optional<Vec3> hit = sphereHit(scene, x, kSize / 2);
        if (!hit) break;
        Vec3 fromLight = glm::normalize(*hit - spot.position);
        float cosAlpha = glm::dot(fromLight, spot.axis);
        Vec3 normal = *hit, toLight = -fromLight;
        Vec3 toViewer = glm::normalize(scene.camera.eye - *hit);
        Color expected = m.ambient * scene.ambientIntensity;
        if (cosAlpha >= spot.cosCutoff) {
            float d = glm::length(*hit - spot.position);
            float nDotL = glm::dot(normal, toLight);
            Vec3 mirror = 2.0f * nDotL * normal - toLight;
            float vDotR = std::max(glm::dot(toViewer, mirror), 0.0f);
            expected += std::pow(cosAlpha, 3.0f) / (1.0f + 0.02f * d * d) *
                        spot.intensity *
                        (m.diffuse * nDotL + m.specular * std::pow(vDotR, m.shininess));
            // Near the edge: within one degree of theta_e.
            if (std::acos(cosAlpha) > radians(7.0f)) ++litInside;
        } else {
            ++darkOutside;
        }
        SCOPED_TRACE("pixel x = " + std::to_string(x));
        expectNear(result.image.at(x, kSize / 2), expected, 1e-3f);
    }
    EXPECT_GT(litInside, 0) << "no pixel checked within a degree inside the cone's edge";
    EXPECT_GT(darkOutside, 0) << "no pixel checked outside the cone";
}

TEST(RaycastRender, BackgroundWhereTheRayMissesEverything) {
    Scene scene = oneSphereScene();
    scene.lights = {DirectionalLight{Color(1.0f), Vec3(0, 0, -1)}};
    RenderResult result = renderRaycast(scene);
    expectNear(result.image.at(0, 0), scene.background, 0.0f);
    expectNear(result.image.at(kSize - 1, kSize - 1), scene.background, 0.0f);
}

TEST(RaycastRender, SameBytesAtAnyThreadCount) {
    Scene scene = oneSphereScene();
    scene.camera.width = 97;  // not a multiple of the tile or packet size
    scene.camera.height = 45;
    scene.settings.samplesPerPixel = 9;
    scene.lights = {PointLight{Color(3.0f), Vec3(2, 3, 4), Attenuation{}}};
    auto withThreads = [](int threads) {
        RenderOptions options;
        options.threads = threads;
        return options;
    };
    Image one = renderRaycast(scene, withThreads(1)).image;
    Image two = renderRaycast(scene, withThreads(2)).image;
    Image many = renderRaycast(scene, withThreads(7)).image;
    ASSERT_EQ(one.pixels().size(), two.pixels().size());
    EXPECT_EQ(0, std::memcmp(one.pixels().data(), two.pixels().data(),
                             one.pixels().size() * sizeof(Color)));
    EXPECT_EQ(0, std::memcmp(one.pixels().data(), many.pixels().data(),
                             one.pixels().size() * sizeof(Color)));
}

TEST(RaycastRender, SupersamplingAveragesInsideThePixel) {
    Scene scene = oneSphereScene();
    scene.lights = {DirectionalLight{Color(1.0f), Vec3(0, 0, -1)}};
    scene.settings.samplesPerPixel = 16;
    RenderResult result = renderRaycast(scene);
    EXPECT_EQ(result.stats.samplesPerPixel, 16);
    EXPECT_EQ(result.stats.primaryRays, uint64_t(16 * kSize * kSize));
    // A silhouette pixel mixes sphere and background; every value stays finite.
    bool mixed = false;
    for (int x = kSize / 2; x < kSize; ++x) {
        Color pixel = result.image.at(x, kSize / 2);
        Color inside = result.image.at(kSize / 2, kSize / 2);
        if (pixel != scene.background && glm::length(pixel - inside) > 0.2f &&
            glm::length(pixel - scene.background) > 0.01f) {
            mixed = true;
        }
    }
    EXPECT_TRUE(mixed);
}

TEST(RaycastRender, PrimitiveIdsAndDepthForEachPixelCentre) {
    Scene scene = oneSphereScene();
    scene.lights = {DirectionalLight{Color(1.0f), Vec3(0, 0, -1)}};
    TriangleMesh wall =
        makeQuad(Vec2(20, 20), 0);  // y = 0 plane; turn it to face +z at z = -3
    for (Vec3& p : wall.positions) p = Vec3(p.x, p.z, -3.0f);
    for (Vec3& n : wall.normals) n = Vec3(0, 0, 1);
    TriangleMesh first = tessellateSphere(Vec3(30, 0, 0), 1.0f, 8, 0);  // out of view
    scene.meshes = {first, wall};
    for (int spp : {1, 4}) {
        scene.settings.samplesPerPixel = spp;
        RenderOptions options;
        options.ids = true;
        RenderResult result = renderRaycast(scene, options);
        ASSERT_EQ(result.primitiveIds.size(), size_t(kSize * kSize));
        uint32_t sphereId = uint32_t(first.triangleCount() + wall.triangleCount());
        size_t centre = size_t(kSize / 2) * kSize + kSize / 2;
        EXPECT_EQ(result.primitiveIds[centre], sphereId);  // the analytic sphere
        EXPECT_NEAR(result.depth[centre], 4.0f,
                    1e-5f);  // eye at z = 5, sphere front z = 1
        uint32_t corner = result.primitiveIds[0];
        EXPECT_GE(corner, uint32_t(first.triangleCount()));  // the wall's two triangles
        EXPECT_LT(corner, sphereId);
        Camera camera(scene.camera, kSize, kSize);
        Ray ray = camera.primaryRay(0.5f, 0.5f);
        EXPECT_NEAR(result.depth[0], -8.0f / ray.direction.z, 1e-4f);  // plane z = -3
    }
    scene.meshes.clear();
    RenderOptions options;
    options.ids = true;
    RenderResult empty = renderRaycast(scene, options);
    EXPECT_EQ(empty.primitiveIds[0], kNoPrimitive);
    EXPECT_TRUE(std::isinf(empty.depth[0]));
}

}  // namespace
}  // namespace illum
