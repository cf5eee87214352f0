#pragma once
// A gait family: parameter sets of one robot at several forward speeds, and the rule that
// picks the set for any commanded speed (issue 12 items 3 and 5). Between two members of
// the same gait class the sets are interpolated scalar by scalar (param::blend), so a
// trot tuned at 0.2 and at 0.5 m/s runs any speed in between; between members of
// different classes the gait switches where their speeds meet, with a hysteresis band so
// that a speed hovering at the boundary does not switch back and forth. A Simulation
// whose setup has a family follows the commanded speed with gait transitions (one blend
// at a time, starting at LF's touch-down): the automatic gait, `command.gait = "auto"`.
#include <optional>
#include <string>
#include <vector>

#include "control/controller_params.h"
#include "gait/aps.h"
#include "gait/classify.h"
#include "motion/motion_params.h"
#include "param/scalar.h"

namespace pronk::rollout {

struct FamilyMember {
  std::string source;      // the preset file as the family names it (relative to the family's folder)
  std::string path;        // where that file was found
  std::string name;        // the member preset's name, for reports
  double speed_mps = 0.0;  // the forward speed it is for
  gait::ApsParams gait;
  motion::MotionParams motion;
  control::ControllerParams control;
  bool operator==(const FamilyMember&) const = default;
};

// The parameter set a family gives for a speed.
struct FamilyPick {
  // Where on the family: member i at i, a fraction of the way to member i + 1 between
  // two members of one class; always a whole number between classes.
  double position = 0.0;
  std::string name;        // the nearer member's name
  gait::ApsParams gait;
  motion::MotionParams motion;
  control::ControllerParams control;
};

struct GaitFamily {
  std::vector<FamilyMember> members;   // by speed, strictly rising
  double blend_strides = 1.0;          // of each transition the family makes
  // The switch between two classes happens this share of the speed gap past the middle
  // of the two members' speeds, in the direction of travel.
  double hysteresis = 0.1;
  bool operator==(const GaitFamily&) const = default;

  bool empty() const { return members.empty(); }
  // The set for forward speed `v`; `current` is the position the robot runs now (for the
  // hysteresis), none at the start.
  FamilyPick pick(double v, std::optional<double> current = std::nullopt) const { return at(position(v, current)); }
  // The same in two steps: where on the family (cheap, every control tick), and the set
  // there (interpolating every parameter, only when the robot is to change).
  double position(double v, std::optional<double> current = std::nullopt) const;
  FamilyPick at(double position) const;
  // Errors with paths under "family.": speeds rising, every member valid, the numbers in range.
  std::vector<param::FieldError> validate() const;
};

// Positions closer than this are the same set: a family does not re-blend for a speed
// change that moves the interpolation by less than 5 % of the way between two members.
inline constexpr double kFamilyRetarget = 0.05;

}  // namespace pronk::rollout
