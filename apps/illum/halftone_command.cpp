// `illum halftone IN OUT --halftone METHOD ...`: any image halftoned as `illum render
// --halftone` writes a render; and the halftone options both commands take.

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>

#include "apps/illum/commands.h"
#include "engine/core/error.h"
#include "engine/image/halftone.h"
#include "engine/image/image_io.h"
#include "engine/image/srgb.h"
#include "engine/scene/settings.h"

namespace illum {

void addHalftoneOptions(CLI::App* command, HalftoneOptions& values) {
    command->add_option(
        "--halftone", values.method,
        "Halftone the image as it is written, on its sRGB-encoded codes: dots (an "
        "amplitude-modulated dot screen), bayer (ordered dithering), floyd-steinberg "
        "(error diffusion) or blue-noise (a void-and-cluster mask); off (default) "
        "changes nothing (docs/scene-format.md, Halftone)");
    command->add_option("--levels", values.levels,
                        "With --halftone: tones per channel, 2 (default: black and "
                        "white) to 65536; as many as the file's codes (256 in 8 bits) "
                        "leaves the image as it is");
    command->add_option("--halftone-cell", values.cell,
                        "With --halftone dots: the screen's cell side in pixels, 2 to 32 "
                        "(default 6)");
    command->add_option("--halftone-angle", values.angle,
                        "With --halftone dots: the screen angle in degrees (default 45); "
                        "R, G and B are screened at it -30, +30 and -45 (15, 75 and 0), "
                        "grey at it");
    command->add_option(
        "--halftone-matrix", values.matrix,
        "With --halftone bayer: the matrix side, 2, 4, 8 (default) or 16");
    command->add_flag("--halftone-grey", values.grey,
                      "With --halftone: one tone per pixel from its luma, in all three "
                      "channels (default: each channel on its own)");
}

HalftoneSettings halftoneSettings(const HalftoneOptions& options) {
    HalftoneSettings settings;
    if (!options.method.empty()) {
        std::optional<HalftoneMethod> method = parseName<HalftoneMethod>(options.method);
        if (!method) {
            throw Error("--halftone: unknown method '" + options.method + "'; expected " +
                        nameList<HalftoneMethod>());
        }
        settings.method = *method;
    }
    bool on = settings.method != HalftoneMethod::Off;
    struct Given {
        const char* flag;
        const std::optional<std::string>& text;
        HalftoneField field;
        std::optional<HalftoneMethod> only;  // the method it belongs to, if one
    };
    for (const Given& given :
         {Given{"--levels", options.levels, HalftoneField::Levels, std::nullopt},
          Given{"--halftone-cell", options.cell, HalftoneField::Cell,
                HalftoneMethod::Dots},
          Given{"--halftone-angle", options.angle, HalftoneField::Angle,
                HalftoneMethod::Dots},
          Given{"--halftone-matrix", options.matrix, HalftoneField::Matrix,
                HalftoneMethod::Bayer}}) {
        if (!given.text) continue;
        if (!on) throw Error(std::string(given.flag) + ": needs --halftone METHOD");
        if (given.only && settings.method != *given.only) {
            throw Error(std::string(given.flag) + ": only with --halftone " +
                        std::string(name(*given.only)) + ", not " + options.method);
        }
        if (std::optional<std::string> problem =
                setHalftoneField(settings, given.field, *given.text))
            throw Error(std::string(given.flag) + ": " + *problem);
    }
    if (options.grey && !on) throw Error("--halftone-grey: needs --halftone METHOD");
    settings.grey = options.grey;
    return settings;
}

CLI::App* addHalftoneCommand(CLI::App& app, HalftoneCommand& command) {
    CLI::App* halftone = app.add_subcommand(
        "halftone",
        "Halftone or dither an image file (.png .tif .tiff .jpg .exr) as `illum render "
        "--halftone` writes a render: on its sRGB-encoded values, EXRs decoded from "
        "linear first and their tones written back linear (docs/scene-format.md, "
        "Halftone).");
    halftone->add_option("input", command.inputPath, "Image to read")->required();
    halftone->add_option("output", command.outputPath, "Image to write")->required();
    addHalftoneOptions(halftone, command.halftone);
    halftone->get_option("--halftone")->required();
    addBitDepthOption(halftone, command.bitDepth);
    halftone
        ->add_option(
            "--threads", command.threads,
            "Worker threads; 0 uses every core. The image is the same for any count")
        ->check(CLI::Range(0, 1024));
    halftone->add_flag("-q,--quiet", command.quiet, "Do not print the summary line");
    return halftone;
}

namespace {

bool isExr(const std::string& path) {
    std::string extension = std::filesystem::path(path).extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(), ::tolower);
    return extension == ".exr";
}

// The input's illum:* metadata (TIFF and JPEG keep theirs as "k=v; k=v" in
// ImageDescription), the halftone added to illum:settings, and the input's path.
ImageMetadata carriedMetadata(const std::string& input,
                              const HalftoneSettings& settings) {
    ImageMetadata read = readImageMetadata(input), kept;
    for (const auto& [key, value] : read) {
        if (key != "ImageDescription") {
            kept.emplace_back(key, value);
            continue;
        }
        for (size_t start = 0; start < value.size();) {
            size_t end = std::min(value.find("; ", start), value.size());
            std::string pair = value.substr(start, end - start);
            size_t equals = pair.find('=');
            if (equals != std::string::npos)
                kept.emplace_back(pair.substr(0, equals), pair.substr(equals + 1));
            start = end + 2;
        }
    }
    ImageMetadata metadata;
    bool settingsSeen = false;
    for (auto& [key, value] : kept) {
        if (key.rfind("illum:", 0) != 0 || key == "illum:halftoneSource") continue;
        if (key == "illum:settings") {
            value += " " + halftoneSummary(settings);
            settingsSeen = true;
        }
        metadata.emplace_back(key, value);
    }
    if (!settingsSeen) metadata.emplace_back("illum:settings", halftoneSummary(settings));
    metadata.emplace_back("illum:halftoneSource", input);
    return metadata;
}

}  // namespace

int runHalftone(const HalftoneCommand& command) {
    HalftoneSettings settings = halftoneSettings(command.halftone);
    checkOutputPath(command.outputPath, command.bitDepth);
    auto start = std::chrono::steady_clock::now();
    Image image = readImage(command.inputPath);
    // Integer formats hold sRGB-encoded values: decoded, so that writing encodes them
    // back to the same codes.
    if (!isExr(command.inputPath)) image = decodeSrgb(image);
    WriteOptions options;
    options.bitsPerChannel = command.bitDepth;
    options.threads = command.threads;
    options.halftone = settings;
    options.metadata = settings.method == HalftoneMethod::Off
                           ? readImageMetadata(command.inputPath)
                           : carriedMetadata(command.inputPath, settings);
    writeImage(command.outputPath, image, options);
    if (!command.quiet) {
        std::string summary = halftoneSummary(settings);
        std::fprintf(stderr, "illum: %dx%d, %s, %.3f s: %s -> %s\n", image.width(),
                     image.height(), summary.empty() ? "halftone=off" : summary.c_str(),
                     secondsSince(start), command.inputPath.c_str(),
                     command.outputPath.c_str());
    }
    return 0;
}

}  // namespace illum
