#pragma once
// Test helper: a known base trajectory and footstep pattern for StarlETH, sampled at the
// physics step, with the joint angles the feet imply (inverse kinematics) and the true
// base motion an IMU would see. The base follows a constant velocity plus sinusoidal
// sway, bob, roll, pitch and yaw; feet either all stand or trot (diagonal pairs, stance
// feet fixed in the world, swing feet on a smooth arc to the next foothold below the hip).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>

#include "model/robot_model.h"

namespace pronk::estimate::test_support {

struct Motion {
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  // mean base velocity, world [m/s]
  double hip_height_m = 0.42;
  double bob_m = 0.0, sway_m = 0.0;                     // vertical and lateral amplitudes
  double roll_rad = 0.0, pitch_rad = 0.0, yaw_rad = 0.0;  // amplitudes of the oscillations
  double frequency_hz = 1.0;                            // of bob, roll and pitch; sway and yaw at half
  bool trot = false;                                    // false: all four feet stand
  double cycle_s = 0.6, duty = 0.6;                     // of the trot
  // A slip: the stance of `slip_leg` that is on the ground at slip_start_s slides at
  // slip_velocity for slip_duration_s (within that stance), and the foot lifts off from
  // where it slid to. slip_leg < 0: no slip.
  int slip_leg = -1;
  double slip_start_s = 0.0, slip_duration_s = 0.0;
  Eigen::Vector3d slip_velocity = Eigen::Vector3d::Zero();
};

struct Sample {
  double time_s = 0.0;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();          // world
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();  // world, the rate that turns the last orientation into this one
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();      // world, the velocity change of the last step / dt
  std::array<Eigen::Vector3d, 4> feet{};                       // world
  model::JointVector q = model::JointVector::Zero();
  std::array<bool, 4> contact{};
};

class SyntheticRobot {
 public:
  SyntheticRobot(const model::RobotModel& model, const Motion& motion, double dt);
  // The sample at time step k (k = 0 is the start; k >= 1 have finite differences).
  Sample sample(int k) const;
  double dt() const { return dt_; }

 private:
  Eigen::Isometry3d pose(double t) const;
  Eigen::Vector3d velocity(double t) const;
  Eigen::Vector3d foot(int leg, double t) const;
  Eigen::Vector3d foothold(int leg, double t) const;   // on the ground below the hip at time t
  bool in_stance(int leg, double t) const;
  // How far stance `cycle` of `leg` has slid by time t (Motion::slip_leg).
  Eigen::Vector3d slid(int leg, double cycle, double t) const;
  const model::RobotModel& model_;
  Motion m_;
  double dt_;
};

}  // namespace pronk::estimate::test_support
