// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <vector>

#include "deroa/planner/kinematics.hpp"

namespace deroa::planner {

/// The values of the L-step plans scored in one planning call, by base-3 plan code: repeated
/// plans are answered without a reward evaluation. Disabled when 3^L > 2^20 (L > 12).
class PlanCache {
 public:
  explicit PlanCache(int horizon);
  /// Forgets every value: the next planning call starts empty.
  void nextCall();
  bool enabled() const { return !stamp_.empty(); }
  std::size_t code(const Turn* plan) const;
  bool lookup(std::size_t code, double& value) const;
  void store(std::size_t code, double value);

 private:
  int horizon_;
  std::vector<std::uint32_t> stamp_;
  std::vector<double> value_;
  std::uint32_t epoch_ = 0;
};

}  // namespace deroa::planner
