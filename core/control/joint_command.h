#pragma once
// What the controller sends the actuators each control tick, and how the actuators turn
// it into torque at every physics step. Stance legs are torque controlled (kp = kd = 0);
// swing legs are position controlled by the actuator's own PD (starleth.md), which runs
// at the physics rate rather than the 400 Hz of the controller, as a drive's inner loop.
#include "model/robot_model.h"

namespace pronk::control {

using model::JointVector;

struct JointCommand {
  JointVector tau_ff = JointVector::Zero();  // feed-forward torque [Nm]
  JointVector q_des = JointVector::Zero();   // position mode target [rad]
  JointVector dq_des = JointVector::Zero();  // [rad/s]
  JointVector kp = JointVector::Zero();      // [Nm/rad]
  JointVector kd = JointVector::Zero();      // [Nm s/rad]
};

inline JointVector actuator_torque(const JointCommand& c, const JointVector& q, const JointVector& dq) {
  return c.tau_ff + c.kp.cwiseProduct(c.q_des - q) + c.kd.cwiseProduct(c.dq_des - dq);
}

}  // namespace pronk::control
