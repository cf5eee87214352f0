#pragma once
// A gait of one robot as a start for another: every dimensional number of a preset scaled
// by dynamic similarity (the same Froude number, Alexander 1984): lengths by the ratio λ
// of the robots' usable leg lengths, masses and forces by their mass ratio μ, times by
// sqrt(λ), speeds by sqrt(λ), torques by μ λ, and each gain so that the closed loop keeps
// its damping ratio and its natural frequency in units of the robot's own time. The
// optimizer's search box, scenarios, cost weights and targets scale with their parameters,
// so `pronk optimize` on the result searches the same space in the other robot's units.
//
// `pronk new --robot DIR --gait trot` writes StarlETH's trot scaled this way; scaling a
// preset onto its own robot changes nothing.
#include <Eigen/Core>

#include "model/robot_model.h"
#include "preset/preset.h"

namespace pronk::preset {

struct RobotScales {
  double length = 1;   // λ: usable leg length (HAA to foot, knee at its straightest allowed)
  double mass = 1;     // μ: total mass
  Eigen::Vector3d body_inertia = Eigen::Vector3d::Ones();   // whole robot about its CoM, per axis
  double leg_inertia = 1;   // one leg about its HFE joint, stretched
  // Limits are the robot's own, not similar: a relatively stronger robot keeps its margin.
  double clamp = 1;    // controller clamps
  double effort = 1;   // drives' torque (URDF effort)
  double time() const;      // sqrt(λ)
  double torque() const;    // μ λ
};

RobotScales robot_scales(const model::RobotModel& from, const model::RobotModel& to);

// `p` (a preset for `from`) scaled onto `to`, each value kept inside its valid range.
// Torque limits (the stance limit, the curriculum's) follow the robots' clamp and drive
// ratios instead of similarity.
Preset scale_to_robot(const Preset& p, const model::RobotModel& from, const model::RobotModel& to);

// The factor one parameter's value is multiplied by ("motion.swing_apex_m": λ, ...).
double scale_factor(std::string_view name, const RobotScales& s);

}  // namespace pronk::preset
