// `pronk render`'s drawing processes (app/frame_process.h): a frame job crosses the socket
// unchanged (every field, and nothing read past its end), a drawn frame's sizes are
// checked, frames drawn in child processes are the bytes drawn in threads, and a child's
// failure reaches the caller as one error. The tests that fork come before the first
// context of this process (ctest runs each test in a process of its own anyway).
#include <gtest/gtest.h>

#include "frame_process.h"
#include "frame_wire.h"
#include "frame_workers.h"
#include "render/offscreen_context.h"
#include "render/render_error.h"
#include "standing_pose.h"

namespace pronk::app {
namespace {

const model::RobotModel& robot() {
  static const model::RobotModel r = model::RobotModel::load_default();
  return r;
}

// A job with something in every field.
FrameJob rich_job(int index) {
  FrameJob job;
  job.index = index;
  const auto pose = render::testing::standing_pose(robot());
  job.scene.robot = &robot();
  job.scene.base_pose = pose.base_pose;
  job.scene.base_pose.translation().x() = 0.05 * index;
  job.scene.q = pose.q;
  sim::TerrainBox box;
  box.center = {1.0, 0.2, 0.025};
  box.half_extents = {0.3, 1.0, 0.025};
  box.yaw_rad = 0.1;
  box.friction = 0.2;
  box.is_plank = true;
  sim::TerrainBox step;   // Eigen leaves a default box's vectors unset
  step.center = {2.0, 0.0, 0.05};
  step.half_extents = {0.5, 1.0, 0.05};
  job.scene.terrain = {box, step};
  job.scene.arrows.push_back({{0.1, 0.2, 0.0}, {0.0, 0.0, 0.3}, {0.9f, 0.1f, 0.2f, 1.0f}});
  render::Trail trail;
  trail.points = {{0, 0, 0}, {0.1, 0.0, 0.02}, {0.2, 0.0, 0.0}};
  job.scene.trails = {trail, render::Trail{}};
  job.camera.view.azimuth_deg = 80.0 + index;
  job.camera.target = {0.05 * index, 0.0, 0.3};
  job.info.title = "walking trot \u00b7 trot";
  job.info.subtitle = "20 s; fell";
  job.info.time_s = 1.25 + index;
  job.info.speed_mps = 0.31;
  job.info.aps.duty_fore = 0.6;
  job.info.gait = gait::schedule_at(job.info.aps, 0.4 + 0.1 * index);
  for (int k = 0; k < 12; ++k)
    job.strip.add(job.info.aps, gait::schedule_at(job.info.aps, 0.05 * k), {k % 2 == 0, k % 3 == 0, true, false});
  job.snapshot_msaa = index == 1 ? 2 : -1;
  job.want_yuv = true;
  job.want_rgb = index == 2;
  return job;
}

TEST(FrameWire, AJobCrossesUnchanged) {
  const FrameJob job = rich_job(3);
  io::ByteWriter bytes, again;
  encode_job(job, bytes);
  FrameJob back;
  decode_job(bytes.bytes(), &robot(), back);
  EXPECT_EQ(back.index, 3);
  EXPECT_EQ(back.scene.robot, &robot());
  EXPECT_TRUE(back.scene.base_pose.matrix() == job.scene.base_pose.matrix());
  EXPECT_TRUE(back.scene.q == job.scene.q);
  ASSERT_EQ(back.scene.terrain.size(), 2u);
  EXPECT_TRUE(back.scene.terrain[0].center == job.scene.terrain[0].center);
  EXPECT_EQ(back.scene.terrain[0].friction, 0.2);
  EXPECT_TRUE(back.scene.terrain[0].is_plank);
  ASSERT_EQ(back.scene.arrows.size(), 1u);
  EXPECT_TRUE(back.scene.arrows[0].rgba == job.scene.arrows[0].rgba);
  ASSERT_EQ(back.scene.trails.size(), 2u);
  EXPECT_EQ(back.scene.trails[0].points.size(), 3u);
  EXPECT_TRUE(back.scene.trails[1].points.empty());
  EXPECT_EQ(back.camera.view.azimuth_deg, 83.0);
  EXPECT_EQ(back.info.title, job.info.title);
  EXPECT_EQ(back.info.subtitle, job.info.subtitle);
  EXPECT_EQ(back.info.aps, job.info.aps);
  EXPECT_EQ(back.info.gait, job.info.gait);
  for (int leg = 0; leg < gait::kNumLegs; ++leg) {
    ASSERT_EQ(back.strip.samples(leg).size(), job.strip.samples(leg).size());
    for (std::size_t i = 0; i < job.strip.samples(leg).size(); ++i) {
      EXPECT_EQ(back.strip.samples(leg)[i].position, job.strip.samples(leg)[i].position);
      EXPECT_EQ(back.strip.samples(leg)[i].contact, job.strip.samples(leg)[i].contact);
    }
  }
  EXPECT_EQ(back.info.strip, nullptr);   // the drawer points it at its own strip
  encode_job(back, again);
  EXPECT_TRUE(again.bytes() == bytes.bytes());
  // A scene without a robot stays without one.
  FrameJob bare = job;
  bare.scene.robot = nullptr;
  bytes.clear();
  encode_job(bare, bytes);
  decode_job(bytes.bytes(), &robot(), back);
  EXPECT_EQ(back.scene.robot, nullptr);
}

TEST(FrameWire, AShortOrLongMessageIsAnError) {
  io::ByteWriter w;
  encode_job(rich_job(0), w);
  std::string bytes = w.bytes();
  FrameJob back;
  for (std::size_t cut : {std::size_t{0}, std::size_t{3}, bytes.size() / 2, bytes.size() - 1})
    EXPECT_THROW(decode_job(bytes.substr(0, cut), &robot(), back), render::RenderError) << cut;
  bytes.push_back('\0');
  EXPECT_THROW(decode_job(bytes, &robot(), back), render::RenderError);
}

TEST(FrameWire, AFramesSizesAreChecked) {
  DrawnFrame f;
  FrameHeader h;
  h.index = 7;
  h.yuv_width = 64;
  h.yuv_height = 48;
  h.image_width = 5;
  h.image_height = 3;
  shape_frame(h, f);
  const auto buffers = frame_buffers(f);
  ASSERT_EQ(buffers.size(), 5u);
  EXPECT_EQ(buffers[0].size, 64u * 48u);
  EXPECT_EQ(buffers[1].size, 32u * 24u);
  EXPECT_EQ(buffers[3].size, 5u * 3u * 3u);
  EXPECT_EQ(buffers[4].size, 0u);
  EXPECT_EQ(header_of(f).index, 7);
  for (auto bad : {FrameHeader{0, 63, 48}, FrameHeader{0, -2, 48}, FrameHeader{0, 0, 48}, FrameHeader{0, 2, 2, 9000, 4},
                   FrameHeader{0, 2, 2, 0, 0, -1, 1}})
    EXPECT_THROW(shape_frame(bad, f), render::RenderError);
}

TEST(FrameWorkers, AChildsFailureIsOneError) {
  try {
    DrawingProcess p(0, 0, render::RenderSettings{}, false, &robot());
    ADD_FAILURE() << "a context of 0x0 started";
  } catch (const render::RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("frame size 0x0"), std::string::npos) << e.what();
  }
  // A scene of another robot cannot go to processes holding this one.
  FrameWorkers workers(2, 32, 32, render::RenderSettings{}, false, FrameWorkers::DrawIn::Processes, &robot());
  const model::RobotModel other = model::RobotModel::load_default();
  FrameJob job = rich_job(0);
  job.scene.robot = &other;
  EXPECT_THROW(workers.submit(std::move(job)), render::RenderError);
}

// Draws jobs 0..3 and returns what came back.
std::vector<DrawnFrame> draw_all(FrameWorkers::DrawIn where, int count) {
  FrameWorkers workers(count, 96, 64, render::RenderSettings{}, true, where, &robot());
  EXPECT_FALSE(workers.renderer_name().empty());
  std::vector<DrawnFrame> out;
  for (int i = 0; i < 4; ++i) {
    if (workers.in_flight() == workers.capacity()) out.emplace_back(), workers.take(out.back());
    workers.submit(rich_job(i));
  }
  while (workers.in_flight() > 0) out.emplace_back(), workers.take(out.back());
  return out;
}

TEST(FrameWorkers, ProcessesDrawTheBytesThreadsDraw) {
  // Processes first: once this process has a context of its own, it forks no more.
  const auto processes = draw_all(FrameWorkers::DrawIn::Processes, 2);
  const auto threads = draw_all(FrameWorkers::DrawIn::Threads, 1);
  ASSERT_EQ(threads.size(), 4u);
  ASSERT_EQ(processes.size(), 4u);
  for (int i = 0; i < 4; ++i) {
    const DrawnFrame& a = threads[std::size_t(i)];
    const DrawnFrame& b = processes[std::size_t(i)];
    EXPECT_EQ(b.index, i);
    EXPECT_EQ(b.yuv.width, 96);
    EXPECT_TRUE(a.yuv.y == b.yuv.y && a.yuv.u == b.yuv.u && a.yuv.v == b.yuv.v) << "frame " << i;
    EXPECT_TRUE(a.image == b.image) << "frame " << i;
    EXPECT_TRUE(a.snapshot == b.snapshot) << "frame " << i;
    EXPECT_EQ(b.image.empty(), i != 2);      // the contact-sheet tile
    EXPECT_EQ(b.snapshot.empty(), i != 1);   // the snapshot
  }
  // The frames differ from one another (the robot moves): the comparison means something.
  EXPECT_FALSE(processes[0].yuv.y == processes[3].yuv.y);

  // Now that this process has contexts, processes are asked for in vain: threads draw.
  ASSERT_TRUE(render::OffscreenContext::made_in_this_process());
  FrameWorkers late(2, 32, 32, render::RenderSettings{}, false, FrameWorkers::DrawIn::Processes, &robot());
  EXPECT_EQ(late.where(), FrameWorkers::DrawIn::Threads);
  EXPECT_THROW(DrawingProcess(32, 32, render::RenderSettings{}, false, &robot()), render::RenderError);
}

}  // namespace
}  // namespace pronk::app
