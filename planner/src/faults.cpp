// SPDX-License-Identifier: MIT
#include "deroa/planner/faults.hpp"

#include <algorithm>
#include <cmath>

namespace deroa::planner {

std::vector<double> failureTimes(const MissionConfig& config, double duration_s, Rng& rng) {
  constexpr double kNever = std::numeric_limits<double>::infinity();
  std::vector<double> t(static_cast<std::size_t>(config.uav_count), kNever);
  switch (config.fault_mode) {
    case FaultMode::None:
      break;
    case FaultMode::Scheduled:
      for (const auto& f : config.scheduled_faults) {
        if (f.uav >= 1 && f.uav <= config.uav_count) {
          auto& slot = t[static_cast<std::size_t>(f.uav - 1)];
          slot = std::min(slot, f.time_s);
        }
      }
      break;
    case FaultMode::Random: {
      const double lambda = config.fault_rate_per_hour / 3600.0;
      for (auto& slot : t) {
        const double u = uniform01(rng);
        const double ti = lambda > 0.0 ? -std::log1p(-u) / lambda : kNever;
        slot = ti < duration_s ? ti : kNever;
      }
      break;
    }
  }
  return t;
}

}  // namespace deroa::planner
