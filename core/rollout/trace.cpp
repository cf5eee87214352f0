#include "rollout/trace.h"

#include <cmath>
#include <cstdio>

#include "io/atomic_file.h"
#include "rollout/attitude.h"

namespace pronk::rollout {
namespace {

constexpr std::array<const char*, 3> kJointNames = {"HAA", "HFE", "KFE"};
constexpr std::array<const char*, 4> kLegs = {"LF", "RF", "LH", "RH"};

// Roll, pitch, yaw (Z-Y-X) of an orientation [rad].
Eigen::Vector3d rpy(const Eigen::Quaterniond& q) {
  const Eigen::Matrix3d R = q.toRotationMatrix();
  return {roll_of(R), pitch_of(R), heading_of(R)};
}

void add_xyz(std::vector<std::string>& c, const std::string& stem, const char* unit) {
  for (const char* axis : {"x", "y", "z"}) c.push_back(stem + "_" + axis + "_" + unit);
}

int role_code(control::LegRole r) {
  switch (r) {
    case control::LegRole::Support: return 0;
    case control::LegRole::Swing: return 1;
    case control::LegRole::SearchingContact: return 2;
    case control::LegRole::Slipping: return 3;
  }
  return -1;
}

}  // namespace

TraceRecorder::TraceRecorder() {
  auto& c = columns_;
  c = {"time_s", "gait_time_s", "cmd_forward_mps", "cmd_lateral_mps", "cmd_yaw_rate_radps"};
  for (const char* who : {"plan", "est", "true"}) {
    const std::string w(who);
    add_xyz(c, w + "_base_pos", "m");
    c.push_back(w + "_roll_rad");
    c.push_back(w + "_pitch_rad");
    c.push_back(w + "_yaw_rad");
    add_xyz(c, w + "_base_vel", "mps");
    add_xyz(c, w + "_base_angvel", "radps");
  }
  add_xyz(c, "acted_base_pos", "m");   // est_base_pos through the controller's position filter
  // What the virtual model's integral action adds (control/load_integral.h).
  c.insert(c.end(), {"load_integral_force_n", "load_integral_roll_nm", "load_integral_pitch_nm"});
  for (const char* leg : kLegs)
    for (const char* j : kJointNames) {
      const std::string n = std::string(leg) + "_" + j;
      for (const char* col : {"_q_rad", "_dq_radps", "_tau_desired_nm", "_tau_applied_nm", "_power_w"})
        c.push_back(n + col);
    }
  for (const char* leg : kLegs) {
    const std::string n(leg);
    c.push_back(n + "_phase");
    c.push_back(n + "_planned_stance");
    c.push_back(n + "_contact_sensed");
    c.push_back(n + "_role");   // 0 support, 1 swing, 2 searching contact, 3 slipping
    add_xyz(c, n + "_force_desired", "n");
    add_xyz(c, n + "_force_measured", "n");
    add_xyz(c, n + "_foot_pos", "m");
    add_xyz(c, n + "_foot_target", "m");
  }
}

void TraceRecorder::record(const Simulation& sim) {
  if (!sim.ticked()) return;
  std::vector<double> v;
  v.reserve(columns_.size());
  const auto& tick = sim.controller().last();
  const auto& m = sim.measurement();
  const auto& s = sim.state();
  const motion::Command cmd = sim.command();
  v.insert(v.end(), {sim.time_s(), sim.gait_time_s(), cmd.forward_mps, cmd.lateral_mps, cmd.yaw_rate_radps});
  auto add3 = [&v](const Eigen::Vector3d& x) { v.insert(v.end(), {x.x(), x.y(), x.z()}); };
  const auto& body = tick.plan.body;
  add3(body.position); add3(rpy(body.orientation)); add3(body.linear_velocity); add3(body.angular_velocity);
  add3(m.base_position); add3(rpy(m.base_orientation)); add3(m.base_linear_velocity); add3(m.base_angular_velocity);
  add3(s.base_pose.translation()); add3(rpy(s.base_orientation)); add3(s.base_linear_velocity);
  add3(s.base_angular_velocity);
  add3(tick.base_position);
  const auto& vmc = sim.controller().params().vmc;
  v.insert(v.end(), {vmc.ki_vertical * tick.load_integral.height, vmc.ki_roll * tick.load_integral.roll,
                     vmc.ki_pitch * tick.load_integral.pitch});
  const auto& act = sim.actuators().state();
  for (int i = 0; i < model::kNumJoints; ++i)
    v.insert(v.end(), {s.q[i], s.dq[i], act.desired[i], act.applied[i], act.applied[i] * s.dq[i]});
  for (int leg = 0; leg < 4; ++leg) {
    const auto& lp = tick.plan.legs[leg];
    v.push_back(lp.phase);
    v.push_back(lp.state == gait::LegState::Stance ? 1.0 : 0.0);
    v.push_back(m.foot_contact[leg] ? 1.0 : 0.0);
    v.push_back(role_code(tick.contact[leg].role));
    add3(tick.foot_force[leg]);
    add3(s.feet[leg].force);
    add3(s.feet[leg].position);
    add3(lp.foot_position);
  }
  values_.insert(values_.end(), v.begin(), v.end());
  ++rows_;
}

std::string TraceRecorder::csv() const {
  std::string out;
  for (std::size_t i = 0; i < columns_.size(); ++i) {
    out += columns_[i];
    out += i + 1 < columns_.size() ? ',' : '\n';
  }
  char buf[32];
  const std::size_t n = columns_.size();
  for (std::size_t i = 0; i < values_.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%.6g", values_[i]);
    out += buf;
    out += (i + 1) % n != 0 ? ',' : '\n';
  }
  return out;
}

void TraceRecorder::write(const std::filesystem::path& path) const { io::write_file_atomically(path, csv()); }

}  // namespace pronk::rollout
