// The Transport over MPI (Open MPI), built as a plugin of its own (libillum_mpi.so) that
// the illum command loads only when mpirun started it (apps/illum/cluster_session.cpp):
// without MPI a process links and loads none of it. Every MPI call is made from the
// thread that loaded it (MPI_THREAD_FUNNELED).

#define OMPI_SKIP_MPICXX 1  // the C interface only
#include <mpi.h>

#include <chrono>
#include <cstdio>
#include <list>
#include <string>
#include <thread>

#include "engine/cluster/transport.h"

namespace illum {
namespace {

class MpiTransport : public Transport {
  public:
    MpiTransport() {
        MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
        MPI_Comm_size(MPI_COMM_WORLD, &size_);
    }

    ~MpiTransport() override {
        // Sends still in flight are waited for, a bounded time, before finishing.
        auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
        while (!sent() && std::chrono::steady_clock::now() < deadline)
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
        MPI_Finalize();
    }

    int rank() const override { return rank_; }
    int size() const override { return size_; }

    void send(int to, int tag, std::string bytes) override {
        Pending& pending = pending_.emplace_back();
        pending.bytes = std::move(bytes);
        MPI_Isend(pending.bytes.data(), int(pending.bytes.size()), MPI_BYTE, to, tag,
                  MPI_COMM_WORLD, &pending.request);
        sent();
    }

    std::optional<Message> poll() override {
        int arrived = 0;
        MPI_Status status;
        MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &arrived, &status);
        if (!arrived) return std::nullopt;
        int count = 0;
        MPI_Get_count(&status, MPI_BYTE, &count);
        Message message{status.MPI_SOURCE, status.MPI_TAG,
                        std::string(size_t(count), '\0')};
        MPI_Recv(message.bytes.data(), count, MPI_BYTE, status.MPI_SOURCE, status.MPI_TAG,
                 MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        return message;
    }

    [[noreturn]] void abort(int exitCode) override {
        MPI_Abort(MPI_COMM_WORLD, exitCode);
        std::_Exit(exitCode);
    }

  private:
    // Whether every message this rank sent has left it, forgetting those that have.
    bool sent() {
        for (auto it = pending_.begin(); it != pending_.end();) {
            int done = 0;
            MPI_Test(&it->request, &done, MPI_STATUS_IGNORE);
            it = done ? pending_.erase(it) : std::next(it);
        }
        return pending_.empty();
    }

    struct Pending {
        std::string bytes;
        MPI_Request request;
    };
    int rank_ = 0, size_ = 1;
    std::list<Pending> pending_;  // stable addresses while MPI holds them
};

}  // namespace
}  // namespace illum

// The plugin's one entry point: MPI started, or nullptr with the reason in `error`.
extern "C" illum::Transport* illumStartMpi(int* argc, char*** argv, char* error,
                                           size_t errorSize) {
    int provided = 0;
    if (MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS) {
        std::snprintf(error, errorSize, "MPI_Init_thread failed");
        return nullptr;
    }
    if (provided < MPI_THREAD_FUNNELED) {
        std::snprintf(error, errorSize,
                      "this MPI does not allow threads (MPI_THREAD_FUNNELED)");
        MPI_Finalize();
        return nullptr;
    }
    return new illum::MpiTransport();
}
