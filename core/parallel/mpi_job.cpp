// The MPI side of pronk: MPI_Init/Finalize and a Channel over MPI point-to-point
// messages. The only file that includes <mpi.h>.
#include <mpi.h>

#include <atomic>
#include <chrono>
#include <list>
#include <mutex>
#include <thread>

#include "parallel/mpi_job.h"

namespace pronk::parallel {
namespace {

constexpr int kTag = 7;   // one tag for all farm messages: MPI keeps them in order

class MpiChannel final : public Channel {
 public:
  MpiChannel(int& argc, char**& argv) {
    int provided = 0;
    // Rank 0 sends from two threads (its heartbeat thread and the optimizer's), never
    // at once: every MPI call below holds mutex_, so SERIALIZED is enough.
    if (MPI_Init_thread(&argc, &argv, MPI_THREAD_SERIALIZED, &provided) != MPI_SUCCESS)
      throw FarmError("MPI_Init_thread failed");
    if (provided < MPI_THREAD_SERIALIZED) {
      MPI_Finalize();
      throw FarmError("this MPI library does not allow MPI calls from more than one thread (MPI_THREAD_SERIALIZED)");
    }
    // A failed send or receive must come back as an error code, not abort the job: the
    // farm finds a dead rank by its silence and stops the run itself, after its checkpoint.
    MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
  }

  ~MpiChannel() override {
    std::unique_lock lock(mutex_);
    // Let the last messages (rank 0's stop to each worker) leave; a dead receiver never
    // takes its share, so give up after a while and free those requests.
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(2);
    while (!pending_.empty() && std::chrono::steady_clock::now() < until) {
      reap();
      lock.unlock();
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
      lock.lock();
    }
    for (auto& p : pending_) MPI_Request_free(&p.request);
    // With a rank gone, OpenMPI 4.1's MPI_Finalize may wait for it for ever (seen here
    // in 2 of 10 runs with a killed worker); every living rank skips it alike
    // (protocol.h), and the launcher sees processes that ended.
    if (!abandoned_) MPI_Finalize();
  }

  int rank() const override { return rank_; }
  void abandon() override { abandoned_ = true; }
  int size() const override { return size_; }

  void send(int to, std::string bytes) override {
    std::lock_guard lock(mutex_);
    reap();
    pending_.push_back({std::move(bytes), MPI_REQUEST_NULL});
    Pending& p = pending_.back();
    if (MPI_Isend(p.bytes.data(), static_cast<int>(p.bytes.size()), MPI_BYTE, to, kTag, MPI_COMM_WORLD, &p.request) !=
        MPI_SUCCESS)
      pending_.pop_back();   // a peer known dead: its silence tells the farm
  }

  std::optional<Message> poll() override {
    std::lock_guard lock(mutex_);
    reap();
    int flag = 0;
    MPI_Message handle;
    MPI_Status status;
    if (MPI_Improbe(MPI_ANY_SOURCE, kTag, MPI_COMM_WORLD, &flag, &handle, &status) != MPI_SUCCESS || !flag)
      return std::nullopt;
    int count = 0;
    MPI_Get_count(&status, MPI_BYTE, &count);
    Message m;
    m.from = status.MPI_SOURCE;
    m.bytes.resize(static_cast<std::size_t>(count));
    if (MPI_Mrecv(m.bytes.data(), count, MPI_BYTE, &handle, MPI_STATUS_IGNORE) != MPI_SUCCESS) return std::nullopt;
    return m;
  }

 private:
  // Drops the sends that have completed (or failed: nothing more can be done for them).
  void reap() {
    for (auto it = pending_.begin(); it != pending_.end();) {
      int done = 0;
      if (MPI_Test(&it->request, &done, MPI_STATUS_IGNORE) != MPI_SUCCESS) done = 1;
      it = done ? pending_.erase(it) : std::next(it);
    }
  }

  struct Pending {
    std::string bytes;      // the buffer MPI reads until the send completes
    MPI_Request request;
  };
  std::mutex mutex_;
  std::list<Pending> pending_;   // a list: buffers in flight keep their addresses
  int rank_ = 0, size_ = 1;
  std::atomic<bool> abandoned_{false};
};

}  // namespace

bool built_with_mpi() { return true; }

std::unique_ptr<Channel> join_mpi_job(int& argc, char**& argv) {
  if (!launched_as_rank()) return nullptr;
  return std::make_unique<MpiChannel>(argc, argv);
}

}  // namespace pronk::parallel
