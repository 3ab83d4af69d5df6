// SPDX-License-Identifier: MIT
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "deroa/planner/mission_result.hpp"
#include "deroa/planner/sensor.hpp"

namespace deroa::planner {

/// Eq. 9 in closed form: P = Σ_c q(c)·(1 − (1 − P_d)^looks(c)), q(c) = p(c)/Σ p over enterable
/// cells (prior normalized to one target). Obstacle cells are excluded. 0 when Σ p = 0.
double discoveryProbability(const geometry::Raster<float>& prior,
                            const geometry::Raster<std::uint8_t>& obstacle,
                            const geometry::Raster<std::int32_t>& looks, double p_d);

/// Eq. 9 step by step: P = 1 − Π_i (1 − m_i), where frame i observes the cells `frames[i]`
/// (row-major indices, distinct within a frame) and m_i = P_d·Σ_{c∈frame i} q_{i−1}(c) is the
/// probability frame i detects the target given no detection before, q_{i−1} the target
/// location posterior after i − 1 misses. Reference for the identity test.
double discoveryProbabilityStepwise(const geometry::Raster<float>& prior,
                                    const geometry::Raster<std::uint8_t>& obstacle,
                                    const std::vector<std::vector<int>>& frames, double p_d);

/// The cells (row-major indices, enterable, on the map) observed by one frame.
/// With `visibility`, only the cells in line of sight from `cell` (terrain occlusion).
std::vector<int> frameCells(const FootprintTables& tables,
                            const geometry::Raster<std::uint8_t>& obstacle, geometry::Cell cell,
                            int heading, const LineOfSight* visibility = nullptr);

/// The minute of a look at `t_s` among `minutes` (times in (60k, 60(k+1)] s are minute k, t = 0
/// minute 0, the last minute takes what is later): MissionResult::pos_gain_per_minute's index.
inline std::size_t minuteOf(double t_s, std::size_t minutes) {
  return std::min(minutes - 1,
                  static_cast<std::size_t>(std::max(0.0, std::ceil(t_s / 60.0) - 1.0)));
}

/// The footprint tables of each group's vehicles (index = UavResult::group); a fleet without
/// groups has one, and converts from it.
class FleetFootprints {
 public:
  FleetFootprints(const FootprintTables& tables) : groups_{&tables} {}  // NOLINT: one group
  explicit FleetFootprints(std::vector<const FootprintTables*> groups)
      : groups_(std::move(groups)) {}
  const FootprintTables& of(const UavResult& u) const {
    return *groups_[static_cast<std::size_t>(u.group)];
  }
  /// The largest footprint and reach of any group.
  int maxFootprint() const;
  double maxReach() const;

 private:
  std::vector<const FootprintTables*> groups_;
};

/// Fills result.metrics (except timing) from the tracks, looks and targets. Pass the mission's
/// `visibility` when occlusion was modelled, so per-UAV recounts see what the frames saw, and
/// its target `motion` (null = static). `first_frames_observed` is false for a re-plan (each
/// UAV's first track point was observed before it), and `first_step` the motion's step its
/// prior stands at (MissionSetup::belief_step).
void computeMetrics(MissionResult& result, const PlanningMap& map, const FleetFootprints& tables,
                    const LineOfSight* visibility = nullptr, const TargetMotion* motion = nullptr,
                    bool first_frames_observed = true, int first_step = 0);

/// The cumulative detection probability over time of one target located by the normalized
/// prior and moving by `motion` (null: static): every frame of the tracks in time order, the
/// target's location posterior predicted through the time steps between them.
struct DetectionOverTime {
  std::vector<PosSample> per_minute;  ///< as Metrics::pos_over_time (moving-target bound)
  double final_probability = 0.0;     ///< P(T)
  double expected_time_s = 0.0;       ///< E[min(T_d, T)]
  double escaped_mass = 0.0;          ///< unsearched mass off the map by T
  /// Σ over frames of the mass the frame newly detects × γ^D, D the fleet's distance flown by
  /// then [km], γ = MissionConfig::discount_per_km: finding early scores more.
  double discounted_probability = 0.0;
  /// Its bound: the same sum over the increments of the best-cells bound (static targets: the
  /// best-cells mass of the swath cells flown by each frame; moving: P_d × the best predicted
  /// mass per frame). A bound since γ^D never grows along the frames.
  double discounted_bound = 0.0;
};
/// `best_cells`: bestCellsMass of the map when the caller has it (computed otherwise).
DetectionOverTime detectionOverTime(const MissionResult& result, const PlanningMap& map,
                                    const FleetFootprints& tables, const LineOfSight* visibility,
                                    const TargetMotion* motion, bool first_frames_observed,
                                    int first_step = 0,
                                    const std::vector<double>* best_cells = nullptr);

/// Entry k (k = 0 .. enterable cells): the sum of the k largest normalized prior masses q(c)
/// over enterable cells, largest first (all 0 when the prior has no mass).
std::vector<double> bestCellsMass(const geometry::Raster<float>& prior,
                                  const geometry::Raster<std::uint8_t>& obstacle);

}  // namespace deroa::planner
