// SPDX-License-Identifier: MIT
#include <algorithm>
#include <cmath>

#include "deroa/planner/pso_planner.hpp"

namespace deroa::planner {

namespace {
constexpr double kVelocityBound = 1.0;
}  // namespace

Turn PsoPlanner::decode(double x) const {
  const int r = static_cast<int>(x + (x >= 0.0 ? 0.5 : -0.5));
  return turns_.clamp(r);
}

PsoPlanner::PsoPlanner(const PlannerSetup& setup)
    : horizon_(setup.config->planner.horizon),
      particles_(std::max(1, setup.config->planner.de.population)),
      iterations_(setup.config->planner.de.generations),
      params_(setup.config->planner.pso),
      turns_(setup.config->turns),
      // x ∈ [lowest − 0.5, highest + 0.5]: each turn owns a width-1 interval.
      x_low_(turns_.lowest() - 0.5),
      x_high_(turns_.highest() + 0.5),
      cache_(setup.config->planner.horizon, turns_) {
  const std::size_t n = static_cast<std::size_t>(particles_) * horizon_;
  x_.assign(n, 0.0);
  v_.assign(n, 0.0);
  pbest_x_.assign(n, 0.0);
  pbest_f_.assign(static_cast<std::size_t>(particles_), 0.0);
  decoded_.assign(static_cast<std::size_t>(horizon_), 0);
}

nlohmann::json PsoPlanner::budget(const MissionConfig& c) {
  const DeParams& de = c.planner.de;
  return {{"fitness_calls_per_cycle",
           static_cast<long long>(std::max(1, de.population)) * (de.generations + 1)},
          {"note",
           "PSO: swarm = DE population, iterations = DE generations: the same population x "
           "(generations + 1) fitness calls per UAV per cycle as DEROA (repeated plans are "
           "answered by each optimizer's cache: timing_ms.reward_evaluations counts the rest)"}};
}

nlohmann::json PsoPlanner::settings(const MissionConfig& c) {
  return {{"pso_inertia", c.planner.pso.inertia},
          {"pso_cognitive", c.planner.pso.cognitive},
          {"pso_social", c.planner.pso.social}};
}

PlanChoice PsoPlanner::plan(const PlanRequest& request, Rng& rng) {
  const int L = horizon_;
  const int P = particles_;
  PlanChoice out;
  const double ms0 = request.reward->ms();
  cache_.nextCall();
  auto eval = [&](const double* x) {
    for (int j = 0; j < L; ++j) {
      decoded_[j] = decode(x[j]);
    }
    const std::size_t code = cache_.enabled() ? cache_.code(decoded_.data()) : 0;
    double v = 0.0;
    if (cache_.enabled() && cache_.lookup(code, v)) {
      ++out.cache_hits;
      return v;
    }
    v = (*request.reward)(decoded_.data());
    ++out.evaluations;
    cache_.store(code, v);
    return v;
  };
  const double x_centre = 0.5 * (x_low_ + x_high_);
  const double x_half = 0.5 * (x_high_ - x_low_);
  int gbest = 0;
  for (int i = 0; i < P; ++i) {
    double* x = &x_[static_cast<std::size_t>(i) * L];
    double* v = &v_[static_cast<std::size_t>(i) * L];
    for (int j = 0; j < L; ++j) {
      if (i == 0) {
        x[j] = 0.0;  // keep straight
        v[j] = 0.0;
      } else if (i == 1) {
        x[j] = turns_.clamp((*request.previous)[static_cast<std::size_t>(j)]);
        v[j] = 0.0;
      } else {
        x[j] = x_centre + (2.0 * uniform01(rng) - 1.0) * x_half;
        v[j] = (2.0 * uniform01(rng) - 1.0) * kVelocityBound;
      }
    }
    pbest_f_[i] = eval(x);
    std::copy(x, x + L, &pbest_x_[static_cast<std::size_t>(i) * L]);
    if (pbest_f_[i] > pbest_f_[gbest]) {
      gbest = i;
    }
  }
  const double w = params_.inertia;
  const double c1 = params_.cognitive;
  const double c2 = params_.social;
  for (int g = 0; g < iterations_; ++g) {
    for (int i = 0; i < P; ++i) {
      double* x = &x_[static_cast<std::size_t>(i) * L];
      double* v = &v_[static_cast<std::size_t>(i) * L];
      const double* pb = &pbest_x_[static_cast<std::size_t>(i) * L];
      const double* gb = &pbest_x_[static_cast<std::size_t>(gbest) * L];
      for (int j = 0; j < L; ++j) {
        const double r1 = uniform01(rng);
        const double r2 = uniform01(rng);
        v[j] = std::clamp(w * v[j] + c1 * r1 * (pb[j] - x[j]) + c2 * r2 * (gb[j] - x[j]),
                          -kVelocityBound, kVelocityBound);
        x[j] = std::clamp(x[j] + v[j], x_low_, x_high_);
      }
      const double f = eval(x);
      if (f >= pbest_f_[i]) {
        pbest_f_[i] = f;
        std::copy(x, x + L, &pbest_x_[static_cast<std::size_t>(i) * L]);
        if (f > pbest_f_[gbest]) {
          gbest = i;
        }
      }
    }
  }
  out.turns.resize(static_cast<std::size_t>(L));
  const double* gb = &pbest_x_[static_cast<std::size_t>(gbest) * L];
  for (int j = 0; j < L; ++j) {
    out.turns[j] = decode(gb[j]);
  }
  out.value = pbest_f_[gbest];
  out.reward_ms = request.reward->ms() - ms0;
  return out;
}

}  // namespace deroa::planner
