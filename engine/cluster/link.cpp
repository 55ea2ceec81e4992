#include "engine/cluster/link.h"

#include <algorithm>
#include <cstdio>
#include <thread>

namespace illum {

Link::Link(Transport& transport, double timeoutSeconds)
    : transport_(transport),
      timeout_(timeoutSeconds),
      lastHeard_(size_t(transport.size()), Clock::now()),
      lastSent_(size_t(transport.size()), Clock::now()),
      released_(size_t(transport.size()), false) {}

void Link::send(int to, Tag tag, std::string bytes) {
    lastSent_[size_t(to)] = Clock::now();
    transport_.send(to, int(tag), std::move(bytes));
}

void Link::release(int rank) { released_[size_t(rank)] = true; }

void Link::beat(Clock::time_point now) {
    auto interval = std::chrono::duration<double>(timeout_ / 4.0);
    for (int other = 0; other < size(); ++other) {
        if (listensTo(other) && now - lastSent_[size_t(other)] > interval)
            send(other, Tag::Heartbeat);
    }
}

void Link::checkHeard(Clock::time_point now) const {
    for (int other = 0; other < size(); ++other) {
        if (!listensTo(other) || released_[size_t(other)]) continue;
        double silent =
            std::chrono::duration<double>(now - lastHeard_[size_t(other)]).count();
        if (silent > timeout_) {
            char text[160];
            std::snprintf(text, sizeof text,
                          "rank %d has sent nothing for %.0f s (the --mpi-timeout): it "
                          "stopped or cannot be reached",
                          other, silent);
            throw LostRank(text);
        }
    }
}

std::optional<Message> Link::receive(std::chrono::microseconds wait) {
    auto start = Clock::now();
    for (;;) {
        auto now = Clock::now();
        beat(now);
        while (std::optional<Message> message = transport_.poll()) {
            lastHeard_[size_t(message->from)] = Clock::now();
            pause_ = kShortestPause;
            if (message->tag != int(Tag::Heartbeat)) return message;
        }
        checkHeard(now);
        if (now - start >= wait) return std::nullopt;
        // The pause between polls doubles while nothing comes, from call to call, up to
        // a millisecond: a quiet link costs few wake-ups and no core is spun.
        std::this_thread::sleep_for(std::min(pause_, wait));
        pause_ = std::min(pause_ * 2, std::chrono::microseconds(1000));
    }
}

}  // namespace illum
