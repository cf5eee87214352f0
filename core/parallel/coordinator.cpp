#include "parallel/coordinator.h"

#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <mutex>
#include <optional>
#include <set>
#include <thread>

#include "parallel/protocol.h"
#include "parallel/tbb_parallelism.h"
#include "rollout/tbb_handoff.h"

namespace pronk::parallel {
namespace {

using protocol::Clock;
using protocol::Kind;
using protocol::seconds_since;

struct Remote {
  int rank = 0;
  protocol::Hello hello;
  bool joined = false;
  int parked = 0;                 // requests that found no task yet
  std::set<std::size_t> held;     // tasks handed out whose result is not back
  std::int64_t batch_sent = -1;   // the last batch whose data it has
  Clock::time_point last_heard;
};

std::string who(const Remote& r) {
  if (!r.joined) return "rank " + std::to_string(r.rank);
  return "rank " + std::to_string(r.rank) + " (pid " + std::to_string(r.hello.pid) + " on " + r.hello.host + ")";
}

// Why a worker's hello cannot join rank 0's job, or empty.
std::string mismatch(const Remote& r, const Fingerprint& mine) {
  const Fingerprint& f = r.hello.fingerprint;
  if (f.build != mine.build)
    return who(r) + " runs another pronk build than rank 0 (the executables differ): run one build on every rank";
  if (f.model != mine.model)
    return who(r) + " reads another robot model file than rank 0: give every rank the same assets";
  if (f.job != mine.job)
    return who(r) + " runs '" + f.job_name + "', rank 0 '" + mine.job_name +
           "', and the command or the preset text differs: give every rank the same command and preset file";
  return {};
}

}  // namespace

struct Coordinator::State {
  State(Channel& c, const FarmOptions& o, int t)
      : channel(c),
        options(o),
        threads(t),
        lost(std::make_unique<std::atomic<bool>[]>(static_cast<std::size_t>(c.size()))) {}

  Remote& remote(int rank) {
    if (rank < 1 || rank > static_cast<int>(remotes.size()))
      throw FarmError("a farm message came from rank " + std::to_string(rank) + ", outside the job");
    return remotes[static_cast<std::size_t>(rank - 1)];
  }

  void start_heartbeat() {
    heartbeat = std::jthread([this](std::stop_token stop) {
      const std::string beat = protocol::bare(Kind::heartbeat);
      auto next = Clock::now();
      while (!stop.stop_requested()) {
        if (Clock::now() >= next) {
          for (int r = 1; r < channel.size(); ++r)
            if (!lost[r]) channel.send(r, beat);
          next = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(options.heartbeat_s));
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
      }
    });
  }

  Channel& channel;
  FarmOptions options;
  int threads;
  // `threads` means that many roll-outs at once, also above oneTBB's default pool (one
  // thread less than the machine's cores); below it the default is left alone.
  std::optional<tbb::global_control> parallelism = allow_parallelism(threads);
  std::unique_ptr<std::atomic<bool>[]> lost;   // by rank; read by the heartbeat thread
  std::vector<Remote> remotes;                  // ranks 1 .. size - 1
  std::int64_t batch_id = 0;
  std::string broken;                           // why no further batch can run
  std::jthread heartbeat;                       // last: stops before the rest goes
};

Coordinator::Coordinator(Channel& channel, const Fingerprint& mine, int threads, const FarmOptions& options)
    : s_(std::make_unique<State>(channel, options, resolve_threads(threads))) {
  State& s = *s_;
  const auto start = Clock::now();
  s.remotes.resize(static_cast<std::size_t>(channel.size() - 1));
  for (std::size_t i = 0; i < s.remotes.size(); ++i) {
    s.remotes[i].rank = static_cast<int>(i) + 1;
    s.remotes[i].last_heard = start;
  }
  s.start_heartbeat();
  std::size_t joined = 0;
  std::string refusal;
  bool missing = false;   // a rank did not join: it may be dead
  try {
    while (joined < s.remotes.size() && refusal.empty()) {
      while (auto m = channel.poll()) {
        Remote& r = s.remote(m->from);
        r.last_heard = Clock::now();
        WireReader in(m->bytes);
        const Kind kind = protocol::kind_of(in);
        if (kind == Kind::hello && !r.joined) {
          r.hello = protocol::read_hello(in);
          r.joined = true;
          ++joined;
          if (refusal.empty()) refusal = mismatch(r, mine);
        } else if (kind != Kind::heartbeat) {
          refusal = who(r) + " sent a farm message out of turn before the start";
        }
      }
      if (refusal.empty() && seconds_since(start) > options.timeout_s)
        for (const Remote& r : s.remotes)
          if (!r.joined) {
            missing = true;
            refusal = who(r) + " did not join the farm within " + std::to_string(static_cast<int>(options.timeout_s)) +
                      " s (did it start the same command, and is it a farm command: optimize or stress?)";
            break;
          }
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  } catch (const WireError& e) {
    refusal = std::string("a rank sent a damaged first message: ") + e.what();
  }
  if (!refusal.empty()) {
    WireWriter w = protocol::begin(Kind::refuse);
    w.text(refusal);
    w.u64(missing);
    const std::string bytes = w.take();
    for (const Remote& r : s.remotes) channel.send(r.rank, bytes);
    if (missing) channel.abandon();
    throw FarmError(refusal);
  }
  for (const Remote& r : s.remotes) channel.send(r.rank, protocol::bare(Kind::welcome));
}

// The end in two steps (protocol.h): stop, then, once every living worker has said
// bye, finish; a worker gone before its bye makes every rank abandon MPI.
Coordinator::~Coordinator() {
  State& s = *s_;
  for (const Remote& r : s.remotes)
    if (!s.lost[r.rank]) s.channel.send(r.rank, protocol::bare(Kind::stop));
  std::vector<bool> bye(s.remotes.size(), false);
  for (bool waiting = true; waiting;) {
    while (auto m = s.channel.poll()) {
      try {
        Remote& r = s.remote(m->from);
        r.last_heard = Clock::now();
        WireReader in(m->bytes);
        if (protocol::kind_of(in) == Kind::bye) bye[static_cast<std::size_t>(r.rank - 1)] = true;
      } catch (const std::exception&) {   // late results and the like: nothing to do now
      }
    }
    waiting = false;
    for (const Remote& r : s.remotes) {
      if (s.lost[r.rank] || bye[static_cast<std::size_t>(r.rank - 1)]) continue;
      if (seconds_since(r.last_heard) > s.options.timeout_s)
        s.lost[r.rank] = true;
      else
        waiting = true;
    }
    if (waiting) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  bool abandon = false;
  for (const Remote& r : s.remotes) abandon = abandon || s.lost[r.rank];
  WireWriter w = protocol::begin(Kind::finish);
  w.u64(abandon);
  const std::string finish = w.take();
  for (const Remote& r : s.remotes)
    if (bye[static_cast<std::size_t>(r.rank - 1)]) s.channel.send(r.rank, finish);
  if (abandon) s.channel.abandon();
  s.heartbeat = {};   // only now: the workers wait for finish on rank 0's heartbeats
}

int Coordinator::ranks() const { return s_->channel.size(); }

std::string Coordinator::describe() const {
  const State& s = *s_;
  int total = s.threads;
  bool same = true;
  for (const Remote& r : s.remotes) {
    total += r.hello.threads;
    same = same && r.hello.threads == s.threads;
  }
  const int n = ranks();
  const std::string ranks_text = std::to_string(n) + (n == 1 ? " rank" : " ranks");
  if (same) return ranks_text + " x " + std::to_string(s.threads) + (s.threads == 1 ? " thread" : " threads");
  return ranks_text + ", " + std::to_string(total) + " threads in all";
}

std::vector<rollout::ScenarioResult> Coordinator::run(const rollout::RolloutBatch& batch,
                                                      const rollout::RunControl& control) {
  State& s = *s_;
  if (!s.broken.empty()) throw FarmError(s.broken);
  const std::size_t n = batch.size();
  const std::int64_t id = ++s.batch_id;
  std::vector<rollout::ScenarioResult> results(n);

  // One counter hands out the tasks, to rank 0's threads and to the workers alike.
  std::atomic<std::size_t> next{0};
  std::atomic<bool> no_more{false};
  auto claim = [&]() -> std::optional<std::size_t> {
    if (no_more) return std::nullopt;
    const std::size_t i = next.fetch_add(1);
    return i < n ? std::optional<std::size_t>(i) : std::nullopt;
  };

  std::mutex mutex;
  std::condition_variable wake;
  std::vector<std::size_t> local_done;
  std::exception_ptr local_error;
  bool local_finished = false;
  std::thread local([&] {
    try {
      tbb::task_arena arena(s.threads);
      rollout::TbbJoin join;  // TSan cannot see oneTBB's hand-overs: rollout/tbb_handoff.h
      arena.execute([&] {
        // As run_batch_locally: one roll-out per task; each takes the next free index.
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 1), rollout::TbbTask([&](const tbb::blocked_range<std::size_t>& r) {
          for (std::size_t k = r.begin(); k < r.end(); ++k) {
            const auto i = claim();
            if (!i) continue;
            rollout::ScenarioResult res = rollout::run_task(batch, *i);
            {
              std::lock_guard lock(mutex);
              results[*i] = std::move(res);
              local_done.push_back(*i);
            }
            wake.notify_one();
          }
        }, &join));
      });
      join.joined();
    } catch (...) {
      std::lock_guard lock(mutex);
      local_error = std::current_exception();
    }
    std::lock_guard lock(mutex);
    local_finished = true;
    wake.notify_one();
  });

  std::string encoded;   // the batch's data, made once for all workers that need them
  auto hand_out = [&](Remote& r) {
    while (r.parked > 0) {
      const auto i = claim();
      if (!i) return;
      if (r.batch_sent != id) {
        if (encoded.empty()) {
          WireWriter w = protocol::begin(Kind::batch);
          w.u64(static_cast<std::uint64_t>(id));
          write_batch(w, batch);
          encoded = w.take();
        }
        s.channel.send(r.rank, encoded);
        r.batch_sent = id;
      }
      WireWriter w = protocol::begin(Kind::task);
      w.u64(static_cast<std::uint64_t>(id));
      w.u64(*i);
      s.channel.send(r.rank, w.take());
      r.held.insert(*i);
      --r.parked;
    }
  };

  std::size_t done = 0;
  std::string failure;
  auto count_done = [&] {
    ++done;
    if (control.progress) control.progress(done, n);
  };
  auto handle = [&](const Message& m) {
    Remote& r = s.remote(m.from);
    r.last_heard = Clock::now();
    WireReader in(m.bytes);
    switch (protocol::kind_of(in)) {
      case Kind::request:
        ++r.parked;
        break;
      case Kind::result: {
        const auto batch_of = static_cast<std::int64_t>(in.u64());
        const std::size_t i = in.u64();
        if (batch_of != id || r.held.erase(i) != 1)
          throw FarmError(who(r) + " returned a roll-out it was not given (batch " + std::to_string(batch_of) +
                          ", task " + std::to_string(i) + ")");
        results[i] = read_result(in);
        count_done();
        break;
      }
      case Kind::failed:
        failure = who(r) + " failed: " + in.text();
        break;
      case Kind::heartbeat:
        break;
      default:
        throw FarmError(who(r) + " sent a farm message out of turn");
    }
  };

  try {
    for (;;) {
      while (auto m = s.channel.poll()) handle(*m);
      if (control.stop.stop_requested()) no_more = true;
      for (Remote& r : s.remotes) hand_out(r);
      {
        std::lock_guard lock(mutex);
        for (std::size_t k = 0; k < local_done.size(); ++k) count_done();
        local_done.clear();
      }
      // Only now, with every message that arrived read, is a silence a silence.
      for (const Remote& r : s.remotes) {
        const double quiet = seconds_since(r.last_heard);
        if (failure.empty() && quiet > s.options.timeout_s) {
          s.lost[r.rank] = true;
          char text[160];
          std::snprintf(text, sizeof text, " sent nothing for %.0f s while it held %zu of this batch's %zu roll-outs",
                        quiet, r.held.size(), n);
          failure = who(r) + text + "; it has probably died";
        }
      }
      if (!failure.empty() || done == n) break;
      std::size_t held = 0;
      for (const Remote& r : s.remotes) held += r.held.size();
      {
        std::unique_lock lock(mutex);
        // Cancelled, and nothing is out (nor done and not yet counted).
        if (no_more && held == 0 && local_finished && local_done.empty()) break;
        wake.wait_for(lock, std::chrono::milliseconds(1), [&] { return !local_done.empty(); });
      }
    }
  } catch (const std::exception& e) {
    failure = e.what();
  }
  // Rank 0's own roll-outs are running on `results`: they must end before it goes.
  no_more = true;
  local.join();
  if (local_error) {
    s.broken = "a roll-out on rank 0 failed";
    std::rethrow_exception(local_error);
  }
  if (!failure.empty()) {
    s.broken = failure;
    throw FarmError(failure);
  }
  if (done < n) {
    // Cancelled between roll-outs: workers that still ask get the next batch's tasks.
    throw rollout::Cancelled();
  }
  return results;
}

}  // namespace pronk::parallel
