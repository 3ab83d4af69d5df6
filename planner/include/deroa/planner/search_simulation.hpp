// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "deroa/planner/mission_config.hpp"
#include "deroa/planner/mission_result.hpp"
#include "deroa/planner/rng.hpp"

namespace deroa::planner {

/// What a search found: the targets with their first detections, and the reports.
struct SearchOutcome {
  std::vector<TargetResult> targets;
  int true_detections = 0;
  int false_alarms = 0;
};

/// Where the reports of a search come from. The coordinator asks for one report per footprint
/// cell a UAV sees (enterable, in line of sight) and applies its Bayes update (Eq. 3).
class ObservationSource {
 public:
  virtual ~ObservationSource() = default;
  /// Whether UAV `uav_id` at `time_s` [s] reports a target in cell `cell` (row·cols + col).
  virtual bool report(geometry::Cell cell, int cell_index, int uav_id, double time_s) = 0;
  /// What the search has found so far.
  virtual SearchOutcome outcome() const = 0;
};

/// The expected observation model of an operational plan: every look is a non-detection, so
/// the map after a look is the Eq. 3 update with "not detected", and nothing is ever found.
class ExpectedSearch final : public ObservationSource {
 public:
  bool report(geometry::Cell /*cell*/, int /*cell_index*/, int /*uav_id*/,
              double /*time_s*/) override {
    return false;
  }
  SearchOutcome outcome() const override { return {}; }
};

/// The Monte-Carlo ground truth of the paper's section 4: `mission.targets` targets drawn from
/// the prior over the enterable cells (at most one per cell; fewer when fewer cells have
/// p > 0), and every report drawn with P_d where a target is and P_fa elsewhere. Its random
/// streams derive from the mission seed (kTargetStream, kSensorStream). With a moving `motion`
/// the targets move by it (kTargetMotionStream), through every time step up to the latest
/// report time asked so far; a target that leaves the map is never seen again.
class SimulatedSearch final : public ObservationSource {
 public:
  /// `sensor_seed` replaces the sensor stream's seed (deroa fly: each flight of a loop draws
  /// its own reports from the same targets).
  SimulatedSearch(const PlanningMap& map, const MissionConfig& config,
                  std::optional<std::uint64_t> sensor_seed = std::nullopt,
                  std::shared_ptr<const TargetMotion> motion = nullptr);
  bool report(geometry::Cell cell, int cell_index, int uav_id, double time_s) override;
  SearchOutcome outcome() const override { return outcome_; }

 private:
  /// The targets' cells now, moved to step moved_to_ (−1: left the map).
  void moveTo(double time_s);

  DetectionModel model_;
  Rng sensor_rng_;
  std::vector<int> target_at_;  ///< per cell: index into outcome_.targets + 1, 0 = none
  SearchOutcome outcome_;
  std::shared_ptr<const TargetMotion> motion_;  ///< null: static targets (target_at_)
  Rng motion_rng_;
  std::vector<int> cell_now_;  ///< moving targets: grid index per target, −1 = off the map
  int moved_to_ = 0;
  int grid_cols_ = 0;
};

}  // namespace deroa::planner
