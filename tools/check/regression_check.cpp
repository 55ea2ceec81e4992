#include "tools/check/regression_check.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <sstream>
#include <thread>
#include <utility>

#include "engine/core/error.h"
#include "engine/image/image_io.h"
#include "engine/image/srgb.h"
#include "engine/image/tone_map.h"
#include "engine/raycast/render_raycast.h"
#include "engine/scene/scene_file.h"
#include "engine/scene/settings.h"
#include "engine/texture/texture_lookup.h"

namespace illum {

std::string_view name(CheckStatus status) {
    switch (status) {
        case CheckStatus::Pass:
            return "pass";
        case CheckStatus::Warn:
            return "warn";
        case CheckStatus::Fail:
            return "FAIL";
        case CheckStatus::SizeMismatch:
            return "size mismatch";
        case CheckStatus::MissingReference:
            return "missing reference";
        case CheckStatus::BadReference:
            return "bad reference";
        case CheckStatus::BadScene:
            return "bad scene";
        case CheckStatus::Added:
            return "added";
        case CheckStatus::Replaced:
            return "replaced";
        case CheckStatus::Unchanged:
            return "unchanged";
    }
    return "?";
}

bool isFailure(CheckStatus status) {
    switch (status) {
        case CheckStatus::Fail:
        case CheckStatus::SizeMismatch:
        case CheckStatus::MissingReference:
        case CheckStatus::BadReference:
        case CheckStatus::BadScene:
            return true;
        default:
            return false;
    }
}

namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

constexpr const char* kManifestName = "check.json";

// What check.json may set for one scene; unset values fall through.
struct ThresholdOverrides {
    std::optional<float> fail, failPercent, hardFail, failRmse, warn, warnPercent,
        hardWarn;

    void applyTo(CompareThresholds& t) const {
        if (fail) t.fail = *fail;
        if (failPercent) t.failPercent = *failPercent;
        if (hardFail) t.hardFail = *hardFail;
        if (failRmse) t.failRmse = *failRmse;
        if (warn) t.warn = *warn;
        if (warnPercent) t.warnPercent = *warnPercent;
        if (hardWarn) t.hardWarn = *hardWarn;
    }
};

struct SceneEntry {
    ThresholdOverrides thresholds;
    std::optional<int> width;
};

// <references>/check.json:
//   {"thresholds": {"fail": 0.004, "failpercent": 0.1, ...},
//    "scenes": {"default": {"width": 240, "thresholds": {...}}}}
struct Manifest {
    ThresholdOverrides thresholds;
    std::map<std::string, SceneEntry> scenes;
};

std::string childPath(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
}

void checkKeys(const Json& object, const std::string& file, const std::string& path,
               std::initializer_list<const char*> keys) {
    if (!object.is_object()) throw SceneError(file, path, "expected an object");
    for (const auto& [key, value] : object.items()) {
        bool known = key == "comment";
        std::string list;
        for (const char* allowed : keys) {
            known = known || key == allowed;
            list += (list.empty() ? "" : ", ") + std::string(allowed);
        }
        if (!known)
            throw SceneError(file, childPath(path, key),
                             "unknown key; expected one of: " + list);
    }
}

ThresholdOverrides readThresholds(const Json& json, const std::string& file,
                                  const std::string& path) {
    checkKeys(json, file, path,
              {"fail", "failpercent", "hardfail", "failrmse", "warn", "warnpercent",
               "hardwarn"});
    ThresholdOverrides t;
    auto read = [&](const char* key, std::optional<float>& into, double max) {
        if (!json.contains(key)) return;
        const Json& value = json.at(key);
        if (!value.is_number() || !(value.get<double>() >= 0.0) ||
            value.get<double>() > max)
            throw SceneError(file, childPath(path, key),
                             "expected a number in [0, " + std::to_string(int(max)) +
                                 "], got " + value.dump());
        into = value.get<float>();
    };
    read("fail", t.fail, 1e30);
    read("failpercent", t.failPercent, 100.0);
    read("hardfail", t.hardFail, 1e30);
    read("failrmse", t.failRmse, 1e30);
    read("warn", t.warn, 1e30);
    read("warnpercent", t.warnPercent, 100.0);
    read("hardwarn", t.hardWarn, 1e30);
    return t;
}

Manifest readManifest(const std::string& referenceDir) {
    Manifest manifest;
    fs::path path = fs::path(referenceDir) / kManifestName;
    if (!fs::exists(path)) return manifest;
    std::string file = path.string();
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    if (!in) throw Error(file + ": cannot read");
    Json json = Json::parse(text.str(), nullptr, false);
    if (json.is_discarded()) throw SceneError(file, "", "not valid JSON");
    checkKeys(json, file, "", {"thresholds", "scenes"});
    if (json.contains("thresholds"))
        manifest.thresholds = readThresholds(json["thresholds"], file, "thresholds");
    if (json.contains("scenes")) {
        const Json& scenes = json["scenes"];
        if (!scenes.is_object())
            throw SceneError(file, "scenes", "expected an object of scene names");
        for (const auto& [sceneName, entryJson] : scenes.items()) {
            if (sceneName == "comment") continue;
            std::string entryPath = "scenes." + sceneName;
            checkKeys(entryJson, file, entryPath, {"width", "thresholds"});
            SceneEntry entry;
            if (entryJson.contains("width")) {
                const Json& width = entryJson["width"];
                if (!width.is_number_integer() || width.get<long long>() < 1 ||
                    width.get<long long>() > kMaxImageSide)
                    throw SceneError(file, entryPath + ".width",
                                     "expected an integer in [1, " +
                                         std::to_string(kMaxImageSide) + "], got " +
                                         width.dump());
                entry.width = width.get<int>();
            }
            if (entryJson.contains("thresholds"))
                entry.thresholds = readThresholds(entryJson["thresholds"], file,
                                                  entryPath + ".thresholds");
            manifest.scenes[sceneName] = entry;
        }
    }
    return manifest;
}

// The checkOptions' thresholds for one scene: built-in < manifest < command line <
// manifest per scene.
CompareThresholds thresholdsFor(const std::string& sceneName, const Manifest& manifest,
                                const CheckOptions& options) {
    CompareThresholds t;
    manifest.thresholds.applyTo(t);
    const CompareThresholds& given = options.thresholds;
    if (options.thresholdsSet.fail) t.fail = given.fail;
    if (options.thresholdsSet.failPercent) t.failPercent = given.failPercent;
    if (options.thresholdsSet.hardFail) t.hardFail = given.hardFail;
    if (options.thresholdsSet.failRmse) t.failRmse = given.failRmse;
    if (options.thresholdsSet.warn) t.warn = given.warn;
    if (options.thresholdsSet.warnPercent) t.warnPercent = given.warnPercent;
    if (options.thresholdsSet.hardWarn) t.hardWarn = given.hardWarn;
    if (auto it = manifest.scenes.find(sceneName); it != manifest.scenes.end())
        it->second.thresholds.applyTo(t);
    return t;
}

bool isExr(const std::string& path) { return fs::path(path).extension() == ".exr"; }

// The render as a reference file of `path`'s format stores it: 8-bit sRGB codes / 255,
// or linear float for EXR.
Image storedValues(const Image& linear, const std::string& path) {
    if (isExr(path)) return linear;
    Image stored(linear.width(), linear.height());
    for (int y = 0; y < linear.height(); ++y) {
        for (int x = 0; x < linear.width(); ++x) {
            const Color& c = linear.at(x, y);
            stored.at(x, y) =
                Color(srgbCode8(c.r), srgbCode8(c.g), srgbCode8(c.b)) / 255.0f;
        }
    }
    return stored;
}

bool identical(const Image& a, const Image& b) {
    return a.width() == b.width() && a.height() == b.height() &&
           std::equal(a.pixels().begin(), a.pixels().end(), b.pixels().begin());
}

std::string sizeText(ImageSize size) {
    return std::to_string(size.width) + "x" + std::to_string(size.height);
}
std::string sizeText(const Image& image) {
    return sizeText(ImageSize{image.width(), image.height()});
}

std::string numbersText(const CompareResult& c) {
    char text[160];
    std::snprintf(text, sizeof text, "RMSE %.5f, max %.4f at (%d, %d), %.3f%% over fail",
                  c.rmse, c.maxError, c.maxErrorX, c.maxErrorY,
                  100.0 * c.fractionOverFail);
    return text;
}

std::string significant(double value, int digits) {
    char text[40];
    std::snprintf(text, sizeof text, "%.*g", digits, value);
    return text;
}

// `measured` and `limit` (measured > limit) with the fewest significant digits, 3 at
// least, that tell them apart; a non-finite measure (compareImages counts one as the
// largest double) as "non-finite".
std::pair<std::string, std::string> distinctNumbers(double measured, double limit) {
    if (!std::isfinite(measured) || measured == std::numeric_limits<double>::max())
        return {"non-finite", significant(limit, 3)};
    int digits = 3;
    while (digits < 17 && significant(measured, digits) == significant(limit, digits))
        ++digits;
    return {significant(measured, digits), significant(limit, digits)};
}

// The reference of `name` in `dir`: the .exr or the .png there, "" if neither; both is
// an error (which one would be meant?).
std::string findReference(const std::string& dir, const std::string& name,
                          std::string& problem) {
    fs::path exr = fs::path(dir) / (name + ".exr"), png = fs::path(dir) / (name + ".png");
    bool hasExr = fs::exists(exr), hasPng = fs::exists(png);
    if (hasExr && hasPng)
        problem = "both " + exr.string() + " and " + png.string() + " exist; keep one";
    if (hasExr) return exr.string();
    if (hasPng) return png.string();
    return "";
}

SceneCheck checkOne(const std::string& scenePath, const Manifest& manifest,
                    const CheckOptions& options, int threads) {
    SceneCheck check;
    check.scenePath = scenePath;
    check.name = fs::path(scenePath).stem().string();
    check.thresholds = thresholdsFor(check.name, manifest, options);
    std::string problem;
    check.referencePath = findReference(options.referenceDir, check.name, problem);
    bool found = !check.referencePath.empty();
    if (!found)
        check.referencePath = (fs::path(options.referenceDir) /
                               (check.name + options.newReferenceExtension))
                                  .string();
    check.linear = isExr(check.referencePath);

    auto start = std::chrono::steady_clock::now();
    Image linear;
    try {
        Scene scene = parseSceneFile(scenePath);
        if (options.adjustScene) options.adjustScene(scene);
        // The command line's size over the manifest's width over the scene's own.
        std::optional<int> width = options.width;
        std::string sizeFrom = options.width ? "--width " + std::to_string(*width)
                               : options.scale
                                   ? "--scale " + significant(*options.scale, 6)
                                   : "the scene's camera";
        auto entry = manifest.scenes.find(check.name);
        if (!options.width && !options.scale && entry != manifest.scenes.end() &&
            entry->second.width) {
            width = entry->second.width;
            sizeFrom = "check.json's width " + std::to_string(*width);
        }
        ImageSize size = checkImageSize({scene.camera.width, scene.camera.height}, width,
                                        options.scale);
        if (size.width > kMaxImageSide || size.height > kMaxImageSide ||
            int64_t(size.width) * size.height > kMaxImagePixels)
            throw Error(scenePath + ": " + sizeFrom + " makes " + sizeText(size) +
                        ", over the limits (sides at most " +
                        std::to_string(kMaxImageSide) + ", at most " +
                        std::to_string(kMaxImagePixels) + " pixels)");
        scene.camera.width = size.width;
        scene.camera.height = size.height;
        check.sizeFrom = sizeFrom;
        RenderOptions renderOptions;
        renderOptions.threads = threads;
        std::unique_ptr<TextureLookup> textures;  // only for a scene with textures
        if (!options.render && !scene.textures.empty()) {
            textures = openTextures(scene, SceneFiles(), textureOptions(scene.settings));
            renderOptions.textures = textures.get();
        }
        linear = options.render ? options.render(scene, renderOptions).image
                                : renderRaycast(scene, renderOptions).image;
        // As `illum render` would write it: the scene's exposure, and for a PNG its tone
        // curve; nothing (no pass) at exposure 0 and clip.
        Image toned;
        OutputKind kind =
            isExr(check.referencePath) ? OutputKind::Linear : OutputKind::Display;
        const Image& output =
            forOutput(linear, scene.settings.tone, kind, toned, threads);
        if (&output != &linear) linear = std::move(toned);
    } catch (const std::exception& e) {
        check.status = CheckStatus::BadScene;
        check.message = e.what();
        return check;
    }
    check.renderSeconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    check.render = storedValues(linear, check.referencePath);
    if (!problem.empty()) {
        check.status = CheckStatus::BadReference;
        check.message = problem;
        return check;
    }

    std::string readProblem;
    if (found) {
        try {
            check.reference = readImage(check.referencePath);
        } catch (const std::exception& e) {
            readProblem = e.what();
        }
    }
    bool sameSize = found && readProblem.empty() &&
                    check.reference.width() == check.render.width() &&
                    check.reference.height() == check.render.height();
    if (sameSize)
        check.comparison = compareImages(check.render, check.reference, check.thresholds);

    if (options.update) {
        if (sameSize && identical(check.render, check.reference)) {
            check.status = CheckStatus::Unchanged;
            return check;
        }
        if (!found) {
            check.status = CheckStatus::Added;
            check.message = "new reference " + check.referencePath;
        } else {
            check.status = CheckStatus::Replaced;
            check.message = !readProblem.empty() ? "was unreadable: " + readProblem
                            : !sameSize          ? "was " + sizeText(check.reference)
                                                 : "was " + numbersText(check.comparison);
        }
        WriteOptions write;
        write.threads = threads;
        write.metadata = {{"illum:scene", scenePath}, {"illum:check", check.name}};
        try {
            writeImage(check.referencePath, linear, write);
        } catch (const std::exception& e) {
            check.status = CheckStatus::BadReference;
            check.message = std::string("cannot write: ") + e.what();
        }
        check.reference = check.render;
        return check;
    }

    if (!found) {
        check.status = CheckStatus::MissingReference;
        check.message = "no " + check.name + ".exr or " + check.name + ".png in " +
                        options.referenceDir + "; make it with --update";
    } else if (!readProblem.empty()) {
        check.status = CheckStatus::BadReference;
        check.message = readProblem;
    } else if (!sameSize) {
        check.status = CheckStatus::SizeMismatch;
        check.message = "render is " + sizeText(check.render) + " (" + check.sizeFrom +
                        "), reference " + sizeText(check.reference);
    } else {
        switch (check.comparison.verdict) {
            case CompareVerdict::Pass:
                check.status = CheckStatus::Pass;
                break;
            case CompareVerdict::Warn:
                check.status = CheckStatus::Warn;
                break;
            case CompareVerdict::Fail:
                check.status = CheckStatus::Fail;
                break;
        }
        check.message =
            exceededText(check.comparison, check.thresholds, check.comparison.verdict);
    }
    return check;
}

}  // namespace

ImageSize checkImageSize(ImageSize camera, std::optional<int> width,
                         std::optional<double> scale) {
    if (width) return {*width, keptAspectSide(*width, camera.width, camera.height)};
    if (scale)
        return {roundedImageSide(camera.width * *scale),
                roundedImageSide(camera.height * *scale)};
    return camera;
}

std::string exceededText(const CompareResult& result, const CompareThresholds& thresholds,
                         CompareVerdict level) {
    std::string text;
    for (const ExceededLimit& limit : exceededLimits(result, thresholds, level)) {
        auto [measured, limitText] = distinctNumbers(limit.measured, limit.limit);
        std::string part = std::string(limit.name) + ": ";
        if (limit.name == "failpercent" || limit.name == "warnpercent") {
            bool fail = limit.name == "failpercent";
            double over = fail ? thresholds.fail : thresholds.warn;
            part += measured + "% of values over " + (fail ? "fail " : "warn ") +
                    significant(over, 6) + " > " + limitText + "%";
        } else if (limit.name == "hardfail" || limit.name == "hardwarn") {
            part += "max " + measured + " > " + limitText;
        } else {
            part += "RMSE " + measured + " > " + limitText;
        }
        text += (text.empty() ? "" : "; ") + part;
    }
    return text;
}

std::vector<std::string> collectScenes(const std::vector<std::string>& paths) {
    std::vector<std::string> scenes;
    for (const std::string& path : paths) {
        std::error_code error;
        if (fs::is_directory(path, error)) {
            std::vector<std::string> inFolder;
            for (const fs::directory_entry& entry : fs::directory_iterator(path, error)) {
                if (entry.path().extension() == ".json" && entry.is_regular_file())
                    inFolder.push_back(entry.path().string());
            }
            if (error) throw Error(path + ": cannot list the folder: " + error.message());
            std::sort(inFolder.begin(), inFolder.end());
            if (inFolder.empty())
                throw Error(path + ": no *.json scene files in the folder");
            scenes.insert(scenes.end(), inFolder.begin(), inFolder.end());
        } else if (fs::exists(path, error)) {
            scenes.push_back(path);
        } else {
            throw Error(path + ": no such scene file or folder");
        }
    }
    std::map<std::string, std::string> byName;
    for (const std::string& scene : scenes) {
        std::string stem = fs::path(scene).stem().string();
        auto [it, added] = byName.emplace(stem, scene);
        if (!added)
            throw Error(scene + " and " + it->second + " would share the reference '" +
                        stem + "'; check them against different --references folders");
    }
    return scenes;
}

std::vector<SceneCheck> runCheck(const std::vector<std::string>& scenePaths,
                                 const CheckOptions& options) {
    if (options.update) {
        std::error_code error;
        fs::create_directories(options.referenceDir, error);
        if (error)
            throw Error(options.referenceDir +
                        ": cannot create the reference folder: " + error.message());
    } else if (!fs::is_directory(options.referenceDir)) {
        throw Error(options.referenceDir +
                    ": no such reference folder (make one with --update)");
    }
    if (options.width && options.scale)
        throw Error("--width and --scale: give one, not both");
    if (options.width && (*options.width < 1 || *options.width > kMaxImageSide))
        throw Error("--width: expected an integer in [1, " +
                    std::to_string(kMaxImageSide) + "], got " +
                    std::to_string(*options.width));
    if (options.scale && !(std::isfinite(*options.scale) && *options.scale > 0.0))
        throw Error("--scale: expected a finite number > 0, got " +
                    significant(*options.scale, 6));
    Manifest manifest = readManifest(options.referenceDir);

    int cores = int(std::max(1u, std::thread::hardware_concurrency()));
    int threadsInAll = options.threads > 0 ? options.threads : cores;
    int jobs = std::clamp(options.jobs, 1, std::max(1, int(scenePaths.size())));
    int threadsPerJob = std::max(1, threadsInAll / jobs);

    std::vector<SceneCheck> checks(scenePaths.size());
    std::atomic<size_t> next{0};
    auto work = [&] {
        for (size_t i = next++; i < scenePaths.size(); i = next++) {
            try {
                checks[i] = checkOne(scenePaths[i], manifest, options, threadsPerJob);
            } catch (const std::exception& e) {  // out of memory, most likely
                checks[i].scenePath = scenePaths[i];
                checks[i].name = fs::path(scenePaths[i]).stem().string();
                checks[i].status = CheckStatus::BadScene;
                checks[i].message = e.what();
            }
        }
    };
    std::vector<std::thread> workers;
    for (int j = 1; j < jobs; ++j) workers.emplace_back(work);
    work();
    for (std::thread& worker : workers) worker.join();
    return checks;
}

}  // namespace illum
