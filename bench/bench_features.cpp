// Rendering only what a scene uses (engine/core/model_features.h), measured: for each
// feature, a scene without it rendered by illum's renderer (which has the feature's code
// and skips it at run time) against the same scene rendered by a path compiled without
// the feature at all; and, for scale, the scene with the feature. All renders of a run
// are interleaved, round after round, and each figure is the median over the rounds.
// Usage:
//   illum_bench_features [--models DIR] [--width W --height H] [--threads N]
//                        [--repetitions R]
// The scene is the conference room of illum_bench (docs/performance.md): 331,179
// triangles, two point lights without attenuation, opaque, no fog, no shadows or
// mirrors, Phong shading.

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "bench/bench_scenes.h"
#include "bench/bench_support.h"
#include "engine/raycast/embree_scene.h"
#include "engine/raycast/feature_paths.h"
#include "engine/raycast/render_raycast.h"
#include "engine/shading/lights.h"
#include "tools/scene_features.h"

namespace {

using namespace illum;

// One render to time: a scene through a path compiled with `features`.
struct Measurement {
    const Scene* scene;
    uint32_t features;
    std::vector<double> milliseconds;
    Image image;  // from the first round
};

struct Row {
    std::string feature;
    std::string without;                   // what the scene without the feature is
    std::string with;                      // and the scene with it
    size_t skipped, leftOut, withFeature;  // indices into the measurements
};

double median(std::vector<double> values) {
    std::sort(values.begin(), values.end());
    size_t n = values.size();
    return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

bool sameBytes(const Image& a, const Image& b) {
    return a.pixels().size() == b.pixels().size() &&
           std::memcmp(a.pixels().data(), b.pixels().data(),
                       a.pixels().size() * sizeof(Color)) == 0;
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
    strip.points = {*lightPosition(scene.lights[0]), *lightPosition(scene.lights[1])};
    strip.radius = 2.0f;
    strip.intensity = {Color(0.01f)};
    strip.attenuation = Attenuation{1.0f, 0.0f, 1e-4f};
    strip.path = makeStripPath(strip);
    scene.strips.push_back(strip);
    return scene;
}

Scene withGouraud(Scene scene) {
    scene.settings.shading = ShadingMode::Gouraud;
    return scene;
}

}  // namespace

int main(int argc, char** argv) {
    bench::CommonOptions options{ILLUM_DEFAULT_MODELS_DIR, 1920, 1080, 0, 5};
    bench::parseCommonOptions(
        argc, argv, options,
        [](const std::string&, const std::string&) { return false; });
    if (argc > 1) {
        std::fprintf(stderr, "illum_bench_features: unknown argument '%s'\n", argv[1]);
        return 2;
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
    const Scene spots = withSpotLights(opaque), attenuated = withAttenuation(opaque),
                fogged = withFog(opaque), transparent = withTransparency(opaque),
                gouraud = withGouraud(opaque), transparentFogged = withFog(transparent),
                shadowed = withShadows(opaque), mirrored = withMirrors(opaque),
                stripped = withStrip(opaque),
                transparentFresnel = withFresnel(transparent),
                everything = withStrip(withFresnel(withMirrors(withShadows(
                    withGouraud(withSpotLights(withAttenuation(transparentFogged)))))));

    std::vector<Measurement> measurements;
    auto measure = [&](const Scene& scene, uint32_t features, bool again = false) {
        for (size_t i = 0; i < measurements.size() && !again; ++i) {
            if (measurements[i].scene == &scene && measurements[i].features == features)
                return i;
        }
        measurements.push_back({&scene, features, {}, {}});
        return measurements.size() - 1;
    };
    const uint32_t all = kAllModelFeatures;
    const char* kTransparent = "K_t 0.3 everywhere, maxDepth 1";
    std::vector<Row> rows = {
        {"spot cones", "point lights", "spot lights, 70 deg, a_e 4", measure(opaque, all),
         measure(opaque, all & ~kSpotCones), measure(spots, all)},
        {"radial attenuation", "a0 = 1, a1 = a2 = 0", "a = (1, 1e-4, 1e-7)",
         measure(opaque, all), measure(opaque, all & ~kRadialAttenuation),
         measure(attenuated, all)},
        {"fog", "opaque, no fog", "fog 1e-4", measure(opaque, all),
         measure(opaque, all & ~kFog), measure(fogged, all)},
        {"fog", "transparent, no fog", "transparent, fog 1e-4", measure(transparent, all),
         measure(transparent, all & ~kFog), measure(transparentFogged, all)},
        {"transmission (K_t blend, secondary rays, media)", "opaque, no fog",
         kTransparent, measure(opaque, all), measure(opaque, all & ~kTransmission),
         measure(transparent, all)},
        {"transmission (K_t blend, secondary rays, media)", "opaque, fog",
         "transparent, fog 1e-4", measure(fogged, all),
         measure(fogged, all & ~kTransmission), measure(transparentFogged, all)},
        {"vertex shading (flat, Gouraud, fast Phong)", "Phong shading", "Gouraud shading",
         measure(opaque, all), measure(opaque, all & ~kVertexShading),
         measure(gouraud, all)},
        {"shadows", "no shadows", "shadows from both lights", measure(opaque, all),
         measure(opaque, all & ~kShadows), measure(shadowed, all)},
        {"mirror reflection and Fresnel", "opaque, no fog",
         "k_r 0.2 everywhere, maxDepth 1", measure(opaque, all),
         measure(opaque, all & ~kMirrorReflection), measure(mirrored, all)},
        {"mirror reflection and Fresnel", "transparent, Fresnel off",
         "transparent, exact Fresnel", measure(transparent, all),
         measure(transparent, all & ~kMirrorReflection),
         measure(transparentFresnel, all)},
        {"strip lights", "no strips", "a strip between the lights, 16 samples",
         measure(opaque, all), measure(opaque, all & ~kStripLights),
         measure(stripped, all)},
        {"all eight", "none of them", "all eight", measure(opaque, all),
         measure(opaque, 0), measure(everything, all)},
        // The noise floor: the same path timed as two separate series.
        {"(control: the full path against itself)", "none of them", "all eight",
         measure(opaque, all), measure(opaque, all, true), measure(everything, all)},
    };

    RenderOptions renderOptions;
    renderOptions.threads = options.threads;
    for (Measurement& m :
         measurements) {  // a warm-up render each, kept for the byte check
        m.image =
            renderRaycastWithFeatures(*m.scene, *base.embree, renderOptions, m.features)
                .image;
    }
    for (int round = 0; round < options.repetitions; ++round) {
        for (size_t k = 0; k < measurements.size();
             ++k) {  // a new starting point each round
            Measurement& m = measurements[(k + size_t(round)) % measurements.size()];
            RenderStats stats = renderRaycastWithFeatures(*m.scene, *base.embree,
                                                          renderOptions, m.features)
                                    .stats;
            m.milliseconds.push_back(stats.renderSeconds * 1e3);
        }
    }

    std::printf(
        "Model features: conference room, %zu triangles, %dx%d, 1 spp, %s threads; "
        "render time in ms, median of %d interleaved rounds\n\n",
        opaque.triangleCount(), options.width, options.height,
        options.threads > 0 ? std::to_string(options.threads).c_str() : "all",
        options.repetitions);
    std::printf(
        "| feature | scene without it | illum (skips it) ms | path compiled without it "
        "ms | illum / compiled without | within 3%% | same bytes | scene with it | "
        "with it ms |\n|---|---|---|---|---|---|---|---|---|\n");
    bool allWithin = true;
    for (const Row& row : rows) {
        double skipped = median(measurements[row.skipped].milliseconds);
        double leftOut = median(measurements[row.leftOut].milliseconds);
        double with = median(measurements[row.withFeature].milliseconds);
        double ratio = skipped / leftOut;
        bool within = ratio <= 1.03;
        allWithin = allWithin && within;
        bool same =
            sameBytes(measurements[row.skipped].image, measurements[row.leftOut].image);
        std::printf("| %s | %s | %.1f | %.1f | %.3f | %s | %s | %s | %.1f |\n",
                    row.feature.c_str(), row.without.c_str(), skipped, leftOut, ratio,
                    within ? "yes" : "no", same ? "yes" : "NO", row.with.c_str(), with);
    }
    std::printf("\n%s; the base scene uses model features %u (model_features.h bits)\n",
                allWithin ? "every ratio is within 3%" : "some ratio is NOT within 3%",
                sceneFeatures(opaque).usedModelFeatures());
    return 0;
}
