#include "frame_wire.h"

#include <cstring>
#include <string>
#include <type_traits>

#include "render/offscreen_context.h"
#include "render/render_error.h"

namespace pronk::app {
namespace {

using Reader = io::ByteReader<render::RenderError>;

template <class M>   // a fixed-size Eigen matrix or vector
void put_matrix(io::ByteWriter& w, const M& m) {
  w.raw(m.data(), sizeof(typename M::Scalar) * std::size_t(m.size()));
}

template <class M>
void get_matrix(Reader& r, M& m) {
  r.raw(m.data(), sizeof(typename M::Scalar) * std::size_t(m.size()));
}

}  // namespace

void encode_job(const FrameJob& job, io::ByteWriter& w) {
  w.pod(job.index);
  const render::Scene& s = job.scene;
  w.u64(s.robot != nullptr);
  put_matrix(w, s.base_pose.matrix());
  put_matrix(w, s.q);
  w.u64(s.terrain.size());
  for (const auto& b : s.terrain) {
    put_matrix(w, b.center);
    put_matrix(w, b.half_extents);
    w.pod(b.yaw_rad);
    w.pod(b.friction);
    w.pod(b.is_plank);
  }
  w.u64(s.arrows.size());
  for (const auto& a : s.arrows) {
    put_matrix(w, a.origin);
    put_matrix(w, a.vector);
    put_matrix(w, a.rgba);
  }
  w.u64(s.trails.size());
  for (const auto& t : s.trails) {
    w.u64(t.points.size());
    for (const auto& p : t.points) put_matrix(w, p);
    put_matrix(w, t.rgba);
  }
  const render::Camera& c = job.camera;
  w.pod(c.view);
  put_matrix(w, c.target);
  const render::OverlayInfo& i = job.info;
  w.text(i.title);
  w.text(i.subtitle);
  w.pod(i.time_s);
  w.pod(i.speed_mps);
  w.pod(i.aps);
  w.pod(i.gait);
  w.pod(i.diagram);
  for (int leg = 0; leg < gait::kNumLegs; ++leg) {
    const auto& row = job.strip.samples(leg);
    w.u64(row.size());
    for (const auto& sample : row) w.pod(sample);
  }
  w.pod(job.snapshot_msaa);
  w.pod(job.want_yuv);
  w.pod(job.want_rgb);
}

void decode_job(std::string_view bytes, const model::RobotModel* robot, FrameJob& job) {
  Reader r(bytes, "a frame job");
  job.index = r.pod<int>();
  render::Scene& s = job.scene;
  s.robot = r.u64() ? robot : nullptr;
  get_matrix(r, s.base_pose.matrix());
  get_matrix(r, s.q);
  s.terrain.resize(r.count(sizeof(double) * 8 + 1));
  for (auto& b : s.terrain) {
    get_matrix(r, b.center);
    get_matrix(r, b.half_extents);
    b.yaw_rad = r.pod<double>();
    b.friction = r.pod<double>();
    b.is_plank = r.pod<bool>();
  }
  s.arrows.resize(r.count(sizeof(double) * 6 + sizeof(float) * 4));
  for (auto& a : s.arrows) {
    get_matrix(r, a.origin);
    get_matrix(r, a.vector);
    get_matrix(r, a.rgba);
  }
  s.trails.resize(r.count(sizeof(std::uint64_t) + sizeof(float) * 4));
  for (auto& t : s.trails) {
    t.points.resize(r.count(sizeof(double) * 3));
    for (auto& p : t.points) get_matrix(r, p);
    get_matrix(r, t.rgba);
  }
  job.camera.view = r.pod<render::CameraView>();
  get_matrix(r, job.camera.target);
  render::OverlayInfo& i = job.info;
  i.title = r.text();
  i.subtitle = r.text();
  i.time_s = r.pod<double>();
  i.speed_mps = r.pod<double>();
  i.aps = r.pod<gait::ApsParams>();
  i.gait = r.pod<gait::GaitState>();
  i.diagram = r.pod<bool>();
  i.strip = nullptr;
  std::array<std::deque<gait::ContactStrip::Sample>, gait::kNumLegs> rows;
  for (auto& row : rows) {
    row.resize(r.count(sizeof(gait::ContactStrip::Sample)));
    for (auto& sample : row) sample = r.pod<gait::ContactStrip::Sample>();
  }
  job.strip = gait::ContactStrip::from_samples(std::move(rows));
  job.snapshot_msaa = r.pod<int>();
  job.want_yuv = r.pod<bool>();
  job.want_rgb = r.pod<bool>();
  r.expect_end();
}

FrameHeader header_of(const DrawnFrame& f) {
  FrameHeader h;
  h.index = f.index;
  h.yuv_width = f.yuv.width;
  h.yuv_height = f.yuv.height;
  h.image_width = f.image.width;
  h.image_height = f.image.height;
  h.snapshot_width = f.snapshot.width;
  h.snapshot_height = f.snapshot.height;
  return h;
}

void shape_frame(const FrameHeader& h, DrawnFrame& f) {
  auto check = [](int w, int height, bool even) {
    const bool empty = w == 0 && height == 0;
    const bool sized = w > 0 && height > 0 && w <= render::OffscreenContext::kMaxSize &&
                       height <= render::OffscreenContext::kMaxSize && (!even || (w % 2 == 0 && height % 2 == 0));
    if (!empty && !sized) throw render::RenderError("a drawing process sent a frame of impossible size");
  };
  check(h.yuv_width, h.yuv_height, true);
  check(h.image_width, h.image_height, false);
  check(h.snapshot_width, h.snapshot_height, false);
  f.index = h.index;
  f.yuv.width = h.yuv_width;
  f.yuv.height = h.yuv_height;
  f.yuv.y.resize(std::size_t(h.yuv_width) * std::size_t(h.yuv_height));
  f.yuv.u.resize(std::size_t(h.yuv_width / 2) * std::size_t(h.yuv_height / 2));
  f.yuv.v.resize(f.yuv.u.size());
  f.image.width = h.image_width;
  f.image.height = h.image_height;
  f.image.rgb.resize(std::size_t(h.image_width) * std::size_t(h.image_height) * 3);
  f.snapshot.width = h.snapshot_width;
  f.snapshot.height = h.snapshot_height;
  f.snapshot.rgb.resize(std::size_t(h.snapshot_width) * std::size_t(h.snapshot_height) * 3);
}

std::vector<Span> frame_buffers(DrawnFrame& f) {
  return {{f.yuv.y.data(), f.yuv.y.size()},
          {f.yuv.u.data(), f.yuv.u.size()},
          {f.yuv.v.data(), f.yuv.v.size()},
          {f.image.rgb.data(), f.image.rgb.size()},
          {f.snapshot.rgb.data(), f.snapshot.rgb.size()}};
}

}  // namespace pronk::app
