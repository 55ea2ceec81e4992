#pragma once
// One rank's link to the others: messages with heartbeats, so that a rank that dies or
// stops answering is noticed within a bounded time instead of hanging the run. Rank 0
// listens to every rank and every rank listens to rank 0 (a star); each sends a heartbeat
// to those listening to it whenever it has sent them nothing for a quarter of the
// timeout.

#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include "engine/cluster/bytes.h"
#include "engine/cluster/transport.h"

namespace illum {

// The protocol's message kinds (cluster.cpp says who sends which).
enum class Tag : int {
    Heartbeat = 1,
    Bytes,     // a piece of the shared bytes (shareBytes)
    Request,   // a rank's finished jobs' results, and how many more it wants
    Jobs,      // rank 0's answer: job indices; none: no more
    Failed,    // a rank's error, for rank 0 to report
    Abort,     // rank 0: stop, the error is reported already
    Finished,  // rank 0: everything is in; end
};

// A rank that has been silent for the timeout: it stopped, hangs or cannot be reached,
// so the run cannot end in order.
class LostRank : public ClusterError {
  public:
    using ClusterError::ClusterError;
};

class Link {
  public:
    using Clock = std::chrono::steady_clock;

    Link(Transport& transport, double timeoutSeconds);

    int rank() const { return transport_.rank(); }
    int size() const { return transport_.size(); }
    double timeoutSeconds() const { return timeout_; }

    void send(int to, Tag tag, std::string bytes = {});

    // The next message other than a heartbeat, if one arrives within `wait`. Keeps the
    // heartbeats going meanwhile. Throws ClusterError naming the rank if one this rank
    // listens to has been silent for the timeout.
    std::optional<Message> receive(std::chrono::microseconds wait);

    // Stops listening to `rank` (it has finished, or has reported its error).
    void release(int rank);

  private:
    void beat(Clock::time_point now);
    void checkHeard(Clock::time_point now) const;
    bool listensTo(int other) const {
        return other != rank() && (rank() == 0 || other == 0);
    }

    static constexpr std::chrono::microseconds kShortestPause{20};

    Transport& transport_;
    double timeout_;
    std::chrono::microseconds pause_ = kShortestPause;
    std::vector<Clock::time_point> lastHeard_, lastSent_;
    std::vector<bool> released_;
};

}  // namespace illum
