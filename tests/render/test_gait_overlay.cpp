// The video overlay's gait diagram against the gait schedule: the planned stance bars'
// ends fall on the pixel columns that the APS values name, for a symmetric trot, a
// gallop whose bars wrap around the cycle's end, and a pattern with D_h != D_f; and the
// measured-contact strip drawn from the schedule's own stance lines up under the bars.
#include <gtest/gtest.h>

#include <cmath>

#include "gait/diagram.h"
#include "render/offscreen_context.h"
#include "render/overlay_renderer.h"
#include "render/scene_from_state.h"

namespace pronk::render {
namespace {

constexpr int kWidth = 1280, kHeight = 720;

struct ColourRun {
  int first, last;  // pixel columns, inclusive
};

bool near_colour(const std::uint8_t* p, const Eigen::Vector4f& c, int tolerance) {
  for (int k = 0; k < 3; ++k)
    if (std::abs(int(p[k]) - int(std::lround(c[k] * 255))) > tolerance) return false;
  return true;
}

// Runs of a leg's colour along row y of the diagram's axis. The white cursor (2 px) is
// seen through: a bar it crosses counts as one run.
std::vector<ColourRun> runs(const Image& img, const GaitDiagramLayout& l, int y, const Eigen::Vector4f& colour, int tolerance) {
  std::vector<ColourRun> out;
  bool in = false;
  const Eigen::Vector4f white(1, 1, 1, 1);
  for (int x = int(l.axis_x0) - 3; x <= int(l.axis_x1) + 3; ++x) {
    if (near_colour(img.pixel(x, y), white, 30)) continue;
    const bool hit = near_colour(img.pixel(x, y), colour, tolerance);
    if (hit && !in) out.push_back({x, x});
    if (hit) out.back().last = x;
    in = hit;
  }
  return out;
}

// A gait state whose cursor sits at cycle fraction `at` on every row.
gait::GaitState cursor_at(const gait::ApsParams& aps, double at) {
  gait::GaitState g;
  g.fore_phase = at;
  g.hind_phase = gait::wrap01(at - aps.lag_pair * aps.cycle_fore_s / aps.cycle_hind_s);
  return g;
}

// A cursor position at least 0.04 cycles away from every bar end, so it splits no end.
double free_cursor(const std::array<std::vector<gait::Interval>, gait::kNumLegs>& bars) {
  for (double at = 0.05; at < 0.96; at += 0.01) {
    bool clear = true;
    for (const auto& leg : bars)
      for (const auto& iv : leg) clear &= std::abs(at - iv.start) > 0.04 && std::abs(at - iv.end) > 0.04;
    if (clear) return at;
  }
  return 0.5;
}

Image draw(const gait::ApsParams& aps, const gait::GaitState& g, const gait::ContactStrip* strip) {
  OffscreenContext context(kWidth, kHeight);
  OverlayRenderer overlay(kHeight);
  OverlayInfo info;
  info.title = "test";
  info.aps = aps;
  info.gait = g;
  info.strip = strip;
  overlay.draw(info, kWidth, kHeight);
  return context.read_pixels();
}

void expect_bars_match(const gait::ApsParams& aps, const char* name) {
  SCOPED_TRACE(name);
  const auto bars = gait::stance_intervals(aps);
  const Image img = draw(aps, cursor_at(aps, free_cursor(bars)), nullptr);
  const GaitDiagramLayout l = OverlayRenderer::diagram_layout(kWidth, kHeight);
  ASSERT_GT(l.axis_x1 - l.axis_x0, 300) << "the axis should be hundreds of pixels wide at 720p";
  for (int leg = 0; leg < gait::kNumLegs; ++leg) {
    SCOPED_TRACE(gait::kLegNames[leg]);
    const int y = int((l.planned_y0[leg] + l.planned_y1[leg]) / 2);
    const auto found = runs(img, l, y, leg_colors()[leg], 2);
    ASSERT_EQ(found.size(), bars[leg].size());
    for (std::size_t i = 0; i < found.size(); ++i) {
      // A bar over [start, end) of the cycle covers the pixels from column(start) up to,
      // not including, column(end).
      EXPECT_NEAR(found[i].first, l.column(bars[leg][i].start), 1.0) << "bar " << i << " start";
      EXPECT_NEAR(found[i].last + 1, l.column(bars[leg][i].end), 1.0) << "bar " << i << " end";
    }
  }
}

TEST(GaitOverlay, TrotBarsSitWhereTheApsValuesSay) {
  expect_bars_match(gait::ApsParams{}, "walking trot");
}

TEST(GaitOverlay, WrappingGallopBarsAreSplitAtTheCycleEnd) {
  gait::ApsParams aps;
  aps.duty_fore = 0.35;
  aps.duty_hind = 0.45;
  aps.lag_fore = 0.15;
  aps.lag_pair = 0.6;
  aps.lag_hind = 0.2;  // RH from 0.8 to 1.25: drawn as [0, 0.25) and [0.8, 1)
  ASSERT_EQ(gait::stance_intervals(aps)[gait::RH].size(), 2u);
  expect_bars_match(aps, "gallop");
}

TEST(GaitOverlay, HindBarsUseTheHindCycle) {
  gait::ApsParams aps;
  aps.cycle_fore_s = 0.8;
  aps.cycle_hind_s = 0.7;
  aps.duty_fore = 0.6;
  aps.duty_hind = 0.4;
  aps.lag_fore = 0.3;
  aps.lag_pair = 0.3;  // LH starts at 0.3 * 0.8 / 0.7 of the hind cycle
  aps.lag_hind = 0.25;
  expect_bars_match(aps, "unsteady");
}

TEST(GaitOverlay, MeasuredStripFromTheScheduleLinesUpUnderTheBars) {
  gait::ApsParams aps;
  aps.duty_fore = aps.duty_hind = 0.6;
  aps.lag_fore = 0.5;
  aps.lag_pair = 0.25;
  aps.lag_hind = 0.5;
  // "Measurements" that follow the plan exactly, sampled at 240 Hz for 1.3 cycles.
  gait::ContactStrip strip;
  gait::GaitState g;
  for (double t = 0; t < 1.3 * aps.cycle_fore_s; t += 1.0 / 240) {
    g = gait::schedule_at(aps, t);
    std::array<bool, gait::kNumLegs> contact{};
    for (int leg = 0; leg < gait::kNumLegs; ++leg) contact[leg] = g.in_stance(leg);
    strip.add(aps, g, contact);
  }
  const Image img = draw(aps, g, &strip);
  const GaitDiagramLayout l = OverlayRenderer::diagram_layout(kWidth, kHeight);
  const auto bars = gait::stance_intervals(aps);
  const double cursor = l.column(gait::diagram_position(aps, g, 0));
  for (int leg = 0; leg < gait::kNumLegs; ++leg) {
    SCOPED_TRACE(gait::kLegNames[leg]);
    const int y = int((l.measured_y0[leg] + l.measured_y1[leg]) / 2);
    // The strip is the leg's colour at 80 % over the strip's grey (48, 52, 60).
    const Eigen::Vector4f grey(48 / 255.0f, 52 / 255.0f, 60 / 255.0f, 1.0f);
    const auto found = runs(img, l, y, 0.8f * leg_colors()[leg] + 0.2f * grey, 3);
    ASSERT_FALSE(found.empty());
    // Every measured run begins or ends at a planned bar end, the cursor, the strip's oldest
    // sample or the axis ends,
    // within one sample (the axis is 1/240 s / 0.8 s of 1 cycle: about 2 px) plus rounding.
    // (The oldest sample, just ahead of the cursor, begins the strip.)
    std::vector<double> edges = {l.axis_x0, l.axis_x1, cursor, l.column(strip.samples(leg).front().position)};
    for (const auto& iv : bars[leg]) {
      edges.push_back(l.column(iv.start));
      edges.push_back(l.column(iv.end));
    }
    for (const ColourRun& r : found) {
      double best_first = 1e9, best_last = 1e9;
      for (double e : edges) {
        best_first = std::min(best_first, std::abs(r.first - e));
        best_last = std::min(best_last, std::abs(r.last + 1 - e));
      }
      EXPECT_LE(best_first, 4.0) << "run " << r.first << ".." << r.last;
      EXPECT_LE(best_last, 4.0) << "run " << r.first << ".." << r.last;
    }
  }
}

}  // namespace
}  // namespace pronk::render
