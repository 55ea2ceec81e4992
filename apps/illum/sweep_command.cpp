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
#include <utility>

#include "apps/illum/cluster_session.h"
#include "apps/illum/scene_command.h"
#include "engine/cluster/jobs.h"
#include "engine/core/error.h"
#include "engine/image/compare.h"
#include "engine/image/image_io.h"
#include "engine/image/srgb.h"
#include "engine/image/tone_map.h"
#include "engine/raster/render_raster.h"
#include "engine/raycast/render_raycast.h"
#include "engine/scene/scene_file.h"
#include "engine/scene/scene_files.h"
#include "engine/scene/settings.h"
#include "engine/shading/lights.h"
#include "engine/texture/texture_lookup.h"
#include "tools/compose.h"
#include "tools/plot.h"

namespace illum {

namespace {

// One point of the sweep: a scene with its settings (renderer, spheres' segments and
// all: renderScene), and the halftone its 8-bit codes get.
struct Configuration {
    Scene scene;
    HalftoneSettings halftone;
};

using Setting = std::pair<std::string, std::string>;

// The sweep's keys beyond the settings table's: the halftone of the PNG codes compared.
const std::vector<std::pair<std::string, HalftoneField>> kHalftoneFields = {
    {"levels", HalftoneField::Levels},
    {"halftone-cell", HalftoneField::Cell},
    {"halftone-angle", HalftoneField::Angle},
    {"halftone-matrix", HalftoneField::Matrix}};

// A halftone key's value onto `halftone`; false if `key` is none of them.
bool setHalftoneKey(HalftoneSettings& halftone, const Setting& setting) {
    const auto& [key, value] = setting;
    if (key == "halftone") {
        std::optional<HalftoneMethod> method = parseName<HalftoneMethod>(value);
        if (!method)
            throw Error("halftone: unknown value '" + value + "'; expected " +
                        nameList<HalftoneMethod>());
        halftone.method = *method;
        return true;
    }
    if (key == "halftone-grey") {
        if (value != "on" && value != "off")
            throw Error("halftone-grey: unknown value '" + value + "'; expected on, off");
        halftone.grey = value == "on";
        return true;
    }
    for (const auto& [name, field] : kHalftoneFields) {
        if (key != name) continue;
        if (std::optional<std::string> problem = setHalftoneField(halftone, field, value))
            throw Error(key + ": " + *problem);
        return true;
    }
    return false;
}

// `base` with `settings` applied: the settings table's keys (settings.h) and the halftone
// keys, checked as the command line's are; `label` names the combination in messages.
Configuration configure(const Scene& base, const std::vector<Setting>& settings,
                        const std::string& label) {
    Configuration c{base, {}};
    SettingOverrides overrides;
    for (const Setting& setting : settings) {
        if (setHalftoneKey(c.halftone, setting)) continue;
        const SettingDefinition* definition = findSetting(setting.first);
        if (!definition) {
            throw Error("unknown sweep key '" + setting.first +
                        "'; expected one of: " + settingNames() +
                        ", halftone, levels, halftone-cell, "
                        "halftone-angle, halftone-matrix, halftone-grey");
        }
        std::string problem;
        std::optional<SettingValue> value =
            parseSettingText(*definition, setting.second, problem);
        if (!value) throw Error(setting.first + ": " + problem);
        overrides.set(*definition, *value);
    }
    try {
        overrides.applyTo(c.scene, SettingOverrides::Spelling::Name);
    } catch (const Error& e) {
        std::string message = e.what();
        size_t colon = message.find(": ");
        throw Error(message.substr(0, colon) + " (" + label + ")" +
                    message.substr(colon));
    }
    return c;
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
            // A vector's values (eye=0,1,5;0,2,5) are apart by ';', its numbers by ','.
            const SettingDefinition* definition = findSetting(setting.first);
            const bool vector = definition && definition->type == SettingType::Vector;
            for (const std::string& value : split(setting.second, vector ? ';' : ',')) {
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

struct Row {
    std::string label;
    double milliseconds = 0, megaRays = 0, rmse = 0, psnr = 0, maxError = 0;
    Image image;
};

// The timing of one configuration (median of `runs` renders) and its image; the errors
// are measured once every row is in. Each render opens the scene's images through
// `files`, as one render of `illum render` does.
Row measure(const Configuration& c, const std::string& name, int runs, int threads,
            const SceneFiles& files) {
    std::vector<double> times;
    RenderResult result;
    RenderOptions options;
    options.threads = threads;
    for (int run = 0; run < runs; ++run) {
        result = renderScene(c.scene, options, files);
        times.push_back(result.stats.renderSeconds);
    }
    std::sort(times.begin(), times.end());
    Row row;
    row.label = name;
    row.milliseconds = times[times.size() / 2] * 1e3;
    double rays = double(result.stats.primaryRays + result.stats.secondaryRays);
    row.megaRays = row.milliseconds > 0 ? rays / (row.milliseconds * 1e-3) * 1e-6 : 0.0;
    Image toned;  // as a PNG of the render shows it: exposure and tone curve
    const Image& shown = forOutput(result.image, c.scene.settings.tone,
                                   OutputKind::Display, toned, threads);
    row.image = c.halftone.method == HalftoneMethod::Off
                    ? encodeSrgb(shown)
                    : halftoneEncoded(shown, c.halftone, 8, threads);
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
    // What the scene was read through, and its renders read its images through: the
    // disk for one process; under MPI, rank 0's copies, the bytes every rank was sent.
    SceneFiles files;

    int jobs() const { return int(configurations.size()); }
    Row run(int job, const SweepCommand& command) const {
        return measure(configurations[size_t(job)], labels[size_t(job)],
                       job == 0 ? 1 : command.runs, command.threads, files);
    }
};

SweepPlan planSweep(const SweepCommand& command, SceneFiles files,
                    bool printSceneWarnings) {
    SweepPlan plan;
    plan.files = std::move(files);
    Scene scene = parseSceneFile(command.scenePath, plan.files);
    if (printSceneWarnings) printWarnings(scene);
    command.overrides.applyTo(scene);  // the sweep's own flags, as render's
    std::vector<Setting> referenceSettings;
    for (const std::string& item : split(command.reference, ',')) {
        if (!referenceSettings.empty() && item.find('=') == std::string::npos)
            referenceSettings.back().second += "," + item;  // a vector's next number
        else
            referenceSettings.push_back(parseSetting(item));
    }
    Configuration reference =
        configure(scene, referenceSettings, label(referenceSettings));
    plan.configurations.push_back(std::move(reference));
    plan.labels.push_back(label(referenceSettings));
    for (const auto& settings : combinations(command.vary)) {  // all checked first
        plan.configurations.push_back(configure(scene, settings, label(settings)));
        plan.labels.push_back(label(settings));
    }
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
            "KEY=V1,V2,... (repeatable); keys: every setting flag's name without "
            "its dashes (" +
                settingNames() +
                "; the values as the flags take them), and halftone (off, dots, "
                "bayer, floyd-steinberg, blue-noise: the render halftoned as an "
                "8-bit PNG's codes), levels (2..65536), halftone-cell (2..32), "
                "halftone-angle (degrees), halftone-matrix (2, 4, 8, 16), "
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
    addSettingOptions(sweep, command.overrides);
    addThreadsOption(sweep, command.threads);
    return sweep;
}

int runSweep(const SweepCommand& command, ClusterSession* cluster, double mpiTimeout) {
    std::optional<Link> link;
    if (cluster) link.emplace(cluster->link(mpiTimeout));
    SweepPlan plan;
    std::string shared;
    if (!link || link->rank() == 0) {
        try {
            checkOutputFolder(command.outputDir);
            plan = planSweep(command, link ? SceneFiles::keepingCopies() : SceneFiles(),
                             true);
            // Under MPI the images are opened here first, as render's shareScene does,
            // so that one no rank can read is reported once, before any render.
            if (link) {
                const Scene& scene = plan.configurations.front().scene;
                openTextures(scene, plan.files, textureOptions(scene.settings));
            }
            std::filesystem::create_directories(command.outputDir);
        } catch (...) {
            if (link) shareBytes(*link, std::nullopt);  // the other ranks stop
            throw;
        }
        if (link) shareBytes(*link, SceneFiles::pack(plan.files.copies()));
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
