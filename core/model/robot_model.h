#pragma once
// RobotModel: the quadruped as loaded from a URDF (urdfdom). Masses, frames and limits
// come from the file only; the kinematics functions below assume the topology of
// StarlETH, ANYmal, A1 and Solo (four legs of HAA (x axis) - HFE (y) - KFE (y) with the
// foot on the shank, the HFE joint below the HAA or beside it), which load() checks.
// Which URDF joints are which, and the robot's figures a URDF has no place for (the
// controller clamp, the power limit, the disturbances that test it), come from a robot
// description (model/robot_description.h); StarlETH's is the default.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "model/robot_figures.h"

namespace pronk::model {

inline constexpr int kNumLegs = 4;
inline constexpr int kJointsPerLeg = 3;
inline constexpr int kNumJoints = kNumLegs * kJointsPerLeg;

enum class Leg { LF = 0, RF = 1, LH = 2, RH = 3 };
inline constexpr std::array<const char*, kNumLegs> kLegNames = {"LF", "RF", "LH", "RH"};
inline constexpr std::array<const char*, kJointsPerLeg> kJointKinds = {"HAA", "HFE", "KFE"};

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using LegJoints = Eigen::Vector3d;              // HAA, HFE, KFE [rad]
using JointVector = Eigen::Matrix<double, kNumJoints, 1>;
// One leg's frames in the base frame (RobotModel::leg_frames): joints 0..2, then the foot.
using LegFrames = std::array<Eigen::Isometry3d, 4>;

// Thrown for a missing or malformed file or a robot that is not four 3-joint legs.
struct ModelError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct JointInfo {
  std::string name;       // "LF_HAA", ...
  Vec3 axis;              // in the joint's own frame (unit)
  Vec3 origin;            // joint frame origin in the parent link frame [m]
  double lower_rad = 0, upper_rad = 0;
  double effort_nm = 0, velocity_radps = 0;
};

// Inertial properties of one rigid link, in that link's frame.
struct LinkInertia {
  std::string name;
  double mass_kg = 0;
  Vec3 com;   // CoM in the link frame [m]
  Mat3 inertia = Mat3::Zero();  // about the CoM, link-frame axes [kg m^2]
};

// Geometry for drawing and collisions, in the owning link frame.
struct Shape {
  enum class Kind { Box, Sphere, Cylinder } kind = Kind::Box;
  Vec3 size = Vec3::Zero();   // box: full extents; sphere: (r, r, r); cylinder: (r, r, length) along z
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
  Eigen::Vector4f rgba{0.6f, 0.6f, 0.6f, 1.0f};
};

struct LegInfo {
  std::string name;                        // "LF"
  Vec3 hip;                                // HAA joint origin in the base frame [m]
  std::array<JointInfo, kJointsPerLeg> joints;
  std::array<LinkInertia, kJointsPerLeg> links;   // hip, thigh, shank (child of each joint)
  Vec3 foot_in_shank;                      // foot centre in the shank frame [m]
  double foot_radius_m = 0;
  // Segment lengths: HAA->HFE (down the hip link), HFE->KFE, KFE->foot [m].
  std::array<double, 3> segment_lengths_m{};
  // HFE's offset beside the HAA along the hip link's y axis [m]: 0 for StarlETH (HFE
  // straight below HAA), +-0.085 for A1 (thigh outboard of the hip motor).
  double lateral_offset_m = 0;
  // +1 where the knee bends with positive KFE angles (hind legs of StarlETH), -1 otherwise.
  int knee_sign = -1;
};

// Visual and collision geometry of one link, for the renderer and the simulation.
struct LinkGeometry {
  std::string link;                 // URDF link name
  int leg = -1;                     // -1 for the base
  int segment = -1;                 // 0 hip, 1 thigh, 2 shank (foot shapes belong to the shank)
  std::vector<Shape> visuals;
  std::vector<Shape> collisions;
};

// Which URDF joint is which of pronk's joints, in joint(i) order (LF, RF, LH, RH; HAA,
// HFE, KFE each). The default is StarlETH's own naming, "LF_HAA" ... "RH_KFE".
struct JointNaming {
  std::array<std::string, kNumJoints> joints;
  static JointNaming pronk_default();
};

class RobotModel {
 public:
  static RobotModel load(const std::filesystem::path& urdf, const JointNaming& naming = JointNaming::pronk_default());
  // The same from the URDF's text; `source` names it in messages. Throws ModelError.
  static RobotModel parse(std::string_view urdf_xml, const std::string& source,
                          const JointNaming& naming = JointNaming::pronk_default());
  // The StarlETH model shipped in assets/ (PRONK_SOURCE_DIR or next to the binary), with
  // its description (assets/starleth/robot.json).
  static RobotModel load_default();
  static std::filesystem::path default_urdf_path();
  // A robot directory's description (robot.json) and the URDF it names: see
  // model/robot_description.h.
  static RobotModel load_robot(const std::filesystem::path& dir);

  const std::string& name() const { return name_; }
  // The figures of the robot's description (StarlETH's unless it says otherwise), and the
  // folder it came from (empty for a bare URDF).
  const RobotFigures& figures() const { return figures_; }
  const std::filesystem::path& source_dir() const { return source_dir_; }
  // name(): the description's name for people ("StarlETH"), else the URDF's robot name.
  void set_description(const std::string& name, const RobotFigures& figures, const std::filesystem::path& dir) {
    if (!name.empty()) name_ = name;
    figures_ = figures;
    source_dir_ = dir;
  }
  const LinkInertia& base() const { return base_; }
  const LegInfo& leg(int i) const { return legs_[i]; }
  const std::array<LegInfo, kNumLegs>& legs() const { return legs_; }
  const std::vector<LinkGeometry>& geometry() const { return geometry_; }
  const JointInfo& joint(int index) const { return legs_[index / 3].joints[index % 3]; }

  double total_mass() const;
  // Whole-robot CoM in the base frame for the given joint angles.
  Vec3 com(const JointVector& q) const;
  // The same from the four legs' leg_frames().
  Vec3 com(const std::array<LegFrames, kNumLegs>& frames) const;

  // Frames of one leg in the base frame: the three joint frames (index 0..2) and the
  // foot (index 3). Joint frame k already includes the rotation of joint k.
  LegFrames leg_frames(int leg, const LegJoints& q) const;
  // Foot centre in the base frame.
  Vec3 foot_position(int leg, const LegJoints& q) const;
  // d foot_position / d q (3x3, base frame).
  Mat3 foot_jacobian(int leg, const LegJoints& q) const;
  // The same from frames leg_frames() already gave, for callers that need both: the
  // forward kinematics run once per leg and tick instead of twice.
  Mat3 foot_jacobian(int leg, const LegFrames& frames) const;
  // Analytic inverse kinematics for the foot centre (base frame), on the knee branch
  // of the leg (knee_sign). Unreachable targets are projected onto the reachable
  // sphere shell; `reachable` tells whether that was needed. Angles are not clamped to
  // limits; within_limits() tells whether they are inside.
  LegJoints inverse_kinematics(int leg, const Vec3& foot_in_base, bool* reachable = nullptr) const;
  bool within_limits(int leg, const LegJoints& q) const;
  // Joint torques that hold the leg's own links against gravity (gravity given in the
  // base frame, e.g. R^T * (0,0,-9.81)): tau = -sum_links J_com^T m g.
  LegJoints gravity_torques(int leg, const LegJoints& q, const Vec3& gravity_in_base) const;
  LegJoints gravity_torques(int leg, const LegFrames& frames, const Vec3& gravity_in_base) const;
  // Reach limits of the foot from the HFE joint [m]: |l1 - l2| .. l1 + l2.
  double max_reach(int leg) const;
  double min_reach(int leg) const;

  // A copy with every joint range narrowed by `range_margin_rad` at both ends and every
  // effort limit lowered to at most `effort_limit_nm`: the optimizer's curriculum moves
  // from an ideal robot towards the real one's limits.
  RobotModel with_limits(double range_margin_rad, double effort_limit_nm) const;
  // A copy carrying a point mass fixed to the trunk at `offset_in_base` (base frame): a
  // payload the controller does not know about. Base mass, CoM and inertia change.
  RobotModel with_payload(double mass_kg, const Vec3& offset_in_base) const;
  // A copy with exactly these joint limits (joint(i) order): how a process of a roll-out
  // farm rebuilds, from its own copy of the shipped model, the model a batch runs on
  // (a curriculum stage's with_limits()) without repeating how it was derived.
  RobotModel with_joint_limits(const JointVector& lower, const JointVector& upper, const JointVector& effort,
                               const JointVector& velocity) const;

  JointVector lower_limits() const;
  JointVector upper_limits() const;
  JointVector effort_limits() const;
  JointVector velocity_limits() const;

 private:
  std::string name_;
  LinkInertia base_;
  std::array<LegInfo, kNumLegs> legs_;
  std::vector<LinkGeometry> geometry_;
  RobotFigures figures_;
  std::filesystem::path source_dir_;
};

}  // namespace pronk::model
