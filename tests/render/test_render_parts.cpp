// The parts of pronk_render that need no GL context: camera views and their parsing,
// the follow camera, contact sheets, PNG files, atomic output files, the scene batch, and the
// video writer's refusals.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "render/atomic_file.h"
#include "render/camera.h"
#include "render/contact_sheet.h"
#include "render/image.h"
#include "render/scene_batch.h"
#include "render/scene_from_state.h"
#include "render/video_writer.h"

namespace pronk::render {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::path(PRONK_BINARY_DIR) / "test_output" / "render_parts";
  fs::create_directories(dir);
  return dir / name;
}

TEST(CameraView, ParsesNamedViewsAndNumbers) {
  EXPECT_EQ(parse_camera_view("side")->azimuth_deg, 90);
  const auto v = parse_camera_view("3.5,-30,20");
  ASSERT_TRUE(v);
  EXPECT_DOUBLE_EQ(v->distance_m, 3.5);
  EXPECT_DOUBLE_EQ(v->azimuth_deg, -30);
  EXPECT_DOUBLE_EQ(v->elevation_deg, 20);
  for (const char* bad : {"", "sideways", "2,45", "2,45,10,1", "0.1,0,10", "2,0,95", "2,0,-20", "2;0;10", "nan,0,10"})
    EXPECT_FALSE(parse_camera_view(bad)) << bad;
}

TEST(Camera, EyeIsDistanceAwayAtAzimuthAndElevation) {
  Camera c;
  c.target = Eigen::Vector3d(1, 2, 0.3);
  c.view.distance_m = 2;
  c.view.azimuth_deg = 90;
  c.view.elevation_deg = 30;
  const Eigen::Vector3d e = c.eye();
  EXPECT_NEAR((e - c.target).norm(), 2, 1e-12);
  EXPECT_NEAR(e.x(), 1, 1e-12);                 // azimuth 90: on the +y side
  EXPECT_NEAR(e.z() - 0.3, 2 * 0.5, 1e-12);     // sin 30
  // The target projects to the image centre.
  const Eigen::Vector4f clip = c.projection_matrix(16.0 / 9) * c.view_matrix() *
                               Eigen::Vector4f(1, 2, 0.3f, 1);
  EXPECT_NEAR(clip.x() / clip.w(), 0, 1e-5);
  EXPECT_NEAR(clip.y() / clip.w(), 0, 1e-5);
}

TEST(FollowCamera, SnapsFirstThenLagsBehind) {
  FollowCamera f(CameraView{}, 0.3, 0.25);
  EXPECT_NEAR(f.update(Eigen::Vector3d(1, 0, 0.4), 0.0).target.x(), 1, 1e-12);
  const Camera c = f.update(Eigen::Vector3d(2, 0, 0.5), 0.25);
  EXPECT_NEAR(c.target.x(), 1 + (1 - std::exp(-1.0)), 1e-12);  // one time constant
  EXPECT_DOUBLE_EQ(c.target.z(), 0.3);                           // height stays
}

TEST(ContactSheet, PicksSpreadEvenlyWithFirstAndLast) {
  EXPECT_EQ(contact_sheet_picks(60, 4), (std::vector<int>{0, 20, 39, 59}));
  EXPECT_EQ(contact_sheet_picks(3, 12), (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(contact_sheet_picks(10, 1), (std::vector<int>{0}));
  EXPECT_TRUE(contact_sheet_picks(0, 5).empty());
}

TEST(ContactSheet, DownscaleAveragesAndSheetLaysOutTiles) {
  Image img(4, 2);
  for (int x = 0; x < 4; ++x)
    for (int y = 0; y < 2; ++y) img.pixel(x, y)[0] = static_cast<std::uint8_t>(x < 2 ? 100 : 200);
  const Image half = downscale(img, 2);
  ASSERT_EQ(half.width, 2);
  ASSERT_EQ(half.height, 1);
  EXPECT_EQ(half.pixel(0, 0)[0], 100);
  EXPECT_EQ(half.pixel(1, 0)[0], 200);
  const Image sheet = contact_sheet({img, img, img}, 2, 4, 1);
  EXPECT_EQ(sheet.width, 2 * 4 + 3);
  EXPECT_EQ(sheet.height, 2 * 2 + 3);
  EXPECT_EQ(sheet.pixel(1, 1)[0], 100);   // first tile's first pixel after the gap
  EXPECT_EQ(sheet.pixel(9, 6)[0], 255);   // the empty fourth cell stays white
  EXPECT_THROW(contact_sheet({}, 2, 4), RenderError);
  EXPECT_THROW(contact_sheet({img, Image(3, 3)}, 2, 4), RenderError);
}

TEST(Png, RoundTripsAndLeavesNoTemporaryFile) {
  Image img(3, 2);
  for (std::size_t i = 0; i < img.rgb.size(); ++i) img.rgb[i] = static_cast<std::uint8_t>(i * 13);
  const fs::path p = scratch("roundtrip.png");
  write_png(img, p);
  EXPECT_TRUE(read_png(p) == img);
  for (const auto& e : fs::directory_iterator(p.parent_path()))
    EXPECT_EQ(e.path().filename().string().find(".partial"), std::string::npos) << e.path();
  EXPECT_THROW(write_png(img, scratch("no/such/folder.png")), RenderError);
  EXPECT_THROW(read_png(scratch("missing.png")), RenderError);
}

TEST(AtomicFile, RemovesTheTemporaryUnlessCommitted) {
  const fs::path final_path = scratch("atomic.txt");
  fs::remove(final_path);
  fs::path temp;
  {
    AtomicFile f(final_path);
    temp = f.temp_path();
    std::ofstream(temp) << "half";
    EXPECT_TRUE(fs::exists(temp));
  }
  EXPECT_FALSE(fs::exists(temp));
  EXPECT_FALSE(fs::exists(final_path));
  {
    AtomicFile f(final_path);
    std::ofstream(f.temp_path()) << "whole";
    f.commit();
  }
  EXPECT_TRUE(fs::exists(final_path));
  EXPECT_THROW(check_writable(scratch("missing/x.png")), RenderError);
  EXPECT_THROW(check_writable(scratch("")), RenderError);  // the folder itself
}

TEST(VideoWriter, RefusesOddSizesAndBadRatesWithoutAFile) {
  const fs::path p = scratch("refused.mp4");
  fs::remove(p);
  VideoSettings s;
  s.width = 321;
  s.height = 240;
  EXPECT_THROW(VideoWriter(p, s), RenderError);
  s.width = 320;
  s.fps = 0;
  EXPECT_THROW(VideoWriter(p, s), RenderError);
  EXPECT_FALSE(fs::exists(p));
}

TEST(VideoWriter, UnfinishedVideoLeavesNoFile) {
  const fs::path p = scratch("unfinished.mp4");
  fs::remove(p);
  VideoSettings s;
  s.width = 64;
  s.height = 48;
  {
    VideoWriter w(p, s);
    w.add_frame(Image(64, 48));
    EXPECT_THROW(w.add_frame(Image(32, 32)), RenderError);
  }
  EXPECT_FALSE(fs::exists(p));
  for (const auto& e : fs::directory_iterator(p.parent_path()))
    EXPECT_EQ(e.path().filename().string().find("unfinished"), std::string::npos) << e.path();
}

TEST(SceneBatch, HoldsEveryVisualShapeOfTheRobotAndMarksCasters) {
  const auto robot = model::RobotModel::load_default();
  const UnitMeshes meshes;
  Scene scene;
  scene.robot = &robot;
  SceneBatch batch;
  build_scene_batch(scene, meshes, batch);
  std::size_t expected = 0;
  for (const auto& link : robot.geometry())
    for (const auto& s : link.visuals) {
      const MeshData& m = s.kind == model::Shape::Kind::Box      ? meshes.box
                          : s.kind == model::Shape::Kind::Sphere ? meshes.sphere
                                                                  : meshes.cylinder;
      expected += m.indices.size();
    }
  EXPECT_EQ(batch.indices.size(), expected);
  EXPECT_EQ(batch.caster_index_count, expected);
  // An arrow and a trail add geometry that casts no shadow.
  scene.arrows.push_back({Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, 0.2), {1, 1, 1, 1}});
  scene.trails.push_back({{Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0.1, 0, 0.05), Eigen::Vector3d(0.2, 0, 0)}, {1, 0, 0, 1}});
  build_scene_batch(scene, meshes, batch);
  EXPECT_EQ(batch.caster_index_count, expected);
  EXPECT_GT(batch.indices.size(), expected);
  // The robot's geometry sits around its base: the shell's top near 0.06 + 0.05 m.
  float top = -1;
  for (int v = 0; v < batch.caster_vertex_count; ++v)
    top = std::max(top, batch.vertices[std::size_t(v) * SceneBatch::kFloatsPerVertex + 2]);
  EXPECT_NEAR(top, 0.11, 0.01);
}

TEST(FootTrails, KeepTheLastSecondsAndRestartOnReset) {
  FootTrails trails(1.0);
  sim::RobotState s;
  for (int i = 0; i <= 30; ++i) {
    s.time_s = i * 0.1;
    s.feet[0].position = Eigen::Vector3d(i * 0.1, 0, 0);
    trails.add(s);
  }
  auto t = trails.trails();
  ASSERT_EQ(t.size(), 4u);
  EXPECT_EQ(t[0].points.size(), 11u);  // 2.0 .. 3.0 s
  EXPECT_NEAR(t[0].points.front().x(), 2.0, 1e-9);
  s.time_s = 0;
  trails.add(s);
  EXPECT_EQ(trails.trails()[0].points.size(), 1u);
}

}  // namespace
}  // namespace pronk::render
