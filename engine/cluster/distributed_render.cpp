#include "engine/cluster/distributed_render.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <thread>

#include "engine/cluster/jobs.h"
#include "engine/cluster/test_fault.h"
#include "engine/raycast/render_raycast.h"

namespace illum {

namespace {

// A tile's pixels, row by row: colours, then path counters and ids with depth when the
// render keeps them.
template <typename T>
void copyRows(const Tile& tile, int width, const std::vector<T>& from, ByteWriter& to) {
    for (int y = tile.y0; y < tile.y1; ++y)
        to.append(&from[size_t(y) * size_t(width) + size_t(tile.x0)],
                  size_t(tile.x1 - tile.x0) * sizeof(T));
}

template <typename T>
void pasteRows(const Tile& tile, int width, ByteReader& from, T* to) {
    size_t rowBytes = size_t(tile.x1 - tile.x0) * sizeof(T);
    for (int y = tile.y0; y < tile.y1; ++y)
        std::memcpy(&to[size_t(y) * size_t(width) + size_t(tile.x0)], from.take(rowBytes),
                    rowBytes);
}

std::string packTile(const Tile& tile, const RenderResult& result) {
    ByteWriter writer;
    int width = result.image.width();
    for (int y = tile.y0; y < tile.y1; ++y)
        writer.append(&result.image.at(tile.x0, y),
                      size_t(tile.x1 - tile.x0) * sizeof(Color));
    if (!result.diagnostics.empty()) copyRows(tile, width, result.diagnostics, writer);
    if (!result.primitiveIds.empty()) {
        copyRows(tile, width, result.primitiveIds, writer);
        copyRows(tile, width, result.depth, writer);
    }
    return writer.take();
}

void unpackTile(const Tile& tile, std::string_view bytes, RenderResult& result) {
    ByteReader reader(bytes);
    int width = result.image.width();
    size_t rowBytes = size_t(tile.x1 - tile.x0) * sizeof(Color);
    for (int y = tile.y0; y < tile.y1; ++y)
        std::memcpy(&result.image.at(tile.x0, y), reader.take(rowBytes), rowBytes);
    if (!result.diagnostics.empty())
        pasteRows(tile, width, reader, result.diagnostics.data());
    if (!result.primitiveIds.empty()) {
        pasteRows(tile, width, reader, result.primitiveIds.data());
        pasteRows(tile, width, reader, result.depth.data());
    }
    if (reader.remaining() != 0)
        throw ClusterError("a tile's bytes do not fit the image");
}

// Rank 0's own tile, from its render into the gathered image: row by row, no bytes.
template <typename T>
void copyTileRows(const Tile& tile, int width, const T* from, T* to) {
    for (int y = tile.y0; y < tile.y1; ++y) {
        size_t start = size_t(y) * size_t(width) + size_t(tile.x0);
        std::copy(from + start, from + start + size_t(tile.x1 - tile.x0), to + start);
    }
}

void copyTile(const Tile& tile, const RenderResult& from, RenderResult& to) {
    int width = from.image.width();
    copyTileRows(tile, width, &from.image.at(0, 0), &to.image.at(0, 0));
    if (!to.diagnostics.empty())
        copyTileRows(tile, width, from.diagnostics.data(), to.diagnostics.data());
    if (!to.primitiveIds.empty()) {
        copyTileRows(tile, width, from.primitiveIds.data(), to.primitiveIds.data());
        copyTileRows(tile, width, from.depth.data(), to.depth.data());
    }
}

// A rank's tiles, as its JobQueue deals them. Other ranks hand in each tile's pixels;
// rank 0 copies its own into the gathered image at once.
class DealtTiles : public TileSource {
  public:
    DealtTiles(JobQueue& queue, RenderResult* gathered, const TestFault& fault, int rank)
        : queue_(queue), gathered_(gathered), fault_(fault), rank_(rank) {}

    int next() override { return queue_.next(); }

    void finished(const Tile& tile, const RenderResult& result) override {
        if (gathered_) {
            copyTile(tile, result, *gathered_);
            queue_.finish(tile.index, {});
        } else {
            queue_.finish(tile.index, packTile(tile, result));
        }
        if (fault_.is("kill", rank_)) std::raise(SIGKILL);
        if (fault_.is("stall", rank_) && stalled_.exchange(true) == false) {
            for (;;) std::this_thread::sleep_for(std::chrono::hours(1));  // a hung render
        }
    }

  private:
    JobQueue& queue_;
    RenderResult* gathered_;
    const TestFault& fault_;
    int rank_;
    std::atomic<bool> stalled_{false};
};

// What each rank tells rank 0 at the end: its counters and times.
std::string reportBytes(const RenderStats& stats, double shareSeconds) {
    ByteWriter writer;
    writer.put(stats);
    writer.put(shareSeconds);
    return writer.take();
}

std::string percent(int part, int whole) {
    char text[16];
    std::snprintf(text, sizeof text, "%d%%",
                  whole > 0 ? int(std::lround(100.0 * part / whole)) : 0);
    return text;
}

}  // namespace

RenderResult renderDistributed(Link& link, const std::function<const Scene&()>& scene,
                               const RenderOptions& options, double shareSeconds,
                               DistributedStats* stats) {
    TestFault fault = TestFault::fromEnvironment();
    RenderResult gathered;
    int width = 0, height = 0;
    if (link.rank() == 0) {
        width = scene().camera.width;
        height = scene().camera.height;
        size_t pixels = size_t(width) * size_t(height);
        gathered.image = Image(width, height);
        if (options.diagnostics) gathered.diagnostics.assign(pixels, {});
        if (options.ids) {
            gathered.primitiveIds.assign(pixels, kNoPrimitive);
            gathered.depth.assign(pixels, 0.0f);
        }
    }
    auto work = [&](JobQueue& queue) {
        if (fault.is("no-bvh", link.rank()))
            throw Error("cannot build its BVH (simulated by ILLUM_TEST_FAULT)");
        DealtTiles tiles(queue, link.rank() == 0 ? &gathered : nullptr, fault,
                         link.rank());
        const Scene& rankScene =
            scene();  // first: a rank's loader may set options.textures
        RenderOptions rankOptions = options;
        rankOptions.tiles = &tiles;
        rankOptions.progress = nullptr;
        RenderResult own = renderRaycast(rankScene, rankOptions);
        return reportBytes(own.stats, shareSeconds);
    };
    int tiles = tileCount(width, height, kTileSize);
    int threads =
        options.threads > 0 ? options.threads : int(std::thread::hardware_concurrency());
    // Tiles take milliseconds: one that takes the whole timeout means a hung render.
    JobPlan plan{tiles, 16, 8 * std::max(threads, 1), link.timeoutSeconds(), "tiles"};
    auto start = std::chrono::steady_clock::now();
    JobRun run = runJobs(link, plan, work, [&](int job, std::string_view bytes) {
        if (!bytes.empty()) unpackTile(tileAt(width, height, job), bytes, gathered);
    });
    if (link.rank() != 0) return {};
    double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    RenderStats& total = gathered.stats;
    DistributedStats facts;
    facts.ranks = link.size();
    facts.tiles = tiles;
    facts.tilesPerRank = run.jobsPerRank;
    facts.gatheredBytes = run.collectedBytes;
    facts.gatherSeconds = run.collectSeconds;
    for (int rank = 0; rank < link.size(); ++rank) {
        ByteReader reader(run.reports[size_t(rank)]);
        RenderStats part = reader.get<RenderStats>();
        facts.shareSeconds.push_back(reader.get<double>());
        facts.buildSeconds.push_back(part.buildSeconds);
        if (rank == 0) {
            total = part;
            continue;
        }
        total.primaryRays += part.primaryRays;
        total.secondaryRays += part.secondaryRays;
        total.totalInternalReflections += part.totalInternalReflections;
        total.mirrorRays += part.mirrorRays;
        total.bailouts += part.bailouts;
        total.depthCutoffs += part.depthCutoffs;
        total.shadowRays += part.shadowRays;
        total.lightSamples += part.lightSamples;
        total.nonFinitePixels += part.nonFinitePixels;
    }
    // The render's time is rank 0's, from dealing the first tile to the last tile in,
    // without its own BVH build.
    total.buildSeconds =
        *std::max_element(facts.buildSeconds.begin(), facts.buildSeconds.end());
    total.renderSeconds = std::max(seconds - facts.buildSeconds[0], 0.0);
    if (stats) *stats = facts;
    return gathered;
}

std::string distributedSummary(const DistributedStats& stats) {
    std::string line = std::to_string(stats.ranks) + " ranks: ";
    std::vector<int> shares = stats.tilesPerRank;
    if (stats.ranks <= 8) {
        for (size_t i = 0; i < shares.size(); ++i) {
            if (i > 0) line += '/';
            line += percent(shares[i], stats.tiles);
        }
    } else {
        std::sort(shares.begin(), shares.end());
        line += percent(shares.front(), stats.tiles) + " to " +
                percent(shares.back(), stats.tiles) + " (median " +
                percent(shares[shares.size() / 2], stats.tiles) + ")";
    }
    char rest[192];
    std::snprintf(
        rest, sizeof rest,
        " of %d tiles; scene's bytes shared in %.1f ms, slowest BVH %.1f ms, gather "
        "%.1f MB in %.1f ms",
        stats.tiles,
        1e3 * *std::max_element(stats.shareSeconds.begin(), stats.shareSeconds.end()),
        1e3 * *std::max_element(stats.buildSeconds.begin(), stats.buildSeconds.end()),
        double(stats.gatheredBytes) * 1e-6, 1e3 * stats.gatherSeconds);
    return line + rest;
}

}  // namespace illum
