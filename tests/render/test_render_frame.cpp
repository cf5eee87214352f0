// An OSMesa frame of the standing robot: not blank, the robot's orange shell around the
// image centre, sky and ground told apart; and the same scene renders to the same pixels.
#include <gtest/gtest.h>

#include <filesystem>

#include "model/robot_model.h"
#include "render/offscreen_context.h"
#include "render/scene_renderer.h"
#include "standing_pose.h"

namespace pronk::render {
namespace {

constexpr int kWidth = 320, kHeight = 240;

// The shell's rgba is (0.93, 0.45, 0.10): lit or in shade it stays a saturated orange,
// unlike the bluish sky, the grey ground and the grey legs.
bool is_orange(const std::uint8_t* p) { return p[0] > 110 && p[0] > p[1] + 45 && p[1] > p[2] + 20; }

struct Mean {
  double r = 0, g = 0, b = 0;
};
Mean mean_rgb(const Image& img, int y0, int y1) {
  Mean m;
  double n = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = 0; x < img.width; ++x) {
      const std::uint8_t* p = img.pixel(x, y);
      m.r += p[0];
      m.g += p[1];
      m.b += p[2];
      ++n;
    }
  m.r /= n;
  m.g /= n;
  m.b /= n;
  return m;
}

class RenderFrame : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { robot_ = new model::RobotModel(model::RobotModel::load_default()); }
  static void TearDownTestSuite() { delete robot_; }

  Image render(const RenderSettings& settings = {}) {
    OffscreenContext context(kWidth, kHeight);
    SceneRenderer renderer(settings);
    const auto pose = testing::standing_pose(*robot_);
    Scene scene;
    scene.robot = robot_;
    scene.base_pose = pose.base_pose;
    scene.q = pose.q;
    Camera camera;
    camera.target = Eigen::Vector3d(0, 0, 0.3);
    renderer.render(scene, camera, kWidth, kHeight);
    return context.read_pixels();
  }

  static model::RobotModel* robot_;
};
model::RobotModel* RenderFrame::robot_ = nullptr;

TEST_F(RenderFrame, StandingRobotIsDrawnAroundTheCentre) {
  const Image img = render();
  ASSERT_EQ(img.width, kWidth);
  ASSERT_EQ(img.height, kHeight);
  std::filesystem::create_directories(std::filesystem::path(PRONK_BINARY_DIR) / "test_output");
  write_png(img, std::filesystem::path(PRONK_BINARY_DIR) / "test_output" / "standing.png");

  // Not blank: the picture has contrast.
  int lo = 255, hi = 0;
  for (std::uint8_t v : img.rgb) {
    lo = std::min<int>(lo, v);
    hi = std::max<int>(hi, v);
  }
  EXPECT_GT(hi - lo, 120);

  // The shell covers a plausible area (a 0.6 m body 2.2 m away fills a few percent of the
  // frame, not a dot and not the whole frame), centred near the image centre.
  long count = 0;
  double cx = 0, cy = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x)
      if (is_orange(img.pixel(x, y))) {
        ++count;
        cx += x;
        cy += y;
      }
  const double fraction = double(count) / (kWidth * kHeight);
  EXPECT_GT(fraction, 0.02);
  EXPECT_LT(fraction, 0.30);
  ASSERT_GT(count, 0);
  cx /= count;
  cy /= count;
  EXPECT_NEAR(cx, kWidth / 2.0, kWidth * 0.15);
  EXPECT_NEAR(cy, kHeight / 2.0, kHeight * 0.2);

  // Sky at the top is bluer and darker-blue than the ground at the bottom.
  const Mean sky = mean_rgb(img, 0, kHeight / 10), ground = mean_rgb(img, kHeight * 9 / 10, kHeight);
  EXPECT_GT(sky.b - sky.r, 25);
  EXPECT_LT(std::abs(ground.b - ground.r), 20);
  EXPECT_GT(std::abs(sky.r - ground.r) + std::abs(sky.g - ground.g) + std::abs(sky.b - ground.b), 40);
}

TEST_F(RenderFrame, SameSceneGivesSamePixels) {
  EXPECT_TRUE(render() == render());
}

TEST_F(RenderFrame, ShadowDarkensTheGroundUnderTheRobot) {
  RenderSettings no_shadow;
  no_shadow.shadows = false;
  const Image with = render(), without = render(no_shadow);
  // The shadow only removes light: summed over the lower half it is clearly darker.
  long diff = 0;
  for (int y = kHeight / 2; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) diff += int(without.pixel(x, y)[1]) - int(with.pixel(x, y)[1]);
  EXPECT_GT(diff, 20L * 500);
}

}  // namespace
}  // namespace pronk::render
