#include "frame_workers.h"

#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>
#include <utility>
#include <vector>

#include "frame_drawer.h"
#include "frame_process.h"
#include "render/gl_loader.h"
#include "render/offscreen_context.h"

namespace pronk::app {

struct FrameWorkers::Impl {
  enum class State { Free, Queued, Drawn };
  struct Slot {
    FrameJob job;
    DrawnFrame out;
    State state = State::Free;
  };

  int width = 0, height = 0;
  render::RenderSettings settings;
  bool overlay = true;
  int count = 1;
  DrawIn where = DrawIn::Threads;
  const model::RobotModel* robot = nullptr;
  std::vector<std::unique_ptr<DrawingProcess>> processes;   // where == Processes: thread k feeds process k
  // Two slots per thread: each thread has a frame to draw while its last one waits to be taken.
  std::vector<Slot> slots;
  std::vector<std::thread> threads;
  mutable std::mutex mutex;
  std::condition_variable changed;
  int submitted = 0, taken = 0, ready = 0;
  bool closing = false;
  std::exception_ptr error;
  std::string renderer_name;

  Slot& slot(int index) { return slots[static_cast<std::size_t>(index) % slots.size()]; }

  void fail(std::exception_ptr e) {
    std::lock_guard lock(mutex);
    if (!error) error = e;
    changed.notify_all();
  }

  bool queued(int i) { return slot(i).state == State::Queued && slot(i).job.index == i; }

  void mark_drawn(Slot& s) {
    std::lock_guard lock(mutex);
    s.state = State::Drawn;
    changed.notify_all();
  }

  // Thread k draws frames k, k + count, k + 2 count, ... in its own context.
  void draw(int k) {
    std::unique_ptr<FrameDrawer> drawer;
    {
      // Contexts start one at a time: the GL loader fills process-wide function pointers.
      static std::mutex startup;
      std::lock_guard one_at_a_time(startup);
      drawer = std::make_unique<FrameDrawer>(width, height, settings, overlay);
      std::lock_guard lock(mutex);
      if (k == 0) renderer_name = render::gl_renderer_string();
      ++ready;
      changed.notify_all();
    }
    for (int i = k;; i += count) {
      {
        std::unique_lock lock(mutex);
        changed.wait(lock, [&] { return closing || error || queued(i); });
        if (closing || error) return;
      }
      drawer->draw(slot(i).job, slot(i).out);
      mark_drawn(slot(i));
    }
  }

  // Thread k has process k draw frames k, k + count, ...: it sends frame i + count as
  // soon as it is queued, before receiving frame i, so the process goes on drawing while
  // frame i travels back.
  void feed(int k) {
    DrawingProcess& process = *processes[std::size_t(k)];
    {
      std::lock_guard lock(mutex);
      ++ready;
      changed.notify_all();
    }
    int outstanding = -1;   // the frame sent and not yet received
    auto receive = [&] {
      process.receive(slot(outstanding).out);
      mark_drawn(slot(outstanding));
      outstanding = -1;
    };
    for (int i = k;; i += count) {
      // Waiting for job i, the outstanding frame goes back at once if it is the one the
      // caller takes next (at the end of the video no job i comes).
      while (true) {
        bool job = false;
        {
          std::unique_lock lock(mutex);
          changed.wait(lock, [&] { return closing || error || queued(i) || (outstanding >= 0 && taken == outstanding); });
          if (closing || error) return;
          job = queued(i);
        }
        if (job) break;
        receive();
      }
      if (!process.send(slot(i).job)) {   // too large to send ahead
        receive();
        process.send(slot(i).job);
      }
      if (outstanding >= 0) receive();
      outstanding = i;
    }
  }

  void run(int k) {
    try {
      if (where == DrawIn::Threads)
        draw(k);
      else
        feed(k);
    } catch (...) {
      fail(std::current_exception());
    }
  }

  void stop() {
    {
      std::lock_guard lock(mutex);
      closing = true;
    }
    changed.notify_all();
    for (auto& t : threads)
      if (t.joinable()) t.join();
  }
};

FrameWorkers::FrameWorkers(int count, int width, int height, const render::RenderSettings& settings, bool overlay,
                           DrawIn where, const model::RobotModel* robot)
    : impl_(std::make_unique<Impl>()) {
  Impl& d = *impl_;
  if (count < 1) throw render::RenderError("frames need at least one drawer, not " + std::to_string(count));
  d.width = width;
  d.height = height;
  d.settings = settings;
  d.overlay = overlay;
  d.count = count;
  // Drawing processes are forked from a process without OSMesa state: one that has made
  // a context (a test, a Python session that drew before) draws in threads, the same frames.
  if (where == DrawIn::Processes && render::OffscreenContext::made_in_this_process()) where = DrawIn::Threads;
  d.where = where;
  d.robot = robot;
  d.slots.resize(static_cast<std::size_t>(2 * count));
  if (where == DrawIn::Processes) {
    // Every fork before the first thread: a child has only the thread that forked it.
    for (int k = 0; k < count; ++k)
      d.processes.push_back(std::make_unique<DrawingProcess>(width, height, settings, overlay, robot));
    d.renderer_name = d.processes.front()->renderer_name();
  }
  for (int k = 0; k < count; ++k) d.threads.emplace_back([&d, k] { d.run(k); });
  std::unique_lock lock(d.mutex);
  d.changed.wait(lock, [&] { return d.ready == count || d.error; });
  if (d.error) {
    const std::exception_ptr e = d.error;
    lock.unlock();
    d.stop();
    std::rethrow_exception(e);
  }
}

FrameWorkers::~FrameWorkers() { impl_->stop(); }

void FrameWorkers::submit(FrameJob job) {
  Impl& d = *impl_;
  std::unique_lock lock(d.mutex);
  if (job.index != d.submitted)
    throw render::RenderError("frame " + std::to_string(job.index) + " was submitted out of order (expected " +
                              std::to_string(d.submitted) + ")");
  if (d.error) std::rethrow_exception(d.error);
  if (d.where == DrawIn::Processes && job.scene.robot && job.scene.robot != d.robot)
    throw render::RenderError("frame " + std::to_string(job.index) +
                              " draws another robot than its drawing processes were started with");
  // Only take() frees a slot, and it runs on this thread: waiting here would never end.
  if (d.submitted - d.taken == static_cast<int>(d.slots.size()))
    throw render::RenderError("every frame slot is in flight: take a frame before submitting another");
  Impl::Slot& s = d.slot(job.index);
  s.job = std::move(job);
  s.state = Impl::State::Queued;
  ++d.submitted;
  d.changed.notify_all();
}

void FrameWorkers::take(DrawnFrame& out) {
  Impl& d = *impl_;
  std::unique_lock lock(d.mutex);
  if (d.taken == d.submitted) throw render::RenderError("no frame is in flight to take");
  Impl::Slot& s = d.slot(d.taken);
  d.changed.wait(lock, [&] { return s.state == Impl::State::Drawn || d.error; });
  if (d.error) std::rethrow_exception(d.error);
  // Swapped, not copied: the caller's last frame becomes the memory of a later one.
  std::swap(out, s.out);
  s.state = Impl::State::Free;
  ++d.taken;
  d.changed.notify_all();
}

int FrameWorkers::in_flight() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->submitted - impl_->taken;
}

int FrameWorkers::capacity() const { return static_cast<int>(impl_->slots.size()); }
double FrameWorkers::drawing_process_cpu_s() const {
  double s = 0.0;
  for (const auto& p : impl_->processes) s += p->cpu_s();
  return s;
}

int FrameWorkers::count() const { return impl_->count; }
FrameWorkers::DrawIn FrameWorkers::where() const { return impl_->where; }
const std::string& FrameWorkers::renderer_name() const { return impl_->renderer_name; }

}  // namespace pronk::app
