#pragma once
// Channel: byte messages between the ranks of a job, the only thing the roll-out farm
// (coordinator.h, worker.h) needs from MPI. mpi_job.cpp implements it on MPI; the tests
// use an in-memory one with threads for ranks. No MPI type appears here.
#include <optional>
#include <stdexcept>
#include <string>

namespace pronk::parallel {

// A rank that differs, failed or went silent, or a damaged message: the run cannot go on.
struct FarmError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Message {
  int from = -1;
  std::string bytes;
};

class Channel {
 public:
  virtual ~Channel() = default;
  virtual int rank() const = 0;
  virtual int size() const = 0;
  // Queues `bytes` for rank `to` and returns at once: a dead receiver must not hang the
  // sender (it is found out by its silence instead). Safe to call from any thread.
  virtual void send(int to, std::string bytes) = 0;
  // The next message that has arrived, if any; never waits. Messages from one sender
  // arrive in the order they were sent.
  virtual std::optional<Message> poll() = 0;
  // A rank of the job is gone: the channel must end without waiting for it (OpenMPI
  // 4.1's MPI_Finalize waits for every rank, dead ones too, and can hang for ever). Every
  // living rank is told to do the same (protocol.h), as one rank's finalize waits for the
  // others.
  virtual void abandon() {}
};

}  // namespace pronk::parallel
