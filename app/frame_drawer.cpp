#include "frame_drawer.h"

namespace pronk::app {

FrameDrawer::FrameDrawer(int width, int height, const render::RenderSettings& settings, bool overlay)
    : width_(width), height_(height), settings_(settings) {
  context_ = std::make_unique<render::OffscreenContext>(width, height);
  renderer_ = std::make_unique<render::SceneRenderer>(settings);
  if (overlay) text_ = std::make_unique<render::OverlayRenderer>(height);
}

const unsigned char* FrameDrawer::draw_rgba(const FrameJob& job) {
  renderer_->render(job.scene, job.camera, width_, height_);
  if (text_) text_->draw(job.info, width_, height_);
  return context_->finish_rgba();
}

void FrameDrawer::draw(FrameJob& job, DrawnFrame& out) {
  job.info.strip = &job.strip;
  out.index = job.index;
  out.snapshot = render::Image();
  if (job.snapshot_msaa >= 0) {
    renderer_->set_msaa_samples(job.snapshot_msaa);
    draw_rgba(job);
    context_->read_pixels(out.snapshot);
    renderer_->set_msaa_samples(settings_.msaa_samples);
  }
  const unsigned char* rgba = draw_rgba(job);
  if (job.want_yuv)
    render::rgba_bottom_up_to_yuv420(rgba, width_, height_, out.yuv);
  else
    out.yuv = render::YuvFrame();
  if (job.want_rgb)
    context_->read_pixels(out.image);
  else
    out.image = render::Image();
}

}  // namespace pronk::app
