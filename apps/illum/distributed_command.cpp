// Renders under mpirun (cluster_session.h, docs/scaling.md): rank 0 reads the scene and
// shares its files' bytes, every rank parses the same bytes and renders the tiles rank 0
// deals it; rank 0 writes the image (render_command.cpp).

#include <chrono>
#include <cstdio>
#include <iostream>

#include "apps/illum/commands.h"
#include "engine/cluster/distributed_render.h"
#include "engine/cluster/jobs.h"
#include "engine/cluster/test_fault.h"
#include "engine/core/error.h"
#include "engine/scene/scene_file.h"
#include "engine/scene/scene_files.h"
#include "engine/texture/texture_lookup.h"

namespace illum {

namespace {}  // namespace

Scene shareScene(const SceneCommand& command, Link& link, double& shareSeconds,
                 std::unique_ptr<TextureLookup>& textures) {
    SceneFiles files = SceneFiles::keepingCopies();
    Scene scene;
    try {
        scene = loadScene(command, files);
        // Opened here first, so that an image no rank can read is reported once; the
        // images' bytes travel with the scene's, and every rank opens the same.
        textures = openTextures(scene, files, textureOptions(scene.settings));
    } catch (...) {
        shareBytes(link, std::nullopt);  // the other ranks stop; this one reports
        throw;
    }
    auto start = std::chrono::steady_clock::now();
    shareBytes(link, SceneFiles::pack(files.copies()));
    shareSeconds = secondsSince(start);
    return scene;
}

RenderResult renderAcrossRanks(Link& link, const Scene& scene,
                               const RenderOptions& options, double shareSeconds,
                               DistributedStats& stats, ClusterSession& session) {
    RenderOptions shared = options;
    shared.progress = nullptr;
    try {
        return renderDistributed(
            link, [&]() -> const Scene& { return scene; }, shared, shareSeconds, &stats);
    } catch (const LostRank& e) {
        // A rank that does not answer cannot be stopped in order: end every rank.
        std::cerr << "illum: error: " << e.what() << "\n";
        session.transport().abort(1);
    }
    return {};  // not reached: abort ends the process
}

int renderAsRank(const SceneCommand& command, ClusterSession& session, double timeout) {
    Link link = session.link(timeout);
    try {
        double shareSeconds = 0.0;  // from the first piece's arrival to the last
        std::string bytes = shareBytes(link, std::nullopt, &shareSeconds);
        Scene scene;
        RenderOptions options;
        std::unique_ptr<TextureLookup> textures;
        auto load = [&]() -> const Scene& {
            if (TestFault::fromEnvironment().is("unreadable-scene", link.rank()))
                throw Error(command.scenePath +
                            ": cannot read the scene (simulated by ILLUM_TEST_FAULT)");
            SceneFiles files(SceneFiles::unpack(bytes));
            scene = loadScene(command, files, /*printSceneWarnings=*/false);
            textures = openTextures(scene, files, textureOptions(scene.settings));
            options.textures = textures.get();  // renderDistributed reads it after load
            return scene;
        };
        options.threads = command.threads;
        options.diagnostics = !command.diagnosticsPath.empty();
        options.ids = !command.idsPath.empty();
        renderDistributed(link, load, options, shareSeconds);
        return 0;
    } catch (const RunStopped&) {
        return 1;  // rank 0 says why
    } catch (const LostRank& e) {
        std::cerr << "illum: error: rank " << link.rank() << ": " << e.what() << "\n";
        session.transport().abort(1);
    }
    return 1;  // not reached: abort ends the process
}

}  // namespace illum
