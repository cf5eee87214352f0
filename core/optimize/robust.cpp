#include "optimize/robust.h"

#include <algorithm>
#include <cmath>

#include "random/random.h"

namespace pronk::optimize {

std::vector<rollout::Scenario> sample_scenarios(const ScenarioSampling& s, const rollout::Setup& setup,
                                                double run_seed, int generation, double noise_scale,
                                                double disturbance_scale) {
  const int n = std::max(1, static_cast<int>(std::lround(s.rollouts)));
  random::Random rng(static_cast<std::uint64_t>(run_seed) * 1000003ull + static_cast<std::uint64_t>(generation) * 7919ull + 17ull);
  std::vector<rollout::Scenario> out;
  const double T = setup.gait.cycle_fore_s;
  for (int k = 0; k < n; ++k) {
    rollout::Scenario sc;
    sc.name = "sample_" + std::to_string(k);
    // Draw every number whether used or not: the sequence must not depend on the scales.
    const double u_push = rng.uniform(), u_force = rng.uniform(), u_dir = rng.uniform(), u_when = rng.uniform();
    const double u_fric = rng.uniform(), u_pay = rng.uniform(), u_px = rng.uniform(), u_py = rng.uniform();
    const double u_step = rng.uniform(), u_up = rng.uniform(), u_h = rng.uniform(), u_plank = rng.uniform();
    const double noise_seed = std::floor(rng.uniform() * 1e6) + 1;
    const double u_kind = rng.uniform();
    if (s.obstacle_share_max > 0) {
      const double lo = std::min(s.obstacle_share_min, s.obstacle_share_max);
      sc.place.path_share = lo + rng.uniform() * (s.obstacle_share_max - lo);
    }
    const bool nominal = k < nominal_rollouts(s);
    // The candidates' setups carry the stage's noise (GaitOptimizer::stage_setup): the
    // noise-free nominal roll-out takes it off.
    sc.noise_free = nominal && s.nominal_noise_free >= 0.5;
    if (noise_scale > 0 && !sc.noise_free) {
      sc.sensor_noise = true;
      sc.noise_scale = noise_scale;
      sc.noise_seed = noise_seed;
    }
    if (!nominal && disturbance_scale > 0) {
      // One kind of disturbance per roll-out, as in the stress suite: all of them at once
      // (a push on ice with a payload over a step) is a harder robot than the real one,
      // and left CMA-ES nothing that survived to learn from.
      enum Kind { Push, Step, Plank, Friction, Payload, kKinds };
      int kind = std::min(static_cast<int>(u_kind * kKinds), kKinds - 1);
      // More steps without a new draw: the fraction of u_kind * kKinds is uniform and
      // independent of the kind, so turning a share of the other kinds into steps keeps
      // the sequence, and the default (one in five) draws exactly as before.
      const double to_step = (s.step_share - 1.0 / kKinds) / (1.0 - 1.0 / kKinds);
      if (kind != Step && u_kind * kKinds - kind < to_step) kind = Step;
      const double nominal_friction = setup.simulation.ground_friction;
      switch (kind) {
        case Push: {
          if (u_push >= s.push_probability) break;
          const double f = disturbance_scale * s.push_force_n * (0.5 + 0.5 * u_force);
          const double a = 2 * M_PI * u_dir;
          // Any time after the first two strides, in any phase.
          const double start = 2 * T + u_when * 3.0;
          sc.pushes.push_back({start, s.push_duration_s, Eigen::Vector3d(f * std::cos(a), f * std::sin(a), 0)});
          break;
        }
        case Step:
          if (u_step >= s.step_probability) break;
          sc.terrain = u_up < s.step_up_share ? rollout::TerrainKind::StepUp : rollout::TerrainKind::StepDown;
          sc.terrain_height_m =
              disturbance_scale * s.step_height_m * (s.step_height_min_share + (1 - s.step_height_min_share) * u_h);
          break;
        case Plank:
          if (u_plank >= s.plank_probability) break;
          sc.terrain = rollout::TerrainKind::Plank;
          sc.terrain_height_m = 0.01;
          sc.plank_friction = std::max(0.2, nominal_friction - disturbance_scale * (nominal_friction - 0.2));
          break;
        case Friction: {
          const double drawn = s.friction_min + u_fric * (s.friction_max - s.friction_min);
          sc.ground_friction = nominal_friction + disturbance_scale * (drawn - nominal_friction);
          break;
        }
        case Payload:
          sc.payload_kg = disturbance_scale * s.payload_max_kg * u_pay;
          sc.payload_offset_m = {0.2 * (u_px - 0.5), 0.1 * (u_py - 0.5), 0.08};
          break;
        default:
          break;
      }
    }
    // No draw depends on it: the same seed gives the same disturbances either way.
    if (s.cross_engine >= 0.5 && k % 2 == 1)
      sc.engine = setup.simulation.engine == sim::EngineKind::Bullet ? sim::EngineKind::MuJoCo : sim::EngineKind::Bullet;
    out.push_back(sc);
  }
  return out;
}

int nominal_rollouts(const ScenarioSampling& s) {
  if (s.include_nominal < 0.5) return 0;
  return s.nominal_in_both_engines >= 0.5 && s.cross_engine >= 0.5 && std::lround(s.rollouts) >= 2 ? 2 : 1;
}

double robust_cost(const std::vector<double>& costs, double worst_weight) {
  if (costs.empty()) return 0.0;
  double sum = 0, worst = costs[0];
  for (double c : costs) {
    sum += c;
    worst = std::max(worst, c);
  }
  const double mean = sum / static_cast<double>(costs.size());
  return mean + worst_weight * (worst - mean);
}

double feasibility_penalty(const ScenarioSampling& s, const rollout::RolloutMetrics& first) {
  double shortfall = 0;
  const double command = first.command_speed_mps;
  if (s.nominal_speed_fraction > 0 && command >= 0.05)
    shortfall += std::max(0.0, s.nominal_speed_fraction * command - first.mean_speed_mps);
  if (s.nominal_apex_min_m > 0) {
    const auto& apex = first.body_apex_per_stride_m;
    // No stride measured (it fell at once): the whole height is missing.
    double mean = 0;
    for (double a : apex) mean += a;
    mean = apex.empty() ? 0.0 : mean / static_cast<double>(apex.size());
    shortfall += std::max(0.0, s.nominal_apex_min_m - mean);
  }
  if (s.nominal_flight_min > 0) shortfall += std::max(0.0, s.nominal_flight_min - first.flight_fraction);
  if (s.nominal_joint_speed_max_radps > 0)
    shortfall += 0.1 * std::max(0.0, first.peak_joint_speed_radps - s.nominal_joint_speed_max_radps);
  if (s.nominal_power_max_w > 0) shortfall += 0.01 * std::max(0.0, first.peak_power_w - s.nominal_power_max_w);
  return s.feasibility_weight * shortfall;
}

double feasibility_penalty(const ScenarioSampling& s, std::span<const rollout::RolloutMetrics> rollouts) {
  const std::size_t n = std::min<std::size_t>(rollouts.size(), static_cast<std::size_t>(std::max(1, nominal_rollouts(s))));
  double worst = 0;
  for (const auto& r : rollouts.first(n)) worst = std::max(worst, feasibility_penalty(s, r));
  return worst;
}

}  // namespace pronk::optimize
