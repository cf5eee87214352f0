#include "parallel/worker.h"

#include <tbb/global_control.h>
#include <tbb/task_arena.h>

#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "parallel/protocol.h"
#include "parallel/tbb_parallelism.h"

namespace pronk::parallel {
namespace {

using Clock = std::chrono::steady_clock;
using protocol::Kind;

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// What the roll-out threads hand back to the message loop: finished messages.
struct Outbox {
  std::mutex mutex;
  std::condition_variable wake;
  std::vector<std::string> messages;
};

std::string failed_message(const std::string& why) {
  WireWriter w = protocol::begin(Kind::failed);
  w.text(why);
  return w.take();
}

}  // namespace

ServeEnd serve(Channel& channel, const Fingerprint& mine, int threads_wanted, const model::RobotModel* shipped,
               const FarmOptions& options) {
  const int threads = resolve_threads(threads_wanted);
  channel.send(0, protocol::hello(protocol::hello_of_this_process(mine, threads)));
  auto last_heard = Clock::now(), last_beat = Clock::now();
  auto beat = [&] {
    if (seconds_since(last_beat) < options.heartbeat_s) return;
    channel.send(0, protocol::bare(Kind::heartbeat));
    last_beat = Clock::now();
  };
  auto check_rank0 = [&] {
    if (seconds_since(last_heard) > options.timeout_s)
      throw FarmError("rank 0 sent nothing for " + std::to_string(static_cast<int>(options.timeout_s)) +
                      " s (it has probably died); this rank stops");
  };

  // The handshake: rank 0 welcomes, refuses, or stops before any work.
  for (bool welcomed = false; !welcomed;) {
    while (!welcomed) {
      auto m = channel.poll();
      if (!m) break;
      if (m->from != 0) continue;
      last_heard = Clock::now();
      WireReader in(m->bytes);
      switch (protocol::kind_of(in)) {
        case Kind::welcome: welcomed = true; break;
        case Kind::refuse: return ServeEnd::refused;
        case Kind::stop: return ServeEnd::stopped;
        case Kind::heartbeat: break;
        default: throw FarmError("rank 0 sent a farm message out of turn before the start");
      }
    }
    if (!welcomed) {
      check_rank0();
      beat();
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  }

  // The roll-outs run on oneTBB workers (enqueued: the message loop never waits for
  // one); `threads` of them, also above oneTBB's default of one less than the cores.
  const auto parallelism = allow_parallelism(threads + 1);
  tbb::task_arena arena(threads, 0);
  auto outbox = std::make_shared<Outbox>();
  std::shared_ptr<const ReceivedBatch> batch;
  std::int64_t batch_id = -1;
  int running = 0;
  bool stopping = false;
  for (int k = 0; k < threads; ++k) channel.send(0, protocol::bare(Kind::request));

  auto start_task = [&](std::int64_t id, std::size_t i) {
    if (!batch || id != batch_id || i >= batch->view().size())
      throw FarmError("rank 0 sent a task of a batch this rank does not have");
    ++running;
    arena.enqueue([outbox, b = batch, id, i] {
      std::string message;
      try {
        WireWriter w = protocol::begin(Kind::result);
        w.u64(static_cast<std::uint64_t>(id));
        w.u64(i);
        write_result(w, rollout::run_task(b->view(), i));
        message = w.take();
      } catch (const std::exception& e) {
        message = failed_message(std::string("a roll-out threw: ") + e.what());
      }
      std::lock_guard lock(outbox->mutex);
      outbox->messages.push_back(std::move(message));
      outbox->wake.notify_one();
    });
  };

  // How the loop ends besides a stop: rank 0 went silent, or this rank met a message it
  // cannot follow (and told rank 0, which reports it).
  enum class Ending { stop, rank0_silent, told_rank0 } ending = Ending::stop;
  for (;;) {
    try {
      while (auto m = channel.poll()) {
        if (m->from != 0 || stopping) continue;
        last_heard = Clock::now();
        WireReader in(m->bytes);
        switch (protocol::kind_of(in)) {
          case Kind::batch: {
            const auto id = static_cast<std::int64_t>(in.u64());
            if (!shipped) throw FarmError("this rank could not load the robot model file");
            batch = std::make_shared<const ReceivedBatch>(read_batch(in, *shipped));
            batch_id = id;
            break;
          }
          case Kind::task: {
            const auto id = static_cast<std::int64_t>(in.u64());
            start_task(id, in.u64());
            break;
          }
          case Kind::stop: stopping = true; break;
          case Kind::heartbeat: break;
          default: throw FarmError("rank 0 sent a farm message out of turn");
        }
      }
    } catch (const std::exception& e) {   // FarmError, WireError
      channel.send(0, failed_message(e.what()));
      ending = Ending::told_rank0;
      stopping = true;
    }
    if (!stopping && seconds_since(last_heard) > options.timeout_s) {
      ending = Ending::rank0_silent;
      stopping = true;
    }

    std::vector<std::string> out;
    {
      std::lock_guard lock(outbox->mutex);
      out.swap(outbox->messages);
    }
    for (auto& message : out) {
      --running;
      if (ending != Ending::stop) continue;
      channel.send(0, std::move(message));
      if (!stopping) channel.send(0, protocol::bare(Kind::request));
    }
    // Running roll-outs hold the batch and the outbox: they finish first.
    if (stopping && running == 0) break;
    beat();
    std::unique_lock lock(outbox->mutex);
    outbox->wake.wait_for(lock, std::chrono::milliseconds(1), [&] { return !outbox->messages.empty(); });
  }
  if (ending == Ending::told_rank0) return ServeEnd::failed;
  if (ending == Ending::rank0_silent)
    throw FarmError("rank 0 sent nothing for " + std::to_string(static_cast<int>(options.timeout_s)) +
                    " s (it has probably died); this rank stops");
  return ServeEnd::stopped;
}

}  // namespace pronk::parallel
