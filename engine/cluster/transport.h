#pragma once
// How the ranks of a distributed run talk: tagged messages of bytes between numbered
// ranks, sent without waiting and received by polling. The protocol (cluster.h) is built
// on this alone, so that it runs on MPI (mpi_transport.cpp, a plugin loaded only under
// mpirun) and, in the tests, on threads of one process (local_transport.h).

#include <cstdint>
#include <optional>
#include <string>

namespace illum {

struct Message {
    int from = -1;
    int tag = 0;
    std::string bytes;
};

class Transport {
  public:
    virtual ~Transport() = default;
    virtual int rank() const = 0;
    virtual int size() const = 0;
    // Queues `bytes` (under 2 GiB) for rank `to`; returns at once. Messages between two
    // ranks arrive in the order sent.
    virtual void send(int to, int tag, std::string bytes) = 0;
    // A message that has arrived for this rank, if any; never waits.
    virtual std::optional<Message> poll() = 0;
    // Ends the whole run at once, every rank, with `exitCode` (MPI_Abort).
    [[noreturn]] virtual void abort(int exitCode) = 0;
};

}  // namespace illum
