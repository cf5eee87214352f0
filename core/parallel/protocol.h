#pragma once
// The farm's messages (coordinator.cpp, worker.cpp), each a Kind and then its fields:
//   worker -> 0:  hello(fingerprint, threads, pid, host), request (one free thread),
//                 result(batch, task, result), failed(text), bye, heartbeat
//   0 -> worker:  welcome, refuse(text, abandon), batch(id, batch), task(batch, index),
//                 stop, finish(abandon), heartbeat
// A worker sends one request per free thread and gets the next task of the current
// batch; a request that finds none waits at rank 0 for the next batch. A batch's data go
// to a worker once, before its first task of that batch. The end: stop, bye (the
// worker's roll-outs are done), finish; `abandon` 1 means a rank is gone and every rank
// ends without MPI_Finalize, which in OpenMPI 4.1 can wait for a dead rank for ever.
#include <chrono>
#include <cstdint>
#include <string>

#include "parallel/fingerprint.h"
#include "parallel/wire.h"

namespace pronk::parallel::protocol {

// Both ends time heartbeats and silences on the steady clock.
using Clock = std::chrono::steady_clock;
inline double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

enum class Kind : std::uint64_t {
  hello = 1, welcome, refuse, request, batch, task, result, failed, heartbeat, stop, bye, finish
};

inline WireWriter begin(Kind k) {
  WireWriter w;
  w.u64(static_cast<std::uint64_t>(k));
  return w;
}

inline std::string bare(Kind k) { return begin(k).take(); }

inline Kind kind_of(WireReader& r) {
  const std::uint64_t k = r.u64();
  if (k < static_cast<std::uint64_t>(Kind::hello) || k > static_cast<std::uint64_t>(Kind::finish))
    throw WireError("a farm message of unknown kind " + std::to_string(k));
  return static_cast<Kind>(k);
}

struct Hello {
  Fingerprint fingerprint;
  int threads = 0;
  std::int64_t pid = 0;
  std::string host;
};

std::string hello(const Hello& h);
Hello read_hello(WireReader& r);

// This process, for hello and for messages about it.
Hello hello_of_this_process(const Fingerprint& f, int threads);

}  // namespace pronk::parallel::protocol
