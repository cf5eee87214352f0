#include "frame_wire.h"

#include <cstring>
#include <string>
#include <type_traits>

#include "render/offscreen_context.h"
#include "render/render_error.h"

namespace pronk::app {
namespace {

class Writer {
 public:
  explicit Writer(std::vector<std::uint8_t>& out) : out_(out) { out_.clear(); }
  void bytes(const void* p, std::size_t n) {
    const auto* b = static_cast<const std::uint8_t*>(p);
    out_.insert(out_.end(), b, b + n);
  }
  template <class T>
  void put(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    bytes(&v, sizeof v);
  }
  template <class M>   // a fixed-size Eigen matrix or vector
  void matrix(const M& m) {
    bytes(m.data(), sizeof(typename M::Scalar) * std::size_t(m.size()));
  }
  void string(const std::string& s) {
    put(std::uint64_t(s.size()));
    bytes(s.data(), s.size());
  }
  template <class T>
  void vector(const std::vector<T>& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    put(std::uint64_t(v.size()));
    bytes(v.data(), sizeof(T) * v.size());
  }

 private:
  std::vector<std::uint8_t>& out_;
};

class Reader {
 public:
  explicit Reader(const std::vector<std::uint8_t>& in) : p_(in.data()), end_(in.data() + in.size()) {}
  void bytes(void* p, std::size_t n) {
    if (n > std::size_t(end_ - p_)) throw render::RenderError("a drawing process sent a truncated message");
    std::memcpy(p, p_, n);
    p_ += n;
  }
  template <class T>
  T get() {
    static_assert(std::is_trivially_copyable_v<T>);
    T v;
    bytes(&v, sizeof v);
    return v;
  }
  template <class M>
  void matrix(M& m) {
    bytes(m.data(), sizeof(typename M::Scalar) * std::size_t(m.size()));
  }
  // A count of items of `item_bytes` each, checked against what is left.
  std::size_t count(std::size_t item_bytes) {
    const auto n = get<std::uint64_t>();
    if (item_bytes > 0 && n > std::uint64_t(end_ - p_) / item_bytes)
      throw render::RenderError("a drawing process sent a count past the end of its message");
    return std::size_t(n);
  }
  void string(std::string& s) {
    s.resize(count(1));
    bytes(s.data(), s.size());
  }
  template <class T>
  void vector(std::vector<T>& v) {
    v.resize(count(sizeof(T)));
    bytes(v.data(), sizeof(T) * v.size());
  }
  void done() const {
    if (p_ != end_) throw render::RenderError("a drawing process sent a message longer than its contents");
  }

 private:
  const std::uint8_t* p_;
  const std::uint8_t* end_;
};

}  // namespace

void encode_job(const FrameJob& job, std::vector<std::uint8_t>& out) {
  Writer w(out);
  w.put(job.index);
  const render::Scene& s = job.scene;
  w.put(std::uint8_t(s.robot != nullptr));
  w.matrix(s.base_pose.matrix());
  w.matrix(s.q);
  w.put(std::uint64_t(s.terrain.size()));
  for (const auto& b : s.terrain) {
    w.matrix(b.center);
    w.matrix(b.half_extents);
    w.put(b.yaw_rad);
    w.put(b.friction);
    w.put(b.is_plank);
  }
  w.put(std::uint64_t(s.arrows.size()));
  for (const auto& a : s.arrows) {
    w.matrix(a.origin);
    w.matrix(a.vector);
    w.matrix(a.rgba);
  }
  w.put(std::uint64_t(s.trails.size()));
  for (const auto& t : s.trails) {
    w.put(std::uint64_t(t.points.size()));
    for (const auto& p : t.points) w.matrix(p);
    w.matrix(t.rgba);
  }
  const render::Camera& c = job.camera;
  w.put(c.view);
  w.matrix(c.target);
  const render::OverlayInfo& i = job.info;
  w.string(i.title);
  w.string(i.subtitle);
  w.put(i.time_s);
  w.put(i.speed_mps);
  w.put(i.aps);
  w.put(i.gait);
  w.put(i.diagram);
  for (int leg = 0; leg < gait::kNumLegs; ++leg) {
    const auto& row = job.strip.samples(leg);
    w.put(std::uint64_t(row.size()));
    for (const auto& sample : row) w.put(sample);
  }
  w.put(job.snapshot_msaa);
  w.put(job.want_yuv);
  w.put(job.want_rgb);
}

void decode_job(const std::vector<std::uint8_t>& in, const model::RobotModel* robot, FrameJob& job) {
  Reader r(in);
  job.index = r.get<int>();
  render::Scene& s = job.scene;
  s.robot = r.get<std::uint8_t>() ? robot : nullptr;
  r.matrix(s.base_pose.matrix());
  r.matrix(s.q);
  s.terrain.resize(r.count(sizeof(double) * 8 + 1));
  for (auto& b : s.terrain) {
    r.matrix(b.center);
    r.matrix(b.half_extents);
    b.yaw_rad = r.get<double>();
    b.friction = r.get<double>();
    b.is_plank = r.get<bool>();
  }
  s.arrows.resize(r.count(sizeof(double) * 6 + sizeof(float) * 4));
  for (auto& a : s.arrows) {
    r.matrix(a.origin);
    r.matrix(a.vector);
    r.matrix(a.rgba);
  }
  s.trails.resize(r.count(sizeof(std::uint64_t) + sizeof(float) * 4));
  for (auto& t : s.trails) {
    t.points.resize(r.count(sizeof(double) * 3));
    for (auto& p : t.points) r.matrix(p);
    r.matrix(t.rgba);
  }
  job.camera.view = r.get<render::CameraView>();
  r.matrix(job.camera.target);
  render::OverlayInfo& i = job.info;
  r.string(i.title);
  r.string(i.subtitle);
  i.time_s = r.get<double>();
  i.speed_mps = r.get<double>();
  i.aps = r.get<gait::ApsParams>();
  i.gait = r.get<gait::GaitState>();
  i.diagram = r.get<bool>();
  i.strip = nullptr;
  std::array<std::deque<gait::ContactStrip::Sample>, gait::kNumLegs> rows;
  for (auto& row : rows) {
    row.resize(r.count(sizeof(gait::ContactStrip::Sample)));
    for (auto& sample : row) sample = r.get<gait::ContactStrip::Sample>();
  }
  job.strip = gait::ContactStrip::from_samples(std::move(rows));
  job.snapshot_msaa = r.get<int>();
  job.want_yuv = r.get<bool>();
  job.want_rgb = r.get<bool>();
  r.done();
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
