#pragma once
// Ranks as threads of one test process: a Channel per rank over shared in-memory queues,
// in order per sender as MPI keeps them. cut() makes a rank vanish as a killed process
// would: it neither sends nor receives from then on.
#include <atomic>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "parallel/channel.h"
#include "parallel/protocol.h"

namespace pronk::test {

class MemoryNetwork {
 public:
  explicit MemoryNetwork(int ranks) : inbox_(ranks), cut_(ranks, false), sent_(ranks, 0), cut_after_(ranks) {}
  int size() const { return static_cast<int>(inbox_.size()); }

  void send(int from, int to, std::string bytes) {
    std::lock_guard lock(mutex_);
    if (cut_[from] || cut_[to]) return;
    ++sent_[from];
    if (cut_after_[from] && kind_of(bytes) == *cut_after_[from]) cut_[from] = true;
    inbox_[to].push_back({from, std::move(bytes)});
  }
  std::optional<parallel::Message> poll(int rank) {
    std::lock_guard lock(mutex_);
    if (cut_[rank] || inbox_[rank].empty()) return std::nullopt;
    parallel::Message m = std::move(inbox_[rank].front());
    inbox_[rank].pop_front();
    return m;
  }
  int sent(int rank) {
    std::lock_guard lock(mutex_);
    return sent_[rank];
  }
  void cut(int rank) {
    std::lock_guard lock(mutex_);
    cut_[rank] = true;
  }
  // The rank vanishes right after its first message of this kind: a count of messages
  // would depend on how many heartbeats the rank's timing happened to send.
  void cut_after_first(int rank, parallel::protocol::Kind kind) {
    std::lock_guard lock(mutex_);
    cut_after_[rank] = kind;
  }

 private:
  static parallel::protocol::Kind kind_of(const std::string& bytes) {
    parallel::WireReader r(bytes);
    return parallel::protocol::kind_of(r);
  }

  std::mutex mutex_;
  std::vector<std::deque<parallel::Message>> inbox_;
  std::vector<bool> cut_;
  std::vector<int> sent_;
  std::vector<std::optional<parallel::protocol::Kind>> cut_after_;
};

class MemoryChannel final : public parallel::Channel {
 public:
  MemoryChannel(MemoryNetwork& net, int rank) : net_(net), rank_(rank) {}
  int rank() const override { return rank_; }
  int size() const override { return net_.size(); }
  void send(int to, std::string bytes) override { net_.send(rank_, to, std::move(bytes)); }
  std::optional<parallel::Message> poll() override { return net_.poll(rank_); }
  void abandon() override { abandoned_ = true; }
  bool abandoned() const { return abandoned_; }

 private:
  MemoryNetwork& net_;
  int rank_;
  std::atomic<bool> abandoned_{false};
};

}  // namespace pronk::test
