// The telemetry CSV (pronk eval --trace): one row per control tick with every column
// named, values that agree with the simulation they came from, and an atomic write that
// reports a bad path.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "io/atomic_file.h"
#include "preset/preset.h"
#include "rollout/metrics.h"
#include "rollout/trace.h"

using namespace pronk;

namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) out.push_back(cell);
  return out;
}

}  // namespace

TEST(Trace, OneRowPerControlTickThatAgreesWithTheSimulation) {
  const model::RobotModel robot = model::RobotModel::load_default();
  const rollout::Setup setup =
      preset::load(std::filesystem::path(PRONK_SOURCE_DIR) / "presets" / "walking_trot.json").setup();
  rollout::TraceRecorder trace;
  int ticks = 0;
  double last_true_z = 0.0, last_time = 0.0;
  rollout::RolloutOptions o{2.0, true, {}};
  o.on_step = [&](const rollout::Simulation& s) {
    trace.record(s);
    if (s.ticked()) {
      ++ticks;
      last_true_z = s.state().base_pose.translation().z();
      last_time = s.time_s();
    }
  };
  rollout::run_rollout(robot, setup, o);
  EXPECT_EQ(trace.rows(), static_cast<std::size_t>(ticks));
  EXPECT_NEAR(static_cast<double>(ticks), 2.0 * setup.control.control_rate_hz, 2.0);

  std::istringstream csv(trace.csv());
  std::string line;
  ASSERT_TRUE(std::getline(csv, line));
  const auto header = split(line);
  EXPECT_EQ(header, trace.columns());
  auto col = [&](const std::string& name) {
    const auto it = std::find(header.begin(), header.end(), name);
    EXPECT_NE(it, header.end()) << name;
    return static_cast<std::size_t>(it - header.begin());
  };
  const std::size_t t = col("time_s"), z = col("true_base_pos_z_m"), est_z = col("est_base_pos_z_m"),
                    stance = col("LF_planned_stance"), fz = col("LF_force_measured_z_n"),
                    tau = col("RH_KFE_tau_applied_nm"), power = col("RH_KFE_power_w"),
                    dq = col("RH_KFE_dq_radps");
  std::vector<std::vector<double>> rows;
  while (std::getline(csv, line)) {
    const auto cells = split(line);
    ASSERT_EQ(cells.size(), header.size());
    std::vector<double> v;
    for (const auto& c : cells) v.push_back(std::stod(c));
    rows.push_back(v);
  }
  ASSERT_EQ(rows.size(), trace.rows());
  int stance_rows = 0;
  double stance_force = 0.0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (i > 0) EXPECT_GT(rows[i][t], rows[i - 1][t]);
    EXPECT_NEAR(rows[i][z], rows[i][est_z], 0.03);   // the estimate follows the truth
    EXPECT_TRUE(rows[i][stance] == 0.0 || rows[i][stance] == 1.0);
    EXPECT_NEAR(rows[i][power], rows[i][tau] * rows[i][dq], 1e-3 + 1e-4 * std::abs(rows[i][power]));
    if (rows[i][stance] == 1.0) {
      ++stance_rows;
      stance_force += rows[i][fz];
    }
  }
  EXPECT_NEAR(rows.back()[t], last_time, 1e-6);
  EXPECT_NEAR(rows.back()[z], last_true_z, 1e-5);
  // A stance foot of a walking trot carries about half of the robot's weight.
  ASSERT_GT(stance_rows, 100);
  EXPECT_NEAR(stance_force / stance_rows, 0.5 * robot.total_mass() * 9.81, 0.25 * robot.total_mass() * 9.81);
}

TEST(Trace, WritesAtomicallyAndNamesABadPath) {
  rollout::TraceRecorder trace;
  const auto dir = std::filesystem::temp_directory_path() / ("pronk_trace_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  trace.write(dir / "t.csv");
  std::ifstream in(dir / "t.csv");
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(split(header), trace.columns());
  try {
    trace.write(dir / "missing" / "t.csv");
    FAIL() << "no error for a missing folder";
  } catch (const io::IoError& e) {
    EXPECT_NE(std::string(e.what()).find("missing"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

// acted_base_pos is what the controller acted on: the estimate itself with the position
// filter off, and with it on the estimate without its tick-to-tick jitter.
TEST(Trace, RecordsTheBasePositionTheControllerActedOn) {
  const model::RobotModel robot = model::RobotModel::load_default();
  rollout::Setup setup = preset::load(std::filesystem::path(PRONK_SOURCE_DIR) / "presets" / "walking_trot.json").setup();
  setup.simulation.sensor = rollout::SensorNoise::robot_like();
  setup.simulation.seed = 3;
  // The summed tick-to-tick change of the estimated and of the acted-on height, and the
  // largest gap between the two.
  struct Heights {
    double est_change = 0.0, acted_change = 0.0, largest_gap = 0.0;
  };
  auto heights = [&](double tau) {
    setup.control.base_position_filter_s = tau;
    rollout::TraceRecorder trace;
    rollout::RolloutOptions o{2.0, true, {}};
    o.on_step = [&](const rollout::Simulation& s) { trace.record(s); };
    rollout::run_rollout(robot, setup, o);
    const auto& c = trace.columns();
    const std::size_t n = c.size();
    const auto est = std::find(c.begin(), c.end(), "est_base_pos_z_m") - c.begin();
    const auto acted = std::find(c.begin(), c.end(), "acted_base_pos_z_m") - c.begin();
    EXPECT_LT(static_cast<std::size_t>(acted), n);
    const auto& v = trace.values();
    Heights h;
    for (std::size_t r = 1; r < trace.rows(); ++r) {
      h.est_change += std::abs(v[r * n + est] - v[(r - 1) * n + est]);
      h.acted_change += std::abs(v[r * n + acted] - v[(r - 1) * n + acted]);
      h.largest_gap = std::max(h.largest_gap, std::abs(v[r * n + acted] - v[r * n + est]));
    }
    return h;
  };
  const Heights off = heights(0.0);
  EXPECT_EQ(off.largest_gap, 0.0);
  EXPECT_EQ(off.est_change, off.acted_change);
  const Heights on = heights(0.02);
  EXPECT_GT(on.largest_gap, 0.001);
  EXPECT_LT(on.acted_change, 0.5 * on.est_change) << "the filter takes the jitter out";
}

// The load integral's columns: zeros while it is off; with it on, under a 4.5 kg payload
// (44 N) the model lacks, a lift that has grown past 20 N after 6 s and never passed its
// bound (half the robot's weight).
TEST(Trace, RecordsWhatTheLoadIntegralAdds) {
  const model::RobotModel robot = model::RobotModel::load_default();
  rollout::Scenario heavy;   // the stress suite's payload at severity 1.5
  heavy.payload_kg = 1.5 * robot.figures().payload_kg;
  heavy.payload_offset_m = robot.figures().payload_offset_m;
  ASSERT_DOUBLE_EQ(heavy.payload_kg, 4.5);
  rollout::Setup setup = preset::load(std::filesystem::path(PRONK_SOURCE_DIR) / "presets" / "walking_trot.json").setup();
  auto lift = [&](bool on) {
    auto& v = setup.control.vmc;
    v.ki_vertical = on ? v.vertical.kp : 0.0;
    v.ki_roll = on ? v.roll.kp : 0.0;
    v.ki_pitch = on ? v.pitch.kp : 0.0;
    rollout::TraceRecorder trace;
    rollout::run_scenario(robot, setup, heavy, 6.0, [&](const rollout::Simulation& s) { trace.record(s); });
    const auto& c = trace.columns();
    const auto col = std::find(c.begin(), c.end(), "load_integral_force_n") - c.begin();
    EXPECT_NE(std::find(c.begin(), c.end(), "load_integral_pitch_nm"), c.end());
    std::vector<double> out;
    for (std::size_t r = 0; r < trace.rows(); ++r) out.push_back(trace.values()[r * c.size() + col]);
    return out;
  };
  for (double f : lift(false)) ASSERT_EQ(f, 0.0);
  const auto on = lift(true);
  ASSERT_FALSE(on.empty());
  EXPECT_GT(on.back(), 20.0);
  EXPECT_LE(*std::max_element(on.begin(), on.end()), 0.5 * robot.total_mass() * 9.81 + 1e-9);
}
