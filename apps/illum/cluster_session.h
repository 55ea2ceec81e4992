#pragma once
// The distributed run this process is one rank of, when mpirun started it with more than
// one process (docs/scaling.md): MPI comes from the plugin libillum_mpi.so, loaded only
// then, so that a plain run neither links nor loads MPI.

#include <memory>

#include "engine/cluster/link.h"
#include "engine/cluster/transport.h"

namespace illum {

class ClusterSession {
  public:
    // nullptr unless mpirun started this process in a world of more than one. Throws
    // Error when the plugin is missing (illum built without ILLUM_MPI) or MPI fails.
    static std::unique_ptr<ClusterSession> join(int& argc, char**& argv);
    ~ClusterSession();  // MPI_Finalize

    int rank() const { return transport_->rank(); }
    int size() const { return transport_->size(); }
    Transport& transport() { return *transport_; }
    // A link whose ranks count as lost after `timeoutSeconds` of silence.
    Link link(double timeoutSeconds) { return Link(*transport_, timeoutSeconds); }

    // The rank mpirun gave this process, read before MPI starts (0 when none).
    static int rankFromEnvironment();

  private:
    explicit ClusterSession(Transport* transport) : transport_(transport) {}
    std::unique_ptr<Transport> transport_;
};

}  // namespace illum
