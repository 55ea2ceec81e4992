// Rendering only what a scene uses (engine/core/model_features.h): the renders that
// bench/feature_cost.py times in each of its builds, the full one and the bench-only
// ones compiled without a feature (engine/core/compiled_features.h). Prints one line per
// render: its name, its render times in ms, and a hash of its pixels.
// Usage:
//   illum_bench_features [--models DIR] [--width W --height H] [--threads N]
//                        [--repetitions R] [--scenes NAME,NAME,...]
//   illum_bench_features --example-scenes DIR
// The first renders variants of the conference room of illum_bench
// (docs/performance.md): 331,179 triangles, two point lights without attenuation,
// opaque, no fog, no shadows or mirrors, Phong shading; each variant adds a feature.
// The second renders the example scenes in DIR small, in Phong and Gouraud shading, with
// the model features each uses (for feature_cost.py's check that leaving out a feature
// changes exactly the images of the scenes that use it).

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <functional>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "bench/bench_scenes.h"
#include "bench/bench_support.h"
#include "engine/raycast/embree_scene.h"
#include "engine/raycast/render_raycast.h"
#include "engine/scene/mesh_lights.h"
#include "engine/scene/scene_file.h"
#include "engine/shading/lights.h"
#include "tools/scene_features.h"

namespace {

using namespace illum;

// FNV-1a over the pixels' bytes: two renders are the same image when their hashes are.
uint64_t pixelHash(const Image& image) {
    uint64_t hash = 1469598103934665603ull;
    const auto* bytes = reinterpret_cast<const unsigned char*>(image.pixels().data());
    size_t size = image.pixels().size() * sizeof(Color);
    for (size_t i = 0; i < size; ++i) hash = (hash ^ bytes[i]) * 1099511628211ull;
    return hash;
}

// The variants of the base scene that add one feature (or two).
Scene withSpotLights(Scene scene) {
    for (Light& light : scene.lights) {
        const PointLight point = std::get<PointLight>(light);
        Vec3 axis = glm::normalize(scene.camera.lookAt - point.position);
        light = SpotLight{point.intensity,          point.position, axis,
                          std::cos(radians(70.0f)), 4.0f,           point.attenuation};
    }
    return scene;
}

Scene withAttenuation(Scene scene) {
    for (Light& light : scene.lights) {
        std::get<PointLight>(light).attenuation = Attenuation{1.0f, 1e-4f, 1e-7f};
    }
    return scene;
}

Scene withFog(Scene scene) {
    scene.fog.density = 1e-4f;  // per scene unit (cm): f = 0.9 at 10 m
    scene.fog.color = Color(0.6f);
    return scene;
}

Scene withTransparency(Scene scene) {
    for (Material& m : scene.materials) {
        m.transparency = 0.3f;
        m.refractiveIndex = 1.5f;
    }
    scene.settings.maxDepth = 1;
    return scene;
}

Scene withShadows(Scene scene) {
    scene.settings.shadows = true;
    return scene;
}

Scene withMirrors(Scene scene) {
    for (Material& m : scene.materials) m.reflectance = Color(0.2f);
    scene.settings.maxDepth = 1;
    return scene;
}

Scene withFresnel(Scene scene) {
    scene.settings.fresnel = FresnelMode::Exact;
    return scene;
}

// A strip light from the first point light to the second, 16 samples, 1/d^2 in
// metres-as-centimetres (a2 = 1e-4).
Scene withStrip(Scene scene) {
    StripLight strip;
    strip.points = {std::get<PointLight>(scene.lights[0]).position,
                    std::get<PointLight>(scene.lights[1]).position};
    strip.radius = 2.0f;
    strip.intensity = {Color(0.01f)};
    strip.attenuation = Attenuation{1.0f, 0.0f, 1e-4f};
    strip.path = makeStripPath(strip);
    scene.lights.push_back(strip);
    return scene;
}

// A quad, a disc, a sphere or a mesh light (the quad's shape in 10,000 triangles, or in
// 2) between the two point lights, 16 samples each and the strip's attenuation: what one
// sample of each costs beside a strip's.
Scene withSurfaceLight(Scene scene, const std::string& kind) {
    Vec3 first = std::get<PointLight>(scene.lights[0]).position;
    Vec3 second = std::get<PointLight>(scene.lights[1]).position;
    Vec3 along = second - first;
    Vec3 across = 4.0f * glm::normalize(glm::cross(along, Vec3(0.0f, 1.0f, 0.0f)));
    Attenuation attenuation{1.0f, 0.0f, 1e-4f};
    Color intensity(0.01f);
    if (kind == "quad") {
        QuadLight quad;  // emits along along x across, downwards
        quad.corner = first - 0.5f * across;
        quad.edge1 = along;
        quad.edge2 = across;
        quad.intensity = intensity;
        quad.attenuation = attenuation;
        scene.lights.push_back(quad);
    } else if (kind == "disc") {
        DiscLight disc;
        disc.center = 0.5f * (first + second);
        disc.radius = 0.5f * glm::length(along);
        disc.intensity = intensity;
        disc.attenuation = attenuation;
        scene.lights.push_back(disc);
    } else if (kind == "mesh" || kind == "mesh2") {
        // The quad's parallelogram as a mesh light: 100 x 50 cells of two triangles
        // (10,000), or one cell (2), each emitting I (I = emission / pi) along
        // edge1 x edge2 only, as the quad does.
        int columns = kind == "mesh" ? 100 : 1, rows = kind == "mesh" ? 50 : 1;
        Vec3 corner = first - 0.5f * across;
        auto at = [&](int i, int k) {
            return corner + (float(i) / float(columns)) * along +
                   (float(k) / float(rows)) * across;
        };
        std::vector<EmittingTriangle> triangles;
        for (int i = 0; i < columns; ++i) {
            for (int k = 0; k < rows; ++k) {
                Vec3 a = at(i, k), b = at(i + 1, k), c = at(i + 1, k + 1),
                     d = at(i, k + 1);
                triangles.push_back({a, b - a, c - a, intensity});
                triangles.push_back({a, c - a, d - a, intensity});
            }
        }
        MeshLight mesh;
        mesh.object = kind;
        mesh.attenuation = attenuation;
        mesh.twoSided = false;
        mesh.triangles = std::make_shared<const EmittingTriangles>(
            emittingTriangles(std::move(triangles)));
        scene.lights.push_back(mesh);
    } else {
        SphereLight sphere;
        sphere.center = 0.5f * (first + second);
        sphere.radius = 2.0f;
        sphere.intensity = intensity;
        sphere.attenuation = attenuation;
        scene.lights.push_back(sphere);
    }
    return scene;
}

Scene withGouraud(Scene scene) {
    scene.settings.shading = ShadingMode::Gouraud;
    return scene;
}

// The example scenes (tests/reference's): they use every feature and leave out every
// feature between them.
int renderExampleScenes(const std::string& scenesDir) {
    for (const char* name : {"bunny", "attenuation-row", "spotlight-stage",
                             "glass-sphere-fog", "fog-density-0.2", "water-tank",
                             "default", "cornell-sphere", "strip-soft-shadow"}) {
        for (ShadingMode shading : {ShadingMode::Phong, ShadingMode::Gouraud}) {
            Scene scene = parseSceneFile(scenesDir + "/" + name + ".json");
            scene.camera.width = 96;
            scene.camera.height = 64;
            scene.settings.samplesPerPixel = 1;
            scene.settings.shading = shading;
            bool laneShaded = shading == ShadingMode::Phong || !scene.spheres.empty();
            std::printf("%s/%s %u %d %016llx\n", name,
                        shading == ShadingMode::Phong ? "phong" : "gouraud",
                        sceneFeatures(scene).usedModelFeatures(), laneShaded ? 1 : 0,
                        (unsigned long long)pixelHash(renderRaycast(scene).image));
        }
    }
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    bench::CommonOptions options{ILLUM_DEFAULT_MODELS_DIR, 1920, 1080, 0, 5};
    std::string names, examplesDir;
    bench::parseCommonOptions(argc, argv, options,
                              [&](const std::string& flag, const std::string& value) {
                                  if (flag == "--scenes") names = value;
                                  if (flag == "--example-scenes") examplesDir = value;
                                  return flag == "--scenes" || flag == "--example-scenes";
                              });
    if (argc > 1) {
        std::fprintf(stderr, "illum_bench_features: unknown argument '%s'\n", argv[1]);
        return 2;
    }
    try {
        if (!examplesDir.empty()) return renderExampleScenes(examplesDir);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "illum_bench_features: %s\n", e.what());
        return 1;
    }
    const char* conference = "/conference/conference.obj.gz";
    if (!bench::modelsPresent("illum_bench_features", options, {conference})) return 1;
    bench::BenchScene base;
    try {
        base = bench::loadBenchScene("conference", options.modelsDir + conference,
                                     bench::Framing::ConferenceCorner, options.width,
                                     options.height, options.threads);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "illum_bench_features: %s\n", e.what());
        return 1;
    }
    const Scene& opaque = base.scene;
    Scene transparent = withTransparency(opaque);
    const std::map<std::string, std::function<Scene()>> variants = {
        {"opaque", [&] { return opaque; }},
        {"spots", [&] { return withSpotLights(opaque); }},
        {"attenuated", [&] { return withAttenuation(opaque); }},
        {"fogged", [&] { return withFog(opaque); }},
        {"transparent", [&] { return transparent; }},
        {"transparent-fogged", [&] { return withFog(transparent); }},
        {"gouraud", [&] { return withGouraud(opaque); }},
        {"shadowed", [&] { return withShadows(opaque); }},
        {"mirrored", [&] { return withMirrors(opaque); }},
        {"transparent-fresnel", [&] { return withFresnel(transparent); }},
        {"stripped", [&] { return withStrip(opaque); }},
        {"quad-lit", [&] { return withSurfaceLight(opaque, "quad"); }},
        {"disc-lit", [&] { return withSurfaceLight(opaque, "disc"); }},
        {"sphere-lit", [&] { return withSurfaceLight(opaque, "sphere"); }},
        {"mesh-lit", [&] { return withSurfaceLight(opaque, "mesh"); }},
        {"mesh2-lit", [&] { return withSurfaceLight(opaque, "mesh2"); }},
        {"everything",
         [&] {
             return withStrip(withFresnel(withMirrors(withShadows(
                 withGouraud(withSpotLights(withAttenuation(withFog(transparent))))))));
         }},
    };
    std::vector<std::string> chosen;
    std::stringstream list(names);
    for (std::string name; std::getline(list, name, ',');) chosen.push_back(name);
    if (names.empty())
        for (const auto& [name, make] : variants) chosen.push_back(name);
    std::vector<Scene> scenes;
    for (const std::string& name : chosen) {
        auto found = variants.find(name);
        if (found == variants.end()) {
            std::fprintf(stderr, "illum_bench_features: no scene '%s' in --scenes\n",
                         name.c_str());
            return 2;
        }
        scenes.push_back(found->second());
    }
    RenderOptions renderOptions;
    renderOptions.threads = options.threads;
    std::vector<uint64_t> hashes;  // from a warm-up render each
    for (const Scene& scene : scenes)
        hashes.push_back(
            pixelHash(renderRaycast(scene, *base.embree, renderOptions).image));
    std::vector<std::vector<double>> milliseconds(scenes.size());
    for (int round = 0; round < options.repetitions; ++round) {
        for (size_t k = 0; k < scenes.size(); ++k) {  // a new starting point each round
            size_t i = (k + size_t(round)) % scenes.size();
            RenderStats stats =
                renderRaycast(scenes[i], *base.embree, renderOptions).stats;
            milliseconds[i].push_back(stats.renderSeconds * 1e3);
        }
    }
    for (size_t i = 0; i < scenes.size(); ++i) {
        std::printf("%s %016llx", chosen[i].c_str(), (unsigned long long)hashes[i]);
        for (double ms : milliseconds[i]) std::printf(" %.3f", ms);
        std::printf("\n");
    }
    return 0;
}
