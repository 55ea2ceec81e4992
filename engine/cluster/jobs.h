#pragma once
// What the ranks of a distributed run do together, on a Link: share rank 0's bytes, and
// run numbered jobs (tiles of one image, combinations of a sweep, frames) dealt out by
// rank 0 as the ranks ask for them, so that a rank with cheap jobs takes more. A job's
// result does not depend on which rank ran it.

#include <chrono>
#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "engine/cluster/link.h"

namespace illum {

// Thrown on a rank other than 0 when rank 0 stopped the run: rank 0 reports why, so this
// rank says nothing and exits non-zero.
class RunStopped : public ClusterError {
  public:
    RunStopped() : ClusterError("stopped by rank 0") {}
};

// Rank 0's `bytes` to every rank, along a binomial tree, in pieces of at most 256 MiB.
// Rank 0 passes nullopt when it could not read them (it reports its own error); the other
// ranks then throw RunStopped. Returns the bytes on every rank; `receiveSeconds`, if
// given, gets the time from their first piece's arrival to their last (0 on rank 0).
std::string shareBytes(Link& link, std::optional<std::string> bytes,
                       double* receiveSeconds = nullptr);

// The jobs one rank has been dealt. Its work takes them with next() and hands in each
// result with finish().
class JobQueue {
  public:
    int next();  // waits; -1 once no more will come
    void finish(int job, std::string result);

    // For the dealing: add jobs, or say no more will come; stop() makes next() return -1
    // at once.
    void add(const std::vector<int>& jobs);
    void close();
    void stop();
    bool closed() const;
    int inHand() const;  // dealt and not finished
    // Waits until inHand() <= `most`, or the work ends, at most `timeout`.
    void waitForRoom(int most, std::chrono::microseconds timeout);
    void workEnded();  // wakes waitForRoom
    // The results handed in since the last call: (job, bytes) in the order finished.
    std::vector<std::pair<int, std::string>> takeResults();

  private:
    mutable std::mutex mutex_;
    std::condition_variable ready_, room_;
    bool workEnded_ = false;
    std::deque<int> jobs_;
    int running_ = 0;
    bool closed_ = false, stopped_ = false;
    std::vector<std::pair<int, std::string>> results_;
};

struct JobPlan {
    int count = 0;            // jobs 0 .. count-1
    int mostPerHandout = 16;  // jobs in one answer at most
    int inHand = 2;           // a rank holding half as many or fewer asks for the rest
    // A rank that holds jobs and hands none in for this long is lost (LostRank): its
    // work hangs. 0: no limit (jobs that may take long, such as whole renders).
    double jobTimeoutSeconds = 0.0;
    const char* jobName = "jobs";  // for that message
};

struct JobRun {
    std::vector<int> jobsPerRank;      // rank 0 only
    std::vector<std::string> reports;  // each rank's `work` result, rank 0 only
    double collectSeconds = 0.0;       // rank 0: in `collect`, for other ranks' results
    uint64_t collectedBytes = 0;       // rank 0: other ranks' result bytes
};

// Every rank calls it. `work` runs on a thread of its own, taking jobs from its queue,
// and returns the rank's report. Rank 0 deals the jobs, to itself too, as ranks ask, and
// gets every job's result, its own too, through `collect(job, bytes)` on the calling
// thread (a work may hand in no bytes for what it kept in place). A `work` that throws on
// any rank stops the run:
// rank 0 throws ClusterError naming the rank and its error, the others RunStopped.
JobRun runJobs(Link& link, const JobPlan& plan,
               const std::function<std::string(JobQueue&)>& work,
               const std::function<void(int job, std::string_view result)>& collect);

}  // namespace illum
