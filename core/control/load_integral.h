#pragma once
// The integral of the body's posture error (height, roll, pitch) for the virtual model's
// ki gains (control/virtual_model.h). A load the model does not know, such as a payload
// off the trunk's centre, leaves the PD gains a steady error: 4.5 kg on StarlETH with
// kp_vertical 600 sinks the walking trot's body 8 cm in the first second and 16 cm by the
// fifth, its knees bend until they reach the 20 Nm clamp, and it falls (docs/results.md,
// session 24). The integral grows the wrench
// that holds the load instead.
//
// What is integrated is the error averaged over a gait cycle (a first-order filter with
// the cycle's duration), less a band: a flight gait's body runs centimetres below its
// planned height by design (the optimizer tuned it so), and integrating that away lifts
// it onto straighter legs that trip on the next bump. Inside the band the integral stays
// 0 and the gait is the one that was tuned.
//
// Anti-windup: nothing moves while fewer than two feet support the body (in flight, or on
// one foot, the force distribution cannot realise the wrench); the force added is bounded
// by half the robot's weight, its torques by that force at the support's edge (half the
// hips' spacing). A gain of 0 keeps its axis at 0, so turning a gain on live starts from
// nothing.
#include "control/virtual_model.h"

namespace pronk::control {

struct LoadIntegralLimits {
  double force_n = 0.0;          // |ki_vertical * height integral|
  double roll_torque_nm = 0.0;   // |ki_roll * roll integral|
  double pitch_torque_nm = 0.0;  // |ki_pitch * pitch integral|
};

class LoadIntegral {
 public:
  void reset() { *this = LoadIntegral{}; }

  // One control tick, `cycle_s` the gait cycle to average over; returns the integral (of
  // the averaged error beyond the band, over time) to give virtual_model.
  const PostureError& update(const PostureError& e, double dt, double cycle_s, int supporting_feet,
                             const VirtualModelGains& g, const LoadIntegralLimits& limits) {
    const bool supported = supporting_feet >= 2;
    if (supported) {
      const double a = dt / (cycle_s + dt);
      mean_.height += a * (e.height - mean_.height);
      mean_.roll += a * (e.roll - mean_.roll);
      mean_.pitch += a * (e.pitch - mean_.pitch);
    }
    step(integral_.height, mean_.height, g.integral_band_m, dt, supported, g.ki_vertical, limits.force_n);
    step(integral_.roll, mean_.roll, g.integral_band_rad, dt, supported, g.ki_roll, limits.roll_torque_nm);
    step(integral_.pitch, mean_.pitch, g.integral_band_rad, dt, supported, g.ki_pitch, limits.pitch_torque_nm);
    return integral_;
  }
  const PostureError& integral() const { return integral_; }

 private:
  static void step(double& x, double mean, double band, double dt, bool integrate, double ki, double limit) {
    if (!(ki > 0.0)) {
      x = 0.0;
      return;
    }
    const double beyond = mean > band ? mean - band : (mean < -band ? mean + band : 0.0);
    if (integrate) x += beyond * dt;
    const double bound = limit / ki;
    x = x > bound ? bound : (x < -bound ? -bound : x);
  }
  PostureError mean_;       // the error averaged over a cycle
  PostureError integral_;
};

}  // namespace pronk::control
