// The distributed run's protocol (engine/cluster/) on ranks that are threads of this
// process (local_transport.h): sharing bytes, dealing jobs, errors and lost ranks, and a
// distributed render against one process's.

#include "engine/cluster/jobs.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cstring>
#include <functional>
#include <thread>

#include "engine/cluster/distributed_render.h"
#include "engine/cluster/local_transport.h"
#include "engine/raycast/render_raycast.h"
#include "engine/scene/scene_file.h"
#include "tests/test_support.h"

namespace illum {
namespace {

// What one rank's run ended with: nothing, or the kind and text of what it threw.
struct Outcome {
    enum Kind { Returned, Stopped, Lost, Failed } kind = Returned;
    std::string message;
};

// Runs `rankMain(link)` on `size` ranks at once; each rank's outcome.
std::vector<Outcome> runRanks(int size, double timeout,
                              const std::function<void(Link&)>& rankMain,
                              LocalNetwork* network = nullptr) {
    LocalNetwork own(size);
    LocalNetwork& net = network ? *network : own;
    std::vector<Outcome> outcomes(size_t(size), Outcome{});
    std::vector<std::thread> threads;
    for (int rank = 0; rank < size; ++rank) {
        threads.emplace_back([&, rank] {
            Link link(net.rank(rank), timeout);
            Outcome& outcome = outcomes[size_t(rank)];
            try {
                rankMain(link);
            } catch (const RunStopped& e) {
                outcome = {Outcome::Stopped, e.what()};
            } catch (const LostRank& e) {
                outcome = {Outcome::Lost, e.what()};
            } catch (const std::exception& e) {
                outcome = {Outcome::Failed, e.what()};
            }
        });
    }
    for (std::thread& thread : threads) thread.join();
    return outcomes;
}

std::string patterned(size_t size) {
    std::string bytes(size, '\0');
    for (size_t i = 0; i < size; ++i) bytes[i] = char((i * 131 + i / 7) & 0xff);
    return bytes;
}

TEST(ShareBytes, EveryRankGetsRankZerosBytesWhateverTheTreesShape) {
    const std::string bytes = patterned(100003);
    for (int size : {2, 3, 4, 5, 8, 9}) {
        std::vector<std::string> got(static_cast<size_t>(size));
        auto outcomes = runRanks(size, 10.0, [&](Link& link) {
            got[size_t(link.rank())] =
                shareBytes(link, link.rank() == 0 ? std::optional(bytes) : std::nullopt);
        });
        for (int rank = 0; rank < size; ++rank) {
            EXPECT_EQ(outcomes[size_t(rank)].kind, Outcome::Returned) << size;
            EXPECT_EQ(got[size_t(rank)], bytes) << "rank " << rank << " of " << size;
        }
    }
}

TEST(ShareBytes, RankZeroThatCannotReadStopsTheOthers) {
    auto outcomes = runRanks(4, 10.0, [](Link& link) { shareBytes(link, std::nullopt); });
    EXPECT_EQ(outcomes[0].kind, Outcome::Returned);
    for (int rank = 1; rank < 4; ++rank)
        EXPECT_EQ(outcomes[size_t(rank)].kind, Outcome::Stopped) << rank;
}

// Job j's result is j's decimal digits, repeated j % 5 times (some results are empty).
std::string resultOf(int job) {
    std::string text;
    for (int i = 0; i < job % 5; ++i) text += std::to_string(job);
    return text;
}

TEST(RunJobs, EveryJobRunsOnceAndEveryResultReachesRankZero) {
    for (int size : {1, 2, 3, 5}) {
        constexpr int kJobs = 157;
        std::vector<int> collected(kJobs, 0);
        std::vector<std::string> results(kJobs);
        JobRun run;
        auto outcomes = runRanks(size, 10.0, [&](Link& link) {
            JobPlan plan{kJobs, 16, 4};
            auto work = [&](JobQueue& queue) {
                int done = 0;
                for (int job = queue.next(); job >= 0; job = queue.next(), ++done)
                    queue.finish(job, resultOf(job));
                return std::to_string(done);
            };
            JobRun mine = runJobs(link, plan, work, [&](int job, std::string_view bytes) {
                ++collected[size_t(job)];
                results[size_t(job)] = std::string(bytes);
            });
            if (link.rank() == 0) run = mine;
        });
        int dealt = 0, reported = 0;
        for (int rank = 0; rank < size; ++rank) {
            EXPECT_EQ(outcomes[size_t(rank)].kind, Outcome::Returned)
                << outcomes[size_t(rank)].message;
            dealt += run.jobsPerRank[size_t(rank)];
            reported += std::stoi(run.reports[size_t(rank)]);
            // Each rank's report is its own count of jobs run: what rank 0 dealt it.
            EXPECT_EQ(std::stoi(run.reports[size_t(rank)]),
                      run.jobsPerRank[size_t(rank)]);
        }
        EXPECT_EQ(dealt, kJobs);
        EXPECT_EQ(reported, kJobs);
        for (int job = 0; job < kJobs; ++job) {
            EXPECT_EQ(collected[size_t(job)], 1) << job;
            EXPECT_EQ(results[size_t(job)], resultOf(job)) << job;
        }
    }
}

TEST(RunJobs, ARankWithCheapJobsTakesMore) {
    // Rank 1's jobs take 2 ms each, rank 0's none: rank 0 runs most of them.
    JobRun run;
    runRanks(2, 10.0, [&](Link& link) {
        auto work = [&](JobQueue& queue) {
            for (int job = queue.next(); job >= 0; job = queue.next()) {
                if (link.rank() == 1)
                    std::this_thread::sleep_for(std::chrono::milliseconds(2));
                queue.finish(job, {});
            }
            return std::string();
        };
        JobRun mine =
            runJobs(link, JobPlan{200, 4, 2}, work, [](int, std::string_view) {});
        if (link.rank() == 0) run = mine;
    });
    EXPECT_GT(run.jobsPerRank[0], 3 * run.jobsPerRank[1]);
    EXPECT_EQ(run.jobsPerRank[0] + run.jobsPerRank[1], 200);
}

TEST(RunJobs, AFailingRankIsNamedByRankZeroAndTheOthersStop) {
    auto outcomes = runRanks(3, 10.0, [&](Link& link) {
        auto work = [&](JobQueue& queue) {
            if (link.rank() == 2) throw Error("cannot build its BVH");
            for (int job = queue.next(); job >= 0; job = queue.next())
                queue.finish(job, {});
            return std::string();
        };
        runJobs(link, JobPlan{50, 4, 2}, work, [](int, std::string_view) {});
    });
    EXPECT_EQ(outcomes[0].kind, Outcome::Failed);
    EXPECT_EQ(outcomes[0].message, "rank 2: cannot build its BVH");
    EXPECT_EQ(outcomes[1].kind, Outcome::Stopped);
    EXPECT_EQ(outcomes[2].kind, Outcome::Stopped);
}

TEST(RunJobs, ASilentRankIsLostWithinTheTimeout) {
    LocalNetwork network(3);
    auto start = std::chrono::steady_clock::now();
    auto outcomes = runRanks(
        3, 0.5,
        [&](Link& link) {
            auto work = [&](JobQueue& queue) {
                for (int job = queue.next(); job >= 0; job = queue.next()) {
                    if (link.rank() == 1) network.silence(1);  // it stops, holding jobs
                    queue.finish(job, {});
                }
                return std::string();
            };
            runJobs(link, JobPlan{5000, 4, 2}, work, [](int, std::string_view) {});
        },
        &network);
    double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_EQ(outcomes[0].kind, Outcome::Lost);
    EXPECT_NE(outcomes[0].message.find("rank 1 has sent nothing"), std::string::npos)
        << outcomes[0].message;
    EXPECT_LT(seconds, 5.0);  // the bound: a few timeouts, never a hang
}

// The distributed render's image, ids and counters are one process's, on any number of
// ranks and threads.
TEST(RenderDistributed, SameBytesAsOneProcessOnAnyNumberOfRanks) {
    Scene scene = parseSceneFile(testing::sourcePath("scenes/glass-sphere-fog.json"));
    scene.camera.width = 123;  // tiles cut by both edges
    scene.camera.height = 77;
    RenderOptions options;
    options.threads = 1;
    options.diagnostics = true;
    options.ids = true;
    RenderResult single = renderRaycast(scene, options);
    for (int size : {2, 3}) {
        RenderResult gathered;
        DistributedStats stats;
        auto outcomes = runRanks(size, 20.0, [&](Link& link) {
            RenderOptions rankOptions = options;
            rankOptions.threads = 1 + link.rank() % 2;
            RenderResult result = renderDistributed(
                link, [&]() -> const Scene& { return scene; }, rankOptions, 0.0, &stats);
            if (link.rank() == 0) gathered = std::move(result);
        });
        for (const Outcome& outcome : outcomes)
            ASSERT_EQ(outcome.kind, Outcome::Returned) << outcome.message;
        ASSERT_EQ(gathered.image.width(), single.image.width());
        EXPECT_EQ(std::memcmp(&gathered.image.at(0, 0), &single.image.at(0, 0),
                              sizeof(Color) * size_t(123 * 77)),
                  0);
        EXPECT_EQ(gathered.primitiveIds, single.primitiveIds);
        EXPECT_EQ(std::memcmp(gathered.depth.data(), single.depth.data(),
                              sizeof(float) * single.depth.size()),
                  0);
        EXPECT_EQ(std::memcmp(gathered.diagnostics.data(), single.diagnostics.data(),
                              sizeof(PathCounters) * single.diagnostics.size()),
                  0);
        EXPECT_EQ(gathered.stats.primaryRays, single.stats.primaryRays);
        EXPECT_EQ(gathered.stats.secondaryRays, single.stats.secondaryRays);
        EXPECT_EQ(gathered.stats.totalInternalReflections,
                  single.stats.totalInternalReflections);
        int dealt = 0;
        for (int tiles : stats.tilesPerRank) dealt += tiles;
        EXPECT_EQ(dealt, tileCount(123, 77, kTileSize));
        EXPECT_EQ(stats.ranks, size);
        EXPECT_NE(distributedSummary(stats).find(std::to_string(size) + " ranks: "),
                  std::string::npos);
    }
}

}  // namespace
}  // namespace illum
