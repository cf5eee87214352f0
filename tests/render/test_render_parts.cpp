// The parts of pronk_render that need no GL context: camera views and their parsing,
// the follow camera, contact sheets, PNG files, atomic output files, the scene batch, the
// video writer's refusals and its colours (RGB to yuv420p and back).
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
#include "render/yuv_frame.h"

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
  // Its own temporary only: the folder is shared with tests that may be writing theirs
  // (AtomicFile's) at this moment under ctest -j.
  std::string own_temporary = ".";
  own_temporary += p.filename().string() + ".partial";
  for (const auto& e : fs::directory_iterator(p.parent_path()))
    EXPECT_NE(e.path().filename().string().rfind(own_temporary, 0), 0u) << e.path();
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

// A picture with every kind of colour: red across, green down, blue in hard diagonal stripes.
Image colourful(int w, int h) {
  Image img(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = img.pixel(x, y);
      p[0] = std::uint8_t((x * 255) / (w - 1));
      p[1] = std::uint8_t((y * 255) / (h - 1));
      p[2] = std::uint8_t(((x + y) % 16 < 8) ? 230 : 20);
    }
  return img;
}

TEST(YuvFrame, IsBt601LimitedRangeFromEitherBufferOrder) {
  const Image img = colourful(64, 48);
  YuvFrame yuv;
  rgb_to_yuv420(img, yuv);
  ASSERT_EQ(yuv.y.size(), 64u * 48u);
  ASSERT_EQ(yuv.u.size(), 32u * 24u);
  for (int y = 0; y < 48; ++y)
    for (int x = 0; x < 64; ++x) {
      const std::uint8_t* p = img.pixel(x, y);
      const double luma = 16 + 219.0 * (0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2]) / 255.0;
      ASSERT_NEAR(yuv.y[y * 64 + x], luma, 1.0) << x << "," << y;
    }
  for (int y = 0; y < 24; ++y)
    for (int x = 0; x < 32; ++x) {
      double r = 0, g = 0, b = 0;
      for (int k = 0; k < 4; ++k) {
        const std::uint8_t* p = img.pixel(2 * x + k % 2, 2 * y + k / 2);
        r += p[0] / 4.0;
        g += p[1] / 4.0;
        b += p[2] / 4.0;
      }
      ASSERT_NEAR(yuv.u[y * 32 + x], 128 + 224.0 * (-0.168736 * r - 0.331264 * g + 0.5 * b) / 255.0, 1.0);
      ASSERT_NEAR(yuv.v[y * 32 + x], 128 + 224.0 * (0.5 * r - 0.418688 * g - 0.081312 * b) / 255.0, 1.0);
    }
  // OSMesa's buffer: RGBA with the bottom row first gives the same planes.
  std::vector<std::uint8_t> rgba(64 * 48 * 4);
  for (int y = 0; y < 48; ++y)
    for (int x = 0; x < 64; ++x) {
      std::copy_n(img.pixel(x, y), 3, &rgba[((47 - y) * 64 + x) * 4]);
      rgba[((47 - y) * 64 + x) * 4 + 3] = 255;
    }
  YuvFrame from_rgba;
  rgba_bottom_up_to_yuv420(rgba.data(), 64, 48, from_rgba);
  EXPECT_EQ(from_rgba.y, yuv.y);
  EXPECT_EQ(from_rgba.u, yuv.u);
  EXPECT_EQ(from_rgba.v, yuv.v);
  EXPECT_THROW(rgba_bottom_up_to_yuv420(rgba.data(), 63, 48, from_rgba), RenderError);
  EXPECT_THROW(rgb_to_yuv420(Image(64, 47), from_rgba), RenderError);
}

// Lossless x264 (crf 0) leaves only the colour conversion: what libavcodec decodes (and
// libswscale turns back into RGB) must be the picture that went in, to a few levels
// where the chroma's 2x2 blocks straddle an edge.
TEST(VideoWriter, ColoursSurviveTheRoundTrip) {
  const fs::path p = scratch("colours.mp4");
  const Image img = colourful(64, 48);
  VideoSettings s;
  s.width = 64;
  s.height = 48;
  s.crf = 0;
  {
    VideoWriter w(p, s);
    for (int i = 0; i < 3; ++i) w.add_frame(img);
    w.finish();
  }
  const auto frames = decode_video(p);
  ASSERT_EQ(frames.size(), 3u);
  // Away from the stripes' edges (whose 2x2 chroma blocks mix both sides) every pixel
  // comes back within a few levels.
  int checked = 0;
  double sum = 0;
  for (int y = 0; y < 48; y += 2)
    for (int x = 0; x < 64; x += 2) {
      const int phase = (x + y) % 16;
      if (phase < 2 || (phase > 5 && phase < 10) || phase > 13) continue;
      for (int c = 0; c < 3; ++c) {
        const int e = std::abs(int(frames[1].pixel(x, y)[c]) - int(img.pixel(x, y)[c]));
        ASSERT_LE(e, 6) << x << "," << y << " channel " << c;
        sum += e;
      }
      ++checked;
    }
  EXPECT_GT(checked, 200);
  EXPECT_LT(sum / (3 * checked), 2.0);
  // A flat colour has no edges: it comes back to within rounding.
  Image flat(64, 48);
  for (std::size_t i = 0; i < flat.rgb.size(); i += 3) {
    flat.rgb[i] = 200;
    flat.rgb[i + 1] = 90;
    flat.rgb[i + 2] = 40;
  }
  {
    VideoWriter w(p, s);
    w.add_frame(flat);
    w.finish();
  }
  const auto back = decode_video(p);
  ASSERT_EQ(back.size(), 1u);
  for (std::size_t i = 0; i < flat.rgb.size(); ++i) ASSERT_NEAR(back[0].rgb[i], flat.rgb[i], 3) << i;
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
