#include "engine/cluster/local_transport.h"

#include "engine/cluster/bytes.h"

namespace illum {

class LocalNetwork::Endpoint : public Transport {
  public:
    Endpoint(LocalNetwork& network, int rank) : network_(network), rank_(rank) {}
    int rank() const override { return rank_; }
    int size() const override { return network_.size(); }
    void send(int to, int tag, std::string bytes) override {
        network_.deliver(rank_, to, tag, std::move(bytes));
    }
    std::optional<Message> poll() override {
        std::lock_guard lock(network_.mutex_);
        auto& box = network_.mailboxes_[size_t(rank_)];
        if (box.empty()) return std::nullopt;
        Message message = std::move(box.front());
        box.pop_front();
        return message;
    }
    [[noreturn]] void abort(int exitCode) override {
        throw ClusterError("aborted with exit code " + std::to_string(exitCode));
    }

  private:
    LocalNetwork& network_;
    int rank_;
};

LocalNetwork::LocalNetwork(int size)
    : mailboxes_(size_t(size)), silenced_(size_t(size), false) {
    for (int rank = 0; rank < size; ++rank)
        endpoints_.push_back(std::make_unique<Endpoint>(*this, rank));
}

LocalNetwork::~LocalNetwork() = default;

Transport& LocalNetwork::rank(int index) { return *endpoints_[size_t(index)]; }

void LocalNetwork::silence(int rank) {
    std::lock_guard lock(mutex_);
    silenced_[size_t(rank)] = true;
}

void LocalNetwork::deliver(int from, int to, int tag, std::string bytes) {
    std::lock_guard lock(mutex_);
    if (silenced_[size_t(from)]) return;
    mailboxes_[size_t(to)].push_back(Message{from, tag, std::move(bytes)});
}

}  // namespace illum
