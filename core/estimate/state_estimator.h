#pragma once
// StateEstimator: the base pose and twist from the IMU, the joint encoders and the contact
// flags, as on StarlETH: the extended Kalman filter of Bloesch et al., "State Estimation
// for Legged Robots: Consistent Fusion of Leg Kinematics and IMU" (RSS 2012), in its
// error-state form.
//
// State (Bloesch, Sec. III-A): base position r and velocity v (world), orientation C
// (base to world), the four foot positions p_i (world), accelerometer bias b_f and gyro
// bias b_w (body). The error state is 27-dimensional, ordered
//   [dr 0..2, dv 3..5, dphi 6..8, db_f 9..11, db_w 12..14, dp_LF 15..17, ... dp_RH 24..26],
// base and biases first so that the prediction's Jacobian is blockdiag(F15, I12); F15 is
// the identity but for five 3x3 blocks, so the covariance prediction is done block by
// block (propagate_covariance), not as dense products. The orientation
// error is a rotation vector in the body frame: C = C^ Exp(dphi).
//
// Prediction: the IMU is the input (Sec. III-B); feet stay where they are with a random
// walk whose noise is small in contact and huge in swing. Update: for every foot the
// kinematic measurement s_i = C^T (p_i - r) from the encoders through the forward
// kinematics (Sec. III-C); a planted foot whose innovation fails the slip gate is taken
// to slide and re-anchored first. Absolute position and yaw are unobservable (Sec. IV): they
// drift; roll, pitch, velocity and the biases are observable once the robot moves.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>

#include "estimate/estimator_params.h"
#include "estimate/imu_model.h"
#include "model/robot_model.h"

namespace pronk::estimate {

inline constexpr int kErrorStateDim = 27;
using Covariance = Eigen::Matrix<double, kErrorStateDim, kErrorStateDim>;

// What the controller reads instead of the true base state.
struct BaseEstimate {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();                  // world [m]
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();     // base to world
  Eigen::Vector3d linear_velocity = Eigen::Vector3d::Zero();           // world [m/s]
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();          // world [rad/s], gyro minus bias, rotated
};

class StateEstimator {
 public:
  // The model must outlive the estimator (its forward kinematics give s_i).
  StateEstimator(const model::RobotModel& model, const EstimatorParams& params,
                 const Eigen::Vector3d& gravity = Eigen::Vector3d(0.0, 0.0, -9.81));

  // Starts from a known base pose and velocity (world; at rest by default), zero biases
  // (with the params' priors), and the feet where the kinematics of q put them. The
  // covariance of the feet is the one implied by p_i = r + C s_i, so they start
  // correlated with the base.
  void reset(const Eigen::Isometry3d& base_pose, const model::JointVector& q,
             const Eigen::Vector3d& linear_velocity = Eigen::Vector3d::Zero());

  // One filter step: prediction over dt with the IMU reading, then the kinematic update
  // of all four feet. Foot i gets the small contact process noise over the step if
  // `contact[i]` holds now and held at the previous update, else the swing noise.
  // `dq` is not used by this filter (it measures foot positions only, as Bloesch 2012);
  // it is in the signature for a leg-velocity measurement and for the caller's sake.
  void update(const ImuReading& imu, const model::JointVector& q, const model::JointVector& dq,
              const std::array<bool, model::kNumLegs>& contact, double dt);

  BaseEstimate estimate() const;

  // The filter's internals, for tests, plots and error reports.
  const Eigen::Vector3d& accel_bias() const { return accel_bias_; }
  const Eigen::Vector3d& gyro_bias() const { return gyro_bias_; }
  const Eigen::Vector3d& foot_position(int leg) const { return feet_[leg]; }
  const Covariance& covariance() const { return P_; }
  const EstimatorParams& params() const { return params_; }
  // How many times the slip gate (EstimatorParams::slip_gate_chi2) re-anchored a foot
  // since the last reset.
  int slips() const { return slips_; }

 private:
  void predict(const ImuReading& imu, const std::array<bool, model::kNumLegs>& contact, double dt);
  void correct(const model::JointVector& q, double dt);
  // P <- F P F^T for the prediction's error dynamics (A = C' [f]x dR^T, dR = Exp(w dt)).
  void propagate_covariance(const Eigen::Matrix3d& A, const Eigen::Matrix3d& dR, double dt);
  // Where the foot's ground contact stays while it rolls, relative to the base, base frame.
  // `frames` are the leg's, from RobotModel::leg_frames.
  Eigen::Vector3d rolling_foot_point(int leg, const model::LegFrames& frames) const;

  const model::RobotModel& model_;
  EstimatorParams params_;
  Eigen::Vector3d gravity_;

  Eigen::Vector3d position_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_ = Eigen::Vector3d::Zero();
  Eigen::Matrix3d orientation_ = Eigen::Matrix3d::Identity();   // base to world
  Eigen::Vector3d accel_bias_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d gyro_bias_ = Eigen::Vector3d::Zero();
  std::array<Eigen::Vector3d, model::kNumLegs> feet_{};
  Eigen::Vector3d last_angular_rate_ = Eigen::Vector3d::Zero();  // gyro reading minus bias, body
  std::array<bool, model::kNumLegs> last_contact_{};             // the previous update's flags
  int slips_ = 0;                                                // feet the slip gate re-anchored
  Covariance P_ = Covariance::Identity();
};

}  // namespace pronk::estimate
