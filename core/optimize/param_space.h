#pragma once
// ParamSpace: every tunable scalar of a roll-out Setup by name ("gait.duty_fore",
// "control.vmc.kp_pitch", "motion.hip_height_fore_knots[2]"), its bounds and whether it
// is free in an optimization; and the map between a Setup and the vector CMA-ES works on.
//
// Ties keep parameters equal that the experiment wants equal, e.g. the steady-state
// D_h = D_f or a bound's DF_h = DF_f: a tied parameter is not searched, it copies its
// leader whenever a vector is applied.
#include <Eigen/Core>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "optimize/cmaes.h"
#include "param/scalar.h"
#include "rollout/setup.h"

namespace pronk::optimize {

struct ParamEntry {
  std::string name;
  param::Range range;   // the valid set (what a preset accepts)
  double lower = 0.0;   // search bounds, inside the valid set
  double upper = 0.0;
  bool free = false;
};

// Unknown names, bounds outside a parameter's valid set, ties to unknown or tied names.
class ParamSpaceError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

class ParamSpace {
 public:
  // Every scalar of `setup`, all fixed, with the typical interval as the default bounds.
  explicit ParamSpace(const rollout::Setup& setup);

  // Frees `name` within [lower, upper] (which must lie in its valid set, lower < upper).
  void set_free(const std::string& name, double lower, double upper);
  // Frees `name` within its typical interval.
  void set_free(const std::string& name);
  void set_fixed(const std::string& name);
  // `follower` copies `leader` (both names of this space).
  void tie(const std::string& follower, const std::string& leader);

  const std::vector<ParamEntry>& entries() const { return entries_; }
  const ParamEntry& entry(const std::string& name) const;
  bool contains(const std::string& name) const { return index_.count(name) > 0; }
  std::vector<std::string> free_names() const;
  const std::map<std::string, std::string>& ties() const { return ties_; }
  int size() const { return static_cast<int>(entries_.size()); }

  // The free parameters' values of `setup`, in the order of free_names().
  Eigen::VectorXd free_values(const rollout::Setup& setup) const;
  // `base` with the free parameters set from `x` (free_names() order) and the ties applied.
  rollout::Setup apply(const Eigen::VectorXd& x, const rollout::Setup& base) const;
  // A CMA-ES problem over the free parameters starting at `start`'s values, which are
  // clipped into the bounds.
  CmaesProblem problem(const rollout::Setup& start, double sigma0) const;

 private:
  std::vector<ParamEntry> entries_;
  std::map<std::string, int> index_;
  std::map<std::string, std::string> ties_;
  int at(const std::string& name) const;
};

// Reads one named scalar of a setup, or sets it. Throw ParamSpaceError for an unknown name.
double get_param(const rollout::Setup& s, const std::string& name);
void set_param(rollout::Setup& s, const std::string& name, double value);

}  // namespace pronk::optimize
