#include "estimate/state_estimator.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "estimate/so3.h"

namespace pronk::estimate {

namespace {

using Mat3 = Eigen::Matrix3d;
using Vec3 = Eigen::Vector3d;
constexpr int kBase = 15;                          // r, v, phi, b_f, b_w
constexpr int kMeas = 3 * model::kNumLegs;         // one s_i per foot
constexpr int R_ = 0, V_ = 3, PHI = 6, BF = 9, BW = 12, FEET = 15;
using Mat12 = Eigen::Matrix<double, kMeas, kMeas>;
using Mat27x12 = Eigen::Matrix<double, kErrorStateDim, kMeas>;

// A variance floor: with noiseless() parameters the filter would otherwise divide by an
// exactly singular innovation covariance.
constexpr double kVarianceFloor = 1e-14;
double var(double sd) { return std::max(sd * sd, kVarianceFloor); }

}  // namespace

StateEstimator::StateEstimator(const model::RobotModel& model, const EstimatorParams& params, const Vec3& gravity)
    : model_(model), params_(params), gravity_(gravity) {
  reset(Eigen::Isometry3d::Identity(), model::JointVector::Zero());
}

void StateEstimator::reset(const Eigen::Isometry3d& base_pose, const model::JointVector& q,
                           const Vec3& linear_velocity) {
  position_ = base_pose.translation();
  orientation_ = Eigen::Quaterniond(base_pose.linear()).normalized().toRotationMatrix();
  velocity_ = linear_velocity;
  accel_bias_.setZero();
  gyro_bias_.setZero();
  last_angular_rate_.setZero();
  // Until the first update the feet have no contact history: the first step treats them
  // as free, so they re-anchor on their kinematics (the base keeps its own prior).
  last_contact_.fill(false);
  slips_ = 0;

  // Independent initial errors: the base's priors, and per foot the kinematic
  // measurement's noise. The feet then follow from p_i = r + C s_i: dp_i = dr - C [s_i]x
  // dphi + C ds_i, so P0 = T diag T^T with that T.
  Eigen::Matrix<double, kErrorStateDim, 1> d;
  d.segment<3>(R_).setConstant(var(params_.initial_position_m));
  d.segment<3>(V_).setConstant(var(params_.initial_velocity_mps));
  d.segment<3>(PHI).setConstant(var(params_.initial_orientation_rad));
  d.segment<3>(BF).setConstant(var(params_.accel_bias_initial_mps2));
  d.segment<3>(BW).setConstant(var(params_.gyro_bias_initial_radps));
  Covariance T = Covariance::Zero();
  T.topLeftCorner<kBase, kBase>().setIdentity();
  Covariance D = Covariance::Zero();
  D.topLeftCorner<kBase, kBase>() = d.head<kBase>().asDiagonal();
  for (int leg = 0; leg < model::kNumLegs; ++leg) {
    const auto frames = model_.leg_frames(leg, q.segment<3>(3 * leg));
    const Vec3 s = rolling_foot_point(leg, frames);
    const Mat3 J = model_.foot_jacobian(leg, frames);
    feet_[leg] = position_ + orientation_ * s;
    const int i = FEET + 3 * leg;
    T.block<3, 3>(i, R_).setIdentity();
    T.block<3, 3>(i, PHI) = -orientation_ * skew(s);
    T.block<3, 3>(i, i) = orientation_;
    D.block<3, 3>(i, i) = var(params_.joint_angle_noise_rad) * J * J.transpose() +
                          var(params_.foot_position_noise_m) * Mat3::Identity();
  }
  P_ = T * D * T.transpose();
}

void StateEstimator::update(const ImuReading& imu, const model::JointVector& q, const model::JointVector& /*dq*/,
                            const std::array<bool, model::kNumLegs>& contact, double dt) {
  if (!(dt > 0.0)) throw std::invalid_argument("StateEstimator::update: dt must be positive");
  predict(imu, contact, dt);
  correct(q, dt);
}

void StateEstimator::predict(const ImuReading& imu, const std::array<bool, model::kNumLegs>& contact, double dt) {
  // Bias-corrected readings (Bloesch Sec. III-B: f = f~ - b_f, w = w~ - b_w).
  const Vec3 w = imu.angular_rate - gyro_bias_;
  const Vec3 f = imu.specific_force - accel_bias_;
  last_angular_rate_ = w;

  // The mean. The reading describes the end of the step (the IMU model rotates the
  // step's mean acceleration with the end orientation), so the orientation is advanced
  // first and the new one rotates f: then v advances exactly by the step's velocity change.
  const Mat3 dR = so3_exp(w * dt);
  orientation_ = orientation_ * dR;
  // Re-orthonormalize: thousands of products of rotation matrices drift off SO(3).
  orientation_ = Eigen::Quaterniond(orientation_).normalized().toRotationMatrix();
  const Vec3 a = orientation_ * f + gravity_;
  position_ += velocity_ * dt + 0.5 * a * dt * dt;
  velocity_ += a * dt;

  // The error dynamics linearized about the new mean (the paper's linearized prediction
  // model, discretized to first order plus the dt^2 terms of the position row):
  //   dphi' = Exp(w dt)^T dphi - dt db_w
  //   dv'   = dv - C' [f]x dphi' dt - C' db_f dt
  //   dr'   = dr + dv dt + (dv' - dv) dt / 2
  // Feet: dp' = dp (identity), so F = blockdiag(F15, I12).
  const Mat3 A = orientation_ * skew(f) * dR.transpose();
  propagate_covariance(A, dR, dt);

  // Discrete process noise. The accelerometer's white noise enters v and, integrated,
  // r (the dt^3/3 and dt^2/2 terms of the continuous-time integral); its rotation into
  // the world frame drops out because the noise is isotropic.
  const double qa = var(params_.accel_noise_mps2_sqrthz);
  for (int k = 0; k < 3; ++k) {
    P_(R_ + k, R_ + k) += qa * dt * dt * dt / 3.0;
    P_(R_ + k, V_ + k) += qa * dt * dt / 2.0;
    P_(V_ + k, R_ + k) += qa * dt * dt / 2.0;
    P_(V_ + k, V_ + k) += qa * dt;
    P_(PHI + k, PHI + k) += var(params_.gyro_noise_radps_sqrthz) * dt;
    P_(BF + k, BF + k) += var(params_.accel_bias_walk_mps3_sqrthz) * dt;
    P_(BW + k, BW + k) += var(params_.gyro_bias_walk_radps2_sqrthz) * dt;
  }
  // Footholds: a random walk, small while the foot is on the ground, huge in swing so
  // that a swinging foot's state follows the kinematics and tells the base nothing.
  // A foot counts as planted over the step only if it was in contact at both ends: in
  // the step of a touch-down it still moved (at ~1 m/s down, 1 mm per step), and that
  // motion read as the base's would bias the height at every touch-down.
  for (int leg = 0; leg < model::kNumLegs; ++leg) {
    const bool planted = contact[leg] && last_contact_[leg];
    last_contact_[leg] = contact[leg];
    const double sd = planted ? params_.foot_contact_noise_m_sqrts : params_.foot_swing_noise_m_sqrts;
    const int i = FEET + 3 * leg;
    P_.block<3, 3>(i, i).diagonal().array() += var(sd) * dt;
  }
}

void StateEstimator::propagate_covariance(const Mat3& A, const Mat3& dR, double dt) {
  // P' = F P F^T for the F above, done as its block rows on P and then its block columns
  // on F P. F is the identity but for five 3x3 blocks, so this costs a sixth of the dense
  // 15x15 products (and leaves the feet's own rows and columns alone, as F does).
  const Mat3 r_phi = -0.5 * dt * dt * A, r_bf = -0.5 * dt * dt * orientation_;
  const Mat3 v_phi = -dt * A, v_bf = -dt * orientation_;
  const Mat3 phi_phi = dR.transpose();
  // Rows: each new block row reads only rows not yet overwritten (r, then v, then phi).
  P_.middleRows<3>(R_) += dt * P_.middleRows<3>(V_) + r_phi * P_.middleRows<3>(PHI) + r_bf * P_.middleRows<3>(BF);
  P_.middleRows<3>(V_) += v_phi * P_.middleRows<3>(PHI) + v_bf * P_.middleRows<3>(BF);
  P_.middleRows<3>(PHI) = (phi_phi * P_.middleRows<3>(PHI)).eval() - dt * P_.middleRows<3>(BW);
  // Columns: the same combination from the right, (F P) F^T.
  P_.middleCols<3>(R_) += dt * P_.middleCols<3>(V_) + P_.middleCols<3>(PHI) * r_phi.transpose() +
                          P_.middleCols<3>(BF) * r_bf.transpose();
  P_.middleCols<3>(V_) += P_.middleCols<3>(PHI) * v_phi.transpose() + P_.middleCols<3>(BF) * v_bf.transpose();
  P_.middleCols<3>(PHI) = (P_.middleCols<3>(PHI) * phi_phi.transpose()).eval() - dt * P_.middleCols<3>(BW);
}

Vec3 StateEstimator::rolling_foot_point(int leg, const model::LegFrames& frames) const {
  // The foot is a sphere that rolls over the ground in stance: its centre travels r times
  // the shank's rotation (v_c = omega x r z = r (omega_y, -omega_x, 0)) while the contact
  // point stays. Taking the centre for a planted point made a rolling trot's estimate
  // lag its true speed by several cm/s. The point that stays put is the centre minus
  // r (phi_y, -phi_x, 0), phi the shank's tilt in the world (its frame's z axis is the
  // base's z at zero joint angles, so the tilt is well inside +-90 degrees).
  if (params_.foot_rolls < 0.5) return frames[3].translation();
  const Mat3 shank_world = orientation_ * frames[3].linear();
  const double phi_y = std::atan2(shank_world(0, 2), shank_world(2, 2));
  const double phi_x = std::atan2(-shank_world(1, 2), shank_world(2, 2));
  const double r = model_.leg(leg).foot_radius_m;
  return frames[3].translation() - orientation_.transpose() * Vec3(r * phi_y, -r * phi_x, 0.0);
}

void StateEstimator::correct(const model::JointVector& q, double dt) {
  // Bloesch Sec. III-C: s_i = C^T (p_i - r) + n_i, with n_i the encoder noise through the
  // leg Jacobian plus the kinematic model error. Its error Jacobian, for C = C^ Exp(dphi):
  //   ds_i = -C^T dr + [s_i]x dphi + C^T dp_i.
  const Mat3 Ct = orientation_.transpose();
  Eigen::Matrix<double, kMeas, 1> y;
  Mat27x12 PHt;
  std::array<Mat3, model::kNumLegs> s_cross;
  Mat12 Rn = Mat12::Zero();
  for (int leg = 0; leg < model::kNumLegs; ++leg) {
    const auto frames = model_.leg_frames(leg, q.segment<3>(3 * leg));
    const Vec3 measured = rolling_foot_point(leg, frames);
    const Vec3 predicted = Ct * (feet_[leg] - position_);
    y.segment<3>(3 * leg) = measured - predicted;
    s_cross[leg] = skew(predicted);
    const Mat3 J = model_.foot_jacobian(leg, frames);
    Rn.block<3, 3>(3 * leg, 3 * leg) = var(params_.joint_angle_noise_rad) * J * J.transpose() +
                                       var(params_.foot_position_noise_m) * Mat3::Identity();
  }
  Mat12 S;
  const auto innovation_covariance = [&] {
    for (int leg = 0; leg < model::kNumLegs; ++leg) {
      // P H_i^T = -P_r C + P_phi [s]x^T + P_p C, and [s]x^T = -[s]x.
      const int i = FEET + 3 * leg;
      PHt.middleCols<3>(3 * leg) = (P_.middleCols<3>(i) - P_.middleCols<3>(R_)) * orientation_ -
                                   P_.middleCols<3>(PHI) * s_cross[leg];
    }
    S = Rn;
    for (int leg = 0; leg < model::kNumLegs; ++leg) {
      const int i = FEET + 3 * leg;
      S.middleRows<3>(3 * leg) += Ct * (PHt.middleRows<3>(i) - PHt.middleRows<3>(R_)) +
                                  s_cross[leg] * PHt.middleRows<3>(PHI);
    }
    S = 0.5 * (S + S.transpose());
  };
  innovation_covariance();
  // The slip gate: a planted foot far from where the filter has it has slid. Its
  // foothold gets the swing noise over this step, so the measurement moves the foot and
  // not the base. The covariance is then rebuilt with the inflated footholds.
  if (params_.slip_gate_chi2 > 0.0) {
    bool slipped = false;
    for (int leg = 0; leg < model::kNumLegs; ++leg) {
      if (!last_contact_[leg]) continue;   // in the air: its foothold follows the kinematics anyway
      const Vec3 yi = y.segment<3>(3 * leg);
      const double d2 = yi.dot(S.block<3, 3>(3 * leg, 3 * leg).ldlt().solve(yi));
      if (!(d2 > params_.slip_gate_chi2)) continue;
      const int i = FEET + 3 * leg;
      P_.block<3, 3>(i, i).diagonal().array() += var(params_.foot_swing_noise_m_sqrts) * dt;
      ++slips_;
      slipped = true;
    }
    if (slipped) innovation_covariance();
  }
  // With S = L L^T and W = L^-1 (P H^T)^T: K = W^T L^-1, dx = K y = W^T (L^-1 y), and
  // P - K (P H^T)^T = P - W^T W, whose lower triangle is enough (P stays symmetric).
  // The forward substitution is written out: Eigen's general triangular solver spends
  // most of its time on blocking for matrices this small.
  const Eigen::LLT<Mat12> llt(S);
  const Mat12& L = llt.matrixLLT();   // L in the lower triangle
  Eigen::Matrix<double, kMeas, kErrorStateDim, Eigen::RowMajor> Wr = PHt.transpose();
  for (int i = 0; i < kMeas; ++i) {
    for (int k = 0; k < i; ++k) {
      Wr.row(i) -= L(i, k) * Wr.row(k);
      y[i] -= L(i, k) * y[k];
    }
    Wr.row(i) /= L(i, i);
    y[i] /= L(i, i);
  }
  const Eigen::Matrix<double, kMeas, kErrorStateDim> W = Wr;   // column access below
  const Eigen::Matrix<double, kErrorStateDim, 1> dx = W.transpose() * y;
  for (int j = 0; j < kErrorStateDim; ++j)
    for (int i = j; i < kErrorStateDim; ++i) P_(j, i) = P_(i, j) -= W.col(i).dot(W.col(j));

  // Inject the error into the nominal state.
  position_ += dx.segment<3>(R_);
  velocity_ += dx.segment<3>(V_);
  orientation_ = orientation_ * so3_exp(dx.segment<3>(PHI));
  accel_bias_ += dx.segment<3>(BF);
  gyro_bias_ += dx.segment<3>(BW);
  for (int leg = 0; leg < model::kNumLegs; ++leg) feet_[leg] += dx.segment<3>(FEET + 3 * leg);
}

BaseEstimate StateEstimator::estimate() const {
  BaseEstimate e;
  e.position = position_;
  e.orientation = Eigen::Quaterniond(orientation_).normalized();
  e.linear_velocity = velocity_;
  // The last gyro reading minus the estimated bias, in the world frame.
  e.angular_velocity = orientation_ * last_angular_rate_;
  return e;
}

}  // namespace pronk::estimate
