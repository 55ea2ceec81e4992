// The raster path end to end against closed forms and invariants, without the ray-cast
// path (tests/crosscheck compares the two).

#include "engine/raster/render_raster.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <optional>
#include <utility>

#include "engine/scene/camera.h"
#include "engine/scene/settings.h"
#include "engine/shading/phong.h"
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

// Only I_emiss: what the shading core returns for it does not depend on the geometry.
Material glowing(Color emission, float transparency = 0.0f, Color filter = Color(1.0f)) {
    Material m;
    m.ambient = Color(0.0f);
    m.diffuse = Color(0.0f);
    m.emission = emission;
    m.transparency = transparency;
    m.transmissionFilter = filter;
    return m;
}

Scene emptyScene(int width = kSize, int height = kSize) {
    Scene scene;
    scene.camera =
        CameraSettings{Vec3(0, 0, 4), Vec3(0.0f), Vec3(0, 1, 0), 40.0f, width, height};
    scene.ambientIntensity = Color(0.3f);
    scene.background = Color(0.05f, 0.1f, 0.15f);
    scene.lights = {kLight};
    return scene;
}

TriangleMesh triangleMesh(Vec3 a, Vec3 b, Vec3 c, uint32_t material) {
    TriangleMesh mesh;
    mesh.positions = {a, b, c};
    Vec3 n = glm::normalize(glm::cross(b - a, c - a));
    mesh.normals = {n, n, n};
    mesh.triangles = {glm::uvec3(0, 1, 2)};
    mesh.materialIds = {material};
    return mesh;
}

// A rectangle at depth z facing +z, [x0, x1] x [y0, y1], as two triangles.
TriangleMesh rectangle(float x0, float x1, float y0, float y1, float z,
                       uint32_t material) {
    TriangleMesh mesh;
    mesh.positions = {Vec3(x0, y0, z), Vec3(x1, y0, z), Vec3(x1, y1, z), Vec3(x0, y1, z)};
    mesh.normals.assign(4, Vec3(0, 0, 1));
    mesh.triangles = {glm::uvec3(0, 1, 2), glm::uvec3(0, 2, 3)};
    mesh.materialIds = {material, material};
    return mesh;
}

// The slanted triangle of tests/raycast/surface_methods_test.cpp, its vertex normals
// tilted apart so the methods differ.
Scene triangleScene(ShadingMode shading) {
    Scene scene = emptyScene();
    scene.materials = {plastic()};
    TriangleMesh mesh;
    mesh.positions = {Vec3(-1.2f, -1, 0), Vec3(1.2f, -1, -0.3f), Vec3(0, 1.2f, 0.2f)};
    mesh.normals = {glm::normalize(Vec3(-0.5f, -0.3f, 1)),
                    glm::normalize(Vec3(0.6f, -0.2f, 1)),
                    glm::normalize(Vec3(0, 0.7f, 1))};
    mesh.triangles = {glm::uvec3(0, 1, 2)};
    mesh.materialIds = {0};
    scene.meshes = {mesh};
    scene.settings.shading = shading;
    return scene;
}

RenderResult render(const Scene& scene,
                    Interpolation interpolation = Interpolation::Perspective,
                    int threads = 0) {
    RasterOptions options;
    options.render.ids = true;
    options.render.threads = threads;
    options.interpolation = interpolation;
    return renderRaster(scene, options);
}

struct Hit {
    Vec3 position;
    float w0, u, v;  // barycentrics of the corners
    float t;
};

// Moller-Trumbore for the pixel centre's ray and one triangle; `margin` keeps away from
// the edges (barycentrics in (margin, 1 - margin)), a negative one accepts near misses.
std::optional<Hit> hitTriangle(const Scene& scene, const Vec3 (&p)[3], int x, int y,
                               float margin) {
    Camera camera(scene.camera, scene.camera.width, scene.camera.height);
    Ray ray = camera.primaryRay(x + 0.5f, y + 0.5f);
    auto [t, u, v] = testing::crossTriangle(ray, p[0], p[1], p[2]);
    if (t <= 0.0f || u < margin || v < margin || u + v > 1.0f - margin)
        return std::nullopt;
    return Hit{ray.at(t), 1.0f - u - v, u, v, t};
}

std::optional<Hit> hitMeshTriangle(const Scene& scene, size_t mesh, size_t triangle,
                                   int x, int y, float margin) {
    const TriangleMesh& m = scene.meshes[mesh];
    const glm::uvec3& t = m.triangles[triangle];
    Vec3 p[3] = {m.positions[t[0]], m.positions[t[1]], m.positions[t[2]]};
    return hitTriangle(scene, p, x, y, margin);
}

LightingEnvironment lighting(const Scene& scene) {
    return LightingEnvironment{scene.lights, scene.ambientIntensity, false,
                               SpecularForm::Phong};
}

void expectNearColor(const Color& actual, const Color& expected, float tolerance,
                     const char* what) {
    for (int c = 0; c < 3; ++c) {
        ASSERT_NEAR(actual[c], expected[c], tolerance * std::max(1.0f, expected[c]))
            << what << " channel " << c;
    }
}

TEST(RasterRender, CoversThePixelCentresInsideATriangle) {
    Scene scene = triangleScene(ShadingMode::Phong);
    RenderResult result = render(scene);
    int inside = 0;
    for (int y = 0; y < kSize; ++y) {
        for (int x = 0; x < kSize; ++x) {
            uint32_t id = result.primitiveIds[size_t(y) * kSize + size_t(x)];
            if (hitMeshTriangle(scene, 0, 0, x, y, 1e-4f)) {
                EXPECT_EQ(id, 0u) << x << "," << y;
                ++inside;
            } else if (!hitMeshTriangle(scene, 0, 0, x, y, -1e-4f)) {
                EXPECT_EQ(id, kNoPrimitive) << x << "," << y;
                EXPECT_EQ(result.image.at(x, y), scene.background);
            }
        }
    }
    EXPECT_GT(inside, kSize * kSize / 5);
}

TEST(RasterRender, TwoTrianglesSharingAnEdgeCoverTheirUnionOnce) {
    // A quad split along a slanted diagonal: every pixel centre of the quad belongs to
    // exactly one of its triangles, none to both (the fill rule, seen through the ids),
    // and the diagonal leaves no gap in the picture.
    Scene scene = emptyScene();
    scene.materials = {glowing(Color(1.0f))};
    TriangleMesh mesh;
    mesh.positions = {Vec3(-1.3f, -1.1f, 0), Vec3(1.2f, -0.9f, -0.4f),
                      Vec3(1.0f, 1.3f, 0.1f), Vec3(-1.1f, 0.9f, 0.3f)};
    mesh.normals.assign(4, Vec3(0, 0, 1));
    mesh.triangles = {glm::uvec3(0, 1, 2), glm::uvec3(0, 2, 3)};
    mesh.materialIds = {0, 0};
    scene.meshes = {mesh};
    RenderResult result = render(scene);
    int counts[2] = {0, 0};
    for (int y = 0; y < kSize; ++y) {
        for (int x = 0; x < kSize; ++x) {
            uint32_t id = result.primitiveIds[size_t(y) * kSize + size_t(x)];
            bool in0 = hitMeshTriangle(scene, 0, 0, x, y, 0.0f).has_value();
            bool in1 = hitMeshTriangle(scene, 0, 1, x, y, 0.0f).has_value();
            bool near0 = hitMeshTriangle(scene, 0, 0, x, y, -1e-4f).has_value();
            bool near1 = hitMeshTriangle(scene, 0, 1, x, y, -1e-4f).has_value();
            if (in0 || in1) {  // inside the union (or on the diagonal)
                ASSERT_TRUE(id == 0 || id == 1) << x << "," << y;
                EXPECT_EQ(result.image.at(x, y), Color(1.0f));
                ++counts[id];
            }
            if (!near0 && !near1) {
                EXPECT_EQ(id, kNoPrimitive) << x << "," << y;
            }
        }
    }
    EXPECT_GT(counts[0], 100);
    EXPECT_GT(counts[1], 100);
}

TEST(RasterRender, DepthIsTheEyeDistanceAlongThePixelCentreRay) {
    Scene scene = emptyScene(kSize + 1, kSize);
    scene.materials = {plastic()};
    scene.meshes = {rectangle(-5, 5, -5, 5, -1.0f, 0)};
    RenderResult result = render(scene);
    Camera camera(scene.camera, kSize + 1, kSize);
    for (auto [x, y] :
         {std::pair{kSize / 2, kSize / 2}, std::pair{3, 7}, std::pair{40, 45}}) {
        Ray ray = camera.primaryRay(x + 0.5f, y + 0.5f);
        float t = -5.0f / ray.direction.z;  // eye z = 4, plane z = -1
        EXPECT_NEAR(result.depth[size_t(y) * (kSize + 1) + size_t(x)], t, 1e-5f * t);
    }
    scene.meshes.clear();
    RenderResult empty = render(scene);
    EXPECT_TRUE(std::isinf(empty.depth[0]));
    EXPECT_EQ(empty.primitiveIds[0], kNoPrimitive);
}

TEST(RasterRender, FlatShadingGivesOneValuePerFace) {
    Scene scene = triangleScene(ShadingMode::Flat);
    const std::vector<Vec3>& p = scene.meshes[0].positions;
    Vec3 centroid = (p[0] + p[1] + p[2]) / 3.0f;
    Vec3 faceNormal = glm::normalize(glm::cross(p[1] - p[0], p[2] - p[0]));
    Color flat = shade(
        ShadingPoint{centroid, faceNormal, glm::normalize(scene.camera.eye - centroid),
                     &scene.materials[0]},
        lighting(scene));
    RenderResult result = render(scene);
    int covered = 0;
    for (size_t i = 0; i < result.primitiveIds.size(); ++i) {
        if (result.primitiveIds[i] != 0) continue;
        EXPECT_EQ(result.image.pixels()[i], flat);
        ++covered;
    }
    EXPECT_GT(covered, kSize * kSize / 5);
}

TEST(RasterRender, GouraudIsTheBarycentricMixOfTheVertexIntensities) {
    Scene scene = triangleScene(ShadingMode::Gouraud);
    const TriangleMesh& mesh = scene.meshes[0];
    Color vertex[3];
    for (int i = 0; i < 3; ++i) {
        vertex[i] =
            shade(ShadingPoint{mesh.positions[i], mesh.normals[i],
                               glm::normalize(scene.camera.eye - mesh.positions[i]),
                               &scene.materials[0]},
                  lighting(scene));
    }
    RenderResult result = render(scene);
    int checked = 0;
    for (int y = 0; y < kSize; ++y) {
        for (int x = 0; x < kSize; ++x) {
            std::optional<Hit> h = hitMeshTriangle(scene, 0, 0, x, y, 0.01f);
            if (!h) continue;
            Color want = h->w0 * vertex[0] + h->u * vertex[1] + h->v * vertex[2];
            expectNearColor(result.image.at(x, y), want, 1e-4f, "Gouraud");
            ++checked;
        }
    }
    EXPECT_GT(checked, kSize * kSize / 5);
}

// The model written out for the one point light, for fast Phong and Phong.
Color modelAt(const Scene& scene, Vec3 n, Vec3 v, Vec3 l, float attenuation) {
    const Material& m = scene.materials[0];
    Color intensity = m.ambient * scene.ambientIntensity;
    float nDotL = glm::dot(n, l);
    if (nDotL <= 0.0f) return intensity;
    float vDotR = std::max(glm::dot(v, 2.0f * nDotL * n - l), 0.0f);
    return intensity +
           attenuation * kLight.intensity *
               (m.diffuse * nDotL + m.specular * std::pow(vDotR, m.shininess));
}

float radialAttenuation(float d) { return 1.0f / (1.0f + 0.05f * d + 0.01f * d * d); }

TEST(RasterRender, FastPhongAndPhongFollowTheirDefinitions) {
    for (ShadingMode shading : {ShadingMode::FastPhong, ShadingMode::Phong}) {
        Scene scene = triangleScene(shading);
        const TriangleMesh& mesh = scene.meshes[0];
        RenderResult result = render(scene);
        int checked = 0;
        for (int y = 0; y < kSize; ++y) {
            for (int x = 0; x < kSize; ++x) {
                std::optional<Hit> h = hitMeshTriangle(scene, 0, 0, x, y, 0.01f);
                if (!h) continue;
                float w[3] = {h->w0, h->u, h->v};
                Vec3 n(0.0f), v(0.0f), l(0.0f);
                float attenuation = 0.0f;
                for (int i = 0; i < 3; ++i) {
                    Vec3 p = mesh.positions[i];
                    float d = glm::length(kLight.position - p);
                    n += w[i] * mesh.normals[i];
                    v += w[i] * glm::normalize(scene.camera.eye - p);
                    l += w[i] * (kLight.position - p) / d;
                    attenuation += w[i] * radialAttenuation(d);
                }
                if (shading == ShadingMode::Phong) {  // recomputed at the point itself
                    v = scene.camera.eye - h->position;
                    l = kLight.position - h->position;
                    attenuation = radialAttenuation(glm::length(l));
                }
                Color want = modelAt(scene, glm::normalize(n), glm::normalize(v),
                                     glm::normalize(l), attenuation);
                expectNearColor(result.image.at(x, y), want, 2e-4f,
                                shading == ShadingMode::Phong ? "Phong" : "fast Phong");
                ++checked;
            }
        }
        EXPECT_GT(checked, kSize * kSize / 5);
    }
}

double imageDifference(const Image& a, const Image& b) {
    double largest = 0.0;
    for (size_t i = 0; i < a.pixels().size(); ++i) {
        largest = std::max(largest, double(glm::length(a.pixels()[i] - b.pixels()[i])));
    }
    return largest;
}

TEST(RasterRender, ScreenAndPerspectiveInterpolationAgreeOnlyParallelToTheFilm) {
    // Parallel to the film, w is the same at every corner: the two interpolations are
    // the same function of the screen position.
    Scene parallel = triangleScene(ShadingMode::Gouraud);
    for (Vec3& p : parallel.meshes[0].positions) p.z = -0.5f;
    EXPECT_LT(imageDifference(render(parallel, Interpolation::Screen).image,
                              render(parallel, Interpolation::Perspective).image),
              1e-5);
    // Strongly slanted: corner depths 1.2 and 7 from the eye, visibly different.
    Scene slanted = triangleScene(ShadingMode::Gouraud);
    slanted.meshes[0].positions = {Vec3(-0.6f, -0.5f, 2.8f), Vec3(2.5f, -1.5f, -3.0f),
                                   Vec3(-1.5f, 2.0f, -3.0f)};
    Image screen = render(slanted, Interpolation::Screen).image;
    Image perspective = render(slanted, Interpolation::Perspective).image;
    EXPECT_GT(imageDifference(screen, perspective), 0.02);
}

TEST(RasterRender, TriangleCrossingTheEyePlaneIsClipped) {
    // A floor from behind the camera to far in front: clipped at the near plane, no
    // NaN, and covering what its pixel-centre rays hit.
    Scene scene = emptyScene();
    scene.materials = {plastic()};
    scene.meshes = {triangleMesh(Vec3(-6, -1, 10), Vec3(6, -1, 10), Vec3(0, -1, -20), 0)};
    for (ShadingMode shading : {ShadingMode::Flat, ShadingMode::Gouraud,
                                ShadingMode::FastPhong, ShadingMode::Phong}) {
        scene.settings.shading = shading;
        for (Interpolation interpolation :
             {Interpolation::Screen, Interpolation::Perspective}) {
            RenderResult result = render(scene, interpolation);
            EXPECT_EQ(result.stats.nonFinitePixels, 0u);
            int covered = 0;
            for (int y = 0; y < kSize; ++y) {
                for (int x = 0; x < kSize; ++x) {
                    size_t i = size_t(y) * kSize + size_t(x);
                    ASSERT_TRUE(
                        std::isfinite(glm::dot(result.image.pixels()[i], Color(1.0f))));
                    std::optional<Hit> h = hitMeshTriangle(scene, 0, 0, x, y, 1e-4f);
                    if (h) {
                        ASSERT_EQ(result.primitiveIds[i], 0u) << x << "," << y;
                        EXPECT_NEAR(result.depth[i], h->t, 1e-4f * h->t);
                        ++covered;
                    } else if (!hitMeshTriangle(scene, 0, 0, x, y, -1e-4f)) {
                        ASSERT_EQ(result.primitiveIds[i], kNoPrimitive) << x << "," << y;
                    }
                }
            }
            EXPECT_GT(covered, kSize * kSize / 4);  // most of the lower half
        }
    }
}

TEST(RasterRender, NearerSurfacesHideFartherOnesInAnyOrder) {
    Scene scene = emptyScene();
    scene.materials = {glowing(Color(1, 0, 0)), glowing(Color(0, 1, 0))};
    TriangleMesh nearer = rectangle(-1.0f, 0.3f, -1.0f, 0.3f, 0.5f, 0);
    TriangleMesh farther = rectangle(-0.5f, 1.0f, -0.5f, 1.0f, -0.5f, 1);
    for (bool nearerFirst : {true, false}) {
        if (nearerFirst) {
            scene.meshes = {nearer, farther};
        } else {
            scene.meshes = {farther, nearer};
        }
        uint32_t nearerIds = nearerFirst ? 0u : 2u;
        RenderResult result = render(scene);
        // The pixel centre ray through (0, 0, z) for any z: both quads cover it.
        Camera camera(scene.camera, kSize, kSize);
        size_t centre = size_t(kSize / 2) * kSize + kSize / 2;
        EXPECT_EQ(result.image.pixels()[centre], Color(1, 0, 0));
        EXPECT_TRUE(result.primitiveIds[centre] == nearerIds ||
                    result.primitiveIds[centre] == nearerIds + 1);
        EXPECT_NEAR(result.depth[centre],
                    3.5f * glm::length(camera.filmOrigin() +
                                       (kSize / 2 + 0.5f) *
                                           (camera.filmRight() + camera.filmDown())),
                    1e-5f);
        // Upper right: only the farther quad.
        int x = kSize * 7 / 10, y = kSize * 3 / 10;
        Ray ray = camera.primaryRay(x + 0.5f, y + 0.5f);
        Vec3 onNear = ray.at(-3.5f / ray.direction.z),
             onFar = ray.at(-4.5f / ray.direction.z);
        ASSERT_TRUE(onNear.x > 0.4f && onNear.y > 0.4f);
        ASSERT_TRUE(onFar.x > 0.5f && onFar.x < 0.9f && onFar.y > 0.5f && onFar.y < 0.9f);
        EXPECT_EQ(result.image.at(x, y), Color(0, 1, 0));
    }
}

TEST(RasterRender, TransparentQuadsBlendBackToFront) {
    // Two overlapping transparent quads in front of an opaque one, listed front first:
    // I = (1 - K1) E1 + K1 T1 [(1 - K2) E2 + K2 T2 E_opaque].
    Scene scene = emptyScene();
    Color e1(0.9f, 0.2f, 0.1f), e2(0.1f, 0.7f, 0.3f), e3(0.2f, 0.3f, 0.9f);
    Color t1(0.8f, 1.0f, 0.9f), t2(1.0f, 0.6f, 0.7f);
    float k1 = 0.4f, k2 = 0.7f;
    scene.materials = {glowing(e1, k1, t1), glowing(e2, k2, t2), glowing(e3)};
    scene.meshes = {rectangle(-1.0f, 0.6f, -1.0f, 0.6f, 0.5f, 0),
                    rectangle(-0.6f, 1.0f, -0.6f, 1.0f, 0.0f, 1),
                    rectangle(-3.0f, 3.0f, -3.0f, 3.0f, -1.0f, 2)};
    RenderResult result = render(scene);
    Color behind = (1.0f - k2) * e2 + k2 * t2 * e3;
    size_t centre = size_t(kSize / 2) * kSize + kSize / 2;  // in all three
    expectNearColor(result.image.pixels()[centre], (1.0f - k1) * e1 + k1 * t1 * behind,
                    1e-6f, "both");
    expectNearColor(result.image.at(kSize / 5, kSize * 4 / 5),
                    (1.0f - k1) * e1 + k1 * t1 * e3, 1e-6f, "front only");
    expectNearColor(result.image.at(kSize * 4 / 5, kSize / 5), behind, 1e-6f,
                    "back only");
    // Ids and depth: the nearest surface, transparent or not.
    EXPECT_LE(result.primitiveIds[centre], 1u);
    // A transparent quad behind the opaque one is hidden.
    scene.meshes[1] = rectangle(-0.6f, 1.0f, -0.6f, 1.0f, -2.0f, 1);
    RenderResult hidden = render(scene);
    expectNearColor(hidden.image.at(kSize * 4 / 5, kSize / 5), e3, 1e-6f, "hidden");
}

TEST(RasterRender, FogOverTheEyeDistance) {
    Scene scene = emptyScene();
    Color emission(0.8f, 0.6f, 0.4f);
    scene.materials = {glowing(emission)};
    scene.meshes = {rectangle(-1, 1, -1, 1, -1.0f, 0)};
    scene.fog = Fog{0.3f, Color(0.5f, 0.55f, 0.6f), true};
    RenderResult result = render(scene);
    size_t centre = size_t(kSize / 2) * kSize + kSize / 2;
    float f = std::exp(-0.3f * result.depth[centre]);
    expectNearColor(result.image.pixels()[centre],
                    f * emission + (1.0f - f) * scene.fog.color, 1e-6f, "fogged");
    EXPECT_EQ(result.image.at(0, 0), scene.fog.color);  // background through fog
    scene.fog.background = false;
    EXPECT_EQ(render(scene).image.at(0, 0), scene.background);
}

TEST(RasterRender, SupersamplingAveragesARegularGrid) {
    // 3 x 3, 4 x 2, 4 x 3: each pixel is k / spp covered by a triangle of constant
    // intensity.
    Scene scene = emptyScene();
    scene.materials = {glowing(Color(1.0f))};
    scene.background = Color(0.0f);
    scene.meshes = {triangleMesh(Vec3(-1.3f, -1.1f, 0), Vec3(1.2f, -0.6f, 0),
                                 Vec3(0.1f, 1.3f, 0), 0)};
    for (int spp : {9, 8, 12}) {
        scene.settings.samplesPerPixel = spp;
        RenderResult result = render(scene);
        EXPECT_EQ(result.stats.samplesPerPixel, spp);
        EXPECT_EQ(result.stats.primaryRays, uint64_t(kSize * kSize * spp));
        int partial = 0;
        for (const Color& c : result.image.pixels()) {
            float covered = c.r * float(spp);
            EXPECT_NEAR(covered, std::round(covered), 1e-4f) << spp;
            if (c.r > 0.0f && c.r < 1.0f) ++partial;
        }
        EXPECT_GT(partial, 20) << spp;  // the edges
    }
}

TEST(RasterRender, AnalyticSpheresAreTessellatedPhongMeshes) {
    Scene analytic = emptyScene();
    analytic.materials = {plastic()};
    analytic.meshes = {rectangle(-3, 3, -3, 3, -2.0f, 0)};
    analytic.spheres = {AnalyticSphere{"ball", Vec3(0.2f, 0.1f, 0.0f), 1.0f, 0}};
    analytic.settings.shading = ShadingMode::Gouraud;  // the rectangle's; spheres: Phong
    Scene tessellated = analytic;
    tessellated.spheres.clear();
    tessellated.meshes.push_back(tessellateSphere(Vec3(0.2f, 0.1f, 0.0f), 1.0f, 32, 0));
    RasterOptions options;
    options.render.ids = true;
    options.sphereSegments = 32;
    RenderResult a = renderRaster(analytic, options);
    tessellated.settings.shading = ShadingMode::Phong;  // the rectangle's differ: skipped
    RenderResult b = renderRaster(tessellated, options);
    // The analytic sphere has one id, after the mesh triangles (2 for the rectangle);
    // where the tessellated mesh shows a sphere triangle, the analytic one shows id 2.
    EXPECT_EQ(a.stats.triangles, b.stats.triangles);
    for (size_t i = 0; i < a.primitiveIds.size(); ++i) {
        uint32_t expected = b.primitiveIds[i] >= 2 && b.primitiveIds[i] != kNoPrimitive
                                ? 2u
                                : b.primitiveIds[i];
        ASSERT_EQ(a.primitiveIds[i], expected) << i;
    }
    for (size_t i = 0; i < a.image.pixels().size(); ++i) {
        if (a.primitiveIds[i] < 2) continue;  // the rectangle: Gouraud against Phong
        ASSERT_EQ(a.image.pixels()[i], b.image.pixels()[i]) << i;
    }
    size_t centre = size_t(kSize / 2) * kSize + kSize / 2;
    EXPECT_EQ(a.primitiveIds[centre], 2u);
}

TEST(RasterRender, AMeshsMethodIsUnchangedBesideTheSpheresPhong) {
    // The spheres' Phong carries more per corner than Gouraud or fast Phong with one
    // light; the mesh beside them must read its own corner values all the same.
    for (ShadingMode shading :
         {ShadingMode::Flat, ShadingMode::Gouraud, ShadingMode::FastPhong}) {
        Scene alone = emptyScene();
        alone.materials = {plastic()};
        alone.meshes = {rectangle(-3, 3, -3, 3, -2.0f, 0)};
        alone.settings.shading = shading;
        Scene beside = alone;
        beside.spheres = {AnalyticSphere{"ball", Vec3(0.2f, 0.1f, 0.0f), 1.0f, 0}};
        RasterOptions options;
        options.render.ids = true;
        RenderResult a = renderRaster(alone, options), b = renderRaster(beside, options);
        int compared = 0;
        for (size_t i = 0; i < b.primitiveIds.size(); ++i) {
            if (b.primitiveIds[i] >= 2) continue;  // the sphere or the background
            ASSERT_EQ(a.image.pixels()[i], b.image.pixels()[i])
                << name(shading) << " " << i;
            ++compared;
        }
        EXPECT_GT(compared, kSize * kSize / 4);
    }
}

TEST(RasterRender, SameBytesAtAnyThreadCount) {
    Scene scene = emptyScene(61, 47);
    Material glass = plastic();
    glass.transparency = 0.5f;
    scene.materials = {plastic(), glass};
    scene.meshes = {rectangle(-3, 3, -3, 3, -1.5f, 0)};
    scene.spheres = {AnalyticSphere{"a", Vec3(-0.5f, 0, 0), 0.8f, 1},
                     AnalyticSphere{"b", Vec3(0.6f, 0.2f, -0.5f), 0.7f, 0}};
    scene.settings.samplesPerPixel = 4;
    scene.fog = Fog{0.1f, Color(0.4f), true};
    RenderResult one = render(scene, Interpolation::Perspective, 1);
    EXPECT_EQ(one.stats.nonFinitePixels, 0u);
    for (int threads : {2, 3, 8}) {
        RenderResult many = render(scene, Interpolation::Perspective, threads);
        ASSERT_EQ(std::memcmp(one.image.pixels().data(), many.image.pixels().data(),
                              one.image.pixels().size() * sizeof(Color)),
                  0)
            << threads << " threads";
        EXPECT_EQ(one.primitiveIds, many.primitiveIds);
        EXPECT_EQ(std::memcmp(one.depth.data(), many.depth.data(),
                              one.depth.size() * sizeof(float)),
                  0);
    }
}

TEST(RasterRender, OnePixelImage) {
    Scene scene = emptyScene(1, 1);
    scene.materials = {plastic()};
    scene.meshes = {rectangle(-1, 1, -1, 1, 0.0f, 0)};
    for (ShadingMode shading : {ShadingMode::Flat, ShadingMode::Gouraud,
                                ShadingMode::FastPhong, ShadingMode::Phong}) {
        scene.settings.shading = shading;
        RenderResult result = render(scene);
        ASSERT_EQ(result.image.width(), 1);
        ASSERT_EQ(result.primitiveIds.size(), 1u);
        EXPECT_LE(result.primitiveIds[0], 1u);
        EXPECT_NEAR(result.depth[0], 4.0f, 1e-5f);  // the centre ray runs along the axis
        EXPECT_NE(result.image.at(0, 0), scene.background);
        EXPECT_TRUE(std::isfinite(result.image.at(0, 0).r));
        EXPECT_EQ(result.stats.width, 1);
        EXPECT_EQ(result.stats.triangles, 2u);
    }
}

}  // namespace
}  // namespace illum
