#include "optimize/param_space.h"

#include <algorithm>

namespace pronk::optimize {

double get_param(const rollout::Setup& s, const std::string& name) {
  const double* found = nullptr;
  s.visit([&](std::string_view n, const double& v, const param::Range&) {
    if (n == name) found = &v;
  });
  if (!found) throw ParamSpaceError("unknown parameter '" + name + "'");
  return *found;
}

void set_param(rollout::Setup& s, const std::string& name, double value) {
  double* found = nullptr;
  s.visit([&](std::string_view n, double& v, const param::Range&) {
    if (n == name) found = &v;
  });
  if (!found) throw ParamSpaceError("unknown parameter '" + name + "'");
  *found = value;
}

ParamSpace::ParamSpace(const rollout::Setup& setup) {
  setup.visit([&](std::string_view name, const double&, const param::Range& r) {
    index_[std::string(name)] = static_cast<int>(entries_.size());
    entries_.push_back({std::string(name), r, r.typical_lower, r.typical_upper, false});
  });
}

int ParamSpace::at(const std::string& name) const {
  const auto it = index_.find(name);
  if (it == index_.end()) throw ParamSpaceError("unknown parameter '" + name + "'");
  return it->second;
}

const ParamEntry& ParamSpace::entry(const std::string& name) const { return entries_[at(name)]; }

void ParamSpace::set_free(const std::string& name, double lower, double upper) {
  ParamEntry& e = entries_[at(name)];
  if (!(lower < upper) || !e.range.contains(lower) || !e.range.contains(upper))
    throw ParamSpaceError("bounds of " + name + " are [" + param::Range::format(lower) + ", " +
                          param::Range::format(upper) + "], expected lower < upper within " + e.range.to_string());
  if (ties_.count(name)) throw ParamSpaceError(name + " is tied to " + ties_.at(name) + " and cannot be free");
  e.lower = lower;
  e.upper = upper;
  e.free = true;
}

void ParamSpace::set_free(const std::string& name) {
  const ParamEntry& e = entries_[at(name)];
  set_free(name, e.lower, e.upper);
}

void ParamSpace::set_fixed(const std::string& name) { entries_[at(name)].free = false; }

void ParamSpace::tie(const std::string& follower, const std::string& leader) {
  at(follower);
  at(leader);
  if (follower == leader || ties_.count(leader))
    throw ParamSpaceError("cannot tie " + follower + " to " + leader + " (a parameter follows one that is not tied)");
  entries_[at(follower)].free = false;
  ties_[follower] = leader;
}

std::vector<std::string> ParamSpace::free_names() const {
  std::vector<std::string> out;
  for (const auto& e : entries_)
    if (e.free) out.push_back(e.name);
  return out;
}

Eigen::VectorXd ParamSpace::free_values(const rollout::Setup& setup) const {
  const auto names = free_names();
  Eigen::VectorXd x(static_cast<Eigen::Index>(names.size()));
  for (std::size_t i = 0; i < names.size(); ++i) x[static_cast<Eigen::Index>(i)] = get_param(setup, names[i]);
  return x;
}

rollout::Setup ParamSpace::apply(const Eigen::VectorXd& x, const rollout::Setup& base) const {
  const auto names = free_names();
  if (x.size() != static_cast<Eigen::Index>(names.size()))
    throw ParamSpaceError("a parameter vector of " + std::to_string(x.size()) + " values for " +
                          std::to_string(names.size()) + " free parameters");
  rollout::Setup s = base;
  for (std::size_t i = 0; i < names.size(); ++i) set_param(s, names[i], x[static_cast<Eigen::Index>(i)]);
  for (const auto& [follower, leader] : ties_) set_param(s, follower, get_param(s, leader));
  return s;
}

CmaesProblem ParamSpace::problem(const rollout::Setup& start, double sigma0) const {
  CmaesProblem p;
  const auto names = free_names();
  const auto n = static_cast<Eigen::Index>(names.size());
  p.x0 = free_values(start);
  p.lower.resize(n);
  p.upper.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const ParamEntry& e = entry(names[static_cast<std::size_t>(i)]);
    p.lower[i] = e.lower;
    p.upper[i] = e.upper;
    p.x0[i] = std::clamp(p.x0[i], e.lower, e.upper);
  }
  p.sigma0 = sigma0;
  return p;
}

}  // namespace pronk::optimize
