// `illum render --frames SPEC... -o PATTERN`, `illum render SCENE --camera-path
// PATH.json -o PATTERN` and `illum render MODEL --turntable N -o PATTERN` (with its
// contact sheet): one image per frame, each the same bytes as `illum render` of
// that frame's scene alone. The one process, or rank 0 under mpirun, reads and checks
// every frame's scene through one SceneFiles before any frame renders; under mpirun it
// shares the files' bytes, the ranks render whole frames dealt one at a time and send
// each image back, and rank 0 writes it.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "apps/illum/commands.h"
#include "engine/cluster/bytes.h"
#include "engine/cluster/jobs.h"
#include "engine/cluster/test_fault.h"
#include "engine/core/error.h"
#include "engine/image/image_io.h"
#include "engine/image/tone_map.h"
#include "engine/raster/render_raster.h"
#include "engine/raycast/render_raycast.h"
#include "engine/scene/camera_path.h"
#include "engine/scene/quick_look.h"
#include "engine/scene/scene_file.h"
#include "tools/compose.h"

namespace illum {
namespace {

// A file name with at most one frame number in it, printf's way: %d, or %0Nd for at
// least N digits (N in 1..9), zero-padded; %% is a literal %.
class NumberPattern {
  public:
    // Nothing, `problem` saying why, if a % starts anything else or there are two
    // numbers.
    static std::optional<NumberPattern> parse(const std::string& text,
                                              std::string& problem) {
        NumberPattern pattern;
        std::string* part = &pattern.before_;
        for (size_t i = 0; i < text.size(); ++i) {
            if (text[i] != '%') {
                *part += text[i];
                continue;
            }
            std::string_view rest = std::string_view(text).substr(i + 1);
            if (rest.starts_with('%')) {
                *part += '%';
                i += 1;
                continue;
            }
            int width = 0;
            if (rest.size() >= 3 && rest[0] == '0' && rest[1] >= '1' && rest[1] <= '9' &&
                rest[2] == 'd') {
                width = rest[1] - '0';
            } else if (!rest.starts_with('d')) {
                problem = "a % must start %d, %0Nd (N in 1..9) or %% (a literal %)";
                return std::nullopt;
            }
            if (pattern.numbered_) {
                problem = "more than one frame number (%d)";
                return std::nullopt;
            }
            pattern.numbered_ = true;
            pattern.width_ = width;
            part = &pattern.after_;
            i += width > 0 ? 3 : 1;
        }
        return pattern;
    }

    bool numbered() const { return numbered_; }

    std::string format(int number) const {
        if (!numbered_) return before_;
        char digits[32];
        std::snprintf(digits, sizeof digits, "%0*d", width_, number);
        return before_ + digits + after_;
    }

  private:
    std::string before_, after_;
    int width_ = 0;  // 0: %d
    bool numbered_ = false;
};

// "FIRST..LAST", each of 1 to 9 digits; nothing if `text` has not that form.
std::optional<std::pair<int, int>> parseRange(std::string_view text) {
    size_t dots = text.find("..");
    if (dots == std::string_view::npos) return std::nullopt;
    auto number = [](std::string_view digits) -> std::optional<int> {
        if (digits.empty() || digits.size() > 9) return std::nullopt;
        int value = 0;
        for (char c : digits) {
            if (c < '0' || c > '9') return std::nullopt;
            value = value * 10 + (c - '0');
        }
        return value;
    };
    std::optional<int> first = number(text.substr(0, dots)),
                       last = number(text.substr(dots + 2));
    if (!first || !last) return std::nullopt;
    return std::pair(*first, *last);
}

struct Frame {
    int number = 0;         // for the output pattern
    std::string scenePath;  // its scene file; with --camera-path, the one scene
    std::string outputPath;
};

// Every frame of the run, in order. With a camera path or a turntable, the frames are
// of one scene.
struct FramePlan {
    std::vector<Frame> frames;
    std::optional<CameraPath> cameraPath;
    std::optional<int> turntable;  // its frame count
    std::string contactSheetPath;  // with a turntable
};

// A turntable frame's turn from the first: 360 / N degrees a frame.
double turntableDegrees(const FramePlan& plan, const Frame& frame) {
    return 360.0 * double(frame.number - 1) / double(*plan.turntable);
}

void addFrame(std::vector<Frame>& frames, int number, std::string scenePath) {
    if (frames.size() == size_t(kMaxFrames)) {
        throw Error("--frames: more than " + std::to_string(kMaxFrames) + " frames");
    }
    frames.push_back({number, std::move(scenePath), ""});
}

// A scene file (frame number: its place among all the frames), or a pattern with its
// range, shots/f%04d.json:1..48 (frame numbers: the range's).
void addFrames(const std::string& spec, std::vector<Frame>& frames) {
    std::string problem;
    size_t colon = spec.rfind(':');
    std::optional<std::pair<int, int>> range;
    if (colon != std::string::npos) range = parseRange(spec.substr(colon + 1));
    if (!range) {
        std::optional<NumberPattern> pattern = NumberPattern::parse(spec, problem);
        if (pattern && pattern->numbered()) {
            throw Error("--frames: '" + spec +
                        "' has a frame number (%d) but no range; write it as '" + spec +
                        ":FIRST..LAST'");
        }
        addFrame(frames, int(frames.size()) + 1, spec);
        return;
    }
    std::optional<NumberPattern> pattern =
        NumberPattern::parse(spec.substr(0, colon), problem);
    if (!pattern) throw Error("--frames: '" + spec + "': " + problem);
    if (!pattern->numbered()) {
        throw Error(
            "--frames: '" + spec +
            "': a range needs a %d or %0Nd in the file name for the frame number");
    }
    if (range->first > range->second) {
        throw Error("--frames: '" + spec + "': expected FIRST..LAST with FIRST <= LAST");
    }
    for (int number = range->first; number <= range->second; ++number)
        addFrame(frames, number, pattern->format(number));
}

// Each frame's output, from -o's pattern; no two frames may write one file.
void assignOutputs(std::vector<Frame>& frames, const std::string& output) {
    std::string problem;
    std::optional<NumberPattern> pattern = NumberPattern::parse(output, problem);
    if (!pattern) throw Error("-o: '" + output + "': " + problem);
    if (!pattern->numbered() && frames.size() > 1) {
        throw Error("-o: '" + output + "' needs a %d or %0Nd for the frame number: " +
                    std::to_string(frames.size()) + " frames would all write it");
    }
    std::map<std::string, size_t> writers;  // output, as a path, -> its first frame
    for (size_t i = 0; i < frames.size(); ++i) {
        frames[i].outputPath = pattern->format(frames[i].number);
        std::string path =
            std::filesystem::path(frames[i].outputPath).lexically_normal().string();
        auto [first, added] = writers.emplace(path, i);
        if (!added) {
            throw Error("-o: frames " + std::to_string(first->second + 1) + " and " +
                        std::to_string(i + 1) + " (of " + std::to_string(frames.size()) +
                        ") would both write " + frames[i].outputPath);
        }
    }
}

std::string readText(const std::string& path, const SceneFiles& files, const char* what) {
    std::string problem = files.problem(path);
    std::optional<FileBytes> bytes;
    if (problem.empty()) bytes = files.read(path, problem);
    if (!bytes)
        throw SceneError(path, "",
                         std::string("cannot read the ") + what + ": " + problem);
    return bytes->bytes();
}

// The frames from the command line, and the camera path file read through `files`; no
// scene is read yet. Every rank plans the same from the same files.
FramePlan planFrames(const SceneCommand& command, const SceneFiles& files) {
    FramePlan plan;
    if (!command.cameraPath.empty()) {
        plan.cameraPath = parseCameraPath(
            readText(command.cameraPath, files, "camera path file"), command.cameraPath);
        for (int number = 1; number <= plan.cameraPath->frames; ++number)
            plan.frames.push_back({number, command.scenePath, ""});
    } else if (command.turntable) {
        plan.turntable = *command.turntable;
        for (int number = 1; number <= *plan.turntable; ++number)
            plan.frames.push_back({number, command.scenePath, ""});
    } else {
        for (const std::string& spec : command.frames) addFrames(spec, plan.frames);
    }
    assignOutputs(plan.frames, command.outputPath);
    if (plan.turntable) {
        plan.contactSheetPath =
            !command.contactSheetPath.empty()
                ? command.contactSheetPath
                : (std::filesystem::path(plan.frames[0].outputPath).parent_path() /
                   "contact-sheet.png")
                      .string();
        auto normal = [](const std::string& path) {
            return std::filesystem::path(path).lexically_normal();
        };
        for (const Frame& frame : plan.frames) {
            if (normal(frame.outputPath) == normal(plan.contactSheetPath)) {
                throw Error("--contact-sheet: " + plan.contactSheetPath + " is frame " +
                            std::to_string(frame.number) +
                            "'s output too; name another with --contact-sheet");
            }
        }
    }
    return plan;
}

// Frame `index`'s scene with the command line's overrides: its scene file, or the
// camera path's scene file with the frame's camera in place of its own.
Scene loadFrame(const FramePlan& plan, size_t index, const SceneCommand& command,
                const SceneFiles& files) {
    const Frame& frame = plan.frames[index];
    Scene scene;
    if (plan.turntable) {
        scene = readScene(frame.scenePath, command, files, turntableDegrees(plan, frame));
    } else if (!plan.cameraPath) {
        scene = readScene(frame.scenePath, command, files);
    } else {
        std::string text = readText(frame.scenePath, files, "scene file");
        try {
            CameraPose pose = cameraPose(*plan.cameraPath, frame.number,
                                         sceneCamera(text, frame.scenePath));
            scene = parseSceneText(sceneTextWithCamera(text, frame.scenePath, pose),
                                   frame.scenePath, files);
        } catch (const SceneError& e) {
            throw Error(command.cameraPath + ": frame " + std::to_string(frame.number) +
                        ": " + e.what());
        }
    }
    applyOverrides(command, scene);
    return scene;
}

// The folders the frames (and a turntable's contact sheet) are written into, as the
// pattern names them: out/ for out/f%03d.png; none for files in the working folder.
std::set<std::string> outputFolders(const FramePlan& plan) {
    std::set<std::string> folders;
    auto add = [&](const std::string& path) {
        std::string folder = std::filesystem::path(path).parent_path().string();
        if (!folder.empty()) folders.insert(folder);
    };
    for (const Frame& frame : plan.frames) add(frame.outputPath);
    if (plan.turntable) add(plan.contactSheetPath);
    return folders;
}

void createOutputFolder(const std::string& folder) {
    std::error_code error;
    std::filesystem::create_directories(folder, error);
    if (error) throw Error(folder + ": cannot create the folder: " + error.message());
}

// Everything a run needs, checked before any frame renders, as `illum render` checks one
// scene: the frames, every output, and every frame's scene, whose warnings are printed
// once each. Every file is read through `files`.
FramePlan checkFrames(const SceneCommand& command, const SceneFiles& files) {
    FramePlan plan = planFrames(command, files);
    std::set<std::string> folders = outputFolders(plan);
    for (const std::string& folder : folders) checkOutputFolder(folder);
    if (plan.cameraPath) {  // the scene as written first, reported as its render would
        Scene scene = parseSceneFile(command.scenePath, files);
        applyOverrides(command, scene);
    }
    std::set<std::string> printed;
    // A turntable's frames differ only in the camera, framed alike from the same bounds:
    // the first stands for all.
    size_t checked = plan.turntable ? 1 : plan.frames.size();
    for (size_t i = 0; i < checked; ++i) {
        Scene scene = loadFrame(plan, i, command, files);
        std::vector<std::string> warnings = scene.warnings;
        if (scene.settings.renderer == Renderer::Raster) {
            try {
                checkRasterScene(scene);
            } catch (const Error& e) {
                throw Error(plan.frames[i].scenePath + ": " + e.what());
            }
            for (std::string& warning : rasterWarnings(scene))
                warnings.push_back(std::move(warning));
        }
        for (const std::string& warning : warnings) {
            if (printed.insert(warning).second)
                std::cerr << "illum: warning: " << warning << "\n";
        }
    }
    for (const std::string& folder : folders) createOutputFolder(folder);
    for (const Frame& frame : plan.frames)
        checkOutputPath(frame.outputPath, command.bitDepth);
    if (plan.turntable) checkOutputPath(plan.contactSheetPath, 0);
    return plan;
}

// A rendered frame, on its way to its file.
struct FrameImage {
    Image image;
    ImageMetadata metadata;  // as `illum render` of its scene writes
    ToneSettings tone;       // its scene's exposure (resolved) and tone curve
    double seconds = 0.0;    // on its rank: reading its scene, the BVH and the render
    uint64_t nonFinitePixels = 0;
    int rank = 0;
};

FrameImage renderFrame(const FramePlan& plan, size_t index, const SceneCommand& command,
                       const SceneFiles& files) {
    auto start = std::chrono::steady_clock::now();
    Scene scene = loadFrame(plan, index, command, files);
    RenderOptions options;
    options.threads = command.threads;
    RenderResult result =
        renderScene(scene, options, files);  // textures from `files` too
    chooseExposure(scene, result.image, plan.frames[index].outputPath, command.quiet);
    FrameImage frame;
    frame.tone = scene.settings.tone;
    int bitDepth = bitsPerChannelFor(plan.frames[index].outputPath, command.bitDepth);
    frame.metadata = imageMetadata(
        scene, settingsSummary(scene, bitDepth, halftoneSettings(command.halftone)));
    frame.image = std::move(result.image);
    frame.nonFinitePixels = result.stats.nonFinitePixels;
    frame.seconds = secondsSince(start);
    return frame;
}

// A frame as bytes, from the rank that rendered it to rank 0: its float pixels whole.
std::string frameBytes(const FrameImage& frame) {
    ByteWriter writer;
    writer.put(int32_t(frame.rank));
    writer.put(frame.seconds);
    writer.put(frame.nonFinitePixels);
    writer.put(uint64_t(frame.metadata.size()));
    for (const auto& [key, value] : frame.metadata) {
        writer.putString(key);
        writer.putString(value);
    }
    writer.put(frame.tone.exposure);
    writer.put(int32_t(frame.tone.curve));
    writer.put(frame.tone.whitePoint);
    writer.put(int32_t(frame.image.width()));
    writer.put(int32_t(frame.image.height()));
    writer.append(frame.image.pixels().data(),
                  sizeof(Color) * frame.image.pixels().size());
    return writer.take();
}

FrameImage frameFromBytes(std::string_view bytes) {
    ByteReader reader(bytes);
    FrameImage frame;
    frame.rank = reader.get<int32_t>();
    frame.seconds = reader.get<double>();
    frame.nonFinitePixels = reader.get<uint64_t>();
    for (uint64_t i = 0, count = reader.get<uint64_t>(); i < count; ++i) {
        std::string key = reader.getString();
        frame.metadata.emplace_back(std::move(key), reader.getString());
    }
    frame.tone.exposure = reader.get<float>();
    frame.tone.curve = ToneCurve(reader.get<int32_t>());
    frame.tone.whitePoint = reader.get<float>();
    int width = reader.get<int32_t>(), height = reader.get<int32_t>();
    if (width <= 0 || height <= 0) throw ClusterError("a frame with no image");
    frame.image = Image(width, height);
    size_t size = sizeof(Color) * size_t(width) * size_t(height);
    std::memcpy(&frame.image.at(0, 0), reader.take(size), size);
    if (reader.remaining() != 0)
        throw ClusterError("a frame's bytes do not fit its image");
    return frame;
}

void writeFrame(const Frame& frame, const FrameImage& image,
                const SceneCommand& command) {
    writeImage(frame.outputPath, image.image,
               outputWriteOptions(command, image.metadata, image.tone));
}

// "illum: frame 3/48 -> out/f0003.png, 41.2 ms" (", rank 1" under mpirun).
void reportFrame(const FramePlan& plan, size_t index, const FrameImage& image,
                 const SceneCommand& command, bool ranks) {
    const Frame& frame = plan.frames[index];
    if (!command.quiet) {
        std::string rank = ranks ? ", rank " + std::to_string(image.rank) : "";
        std::fprintf(stderr, "illum: frame %zu/%zu -> %s, %.1f ms%s\n", index + 1,
                     plan.frames.size(), frame.outputPath.c_str(), image.seconds * 1e3,
                     rank.c_str());
    }
    if (image.nonFinitePixels > 0) {
        std::fprintf(stderr,
                     "illum: warning: frame %zu (%s): %llu non-finite pixels were set "
                     "to 0\n",
                     index + 1, frame.outputPath.c_str(),
                     static_cast<unsigned long long>(image.nonFinitePixels));
    }
}

// A turntable's frames, shrunk, for its contact sheet.
class ContactSheet {
  public:
    explicit ContactSheet(const FramePlan& plan) : plan_(plan) {
        if (plan.turntable) panels_.resize(plan.frames.size());
    }

    void add(size_t index, const FrameImage& frame) {
        if (!plan_.turntable) return;
        // Frame 1's, whichever rank's frame arrives first: the frames' summaries
        // differ by their camera (eye=, lookAt=).
        if (index == 0) metadata_ = frame.metadata;
        char label[64];
        std::snprintf(label, sizeof label, "%d: %g deg", plan_.frames[index].number,
                      turntableDegrees(plan_, plan_.frames[index]));
        int width = std::min(kThumbnailWidth, frame.image.width());
        Image toned;  // as the frame's own file shows it
        const Image& shown =
            forOutput(frame.image, frame.tone, OutputKind::Display, toned);
        panels_[index] = {thumbnail(shown, width), label};
    }

    // The panels in frame order, ceil(sqrt(N)) to a row; "illum: contact sheet -> ...".
    void write(const SceneCommand& command) const {
        if (!plan_.turntable) return;
        int columns = 1;
        while (columns * columns < int(panels_.size())) ++columns;
        WriteOptions options;
        options.metadata = metadata_;
        writeImage(plan_.contactSheetPath, composeGrid(panels_, columns, 8, nullptr, 12),
                   options);
        if (!command.quiet)
            std::fprintf(stderr, "illum: contact sheet -> %s\n",
                         plan_.contactSheetPath.c_str());
    }

  private:
    static constexpr int kThumbnailWidth = 160;
    const FramePlan& plan_;
    std::vector<LabelledPanel> panels_;
    ImageMetadata metadata_;
};

// "illum: 48 frames in 2.31 s (reading and checking the scenes 0.12 s)", then under
// mpirun "; 2 ranks: 25/23 frames".
void reportRun(const FramePlan& plan, double seconds, double checkSeconds,
               const std::vector<int>& framesPerRank, const SceneCommand& command) {
    if (command.quiet) return;
    std::string line = std::to_string(plan.frames.size()) +
                       (plan.frames.size() == 1 ? " frame" : " frames");
    char times[128];
    std::snprintf(times, sizeof times,
                  " in %.2f s (reading and checking the scenes %.2f s)", seconds,
                  checkSeconds);
    line += times;
    if (framesPerRank.size() > 1) {
        line += "; " + std::to_string(framesPerRank.size()) + " ranks: ";
        for (size_t rank = 0; rank < framesPerRank.size(); ++rank) {
            if (rank > 0) line += '/';
            line += std::to_string(framesPerRank[rank]);
        }
        line += " frames";
    }
    std::fprintf(stderr, "illum: %s\n", line.c_str());
}

}  // namespace

int runFrames(const SceneCommand& command, ClusterSession* cluster, double mpiTimeout) {
    auto start = std::chrono::steady_clock::now();
    std::optional<Link> link;
    if (cluster) link.emplace(cluster->link(mpiTimeout));
    // One SceneFiles for every frame: a file several frames use is read once, and every
    // read of it sees the same bytes; under mpirun these are the bytes shared.
    SceneFiles files = SceneFiles::keepingCopies();
    FramePlan plan;
    double checkSeconds = 0.0;
    if (!link || link->rank() == 0) {
        try {
            plan = checkFrames(command, files);
        } catch (...) {
            if (link) shareBytes(*link, std::nullopt);  // the other ranks stop
            throw;
        }
        checkSeconds = secondsSince(start);
        if (link) shareBytes(*link, SceneFiles::pack(files.copies()));
    }
    ContactSheet sheet(plan);
    if (!link) {
        for (size_t i = 0; i < plan.frames.size(); ++i) {
            FrameImage image = renderFrame(plan, i, command, files);
            writeFrame(plan.frames[i], image, command);
            reportFrame(plan, i, image, command, false);
            sheet.add(i, image);
        }
        sheet.write(command);
        reportRun(plan, secondsSince(start), checkSeconds, {}, command);
        return 0;
    }
    std::optional<std::string> writeError;  // rank 0: the first frame it could not write
    JobRun run;
    try {
        std::string shared;
        if (link->rank() != 0) shared = shareBytes(*link, std::nullopt);
        auto work = [&](JobQueue& queue) {
            std::optional<SceneFiles> given;  // the other ranks read rank 0's bytes
            FramePlan ownPlan;
            const FramePlan* rankPlan = &plan;
            const SceneFiles* rankFiles = &files;
            if (link->rank() != 0) {
                if (TestFault::fromEnvironment().is("unreadable-scene", link->rank()))
                    throw Error(
                        "cannot read the frames' scenes (simulated by "
                        "ILLUM_TEST_FAULT)");
                given.emplace(SceneFiles::unpack(shared));
                std::string().swap(shared);
                ownPlan = planFrames(command, *given);
                rankPlan = &ownPlan;
                rankFiles = &*given;
            }
            for (int job = queue.next(); job >= 0; job = queue.next()) {
                FrameImage image =
                    renderFrame(*rankPlan, size_t(job), command, *rankFiles);
                image.rank = link->rank();
                queue.finish(job, frameBytes(image));
            }
            return std::string();
        };
        // Rank 0 writes each frame as it comes in. After a frame it cannot write it
        // writes no more, and reports the first such error once every frame is in
        // (collect must not throw: the run would end with the ranks still at work).
        auto collect = [&](int job, std::string_view bytes) {
            if (writeError) return;
            try {
                FrameImage image = frameFromBytes(bytes);
                writeFrame(plan.frames[size_t(job)], image, command);
                reportFrame(plan, size_t(job), image, command, true);
                sheet.add(size_t(job), image);
            } catch (const std::exception& e) {
                writeError = e.what();
            }
        };
        // One frame in hand: a rank renders one frame at a time, as long as it takes.
        run = runJobs(*link, JobPlan{int(plan.frames.size()), 1, 1, 0.0, "frames"}, work,
                      collect);
    } catch (const RunStopped&) {
        return 1;  // rank 0 says why
    } catch (const LostRank& e) {
        std::cerr << "illum: error: rank " << link->rank() << ": " << e.what() << "\n";
        cluster->transport().abort(1);
    }
    if (link->rank() != 0) return 0;
    if (writeError) throw Error(*writeError);
    sheet.write(command);
    reportRun(plan, secondsSince(start), checkSeconds, run.jobsPerRank, command);
    return 0;
}

}  // namespace illum
