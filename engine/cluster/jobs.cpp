#include "engine/cluster/jobs.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <exception>
#include <thread>
#include <utility>

namespace illum {

namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

constexpr size_t kPieceBytes = size_t(256) << 20;

// The binomial tree of shareBytes: rank r's parent clears r's lowest set bit; its
// children are r + 2^k for each 2^k below that bit (every 2^k < size for rank 0).
int lowestBit(int rank) { return rank & -rank; }

std::vector<int> treeChildren(int rank, int size) {
    std::vector<int> children;
    int limit = rank == 0 ? size : lowestBit(rank);
    for (int step = 1; step < limit && rank + step < size; step *= 2)
        children.push_back(rank + step);
    std::reverse(children.begin(), children.end());  // farthest subtree first
    return children;
}

// The next message, waiting as long as it takes (Link bounds the wait by its timeout).
Message awaitMessage(Link& link) {
    for (;;) {
        if (std::optional<Message> message = link.receive(10ms))
            return std::move(*message);
    }
}

// A job's work on its own thread: its report, or its error's text.
class WorkThread {
  public:
    WorkThread(const std::function<std::string(JobQueue&)>& work, JobQueue& queue)
        : thread_([this, &work, &queue] {
              try {
                  report_ = work(queue);
              } catch (const std::exception& e) {
                  error_ = e.what();
              } catch (...) {
                  error_ = "unknown error";
              }
              done_.store(true, std::memory_order_release);
              queue.workEnded();
          }) {}
    // A work that does not end soon after its queue is stopped hangs: it is left behind,
    // as the run is ending (LostRank).
    ~WorkThread() {
        if (!thread_.joinable()) return;
        for (int wait = 0; wait < 1000 && !done(); ++wait)
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
        if (done()) {
            thread_.join();
        } else {
            thread_.detach();
        }
    }
    bool done() const { return done_.load(std::memory_order_acquire); }
    void join() {
        if (thread_.joinable()) thread_.join();
    }
    const std::optional<std::string>& error() const { return error_; }
    std::string& report() { return report_; }

  private:
    std::string report_;
    std::optional<std::string> error_;
    std::atomic<bool> done_{false};
    std::thread thread_;
};

// A rank's request: its results since the last one, how many jobs it wants, and, in its
// last request, its report.
std::string requestBytes(std::vector<std::pair<int, std::string>> results, int wanted,
                         const std::string* report) {
    ByteWriter writer;
    writer.put(int32_t(wanted));
    writer.put(uint8_t(report != nullptr));
    if (report) writer.putString(*report);
    writer.put(uint64_t(results.size()));
    for (auto& [job, bytes] : results) {
        writer.put(int32_t(job));
        writer.putString(bytes);
    }
    return writer.take();
}

std::string jobsBytes(const std::vector<int>& jobs) {
    ByteWriter writer;
    writer.putVector(jobs);
    return writer.take();
}

[[noreturn]] void stopOthers(Link& link, int failed, const std::string& message) {
    for (int rank = 1; rank < link.size(); ++rank) {
        link.send(rank, Tag::Abort);
        if (rank == failed) link.release(rank);
    }
    throw ClusterError(message);
}

JobRun dealJobs(Link& link, const JobPlan& plan,
                const std::function<std::string(JobQueue&)>& work,
                const std::function<void(int, std::string_view)>& collect) {
    JobRun run;
    run.jobsPerRank.assign(size_t(link.size()), 0);
    run.reports.assign(size_t(link.size()), {});
    int nextJob = 0;
    // Guided handouts: a share of what is left, smaller as the end nears.
    auto deal = [&](int rank, int wanted) {
        int left = plan.count - nextJob;
        int share = std::max(1, left / (2 * link.size()));
        int count = std::min({wanted, plan.mostPerHandout, share, left});
        std::vector<int> jobs;
        for (int i = 0; i < count; ++i) jobs.push_back(nextJob++);
        run.jobsPerRank[size_t(rank)] += count;
        return jobs;
    };
    JobQueue queue;
    auto topUp = [&] {
        if (queue.closed()) return;
        if (nextJob == plan.count) {
            queue.close();
        } else if (queue.inHand() <= plan.inHand / 2) {
            queue.add(deal(0, plan.inHand - queue.inHand()));
        }
    };
    topUp();
    WorkThread own(work, queue);
    int othersDone = 0;
    bool ownDone = false;
    // Each rank's jobs dealt and not handed in, and when it last handed one in: a rank
    // whose work hangs still sends heartbeats, so it is lost when it holds jobs and hands
    // none in for plan.jobTimeoutSeconds.
    std::vector<int> held(size_t(link.size()), 0);
    std::vector<Clock::time_point> handedIn(size_t(link.size()), Clock::now());
    auto checkProgress = [&](int ownHeld) {
        if (plan.jobTimeoutSeconds <= 0.0) return;
        held[0] = ownHeld;
        auto now = Clock::now();
        for (int rank = 0; rank < link.size(); ++rank) {
            double idle =
                std::chrono::duration<double>(now - handedIn[size_t(rank)]).count();
            if (held[size_t(rank)] > 0 && idle > plan.jobTimeoutSeconds) {
                queue.stop();
                char text[200];
                std::snprintf(text, sizeof text,
                              "rank %d has handed in none of its %d %s for %.0f s (the "
                              "--mpi-timeout): its work hangs",
                              rank, held[size_t(rank)], plan.jobName, idle);
                throw LostRank(text);
            }
        }
    };
    while (!ownDone || othersDone < link.size() - 1) {
        topUp();
        for (auto& [job, bytes] : queue.takeResults()) {
            collect(job, bytes);
            handedIn[0] = Clock::now();
        }
        if (!ownDone && own.done()) {
            own.join();
            ownDone = true;
            if (own.error()) stopOthers(link, -1, "rank 0: " + *own.error());
            run.reports[0] = std::move(own.report());
            for (auto& [job, bytes] : queue.takeResults()) collect(job, bytes);
        }
        std::optional<Message> message;
        try {
            message = link.receive(ownDone ? 10ms : 200us);
        } catch (...) {
            queue.stop();
            throw;
        }
        checkProgress(queue.inHand());
        if (!message) continue;
        int from = message->from;
        if (message->tag == int(Tag::Failed)) {
            queue.stop();
            stopOthers(link, from,
                       "rank " + std::to_string(from) + ": " + message->bytes);
        }
        if (message->tag != int(Tag::Request)) continue;
        ByteReader reader(message->bytes);
        int wanted = reader.get<int32_t>();
        bool last = reader.get<uint8_t>() != 0;
        if (last) run.reports[size_t(from)] = reader.getString();
        uint64_t results = reader.get<uint64_t>();
        auto start = std::chrono::steady_clock::now();
        for (uint64_t i = 0; i < results; ++i) {
            int job = reader.get<int32_t>();
            uint64_t size = reader.get<uint64_t>();
            if (job < 0 || job >= plan.count) throw ClusterError("a result for no job");
            collect(job, std::string_view(reader.take(size), size_t(size)));
            run.collectedBytes += size;
        }
        run.collectSeconds +=
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
                .count();
        held[size_t(from)] -= int(results);
        if (results > 0) handedIn[size_t(from)] = Clock::now();
        if (last) {
            ++othersDone;
            link.release(from);
        } else {
            std::vector<int> jobs = deal(from, wanted);
            if (held[size_t(from)] == 0) handedIn[size_t(from)] = Clock::now();
            held[size_t(from)] += int(jobs.size());
            link.send(from, Tag::Jobs, jobsBytes(jobs));
        }
    }
    for (int rank = 1; rank < link.size(); ++rank) link.send(rank, Tag::Finished);
    return run;
}

JobRun takeJobs(Link& link, const JobPlan& plan,
                const std::function<std::string(JobQueue&)>& work) {
    JobQueue queue;
    WorkThread own(work, queue);
    bool asked = false;
    auto stopWork = [&] {
        queue.stop();
        own.join();
    };
    for (;;) {
        if (own.done()) {
            own.join();
            if (own.error()) {
                link.send(0, Tag::Failed, *own.error());
            } else {
                link.send(0, Tag::Request,
                          requestBytes(queue.takeResults(), 0, &own.report()));
            }
            for (;;) {  // rank 0's word: finished, or stop
                Message message = awaitMessage(link);
                if (message.tag == int(Tag::Finished) && !own.error()) return {};
                if (message.tag == int(Tag::Abort) || message.tag == int(Tag::Finished))
                    throw RunStopped();
            }
        }
        if (!asked && !queue.closed() && queue.inHand() <= plan.inHand / 2) {
            link.send(
                0, Tag::Request,
                requestBytes(queue.takeResults(), plan.inHand - queue.inHand(), nullptr));
            asked = true;
        }
        std::optional<Message> message;
        try {
            // While an answer is due, poll for it; else sleep until the hand is half
            // empty (after the last jobs: until the work ends), a millisecond at most,
            // then look once.
            if (!asked) queue.waitForRoom(queue.closed() ? -1 : plan.inHand / 2, 1ms);
            message = link.receive(asked ? 200us : 0us);
        } catch (...) {
            stopWork();
            throw;
        }
        if (!message) continue;
        if (message->tag == int(Tag::Abort)) {
            stopWork();
            throw RunStopped();
        }
        if (message->tag == int(Tag::Jobs)) {
            asked = false;
            std::vector<int> jobs = ByteReader(message->bytes).getVector<int>();
            if (jobs.empty()) {
                queue.close();
            } else {
                queue.add(jobs);
            }
        }
    }
}

}  // namespace

std::string shareBytes(Link& link, std::optional<std::string> bytes,
                       double* receiveSeconds) {
    if (receiveSeconds) *receiveSeconds = 0.0;
    std::vector<int> children = treeChildren(link.rank(), link.size());
    auto forward = [&](const std::string& piece) {
        for (int child : children) link.send(child, Tag::Bytes, piece);
    };
    if (link.rank() == 0) {
        ByteWriter header;
        header.put(uint8_t(bytes.has_value()));
        header.put(uint64_t(bytes ? bytes->size() : 0));
        forward(header.take());
        if (!bytes) {
            for (int rank = 1; rank < link.size(); ++rank) link.release(rank);
            return {};
        }
        for (size_t at = 0; at < bytes->size(); at += kPieceBytes)
            forward(bytes->substr(at, kPieceBytes));
        return std::move(*bytes);
    }
    auto nextPiece = [&] {
        for (;;) {
            Message message = awaitMessage(link);
            if (message.tag == int(Tag::Abort)) throw RunStopped();
            if (message.tag == int(Tag::Bytes)) return std::move(message.bytes);
        }
    };
    std::string header = nextPiece();
    auto start = Clock::now();
    forward(header);
    ByteReader reader(header);
    bool ok = reader.get<uint8_t>() != 0;
    uint64_t size = reader.get<uint64_t>();
    if (!ok) throw RunStopped();
    std::string shared;
    shared.reserve(size_t(size));
    while (shared.size() < size) {
        std::string piece = nextPiece();
        forward(piece);
        shared += piece;
    }
    if (receiveSeconds)
        *receiveSeconds = std::chrono::duration<double>(Clock::now() - start).count();
    return shared;
}

int JobQueue::next() {
    std::unique_lock lock(mutex_);
    ready_.wait(lock, [&] { return stopped_ || closed_ || !jobs_.empty(); });
    if (stopped_ || jobs_.empty()) return -1;
    int job = jobs_.front();
    jobs_.pop_front();
    ++running_;
    return job;
}

void JobQueue::finish(int job, std::string result) {
    {
        std::lock_guard lock(mutex_);
        --running_;
        results_.emplace_back(job, std::move(result));
    }
    room_.notify_all();
}

void JobQueue::waitForRoom(int most, std::chrono::microseconds timeout) {
    std::unique_lock lock(mutex_);
    room_.wait_for(lock, timeout,
                   [&] { return workEnded_ || int(jobs_.size()) + running_ <= most; });
}

void JobQueue::workEnded() {
    {
        std::lock_guard lock(mutex_);
        workEnded_ = true;
    }
    room_.notify_all();
}

void JobQueue::add(const std::vector<int>& jobs) {
    {
        std::lock_guard lock(mutex_);
        jobs_.insert(jobs_.end(), jobs.begin(), jobs.end());
    }
    ready_.notify_all();
}

void JobQueue::close() {
    {
        std::lock_guard lock(mutex_);
        closed_ = true;
    }
    ready_.notify_all();
}

void JobQueue::stop() {
    {
        std::lock_guard lock(mutex_);
        stopped_ = true;
    }
    ready_.notify_all();
}

bool JobQueue::closed() const {
    std::lock_guard lock(mutex_);
    return closed_;
}

int JobQueue::inHand() const {
    std::lock_guard lock(mutex_);
    return int(jobs_.size()) + running_;
}

std::vector<std::pair<int, std::string>> JobQueue::takeResults() {
    std::lock_guard lock(mutex_);
    return std::exchange(results_, {});
}

JobRun runJobs(Link& link, const JobPlan& plan,
               const std::function<std::string(JobQueue&)>& work,
               const std::function<void(int, std::string_view)>& collect) {
    if (link.rank() == 0) return dealJobs(link, plan, work, collect);
    return takeJobs(link, plan, work);
}

}  // namespace illum
