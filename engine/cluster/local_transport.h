#pragma once
// Ranks as threads of one process (Transport): the protocol's tests run on it, faults
// and all, without MPI.

#include <deque>
#include <memory>
#include <mutex>
#include <vector>

#include "engine/cluster/transport.h"

namespace illum {

class LocalNetwork {
  public:
    explicit LocalNetwork(int size);
    ~LocalNetwork();
    Transport& rank(int index);
    int size() const { return int(endpoints_.size()); }
    // From now on whatever `rank` sends is lost: it looks stopped to the others.
    void silence(int rank);

  private:
    class Endpoint;
    friend class Endpoint;
    void deliver(int from, int to, int tag, std::string bytes);

    std::mutex mutex_;
    std::vector<std::deque<Message>> mailboxes_;
    std::vector<bool> silenced_;
    std::vector<std::unique_ptr<Endpoint>> endpoints_;
};

}  // namespace illum
