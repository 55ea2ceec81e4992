// Lecture 07 §IX in the ray-cast path: flat, Gouraud and Phong on one triangle, each
// pixel against the method's definition evaluated here with the model written out again.

#include <gtest/gtest.h>

#include <cmath>
#include <optional>

#include "engine/raycast/render_raycast.h"
#include "engine/scene/camera.h"
#include "tests/test_scenes.h"

namespace illum {
namespace {

constexpr int kSize = 48;
const PointLight kLight{Color(1.5f, 1.2f, 1.0f), Vec3(-1, 2, 3),
                        Attenuation{1, 0.05f, 0.01f}};

Material plastic() {
    Material m;
    m.ambient = Color(0.2f, 0.1f, 0.1f);
    m.diffuse = Color(0.6f, 0.5f, 0.4f);
    m.specular = Color(0.4f);
    m.shininess = 12.0f;
    return m;
}

// One triangle facing the camera, its vertex normals tilted apart so the methods differ.
Scene triangleScene(ShadingMode shading) {
    Scene scene;
    scene.camera =
        CameraSettings{Vec3(0, 0, 4), Vec3(0.0f), Vec3(0, 1, 0), 40.0f, kSize, kSize};
    scene.ambientIntensity = Color(0.3f);
    scene.materials = {plastic()};
    TriangleMesh mesh;
    mesh.positions = {Vec3(-1.2f, -1, 0), Vec3(1.2f, -1, -0.3f), Vec3(0, 1.2f, 0.2f)};
    mesh.normals = {glm::normalize(Vec3(-0.5f, -0.3f, 1)),
                    glm::normalize(Vec3(0.6f, -0.2f, 1)),
                    glm::normalize(Vec3(0, 0.7f, 1))};
    mesh.triangles = {glm::uvec3(0, 1, 2)};
    mesh.materialIds = {0};
    scene.meshes = {mesh};
    scene.lights = {kLight};
    scene.settings.shading = shading;
    return scene;
}

// k_a I_a + f_rad I [k_d N.L + k_s (V.R)^n_s] for the one point light, from scratch.
Color modelAt(const Scene& scene, Vec3 p, Vec3 n, Vec3 v) {
    const Material& m = scene.materials[0];
    Color intensity = m.ambient * scene.ambientIntensity;
    Vec3 toLight = kLight.position - p;
    float d = glm::length(toLight);
    toLight /= d;
    float nDotL = glm::dot(n, toLight);
    if (nDotL <= 0.0f) return intensity;
    Vec3 mirror = 2.0f * nDotL * n - toLight;
    float vDotR = std::max(glm::dot(v, mirror), 0.0f);
    float fRad = 1.0f / (1.0f + 0.05f * d + 0.01f * d * d);
    return intensity +
           fRad * kLight.intensity *
               (m.diffuse * nDotL + m.specular * std::pow(vDotR, m.shininess));
}

struct Hit {
    Vec3 position;
    float w0, u, v;
};

// Moller-Trumbore, for the pixel centre's ray.
std::optional<Hit> hitTriangle(const Scene& scene, int x, int y) {
    Camera camera(scene.camera, kSize, kSize);
    Ray ray = camera.primaryRay(x + 0.5f, y + 0.5f);
    const std::vector<Vec3>& p = scene.meshes[0].positions;
    auto [t, u, v] = testing::crossTriangle(ray, p[0], p[1], p[2]);
    // Keep away from the edges, where the two intersectors may disagree.
    if (u < 0.02f || v < 0.02f || u + v > 0.98f) return std::nullopt;
    return Hit{ray.at(t), 1.0f - u - v, u, v};
}

template <typename Expected>
void expectEveryCoveredPixel(const Scene& scene, Expected expected) {
    Image image = renderRaycast(scene).image;
    int checked = 0;
    for (int y = 0; y < kSize; ++y) {
        for (int x = 0; x < kSize; ++x) {
            std::optional<Hit> hit = hitTriangle(scene, x, y);
            if (!hit) continue;
            Color want = expected(*hit);
            for (int c = 0; c < 3; ++c) {
                ASSERT_NEAR(image.at(x, y)[c], want[c], 2e-4f * std::max(1.0f, want[c]))
                    << "pixel " << x << "," << y << " channel " << c;
            }
            ++checked;
        }
    }
    EXPECT_GT(checked, kSize * kSize / 5);
}

TEST(SurfaceMethods, FlatShadesTheCentroidWithTheFaceNormal) {
    Scene scene = triangleScene(ShadingMode::Flat);
    const std::vector<Vec3>& p = scene.meshes[0].positions;
    Vec3 centroid = (p[0] + p[1] + p[2]) / 3.0f;
    Vec3 faceNormal = glm::normalize(glm::cross(p[1] - p[0], p[2] - p[0]));
    Color flat =
        modelAt(scene, centroid, faceNormal, glm::normalize(scene.camera.eye - centroid));
    expectEveryCoveredPixel(scene, [&](const Hit&) { return flat; });
}

TEST(SurfaceMethods, GouraudInterpolatesTheVertexIntensities) {
    Scene scene = triangleScene(ShadingMode::Gouraud);
    const TriangleMesh& mesh = scene.meshes[0];
    Color vertex[3];
    for (int i = 0; i < 3; ++i) {
        vertex[i] = modelAt(scene, mesh.positions[i], mesh.normals[i],
                            glm::normalize(scene.camera.eye - mesh.positions[i]));
    }
    expectEveryCoveredPixel(scene, [&](const Hit& h) {
        return h.w0 * vertex[0] + h.u * vertex[1] + h.v * vertex[2];
    });
}

TEST(SurfaceMethods, FastPhongInterpolatesNormalViewAndLightVectors) {
    Scene scene = triangleScene(ShadingMode::FastPhong);
    const TriangleMesh& mesh = scene.meshes[0];
    const Material& m = scene.materials[0];
    expectEveryCoveredPixel(scene, [&](const Hit& h) {
        float w[3] = {h.w0, h.u, h.v};
        Vec3 n(0.0f), v(0.0f), l(0.0f);
        float attenuation = 0.0f;
        for (int i = 0; i < 3; ++i) {
            Vec3 p = mesh.positions[i];
            Vec3 toLight = kLight.position - p;
            float d = glm::length(toLight);
            n += w[i] * mesh.normals[i];
            v += w[i] * glm::normalize(scene.camera.eye - p);
            l += w[i] * toLight / d;
            attenuation += w[i] / (1.0f + 0.05f * d + 0.01f * d * d);
        }
        n = glm::normalize(n);
        v = glm::normalize(v);
        l = glm::normalize(l);
        Color intensity = m.ambient * scene.ambientIntensity;
        float nDotL = glm::dot(n, l);
        if (nDotL <= 0.0f) return intensity;
        float vDotR = std::max(glm::dot(v, 2.0f * nDotL * n - l), 0.0f);
        return intensity +
               attenuation * kLight.intensity *
                   (m.diffuse * nDotL + m.specular * std::pow(vDotR, m.shininess));
    });
    // Not the same as Phong: positions are not re-evaluated per pixel.
    Scene phong = triangleScene(ShadingMode::Phong);
    Image a = renderRaycast(scene).image, b = renderRaycast(phong).image;
    double difference = 0.0;
    for (size_t i = 0; i < a.pixels().size(); ++i)
        difference += glm::length(a.pixels()[i] - b.pixels()[i]);
    EXPECT_GT(difference, 1e-3);
}

TEST(SurfaceMethods, PhongEvaluatesTheModelWithTheInterpolatedNormal) {
    Scene scene = triangleScene(ShadingMode::Phong);
    const TriangleMesh& mesh = scene.meshes[0];
    expectEveryCoveredPixel(scene, [&](const Hit& h) {
        Vec3 n = glm::normalize(h.w0 * mesh.normals[0] + h.u * mesh.normals[1] +
                                h.v * mesh.normals[2]);
        return modelAt(scene, h.position, n,
                       glm::normalize(scene.camera.eye - h.position));
    });
}

TEST(SurfaceMethods, BackFacesAreShadedFromTheViewersSide) {
    // The same triangle wound the other way round: normals pointing away from the
    // camera are turned towards it, so the picture does not change.
    Scene front = triangleScene(ShadingMode::Phong);
    Scene back = front;
    TriangleMesh& mesh = back.meshes[0];
    mesh.triangles = {glm::uvec3(0, 2, 1)};
    for (Vec3& n : mesh.normals) n = -n;
    Image a = renderRaycast(front).image, b = renderRaycast(back).image;
    for (size_t i = 0; i < a.pixels().size(); ++i) {
        EXPECT_NEAR(glm::length(a.pixels()[i] - b.pixels()[i]), 0.0f, 1e-5f);
    }
}

TEST(SurfaceMethods, FineTessellatedSphereMatchesTheAnalyticOne) {
    Scene analytic;
    analytic.camera =
        CameraSettings{Vec3(0, 0, 4), Vec3(0.0f), Vec3(0, 1, 0), 35.0f, 64, 64};
    analytic.ambientIntensity = Color(0.2f);
    analytic.materials = {plastic()};
    analytic.lights = {kLight};
    analytic.spheres = {AnalyticSphere{"ball", Vec3(0.0f), 1.0f, 0}};
    Scene tessellated = analytic;
    tessellated.spheres.clear();
    tessellated.meshes = {tessellateSphere(Vec3(0.0f), 1.0f, 512, 0)};
    Image a = renderRaycast(analytic).image, b = renderRaycast(tessellated).image;
    double sumSquares = 0.0;
    int both = 0;
    for (size_t i = 0; i < a.pixels().size(); ++i) {
        if (a.pixels()[i] == Color(0.0f) || b.pixels()[i] == Color(0.0f)) continue;
        Vec3 d = a.pixels()[i] - b.pixels()[i];
        sumSquares += glm::dot(d, d) / 3.0;
        ++both;
    }
    ASSERT_GT(both, 64 * 64 / 4);
    // 512 segments: facets are under 0.7 degrees, so normals differ by well under 1%.
    EXPECT_LT(std::sqrt(sumSquares / both), 0.003);
}

}  // namespace
}  // namespace illum
