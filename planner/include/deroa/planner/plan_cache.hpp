// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <vector>

#include "deroa/planner/kinematics.hpp"

namespace deroa::planner {

/// The values of the L-step plans scored in one planning call, by plan code (base
/// turns.size(), TurnSet::digit): repeated plans are answered without a reward evaluation.
/// Disabled when size^L > 2^20 (three turns: L > 12).
class PlanCache {
 public:
  PlanCache(int horizon, TurnSet turns);
  /// Forgets every value: the next planning call starts empty.
  void nextCall();
  bool enabled() const { return !stamp_.empty(); }
  std::size_t code(const Turn* plan) const;
  bool lookup(std::size_t code, double& value) const;
  void store(std::size_t code, double value);

 private:
  int horizon_;
  TurnSet turns_;
  std::vector<std::uint32_t> stamp_;
  std::vector<double> value_;
  std::uint32_t epoch_ = 0;
};

}  // namespace deroa::planner
