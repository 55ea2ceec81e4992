// Birefringence's figures and cost (docs/scene-format.md, Birefringent crystals;
// docs/performance.md, "Birefringence"): scenes/calcite.json rendered with its crystal,
// with isotropic stand-ins and with other optic axes, as a contact sheet; each variant's
// render time (median of --runs) and secondary rays; and the walk-off angle of
// extraordinaryWave against the closed form over the angle to the axis, as a plot.
//
//   illum_birefringence_figures [--scene scenes/calcite.json] [--width 400] [--runs 5]
//                               [--out docs/birefringence]

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "bench/figure_support.h"
#include "engine/core/error.h"
#include "engine/image/image_io.h"
#include "engine/raycast/render_raycast.h"
#include "engine/scene/scene_file.h"
#include "engine/shading/optics.h"
#include "tools/compose.h"
#include "tools/plot.h"

namespace illum {
namespace {

constexpr float kOrdinary = 1.658f, kExtraordinary = 1.486f;  // calcite

struct Variant {
    std::string label;
    void (*change)(Scene&, Material&);
};

const Variant kVariants[] = {
    {"calcite: n_o 1.658, n_e 1.486,\naxis 45 degrees from the top's normal",
     [](Scene&, Material&) {}},
    {"isotropic, n = n_o:\nthe ordinary image alone",
     [](Scene&, Material& m) { m.extraordinaryIndex = 0.0f; }},
    {"isotropic, n = n_e",
     [](Scene&, Material& m) {
         m.refractiveIndex = m.extraordinaryIndex;
         m.extraordinaryIndex = 0.0f;
     }},
    {"axis along the top's normal: no walk-off\nat normal incidence, but the view is "
     "oblique",
     [](Scene&, Material& m) { m.opticAxis = Vec3(0, 1, 0); }},
    {"axis along the block's x: waves across it\nhave n_e and no walk-off",
     [](Scene&, Material& m) { m.opticAxis = Vec3(1, 0, 0); }},
    {"--transparency blend:\nno bending, no split",
     [](Scene& s, Material&) { s.settings.transparency = TransparencyModel::Blend; }},
};

Material& crystalOf(Scene& scene) {
    for (Material& m : scene.materials)
        if (m.birefringent()) return m;
    throw Error(scene.sourcePath + ": no birefringent material");
}

double median(std::vector<double> values) {
    std::sort(values.begin(), values.end());
    return values[values.size() / 2];
}

// rho(theta) from tan(rho) = (n_o^2 - n_e^2) sin cos / (n_e^2 cos^2 + n_o^2 sin^2).
double closedFormWalkOff(double theta) {
    double no2 = kOrdinary * kOrdinary, ne2 = kExtraordinary * kExtraordinary;
    double s = std::sin(theta), c = std::cos(theta);
    return std::atan((no2 - ne2) * s * c / (ne2 * c * c + no2 * s * s));
}

// The same from extraordinaryWave at normal incidence, axis at theta to the normal.
double computedWalkOff(double theta) {
    const Vec3 into(0, 0, -1);
    UniaxialCrystal calcite{Vec3(float(std::sin(theta)), 0.0f, -float(std::cos(theta))),
                            kOrdinary, kExtraordinary};
    Vec3 ray = extraordinaryWave(Vec3(0.0f), into, calcite)->direction;
    return std::acos(std::clamp(double(glm::dot(ray, into)), -1.0, 1.0));
}

void writeWalkOffPlot(const std::string& path) {
    std::vector<PlotPoint> points;
    double worst = 0.0;
    for (int degrees = 0; degrees <= 90; degrees += 5) {
        double theta = degrees * M_PI / 180.0;
        double closed = closedFormWalkOff(theta) * 180.0 / M_PI;
        double computed = computedWalkOff(theta) * 180.0 / M_PI;
        worst = std::max(worst, std::abs(closed - computed));
        points.push_back({double(degrees), closed, "", 0, 0});
        points.push_back({double(degrees), computed, "", 1, 1});
    }
    PlotAxes axes{"Calcite's walk-off at normal incidence",
                  "angle between the wave normal and the optic axis (degrees)",
                  "walk-off angle rho (degrees)",
                  {"closed form", "extraordinaryWave"},
                  {},
                  false,
                  false};
    writeScatterSvg(path, points, axes);
    std::printf("walk-off: largest difference %.2e degrees; at 45 degrees %.4f\n", worst,
                closedFormWalkOff(M_PI / 4.0) * 180.0 / M_PI);
}

int run(int argc, char** argv) {
    std::string scenePath = std::string(ILLUM_SOURCE_DIR) + "/scenes/calcite.json";
    std::string out;
    int width = 400, runs = 5;
    for (int i = 1; i + 1 < argc; i += 2) {
        if (!std::strcmp(argv[i], "--scene"))
            scenePath = argv[i + 1];
        else if (!std::strcmp(argv[i], "--out"))
            out = argv[i + 1];
        else if (!std::strcmp(argv[i], "--width"))
            width = std::stoi(argv[i + 1]);
        else if (!std::strcmp(argv[i], "--runs"))
            runs = std::stoi(argv[i + 1]);
        else
            throw Error(std::string("unknown option ") + argv[i]);
    }
    const Scene original = parseSceneFile(scenePath);
    std::printf("%s at %dx%d, %d spp, median of %d renders\n\n", scenePath.c_str(), width,
                width * original.camera.height / original.camera.width,
                original.settings.samplesPerPixel, runs);
    std::printf(
        "| variant | render ms | secondary rays | of which totally reflected |\n");
    std::printf("|---|---|---|---|\n");
    std::vector<LabelledPanel> panels;
    for (const Variant& variant : kVariants) {
        Scene scene = original;
        scene.camera.height = width * scene.camera.height / scene.camera.width;
        scene.camera.width = width;
        variant.change(scene, crystalOf(scene));
        std::vector<double> times;
        RenderResult result;
        for (int r = 0; r < runs; ++r) {
            result = renderRaycast(scene);
            times.push_back(result.stats.renderSeconds);
        }
        std::string label = variant.label;
        std::replace(label.begin(), label.end(), '\n', ' ');
        std::printf("| %s | %.1f | %.2f M | %.2f M |\n", label.c_str(),
                    1e3 * median(times), 1e-6 * double(result.stats.secondaryRays),
                    1e-6 * double(result.stats.totalInternalReflections));
        panels.push_back({result.image, variant.label});
    }
    if (!out.empty()) {
        bench::writeContactSheet(out + "/contact-sheet.png", panels, 3, 8, 14);
        writeWalkOffPlot(out + "/walk-off.svg");
        std::printf("\n%s/contact-sheet.png, %s/walk-off.svg\n", out.c_str(),
                    out.c_str());
    }
    return 0;
}

}  // namespace
}  // namespace illum

int main(int argc, char** argv) {
    return illum::bench::runMain("illum_birefringence_figures", illum::run, argc, argv);
}
