// Halftoning's cost and quality (docs/performance.md, "Halftone and dithering"): a scene
// rendered once, its 8-bit sRGB codes (what writeImage stores) halftoned by each method
// at levels 2, 4 and 8. Cost: halftoneCodes alone on a fresh copy of the codes, median of
// --repetitions runs, in ms per megapixel. Quality: the PSNR of the halftone against the
// continuous codes after both are blurred by the same Gaussian, sigma = half the default
// dot cell (3 pixels), roughly what the eye integrates at a distance where the cells
// vanish; on sRGB-encoded values in [0, 1] (grey methods against the luma image). With
// --out DIR it also writes DIR/contact-sheet.png: 1:1 crops of the render and of each
// method (tools/compose.h). Usage:
//   illum_bench_halftone [SCENE.json] [--width W --height H] [--repetitions R]
//                        [--threads N] [--out DIR]
// Defaults: scenes/default.json at 1280x720, 5 repetitions, every core.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "bench/figure_support.h"
#include "engine/image/halftone.h"
#include "engine/image/image_io.h"
#include "engine/image/srgb.h"
#include "engine/raycast/render_raycast.h"
#include "engine/scene/scene_file.h"
#include "tools/compose.h"

namespace illum {
namespace {

using Clock = std::chrono::steady_clock;
using Codes = std::vector<uint8_t>;

constexpr double kBlurSigma = 3.0;  // pixels: half the default dot cell of 6

struct Method {
    const char* label;
    HalftoneSettings settings;
};

HalftoneSettings settingsOf(HalftoneMethod method, int levels, bool grey = false,
                            int matrix = 8) {
    HalftoneSettings s;
    s.method = method;
    s.levels = levels;
    s.grey = grey;
    s.matrix = matrix;
    return s;
}

std::vector<Method> methods(int levels) {
    return {
        {"dots (cell 6, 15/75/0 deg)", settingsOf(HalftoneMethod::Dots, levels)},
        {"dots grey (cell 6, 45 deg)", settingsOf(HalftoneMethod::Dots, levels, true)},
        {"bayer 8x8", settingsOf(HalftoneMethod::Bayer, levels)},
        {"bayer 4x4", settingsOf(HalftoneMethod::Bayer, levels, false, 4)},
        {"floyd-steinberg", settingsOf(HalftoneMethod::FloydSteinberg, levels)},
        {"blue-noise 64x64", settingsOf(HalftoneMethod::BlueNoise, levels)}};
}

// Codes as encoded values in [0, 1], one float per channel.
std::vector<float> encoded(const Codes& codes) {
    std::vector<float> values(codes.size());
    for (size_t i = 0; i < codes.size(); ++i) values[i] = float(codes[i]) / 255.0f;
    return values;
}

// Each pixel's luma code (halftone.h's Y') in all three channels: what grey halftones
// are measured against.
Codes greyCodes(const Codes& codes) {
    Codes grey(codes.size());
    for (size_t i = 0; i < codes.size(); i += 3) {
        uint32_t y = (2126 * uint32_t(codes[i]) + 7152 * uint32_t(codes[i + 1]) +
                      722 * uint32_t(codes[i + 2]) + 5000) /
                     10000;
        grey[i] = grey[i + 1] = grey[i + 2] = uint8_t(y);
    }
    return grey;
}

// A separable Gaussian of kBlurSigma, cut at 3 sigma, edges clamped.
std::vector<float> blurred(const std::vector<float>& values, int width, int height) {
    int reach = int(std::ceil(3.0 * kBlurSigma));
    std::vector<float> weights;
    float total = 0.0f;
    for (int d = -reach; d <= reach; ++d) {
        weights.push_back(float(std::exp(-d * d / (2.0 * kBlurSigma * kBlurSigma))));
        total += weights.back();
    }
    for (float& w : weights) w /= total;
    auto pass = [&](const std::vector<float>& in, bool across) {
        std::vector<float> out(in.size(), 0.0f);
        for (int y = 0; y < height; ++y) {
            for (int x = 0; x < width; ++x) {
                for (int c = 0; c < 3; ++c) {
                    float sum = 0.0f;
                    for (int d = -reach; d <= reach; ++d) {
                        int sx = across ? std::clamp(x + d, 0, width - 1) : x;
                        int sy = across ? y : std::clamp(y + d, 0, height - 1);
                        sum +=
                            weights[size_t(d + reach)] *
                            in[(size_t(sy) * size_t(width) + size_t(sx)) * 3 + size_t(c)];
                    }
                    out[(size_t(y) * size_t(width) + size_t(x)) * 3 + size_t(c)] = sum;
                }
            }
        }
        return out;
    };
    return pass(pass(values, true), false);
}

double psnr(const std::vector<float>& a, const std::vector<float>& b) {
    double sum = 0.0;
    for (size_t i = 0; i < a.size(); ++i)
        sum += double(a[i] - b[i]) * double(a[i] - b[i]);
    double mse = sum / double(a.size());
    return mse > 0.0 ? 10.0 * std::log10(1.0 / mse) : 99.0;
}

// The crop [x0, x0 + w) x [y0, y0 + h) of codes, as a linear image for a panel.
Image panel(const Codes& codes, int width, int x0, int y0, int w, int h) {
    Image image(w, h);
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            const uint8_t* c =
                &codes[(size_t(y0 + y) * size_t(width) + size_t(x0 + x)) * 3];
            image.at(x, y) =
                Color(srgbToLinear(c[0] / 255.0f), srgbToLinear(c[1] / 255.0f),
                      srgbToLinear(c[2] / 255.0f));
        }
    }
    return image;
}

int run(int argc, char** argv) {
    std::string scenePath = "scenes/default.json", out;
    int width = 1280, height = 720, repetitions = 5, threads = 0;
    for (int i = 1; i < argc; ++i) {
        std::string flag = argv[i];
        const char* value = i + 1 < argc ? argv[i + 1] : nullptr;
        if (flag.rfind("--", 0) != 0) {
            scenePath = flag;
            continue;
        }
        if (!value) {
            std::fprintf(stderr, "illum_bench_halftone: %s needs a value\n",
                         flag.c_str());
            return 1;
        }
        ++i;
        if (flag == "--width") {
            width = std::atoi(value);
        } else if (flag == "--height") {
            height = std::atoi(value);
        } else if (flag == "--repetitions") {
            repetitions = std::max(1, std::atoi(value));
        } else if (flag == "--threads") {
            threads = std::atoi(value);
        } else if (flag == "--out") {
            out = value;
        } else {
            std::fprintf(stderr, "illum_bench_halftone: unknown flag %s\n", flag.c_str());
            return 1;
        }
    }
    Scene scene = parseSceneFile(scenePath);
    scene.camera.width = width;
    scene.camera.height = height;
    RenderOptions options;
    options.threads = threads;
    Image render = renderRaycast(scene, options).image;
    Codes codes(size_t(width) * size_t(height) * 3);
    for (size_t i = 0; i < codes.size(); ++i)
        codes[i] = srgbCode8((&render.pixels().data()->r)[i]);
    std::vector<float> continuous = blurred(encoded(codes), width, height);
    std::vector<float> continuousGrey = blurred(encoded(greyCodes(codes)), width, height);
    double megapixels = double(width) * double(height) * 1e-6;
    auto maskStart = Clock::now();
    blueNoiseRanks();  // the mask is made once per process: apart from the timings
    double maskMilliseconds =
        std::chrono::duration<double>(Clock::now() - maskStart).count() * 1e3;

    std::printf(
        "%s at %dx%d, %d threads (0: all), median of %d; PSNR after a Gaussian of "
        "sigma %.1f px; the blue-noise mask made in %.1f ms\n\n",
        scenePath.c_str(), width, height, threads, repetitions, kBlurSigma,
        maskMilliseconds);
    std::printf("| method | levels | ms per MP | PSNR dB |\n|---|---|---|---|\n");
    for (int levels : {2, 4, 8}) {
        for (const Method& method : methods(levels)) {
            std::vector<double> times;
            Codes result;
            for (int r = 0; r < repetitions; ++r) {
                result = codes;
                auto start = Clock::now();
                halftoneCodes(result.data(), width, height, method.settings, threads);
                times.push_back(
                    std::chrono::duration<double>(Clock::now() - start).count());
            }
            std::sort(times.begin(), times.end());
            double milliseconds = times[times.size() / 2] * 1e3;
            double quality = psnr(blurred(encoded(result), width, height),
                                  method.settings.grey ? continuousGrey : continuous);
            std::printf("| %s | %d | %.2f | %.2f |\n", method.label, levels,
                        milliseconds / megapixels, quality);
            std::fflush(stdout);
        }
    }
    if (out.empty()) return 0;

    // The contact sheet: 1:1 crops around the image's centre, 2 levels, and 4 for two.
    int w = std::min(width, 320), h = std::min(height, 240);
    int x0 = (width - w) / 2, y0 = (height - h) / 2;
    std::vector<LabelledPanel> panels{{panel(codes, width, x0, y0, w, h), "continuous"}};
    auto add = [&](const char* label, const HalftoneSettings& s) {
        Codes result = codes;
        halftoneCodes(result.data(), width, height, s, threads);
        panels.push_back({panel(result, width, x0, y0, w, h), label});
    };
    add("dots, 2 levels", settingsOf(HalftoneMethod::Dots, 2));
    add("dots grey, 2 levels", settingsOf(HalftoneMethod::Dots, 2, true));
    add("bayer 8x8, 2 levels", settingsOf(HalftoneMethod::Bayer, 2));
    add("floyd-steinberg, 2 levels", settingsOf(HalftoneMethod::FloydSteinberg, 2));
    add("blue-noise, 2 levels", settingsOf(HalftoneMethod::BlueNoise, 2));
    add("bayer 8x8, 4 levels", settingsOf(HalftoneMethod::Bayer, 4));
    add("floyd-steinberg grey, 2", settingsOf(HalftoneMethod::FloydSteinberg, 2, true));
    std::string sheet = out + "/contact-sheet.png";
    bench::writeContactSheet(sheet, panels, 4, 8, 14, 9);
    std::printf("\nwrote %s\n", sheet.c_str());
    return 0;
}

}  // namespace
}  // namespace illum

int main(int argc, char** argv) {
    return illum::bench::runMain("illum_bench_halftone", illum::run, argc, argv);
}
