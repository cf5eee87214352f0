#include "frame_workers.h"

#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>
#include <utility>
#include <vector>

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

  // Thread k draws frames k, k + count, k + 2 count, ... in its own context.
  void run(int k) {
    try {
      std::unique_ptr<render::OffscreenContext> context;
      std::unique_ptr<render::SceneRenderer> renderer;
      std::unique_ptr<render::OverlayRenderer> text;
      {
        // Contexts start one at a time: the GL loader fills process-wide function pointers.
        static std::mutex startup;
        std::lock_guard one_at_a_time(startup);
        context = std::make_unique<render::OffscreenContext>(width, height);
        renderer = std::make_unique<render::SceneRenderer>(settings);
        if (overlay) text = std::make_unique<render::OverlayRenderer>(height);
        std::lock_guard lock(mutex);
        if (k == 0) renderer_name = render::gl_renderer_string();
        ++ready;
        changed.notify_all();
      }
      auto draw = [&](FrameJob& job) {
        renderer->render(job.scene, job.camera, width, height);
        if (text) text->draw(job.info, width, height);
        return context->finish_rgba();
      };
      for (int i = k;; i += count) {
        Slot* s = nullptr;
        {
          std::unique_lock lock(mutex);
          changed.wait(lock, [&] { return closing || error || (slot(i).state == State::Queued && slot(i).job.index == i); });
          if (closing || error) return;
          s = &slot(i);
        }
        FrameJob& job = s->job;
        job.info.strip = &job.strip;
        s->out.index = i;
        s->out.snapshot = render::Image();
        if (job.snapshot_msaa >= 0) {
          renderer->set_msaa_samples(job.snapshot_msaa);
          draw(job);
          context->read_pixels(s->out.snapshot);
          renderer->set_msaa_samples(settings.msaa_samples);
        }
        const unsigned char* rgba = draw(job);
        if (job.want_yuv)
          render::rgba_bottom_up_to_yuv420(rgba, width, height, s->out.yuv);
        else
          s->out.yuv = render::YuvFrame();
        if (job.want_rgb)
          context->read_pixels(s->out.image);
        else
          s->out.image = render::Image();
        std::lock_guard lock(mutex);
        s->state = State::Drawn;
        changed.notify_all();
      }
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

FrameWorkers::FrameWorkers(int threads, int width, int height, const render::RenderSettings& settings, bool overlay)
    : impl_(std::make_unique<Impl>()) {
  Impl& d = *impl_;
  if (threads < 1) throw render::RenderError("frames need at least one drawing thread, not " + std::to_string(threads));
  d.width = width;
  d.height = height;
  d.settings = settings;
  d.overlay = overlay;
  d.count = threads;
  d.slots.resize(static_cast<std::size_t>(2 * threads));
  for (int k = 0; k < threads; ++k) d.threads.emplace_back([&d, k] { d.run(k); });
  std::unique_lock lock(d.mutex);
  d.changed.wait(lock, [&] { return d.ready == threads || d.error; });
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
int FrameWorkers::threads() const { return impl_->count; }
const std::string& FrameWorkers::renderer_name() const { return impl_->renderer_name; }

}  // namespace pronk::app
