#pragma once
// One image rendered by every rank of a distributed run (jobs.h): each rank builds its
// own BVH and renders the tiles rank 0 deals it; their pixels stream back to rank 0 with
// each request. The image is the same, byte for byte, as one process's render: a tile's
// pixels depend on the scene alone.

#include <functional>
#include <string>
#include <vector>

#include "engine/cluster/link.h"
#include "engine/render/render.h"
#include "engine/scene/scene.h"

namespace illum {

// What rank 0 saw of a distributed render, for its summary and docs/scaling.md.
struct DistributedStats {
    int ranks = 1;
    int tiles = 0;
    std::vector<int> tilesPerRank;
    std::vector<double> shareSeconds;  // per rank: the scene's bytes, first to last
    std::vector<double> buildSeconds;  // per rank: its BVH
    uint64_t gatheredBytes = 0;        // other ranks' tiles
    double gatherSeconds = 0.0;        // rank 0, copying them in
};

// Every rank calls it with the same options, and `scene` giving the same scene (parsed
// from the same bytes): rank 0's is called at once, the others' on their work thread, so
// that a rank's parse error is reported by rank 0 like its render's. Rank 0 returns the
// whole image with every rank's counters summed and fills `stats`; the others return an
// empty result. `shareSeconds` is this rank's time receiving the shared bytes, or rank
// 0's sending them. Ray-cast path only.
// Throws as runJobs does.
RenderResult renderDistributed(Link& link, const std::function<const Scene&()>& scene,
                               const RenderOptions& options, double shareSeconds,
                               DistributedStats* stats = nullptr);

// "2 ranks: 52%/48% of 510 tiles" (beyond 8 ranks: the smallest, median and largest
// share), then the scene's sharing, the slowest BVH build and the gather.
std::string distributedSummary(const DistributedStats& stats);

}  // namespace illum
