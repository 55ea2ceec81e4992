#include "apps/illum/cluster_session.h"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "engine/core/error.h"

namespace illum {
namespace {

// Open MPI's mpirun tells each process the world's size and its rank.
int environmentInteger(const char* name, int fallback) {
    const char* value = std::getenv(name);
    return value ? std::atoi(value) : fallback;
}

// The plugin sits in lib/illum/ beside the command's bin/, in the build tree as
// installed (ILLUM_PLUGIN_DIR: that folder relative to the command's).
std::string pluginPath() {
    std::error_code error;
    std::filesystem::path command =
        std::filesystem::read_symlink("/proc/self/exe", error);
    return (command.parent_path() / ILLUM_PLUGIN_DIR / "libillum_mpi.so").string();
}

using StartMpi = Transport* (*)(int*, char***, char*, size_t);

}  // namespace

int ClusterSession::rankFromEnvironment() {
    return environmentInteger("OMPI_COMM_WORLD_RANK", 0);
}

std::unique_ptr<ClusterSession> ClusterSession::join(int& argc, char**& argv) {
    int size = environmentInteger("OMPI_COMM_WORLD_SIZE", 1);
    if (size <= 1) return nullptr;
    std::string path = pluginPath();
    void* plugin = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!plugin) {
        throw Error("mpirun started " + std::to_string(size) +
                    " ranks, but this illum cannot load its MPI plugin (built without "
                    "ILLUM_MPI, or not installed beside it): " +
                    dlerror());
    }
    auto start = reinterpret_cast<StartMpi>(dlsym(plugin, "illumStartMpi"));
    if (!start) throw Error(path + ": not illum's MPI plugin (no illumStartMpi)");
    char error[256] = "";
    Transport* transport = start(&argc, &argv, error, sizeof error);
    if (!transport) throw Error(std::string("cannot start MPI: ") + error);
    // The plugin stays loaded: MPI's libraries do not survive being unloaded.
    return std::unique_ptr<ClusterSession>(new ClusterSession(transport));
}

ClusterSession::~ClusterSession() = default;

}  // namespace illum
