// SPDX-License-Identifier: MIT
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "deroa/planner/kinematics.hpp"
#include "deroa/planner/plan_cache.hpp"
#include "deroa/planner/rng.hpp"

namespace deroa::planner {

/// DE settings (section 3.1).
struct DeParams {
  int population = 24;           ///< P ≥ 1
  int generations = 24;          ///< G ≥ 0
  double mutation_factor = 0.8;  ///< F
  double crossover_rate = 0.7;   ///< CR ∈ [0, 1]
  /// Probability that a crossed-over gene takes a uniformly random turn instead of the DE
  /// mutant (random-reset mutation). With only a few values per gene the difference vectors
  /// vanish once the population agrees, so plain DE stagnates; this keeps it exploring.
  double reset_rate = 0.1;
};

/// The best plan found and how much work it took.
struct DeResult {
  std::vector<Turn> best;  ///< L turns of the optimizer's TurnSet
  double value = 0.0;      ///< fitness of `best`
  int evaluations = 0;     ///< fitness calls actually made (cache hits excluded)
  int cache_hits = 0;
};

/// DE/rand/1/bin over discrete turn sequences, maximizing a fitness.
///
/// Genes are turns of a TurnSet ({−1, 0, +1} for the paper) taken as integers, so with 180°
/// turns −3 and +4, 45° apart as headings, are the two ends of the gene range.
/// - Initialization: the caller's seed plans first (we pass "keep straight" and the previous
///   cycle's plan shifted by the executed steps — a warm start), clamped to the set, the rest
///   uniform over the set.
/// - Mutation: v = x_r1 + F·(x_r2 − x_r3) with r1, r2, r3 distinct and ≠ i (drawn with
///   replacement when P < 4), rounded to the nearest integer (halves away from 0) and clamped
///   to the set.
/// - Random reset: a crossed-over gene is, with probability reset_rate, a uniform random turn
///   instead of v_j (see DeParams::reset_rate).
/// - Binomial crossover: u_j = v_j if uniform01 < CR or j = j_rand (forced index), else x_j.
/// - Greedy selection, in place: u replaces x_i when f(u) ≥ f(x_i).
/// Fitness values are cached per plan (PlanCache: base-|set| code) when |set|^L ≤ 2^20, so
/// duplicates in the discrete space cost nothing. Deterministic for a given rng state.
class DeOptimizer {
 public:
  DeOptimizer(int horizon, DeParams params, TurnSet turns = TurnSet())
      : horizon_(horizon), params_(params), turns_(turns), cache_(horizon, turns) {
    const int p = std::max(1, params_.population);
    population_.assign(static_cast<std::size_t>(p) * horizon_, 0);
    fitness_.assign(static_cast<std::size_t>(p), 0.0);
    trial_.assign(static_cast<std::size_t>(horizon_), 0);
  }

  int horizon() const { return horizon_; }
  const DeParams& params() const { return params_; }

  /// Runs DE. `fitness(const Turn* plan)` returns the value to maximize.
  template <typename Fitness>
  DeResult optimize(const std::vector<std::vector<Turn>>& seeds, Rng& rng, Fitness&& fitness) {
    const int L = horizon_;
    const int P = std::max(1, params_.population);
    const TurnSet turns = turns_;  // a local: stores to the genes cannot change it
    cache_.nextCall();
    DeResult result;
    auto eval = [&](const Turn* x) -> double {
      const std::size_t code = cache_.enabled() ? cache_.code(x) : 0;
      double v = 0.0;
      if (cache_.enabled() && cache_.lookup(code, v)) {
        ++result.cache_hits;
        return v;
      }
      v = static_cast<double>(fitness(x));
      ++result.evaluations;
      cache_.store(code, v);
      return v;
    };
    for (int i = 0; i < P; ++i) {
      Turn* x = &population_[static_cast<std::size_t>(i) * L];
      if (i < static_cast<int>(seeds.size())) {
        for (int j = 0; j < L; ++j) {
          x[j] = j < static_cast<int>(seeds[i].size()) ? turns.clamp(seeds[i][j]) : 0;
        }
      } else {
        for (int j = 0; j < L; ++j) {
          x[j] = turns.fromDigit(uniformIndex(rng, turns.size()));
        }
      }
      fitness_[i] = eval(x);
    }
    const double F = params_.mutation_factor;
    const double CR = params_.crossover_rate;
    for (int g = 0; g < params_.generations; ++g) {
      for (int i = 0; i < P; ++i) {
        int r1 = 0;
        int r2 = 0;
        int r3 = 0;
        if (P >= 4) {
          do {
            r1 = uniformIndex(rng, P);
          } while (r1 == i);
          do {
            r2 = uniformIndex(rng, P);
          } while (r2 == i || r2 == r1);
          do {
            r3 = uniformIndex(rng, P);
          } while (r3 == i || r3 == r1 || r3 == r2);
        } else {
          r1 = uniformIndex(rng, P);
          r2 = uniformIndex(rng, P);
          r3 = uniformIndex(rng, P);
        }
        const Turn* x = &population_[static_cast<std::size_t>(i) * L];
        const Turn* x1 = &population_[static_cast<std::size_t>(r1) * L];
        const Turn* x2 = &population_[static_cast<std::size_t>(r2) * L];
        const Turn* x3 = &population_[static_cast<std::size_t>(r3) * L];
        const int j_rand = uniformIndex(rng, L);
        for (int j = 0; j < L; ++j) {
          if (j == j_rand || uniform01(rng) < CR) {
            if (params_.reset_rate > 0.0 && uniform01(rng) < params_.reset_rate) {
              trial_[j] = turns.fromDigit(uniformIndex(rng, turns.size()));
            } else {
              const double v = x1[j] + F * (x2[j] - x3[j]);
              // Round half away from zero, then clamp to the set.
              const int rounded = static_cast<int>(v + (v >= 0.0 ? 0.5 : -0.5));
              trial_[j] = turns.clamp(rounded);
            }
          } else {
            trial_[j] = x[j];
          }
        }
        const double f = eval(trial_.data());
        if (f >= fitness_[i]) {
          std::copy(trial_.begin(), trial_.end(), &population_[static_cast<std::size_t>(i) * L]);
          fitness_[i] = f;
        }
      }
    }
    int best = 0;
    for (int i = 1; i < P; ++i) {
      if (fitness_[i] > fitness_[best]) {
        best = i;
      }
    }
    result.best.assign(&population_[static_cast<std::size_t>(best) * L],
                       &population_[static_cast<std::size_t>(best) * L] + L);
    result.value = fitness_[best];
    return result;
  }

 private:
  int horizon_;
  DeParams params_;
  TurnSet turns_;
  PlanCache cache_;
  std::vector<Turn> population_;
  std::vector<double> fitness_;
  std::vector<Turn> trial_;
};

}  // namespace deroa::planner
