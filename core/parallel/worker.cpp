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
#include "rollout/tbb_handoff.h"

namespace pronk::parallel {
namespace {

using protocol::Clock;
using protocol::Kind;
using protocol::seconds_since;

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

  // The handshake: rank 0 welcomes or refuses this rank.
  for (bool welcomed = false; !welcomed;) {
    while (!welcomed) {
      auto m = channel.poll();
      if (!m) break;
      if (m->from != 0) continue;
      last_heard = Clock::now();
      WireReader in(m->bytes);
      switch (protocol::kind_of(in)) {
        case Kind::welcome: welcomed = true; break;
        case Kind::refuse:
          in.text();
          if (in.u64() != 0) channel.abandon();
          return ServeEnd::refused;
        case Kind::heartbeat: break;
        default: throw FarmError("rank 0 sent a farm message out of turn before the start");
      }
    }
    if (!welcomed) {
      if (seconds_since(last_heard) > options.timeout_s) {
        channel.abandon();
        check_rank0();
      }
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
  for (int k = 0; k < threads; ++k) channel.send(0, protocol::bare(Kind::request));

  auto start_task = [&](std::int64_t id, std::size_t i) {
    if (!batch || id != batch_id || i >= batch->view().size())
      throw FarmError("rank 0 sent a task of a batch this rank does not have");
    ++running;
    // TbbTask: TSan cannot see oneTBB hand this functor to its worker (rollout/tbb_handoff.h);
    // the results come back through the outbox's mutex.
    arena.enqueue(rollout::TbbTask([outbox, b = batch, id, i] {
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
    }));
  };

  // The end has two steps, so that every living rank ends MPI the same way: rank 0
  // says stop, this rank answers bye once its roll-outs are done, and rank 0's finish
  // says whether every rank said bye (MPI_Finalize) or one is gone (abandon()).
  bool failed = false;       // met a message it cannot follow and told rank 0: no more work
  bool stop_asked = false, said_bye = false, finished = false;
  while (!finished) {
    try {
      while (auto m = channel.poll()) {
        if (m->from != 0) continue;
        last_heard = Clock::now();
        WireReader in(m->bytes);
        const Kind kind = protocol::kind_of(in);
        if ((failed || stop_asked) && (kind == Kind::batch || kind == Kind::task)) continue;
        switch (kind) {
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
          case Kind::stop: stop_asked = true; break;
          case Kind::finish:
            if (in.u64() != 0) channel.abandon();
            finished = true;
            break;
          case Kind::heartbeat: break;
          default: throw FarmError("rank 0 sent a farm message out of turn");
        }
      }
    } catch (const std::exception& e) {   // FarmError, WireError: rank 0 reports it
      channel.send(0, failed_message(e.what()));
      failed = true;
    }

    std::vector<std::string> out;
    {
      std::lock_guard lock(outbox->mutex);
      out.swap(outbox->messages);
    }
    for (auto& message : out) {
      --running;
      if (failed || stop_asked) continue;
      channel.send(0, std::move(message));
      channel.send(0, protocol::bare(Kind::request));
    }
    // Running roll-outs hold the batch and the outbox: bye only once they are done.
    if (stop_asked && !said_bye && running == 0) {
      channel.send(0, protocol::bare(Kind::bye));
      said_bye = true;
    }
    if (!finished && seconds_since(last_heard) > options.timeout_s) {
      // Rank 0 is gone, and MPI_Finalize would wait for it.
      channel.abandon();
      while (running > 0) {
        std::unique_lock lock(outbox->mutex);
        outbox->wake.wait_for(lock, std::chrono::milliseconds(10));
        running -= static_cast<int>(outbox->messages.size());
        outbox->messages.clear();
      }
      check_rank0();
    }
    beat();
    std::unique_lock lock(outbox->mutex);
    outbox->wake.wait_for(lock, std::chrono::milliseconds(1), [&] { return !outbox->messages.empty(); });
  }
  return failed ? ServeEnd::failed : ServeEnd::stopped;
}

}  // namespace pronk::parallel
