#pragma once
// The throughput scenes (docs/performance.md): real meshes from ../shared/models with
// their MTL materials (a grey Phong one where there is none), two point lights, framed
// so that most pixels hit.

#include <tbb/task_arena.h>

#include <cmath>
#include <memory>
#include <string>

#include "engine/raycast/embree_scene.h"
#include "engine/scene/scene.h"
#include "engine/scene/scene_file.h"

namespace illum::bench {

enum class Framing {
    ConferenceCorner,  // the conference room from inside, from a corner across the table
    ObjectFront,   // an object seen from -z (the armadillo's front), zoomed on the chest
    SponzaAtrium,  // the Sponza atrium from one end of the nave, up at the arcades
};

struct BenchScene {
    std::string name;
    Scene scene;
    std::unique_ptr<EmbreeScene> embree;
};

struct MeshBounds {
    Vec3 lower{1e30f}, upper{-1e30f};
    Vec3 center() const { return 0.5f * (lower + upper); }
    Vec3 extent() const { return upper - lower; }
};

inline MeshBounds meshBounds(const Scene& scene) {
    MeshBounds bounds;
    for (const TriangleMesh& mesh : scene.meshes) {
        for (const Vec3& p : mesh.positions) {
            bounds.lower = glm::min(bounds.lower, p);
            bounds.upper = glm::max(bounds.upper, p);
        }
    }
    return bounds;
}

inline void frame(Scene& scene, Framing framing) {
    switch (framing) {
        case Framing::ConferenceCorner:
            scene.camera.eye = Vec3(1500, 500, -900);
            scene.camera.lookAt = Vec3(0, 150, 0);
            scene.camera.fovYDegrees = 60.0f;
            scene.lights = {
                PointLight{Color(0.7f), Vec3(333, 550, -193), Attenuation{}},
                PointLight{Color(0.4f), Vec3(1200, 550, -700), Attenuation{}}};
            return;
        case Framing::SponzaAtrium:
            scene.camera.eye = Vec3(-14.0f, 2.0f, 0.5f);
            scene.camera.lookAt = Vec3(6.0f, 4.5f, -0.5f);
            scene.camera.fovYDegrees = 60.0f;
            scene.lights = {
                PointLight{Color(0.7f), Vec3(0.0f, 12.0f, 0.0f), Attenuation{}},
                PointLight{Color(0.4f), Vec3(-9.0f, 4.0f, 2.5f), Attenuation{}}};
            return;
        case Framing::ObjectFront: {
            MeshBounds bounds = meshBounds(scene);
            Vec3 extent = bounds.extent(), center = bounds.center();
            float halfFov = radians(scene.camera.fovYDegrees) * 0.5f;
            float distance = 0.5f * extent.z + 0.14f * extent.y / std::tan(halfFov);
            center.y += 0.12f * extent.y;  // the chest
            scene.camera.lookAt = center;
            scene.camera.eye = center - Vec3(0.0f, 0.0f, distance);
            float r = glm::length(extent);
            scene.lights = {
                PointLight{Color(0.8f), center + Vec3(r, r, -r), Attenuation{}},
                PointLight{Color(0.5f), center + Vec3(-r, 0.2f * r, -r), Attenuation{}}};
            return;
        }
    }
}

// The mesh at `objPath` with its MTL materials (grey Phong where a face has none), at
// width x height, 1 spp, Phong shading, `bvh` layout; no BVH yet.
inline Scene benchScene(const std::string& objPath, Framing framing, int width,
                        int height, BvhLayout bvh = BvhLayout::Fast) {
    Scene scene;
    Material material;
    material.name = "default";
    material.ambient = Color(0.1f);
    material.diffuse = Color(0.7f);
    material.specular = Color(0.3f);
    material.shininess = 32.0f;
    scene.materials = {material};
    scene.ambientIntensity = Color(0.2f);
    scene.camera.width = width;
    scene.camera.height = height;
    scene.camera.fovYDegrees = 40.0f;
    scene.settings.shading = ShadingMode::Phong;
    scene.settings.bvh = bvh;
    loadObjMesh(objPath, Mat4(1.0f), "bench", scene);
    frame(scene, framing);
    return scene;
}

// benchScene() with its BVH built with `threads` threads.
inline BenchScene loadBenchScene(const std::string& name, const std::string& objPath,
                                 Framing framing, int width, int height, int threads,
                                 BvhLayout bvh = BvhLayout::Fast) {
    BenchScene bench{name, benchScene(objPath, framing, width, height, bvh), nullptr};
    tbb::task_arena arena(threads > 0 ? threads : tbb::task_arena::automatic);
    arena.execute([&] { bench.embree = std::make_unique<EmbreeScene>(bench.scene); });
    return bench;
}

}  // namespace illum::bench
