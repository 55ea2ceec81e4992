// render.textureFilter's speed-accuracy trade (docs/performance.md, "Texture filters"):
// a checker floor to the horizon, rendered at 1 spp with each filter, timed (median of
// --runs, the modes interleaved) and compared with a reference of --reference-spp
// stratified samples per pixel read with closest filtering (the pixel's box average of
// the texels its samples hit). The error is the RMSE and the mean absolute difference of
// the linear values over the whole image, and the RMSE over the floor's far and near
// halves of rows. The scene and its checker image are written to --out DIR (without it,
// a temporary folder), then read as any scene file; the contact sheet (the reference,
// each mode and each mode's error) to --sheet PATH, or with --out to
// DIR/contact-sheet.png.
//
//   illum_texture_filters [--width 480] [--runs 5] [--reference-spp 1024] [--threads N]
//                         [--out DIR] [--sheet PATH]
//
// The floor: a quad of kFloorSize x kFloorSize with a 1024² image of 32 x 32 squares
// repeated every kRepeat units (squares of kRepeat / 32, texels of kRepeat / 1024), lit
// by one directional light from above, the camera kEyeHeight over it looking at the
// floor kLookAtDistance ahead: the squares go from many pixels wide at the bottom to many
// per pixel at the horizon.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "bench/figure_support.h"
#include "engine/core/error.h"
#include "engine/image/image_io.h"
#include "engine/raycast/render_raycast.h"
#include "engine/scene/scene_file.h"
#include "engine/scene/scene_files.h"
#include "engine/texture/texture_lookup.h"
#include "tools/compose.h"

namespace illum {
namespace {

namespace fs = std::filesystem;

constexpr int kCheckerTexels = 1024, kCheckerSquares = 32;
constexpr float kLight = 0.85f, kDark = 0.06f;  // the squares' linear values
constexpr float kFloorSize = 1000.0f, kRepeat = 8.0f;
constexpr float kEyeHeight = 1.0f, kFovY = 40.0f;
constexpr float kLookAtDistance = 8.5f;  // the point looked at, on the floor
constexpr float kErrorGain = 2.0f;       // the error panels' |difference| x this
constexpr int kSheetColumns = 320;       // each panel: the image's middle columns

struct Mode {
    const char* name;
    TextureFilter filter;
};
constexpr Mode kModes[] = {{"closest", TextureFilter::Closest},
                           {"bilinear", TextureFilter::Bilinear},
                           {"trilinear", TextureFilter::Trilinear},
                           {"anisotropic", TextureFilter::Anisotropic}};

void writeChecker(const std::string& path) {
    Image image(kCheckerTexels, kCheckerTexels);
    const int side = kCheckerTexels / kCheckerSquares;
    for (int y = 0; y < kCheckerTexels; ++y)
        for (int x = 0; x < kCheckerTexels; ++x)
            image.at(x, y) = Color((x / side + y / side) % 2 ? kDark : kLight);
    writeImage(path, image, WriteOptions{});
}

// The scene as a JSON file beside its image, so that it can be rendered by `illum
// render` too.
void writeScene(const std::string& path, int width, int height) {
    float scale = kFloorSize / kRepeat;
    std::ofstream out(path);
    out << "{\n"
           "  \"comment\": \"A checker floor to the horizon "
           "(bench/texture_filters.cpp).\",\n"
           "  \"camera\": {\"eye\": [0, "
        << kEyeHeight << ", 0], \"lookAt\": [0, 0, " << -kLookAtDistance
        << "], \"fovY\": " << kFovY << ", \"width\": " << width
        << ", \"height\": " << height
        << "},\n"
           "  \"ambient\": [0.2, 0.2, 0.2],\n"
           "  \"background\": [0.35, 0.45, 0.6],\n"
           "  \"lights\": [{\"type\": \"directional\", \"intensity\": [0.8, 0.8, 0.8], "
           "\"direction\": [0, -1, 0]}],\n"
           "  \"materials\": {\"checker\": {\"ambient\": 1, \"diffuse\": {\"texture\": "
           "\"checker.png\", \"scale\": ["
        << scale << ", " << scale
        << "]}, \"specular\": 0, \"shininess\": 1}},\n"
           "  \"objects\": [{\"type\": \"quad\", \"size\": ["
        << kFloorSize << ", " << kFloorSize << "], \"material\": \"checker\"}]\n}\n";
    if (!out) throw Error(path + ": cannot write the scene");
}

// The image row the horizon crosses: the camera looks down by atan(h / d).
int horizonRow(int height) {
    float pitch = std::atan(kEyeHeight / kLookAtDistance);
    float halfFov = radians(kFovY) / 2.0f;
    return int(std::lround(height / 2.0 * (1.0 - std::tan(pitch) / std::tan(halfFov))));
}

struct FilterError {
    double rmse = 0.0, meanAbs = 0.0, farRmse = 0.0, nearRmse = 0.0;
};

// Differences of the linear values over rows [y0, y1): the RMSE and mean |difference|.
void differences(const Image& a, const Image& b, int y0, int y1, double& rmse,
                 double* meanAbs = nullptr) {
    double squares = 0.0, absolutes = 0.0;
    size_t count = 0;
    for (int y = y0; y < y1; ++y) {
        for (int x = 0; x < a.width(); ++x) {
            Color d = a.at(x, y) - b.at(x, y);
            for (int c = 0; c < 3; ++c) {
                squares += double(d[c]) * double(d[c]);
                absolutes += std::abs(double(d[c]));
            }
            count += 3;
        }
    }
    rmse = std::sqrt(squares / double(count));
    if (meanAbs) *meanAbs = absolutes / double(count);
}

FilterError errorOf(const Image& image, const Image& reference) {
    FilterError e;
    int height = image.height(), horizon = horizonRow(height);
    int middle = (horizon + height) / 2;
    differences(image, reference, 0, height, e.rmse, &e.meanAbs);
    differences(image, reference, horizon, middle, e.farRmse);
    differences(image, reference, middle, height, e.nearRmse);
    return e;
}

Image errorImage(const Image& image, const Image& reference) {
    Image out(image.width(), image.height());
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x)
            out.at(x, y) = kErrorGain * glm::abs(image.at(x, y) - reference.at(x, y));
    return out;
}

// The middle kSheetColumns columns (or all) of `image`, from row `top` down.
Image cropOf(const Image& image, int top) {
    int columns = std::min(kSheetColumns, image.width());
    int left = (image.width() - columns) / 2, rows = image.height() - top;
    Image out(columns, rows);
    for (int y = 0; y < rows; ++y)
        for (int x = 0; x < columns; ++x) out.at(x, y) = image.at(left + x, top + y);
    return out;
}

double median(std::vector<double> values) {
    std::sort(values.begin(), values.end());
    return values[values.size() / 2];
}

RenderResult render(const Scene& scene, const TextureLookup* textures, int threads) {
    RenderOptions options;
    options.textures = textures;
    options.threads = threads;
    return renderRaycast(scene, options);
}

int run(int argc, char** argv) {
    int width = 480, runs = 5, referenceSpp = 1024, threads = 0;
    std::string out, sheet;
    for (int i = 1; i < argc; i += 2) {
        if (i + 1 >= argc) throw Error(std::string(argv[i]) + ": needs a value");
        std::string flag = argv[i], value = argv[i + 1];
        if (flag == "--width")
            width = std::stoi(value);
        else if (flag == "--runs")
            runs = std::stoi(value);
        else if (flag == "--reference-spp")
            referenceSpp = std::stoi(value);
        else if (flag == "--threads")
            threads = std::stoi(value);
        else if (flag == "--out")
            out = value;
        else if (flag == "--sheet")
            sheet = value;
        else
            throw Error("unknown option " + flag);
    }
    if (width < 16 || runs < 1 || referenceSpp < 1)
        throw Error("--width >= 16, --runs and --reference-spp >= 1");
    int height = width * 9 / 16;
    std::string folder =
        out.empty() ? (fs::temp_directory_path() / "illum-texture-filters").string()
                    : out;
    fs::create_directories(folder);
    writeChecker(folder + "/checker.png");
    writeScene(folder + "/checker-floor.json", width, height);
    Scene scene = parseSceneFile(folder + "/checker-floor.json");

    std::vector<std::unique_ptr<TextureLookup>> lookups;
    for (const Mode& mode : kModes)
        lookups.push_back(openTextures(scene, SceneFiles(), TextureOptions{mode.filter}));

    Scene reference = scene;
    reference.settings.samplesPerPixel = referenceSpp;
    RenderResult truth = render(reference, lookups[0].get(), threads);
    std::printf(
        "checker floor at %dx%d; reference: %d spp, closest, %.1f s; every mode 1 spp, "
        "median of %d renders, interleaved\n\n",
        width, height, truth.stats.samplesPerPixel, truth.stats.renderSeconds, runs);

    // Each run renders every mode once, the untextured floor first.
    const size_t count = std::size(kModes);
    std::vector<std::vector<double>> times(count + 1);
    std::vector<Image> images(count);
    for (int r = 0; r < runs; ++r) {
        times[count].push_back(render(scene, nullptr, threads).stats.renderSeconds);
        for (size_t m = 0; m < count; ++m) {
            RenderResult result = render(scene, lookups[m].get(), threads);
            times[m].push_back(result.stats.renderSeconds);
            images[m] = result.image;
        }
    }
    double untextured = median(times[count]);
    std::printf(
        "| render.textureFilter | render (ms) | against untextured | RMSE | mean abs | "
        "RMSE, far half | RMSE, near half |\n|---|---|---|---|---|---|---|\n");
    std::printf("| untextured (the factor alone) | %.1f | 1 | | | | |\n",
                1e3 * untextured);
    std::vector<LabelledPanel> panels{
        {truth.image, "reference: closest, " + std::to_string(referenceSpp) + " spp"}};
    std::vector<LabelledPanel> errorPanels;
    for (size_t m = 0; m < count; ++m) {
        FilterError e = errorOf(images[m], truth.image);
        double ms = 1e3 * median(times[m]);
        std::printf("| %s | %.1f | %.2f | %.4f | %.4f | %.4f | %.4f |\n", kModes[m].name,
                    ms, ms / (1e3 * untextured), e.rmse, e.meanAbs, e.farRmse,
                    e.nearRmse);
        char label[96];
        std::snprintf(label, sizeof label, "%s, 1 spp: RMSE %.4f", kModes[m].name,
                      e.rmse);
        panels.push_back({images[m], label});
        std::snprintf(label, sizeof label, "%s: error", kModes[m].name);
        errorPanels.push_back({errorImage(images[m], truth.image), label});
    }
    if (!sheet.empty() || !out.empty()) {
        std::string path = sheet.empty() ? folder + "/contact-sheet.png" : sheet;
        // From a little above the horizon down (the sky is the same in all), the
        // middle columns (the floor is symmetric about them): the sheet stays small.
        int top = std::max(0, horizonRow(height) - height / 20);
        std::vector<LabelledPanel> cropped;
        for (const LabelledPanel& p : panels)
            cropped.push_back({cropOf(p.image, top), p.label});
        Image blank = cropOf(Image(width, height), top);
        char key[64];
        std::snprintf(key, sizeof key, "below each mode:\n|mode - reference| x %.0f",
                      kErrorGain);
        cropped.push_back({blank, key});
        for (const LabelledPanel& p : errorPanels)
            cropped.push_back({cropOf(p.image, top), p.label});
        bench::writeContactSheet(path, cropped, int(count + 1), 6, 13, 9);
        std::printf("\n%s\n", path.c_str());
    }
    return 0;
}

}  // namespace
}  // namespace illum

int main(int argc, char** argv) {
    return illum::bench::runMain("illum_texture_filters", illum::run, argc, argv);
}
