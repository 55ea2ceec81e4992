#include "apps/illum/sweep_command.h"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>

#include "apps/illum/cluster_session.h"
#include "apps/illum/scene_command.h"
#include "engine/cluster/jobs.h"
#include "engine/core/error.h"
#include "engine/image/compare.h"
#include "engine/image/image_io.h"
#include "engine/image/srgb.h"
#include "engine/raster/render_raster.h"
#include "engine/raycast/render_raycast.h"
#include "engine/scene/scene_file.h"
#include "engine/scene/scene_files.h"
#include "engine/scene/settings.h"
#include "engine/shading/lights.h"
#include "tools/compose.h"
#include "tools/plot.h"

namespace illum {

namespace {

// One point of the sweep: a scene with its settings, and how to render it.
struct Configuration {
    Scene scene;
    bool raster = false;
    Interpolation interpolation = Interpolation::Perspective;
    int sphereSegments = 0;  // 0: analytic spheres (ray-cast), 256 tessellated (raster)
    HalftoneSettings halftone;  // applied to the render as an 8-bit PNG's codes
};

using Setting = std::pair<std::string, std::string>;

const std::vector<std::string> kKeys = {"renderer",
                                        "shading",
                                        "interpolation",
                                        "specular",
                                        "transparency",
                                        "spp",
                                        "max-depth",
                                        "sphere-segments",
                                        "bvh",
                                        "shadows",
                                        "fresnel",
                                        "adc-bailout",
                                        "strip-samples",
                                        "strip-error-target",
                                        "halftone",
                                        "levels",
                                        "halftone-cell",
                                        "halftone-angle",
                                        "halftone-matrix",
                                        "halftone-grey"};

int integer(const std::string& key, const std::string& value, int low, int high) {
    size_t used = 0;
    int parsed = 0;
    try {
        parsed = std::stoi(value, &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (used != value.size() || parsed < low || parsed > high) {
        throw Error(key + ": expected an integer in " + std::to_string(low) + ".." +
                    std::to_string(high) + ", got '" + value + "'");
    }
    return parsed;
}

// A number below 1 that `low` accepts (its lower end), written as the whole value;
// `range` names the interval in the message.
template <typename Low>
float fraction(const std::string& key, const std::string& value, const char* range,
               Low low) {
    size_t used = 0;
    float parsed = -1.0f;
    try {
        parsed = std::stof(value, &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (used != value.size() || !(low(parsed) && parsed < 1.0f))
        throw Error(key + ": expected a number in " + range + ", got '" + value + "'");
    return parsed;
}

template <typename Enum>
Enum choice(const std::string& key, const std::string& value) {
    std::optional<Enum> parsed = parseName<Enum>(value);
    if (!parsed) {
        throw Error(key + ": unknown value '" + value + "'; expected " +
                    nameList<Enum>());
    }
    return *parsed;
}

void applySetting(Configuration& c, const Setting& setting) {
    const auto& [key, value] = setting;
    RenderSettings& s = c.scene.settings;
    if (key == "renderer") {
        if (value != "raycast" && value != "raster")
            throw Error("renderer: unknown value '" + value +
                        "'; expected raycast, raster");
        c.raster = value == "raster";
    } else if (key == "shading") {
        s.shading = choice<ShadingMode>(key, value);
    } else if (key == "interpolation") {
        if (value != "perspective" && value != "screen")
            throw Error("interpolation: unknown value '" + value +
                        "'; expected perspective, screen");
        c.interpolation =
            value == "screen" ? Interpolation::Screen : Interpolation::Perspective;
    } else if (key == "specular") {
        s.overrideSpecular = true;
        s.specular = choice<SpecularForm>(key, value);
    } else if (key == "transparency") {
        s.transparency = choice<TransparencyModel>(key, value);
    } else if (key == "spp") {
        s.samplesPerPixel = integer(key, value, 1, kMaxSamplesPerPixel);
    } else if (key == "max-depth") {
        s.maxDepth = integer(key, value, 0, kMaxDepthLimit);
    } else if (key == "bvh") {
        s.bvh = choice<BvhLayout>(key, value);
    } else if (key == "adc-bailout") {
        s.adcBailout = fraction(key, value, "[0, 1)", [](float f) { return f >= 0.0f; });
    } else if (key == "fresnel") {
        s.fresnel = choice<FresnelMode>(key, value);
    } else if (key == "shadows") {
        if (value != "on" && value != "off")
            throw Error("shadows: unknown value '" + value + "'; expected on, off");
        s.shadows = value == "on";
    } else if (key == "strip-samples" || key == "stripSamples") {
        // Every strip light's samples per shaded point, or "auto" (0).
        int samples = value == "auto" ? 0 : integer(key, value, 1, kMaxStripSamples);
        for (StripLight& strip : c.scene.strips) strip.samples = samples;
    } else if (key == "strip-error-target") {
        float target = fraction(key, value, "(0, 1)", [](float f) { return f > 0.0f; });
        for (StripLight& strip : c.scene.strips) strip.errorTarget = target;
    } else if (key == "halftone") {
        c.halftone.method = choice<HalftoneMethod>(key, value);
    } else if (key == "levels" || key == "halftone-cell" || key == "halftone-angle" ||
               key == "halftone-matrix") {
        HalftoneField field = key == "levels"           ? HalftoneField::Levels
                              : key == "halftone-cell"  ? HalftoneField::Cell
                              : key == "halftone-angle" ? HalftoneField::Angle
                                                        : HalftoneField::Matrix;
        if (std::optional<std::string> problem =
                setHalftoneField(c.halftone, field, value))
            throw Error(key + ": " + *problem);
    } else if (key == "halftone-grey") {
        if (value != "on" && value != "off")
            throw Error("halftone-grey: unknown value '" + value + "'; expected on, off");
        c.halftone.grey = value == "on";
    } else if (key == "sphere-segments") {
        c.sphereSegments = integer(key, value, 0, 4096);
    } else {
        std::string known;
        for (const std::string& k : kKeys) known += (known.empty() ? "" : ", ") + k;
        throw Error("unknown sweep key '" + key + "'; expected one of: " + known);
    }
}

// settings.h's validate() on a configuration, in the sweep's own terms.
void checkConfiguration(const Configuration& c, const std::string& label) {
    std::optional<SettingsProblem> problem = validate(c.scene.camera, c.scene.settings);
    if (!problem) return;
    constexpr SettingsFieldNames kSpellings{"--width", "--height", "--width/--height",
                                            "spp", "max-depth"};
    throw Error(std::string(fieldName(problem->field, kSpellings)) + " (" +
                (label.empty() ? "the scene's" : label) + "): " + problem->message);
}

Setting parseSetting(const std::string& text) {
    size_t equals = text.find('=');
    if (equals == std::string::npos || equals == 0 || equals + 1 == text.size())
        throw Error("expected KEY=VALUE, got '" + text + "'");
    return {text.substr(0, equals), text.substr(equals + 1)};
}

std::vector<std::string> split(const std::string& text, char separator) {
    std::vector<std::string> parts;
    std::stringstream stream(text);
    for (std::string part; std::getline(stream, part, separator);) parts.push_back(part);
    return parts;
}

// Every combination of the --vary lists, the first key varying slowest.
std::vector<std::vector<Setting>> combinations(const std::vector<std::string>& vary) {
    std::vector<std::vector<Setting>> all{{}};
    for (const std::string& item : vary) {
        Setting setting = parseSetting(item);
        std::vector<std::vector<Setting>> next;
        for (const auto& partial : all) {
            for (const std::string& value : split(setting.second, ',')) {
                auto extended = partial;
                extended.emplace_back(setting.first, value);
                next.push_back(extended);
            }
        }
        all = next;
    }
    return all;
}

std::string label(const std::vector<Setting>& settings) {
    std::string text;
    for (const auto& [key, value] : settings)
        text += (text.empty() ? "" : " ") + key + "=" + value;
    return text.empty() ? "scene settings" : text;
}

RenderResult render(const Configuration& c, int threads) {
    if (c.raster) {
        RasterOptions options;
        options.render.threads = threads;
        options.interpolation = c.interpolation;
        if (c.sphereSegments > 0) options.sphereSegments = c.sphereSegments;
        return renderRaster(c.scene, options);
    }
    RenderOptions options;
    options.threads = threads;
    if (c.sphereSegments == 0) return renderRaycast(c.scene, options);
    Scene tessellated = c.scene;  // the built-in spheres as meshes of that many segments
    for (const AnalyticSphere& s : tessellated.spheres) {
        tessellated.meshes.push_back(
            tessellateSphere(s.center, s.radius, c.sphereSegments, s.materialId));
    }
    tessellated.spheres.clear();
    return renderRaycast(tessellated, options);
}

struct Row {
    std::string label;
    double milliseconds = 0, megaRays = 0, rmse = 0, psnr = 0, maxError = 0;
    Image image;
};

// The timing of one configuration (median of `runs` renders) and its image; the errors
// are measured once every row is in.
Row measure(const Configuration& c, const std::string& name, int runs, int threads) {
    std::vector<double> times;
    RenderResult result;
    for (int run = 0; run < runs; ++run) {
        result = render(c, threads);
        times.push_back(result.stats.renderSeconds);
    }
    std::sort(times.begin(), times.end());
    Row row;
    row.label = name;
    row.milliseconds = times[times.size() / 2] * 1e3;
    double rays = double(result.stats.primaryRays + result.stats.secondaryRays);
    row.megaRays = row.milliseconds > 0 ? rays / (row.milliseconds * 1e-3) * 1e-6 : 0.0;
    row.image = c.halftone.method == HalftoneMethod::Off
                    ? encodeSrgb(result.image)
                    : halftoneEncoded(result.image, c.halftone, 8, threads);
    return row;
}

void compareWithReference(Row& row, const Image& reference) {
    CompareResult comparison = compareImages(row.image, reference);
    row.rmse = comparison.rmse;
    row.psnr = comparison.psnr;
    row.maxError = comparison.maxError;
}

// A row as bytes, from the rank that measured it to rank 0.
std::string rowBytes(const Row& row) {
    ByteWriter writer;
    writer.putString(row.label);
    writer.put(row.milliseconds);
    writer.put(row.megaRays);
    writer.put(int32_t(row.image.width()));
    writer.put(int32_t(row.image.height()));
    writer.append(&row.image.at(0, 0),
                  sizeof(Color) * size_t(row.image.width()) * size_t(row.image.height()));
    return writer.take();
}

Row rowFromBytes(std::string_view bytes) {
    ByteReader reader(bytes);
    Row row;
    row.label = reader.getString();
    row.milliseconds = reader.get<double>();
    row.megaRays = reader.get<double>();
    int width = reader.get<int32_t>(), height = reader.get<int32_t>();
    if (width <= 0 || height <= 0) throw ClusterError("a sweep row with no image");
    row.image = Image(width, height);
    size_t size = sizeof(Color) * size_t(width) * size_t(height);
    std::memcpy(&row.image.at(0, 0), reader.take(size), size);
    return row;
}

// Every configuration of the sweep, checked, with the reference's: job 0 is the
// reference (one render), job i the i-th combination.
struct SweepPlan {
    std::vector<Configuration> configurations;
    std::vector<std::string> labels;

    int jobs() const { return int(configurations.size()); }
    Row run(int job, const SweepCommand& command) const {
        return measure(configurations[size_t(job)], labels[size_t(job)],
                       job == 0 ? 1 : command.runs, command.threads);
    }
};

SweepPlan planSweep(const SweepCommand& command, const SceneFiles& files,
                    bool printSceneWarnings) {
    Scene scene = parseSceneFile(command.scenePath, files);
    if (printSceneWarnings) printWarnings(scene);
    if (command.width > 0) scene.camera.width = command.width;
    if (command.height > 0) scene.camera.height = command.height;
    Configuration base{scene};
    SweepPlan plan;
    Configuration referenceConfiguration = base;
    std::vector<Setting> referenceSettings;
    for (const std::string& item : split(command.reference, ',')) {
        referenceSettings.push_back(parseSetting(item));
        applySetting(referenceConfiguration, referenceSettings.back());
    }
    std::vector<std::vector<Setting>> all = combinations(command.vary);
    for (const auto& settings : all) {  // all checked before anything renders
        Configuration c = base;
        for (const Setting& s : settings) applySetting(c, s);
        checkConfiguration(c, label(settings));
        plan.configurations.push_back(std::move(c));
        plan.labels.push_back(label(settings));
    }
    checkConfiguration(referenceConfiguration, label(referenceSettings));
    plan.configurations.insert(plan.configurations.begin(),
                               std::move(referenceConfiguration));
    plan.labels.insert(plan.labels.begin(), label(referenceSettings));
    return plan;
}

void reportProgress(int job, int jobs, const Row& row) {
    if (job == 0) return;
    std::fprintf(stderr, "illum sweep: %d/%d %s: %.1f ms\n", job, jobs - 1,
                 row.label.c_str(), row.milliseconds);
}

void writeReports(const SweepCommand& command, const Row& reference,
                  const std::vector<Row>& rows, int ranks) {
    std::filesystem::path dir(command.outputDir);
    std::ofstream md(dir / "sweep.md"), csv(dir / "sweep.csv");
    if (!md || !csv)
        throw Error(command.outputDir + ": cannot write the sweep's reports");
    md << "# Sweep of " << command.scenePath << "\n\nReference: " << reference.label
       << " (" << std::lround(reference.milliseconds) << " ms). Median of "
       << command.runs << " renders each; errors on sRGB-encoded values in [0, 1].\n\n"
       << (ranks > 1
               ? "Rendered by " + std::to_string(ranks) +
                     " MPI ranks side by side: each figure is timed on one rank, "
                     "and ranks that share a machine share its cores and memory.\n\n"
               : std::string())
       << "| settings | ms | Mrays/s | RMSE | PSNR dB | max error "
          "|\n|---|---|---|---|---|---|\n";
    csv << "settings,milliseconds,mrays_per_second,rmse,psnr_db,max_error\n";
    for (const Row& r : rows) {
        char line[512];
        std::snprintf(line, sizeof line, "| %s | %.1f | %.1f | %.5f | %.2f | %.4f |\n",
                      r.label.c_str(), r.milliseconds, r.megaRays, r.rmse, r.psnr,
                      r.maxError);
        md << line;
        std::snprintf(line, sizeof line, "\"%s\",%.3f,%.3f,%.6f,%.3f,%.5f\n",
                      r.label.c_str(), r.milliseconds, r.megaRays, r.rmse, r.psnr,
                      r.maxError);
        csv << line;
    }
    md << "\n![contact sheet](contact.png)\n\n![time against error](plot.svg)\n";

    auto lines = [](std::string text) {  // one setting a line
        std::replace(text.begin(), text.end(), ' ', '\n');
        return text;
    };
    std::vector<LabelledPanel> panels{{decodeSrgb(thumbnail(reference.image, 200)),
                                       "reference\n" + lines(reference.label)}};
    for (const Row& r : rows) {
        char errors[64];
        std::snprintf(errors, sizeof errors, "\n%.0f ms, %.1f dB", r.milliseconds,
                      r.psnr);
        panels.push_back({decodeSrgb(thumbnail(r.image, 200)), lines(r.label) + errors});
    }
    writeImage((dir / "contact.png").string(), composeGrid(panels, 4, 8, nullptr, 12),
               {});

    std::vector<PlotPoint> points;
    for (const Row& r : rows) points.push_back({r.milliseconds, r.rmse, "", 0, 0, false});
    for (size_t i : paretoFront(points)) {  // name the front only: the table has the rest
        points[i].highlighted = true;
        points[i].label = rows[i].label;
    }
    writeScatterSvg((dir / "plot.svg").string(), points,
                    PlotAxes{"Sweep of " + command.scenePath,
                             "render time (ms)",
                             "RMSE against the reference",
                             {},
                             {},
                             false});
}

}  // namespace

CLI::App* addSweepCommand(CLI::App& app, SweepCommand& command) {
    CLI::App* sweep = app.add_subcommand(
        "sweep",
        "Render every combination of --vary settings; report each one's time (median "
        "of --runs), Mrays/s and RMSE/PSNR/max error against the --reference render, "
        "as sweep.md, sweep.csv, contact.png and plot.svg (Pareto front marked).");
    sweep->add_option("scene", command.scenePath, "Scene file (JSON)")->required();
    sweep
        ->add_option(
            "--vary", command.vary,
            "KEY=V1,V2,... (repeatable); keys: renderer, shading, interpolation, "
            "specular, transparency, spp, max-depth, sphere-segments, bvh, shadows (on, "
            "off), fresnel (off, schlick, exact), adc-bailout (in [0, 1)), strip-samples "
            "(1..4096 or auto, every strip light), strip-error-target (in (0, 1)), "
            "halftone (off, dots, bayer, floyd-steinberg, blue-noise: the render "
            "halftoned as an 8-bit PNG's codes), levels (2..65536), halftone-cell "
            "(2..32), halftone-angle (degrees), halftone-matrix (2, 4, 8, 16), "
            "halftone-grey (on, off)")
        ->required();
    sweep
        ->add_option(
            "--reference", command.reference,
            "KEY=V,KEY=V,... the reference render's settings (others: the scene's)")
        ->required();
    sweep->add_option("-o,--output", command.outputDir,
                      "Folder for the reports (created)");
    sweep
        ->add_option("--runs", command.runs, "Timed renders per combination, median kept")
        ->check(CLI::Range(1, 100));
    sweep->add_option("--width", command.width, "Image width (0: the scene's)");
    sweep->add_option("--height", command.height, "Image height (0: the scene's)");
    sweep->add_option("--threads", command.threads, "Worker threads; 0 uses every core");
    return sweep;
}

int runSweep(const SweepCommand& command, ClusterSession* cluster, double mpiTimeout) {
    std::optional<Link> link;
    if (cluster) link.emplace(cluster->link(mpiTimeout));
    SweepPlan plan;
    std::string shared;
    if (!link || link->rank() == 0) {
        SceneFiles files = link ? SceneFiles::keepingCopies() : SceneFiles();
        try {
            checkOutputFolder(command.outputDir);
            plan = planSweep(command, files, true);
            std::filesystem::create_directories(command.outputDir);
        } catch (...) {
            if (link) shareBytes(*link, std::nullopt);  // the other ranks stop
            throw;
        }
        if (link) shareBytes(*link, SceneFiles::pack(files.copies()));
    }
    std::vector<Row> rows;
    if (!link) {
        for (int job = 0; job < plan.jobs(); ++job) {
            rows.push_back(plan.run(job, command));
            reportProgress(job, plan.jobs(), rows.back());
        }
    } else {
        try {
            if (link->rank() != 0) shared = shareBytes(*link, std::nullopt);
            rows.resize(size_t(plan.jobs()));
            auto work = [&](JobQueue& queue) {
                SweepPlan ownPlan;  // the other ranks parse rank 0's bytes
                const SweepPlan* rankPlan = &plan;
                if (link->rank() != 0) {
                    ownPlan =
                        planSweep(command, SceneFiles(SceneFiles::unpack(shared)), false);
                    rankPlan = &ownPlan;
                }
                for (int job = queue.next(); job >= 0; job = queue.next())
                    queue.finish(job, rowBytes(rankPlan->run(job, command)));
                return std::string();
            };
            // One job in hand: a rank renders one configuration at a time.
            runJobs(*link, JobPlan{plan.jobs(), 1, 1}, work,
                    [&](int job, std::string_view bytes) {
                        rows[size_t(job)] = rowFromBytes(bytes);
                        reportProgress(job, plan.jobs(), rows[size_t(job)]);
                    });
        } catch (const RunStopped&) {
            return 1;  // rank 0 says why
        } catch (const LostRank& e) {
            std::cerr << "illum: error: rank " << link->rank() << ": " << e.what()
                      << "\n";
            cluster->transport().abort(1);
        }
        if (link->rank() != 0) return 0;
    }
    Row reference = std::move(rows.front());
    rows.erase(rows.begin());
    for (Row& row : rows) compareWithReference(row, reference.image);
    writeReports(command, reference, rows, link ? link->size() : 1);
    std::printf("wrote %s/{sweep.md,sweep.csv,contact.png,plot.svg}\n",
                command.outputDir.c_str());
    return 0;
}

}  // namespace illum
