// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "deroa/geometry/raster.hpp"
#include "deroa/planner/target_motion.hpp"

namespace deroa::planner {

/// Sensor reliability: P(D|H) = p_d (detection given a target), P(D|¬H) = p_fa (false alarm).
struct DetectionModel {
  double p_d = 0.9;
  double p_fa = 0.05;
};

/// Bayes update of one cell, Eq. 3:
///   detection:     P(H|D)  = P_d·p / (P_d·p + P_fa·(1 − p))
///   no detection:  P(H|¬D) = (1−P_d)·p / ((1−P_d)·p + (1−P_fa)·(1 − p))
/// When the denominator is 0 the observation has zero likelihood under both hypotheses (e.g. a
/// detection with P_fa = 0 at p = 0, or no detection with P_d = 1 at p = 1): the model rules it
/// out, so it carries no usable information and p is returned unchanged (never NaN).
/// The result is clamped to [0, 1].
double bayesUpdate(double p, bool detected, const DetectionModel& model);

/// The shared probability map (paper 3.3): target-existence probability per cell, the obstacle
/// mask and per-cell look counts. One map for the whole fleet (see planner/README.md).
/// Storage is row-major, index = row·cols + col.
class WorldModel {
 public:
  WorldModel() = default;
  /// `prior` values must lie in [0, 1]. Obstacle cells are never observed.
  WorldModel(const geometry::Raster<float>& prior, const geometry::Raster<std::uint8_t>& obstacle,
             DetectionModel model);

  /// Targets move by `motion` between looks (null or static: they do not); the map stands at
  /// time step `step` of it.
  void setMotion(std::shared_ptr<const TargetMotion> motion, int step = 0);
  /// The motion, or null when targets are static.
  const TargetMotion* motion() const { return motion_.get(); }
  /// Predicts the map through every whole time step up to `t_s` (never backwards: a look
  /// reported for an earlier time is applied to the map as it is, at most one step late).
  void advanceTo(double t_s);
  /// Time steps predicted so far (0 for static targets).
  int step() const { return step_; }

  const geometry::GridSpec& spec() const { return spec_; }
  int rows() const { return spec_.rows; }
  int cols() const { return spec_.cols; }
  int index(geometry::Cell c) const { return c.row * spec_.cols + c.col; }
  bool contains(geometry::Cell c) const { return spec_.contains(c); }
  /// On the map and not an obstacle.
  bool enterable(geometry::Cell c) const { return contains(c) && blocked_[index(c)] == 0; }
  bool enterableIndex(int i) const { return blocked_[i] == 0; }

  double probability(geometry::Cell c) const { return probability_[index(c)]; }
  double probabilityAt(int i) const { return probability_[i]; }
  double prior(geometry::Cell c) const { return prior_[index(c)]; }
  double priorAt(int i) const { return prior_[i]; }
  std::int32_t looks(geometry::Cell c) const { return looks_[index(c)]; }
  std::int32_t looksAt(int i) const { return looks_[i]; }

  /// One observation of cell `c` (must be enterable): Bayes update Eq. 3 and look count + 1.
  void observe(geometry::Cell c, bool detected);

  /// Whether a cell has been looked at: by this mission, or before it (markSeenBefore). The
  /// planner's "unseen cells" are the cells not seen; look counts are this mission's own.
  bool seenAt(int i) const { return seen_[i] != 0; }
  /// Cells with earlier_looks > 0 count as seen (a re-plan: the flown looks, already in the
  /// probabilities it starts from). Same grid as the model.
  void markSeenBefore(const geometry::Raster<std::int32_t>& earlier_looks);

  /// The per-cell arrays behind probabilityAt, looksAt, seenAt and enterableIndex (row-major), for
  /// loops that must not reload them after every store (the reward's inner loop).
  const float* probabilityData() const { return probability_.data(); }
  const std::int32_t* looksData() const { return looks_.data(); }
  const std::uint8_t* seenData() const { return seen_.data(); }
  const std::uint8_t* blockedData() const { return blocked_.data(); }

  const DetectionModel& detectionModel() const { return model_; }

  /// The current map (after all updates so far) and the look counts as rasters.
  geometry::Raster<float> posterior() const;
  geometry::Raster<std::int32_t> lookCounts() const;

 private:
  geometry::GridSpec spec_;
  DetectionModel model_;
  std::vector<float> prior_;
  std::vector<float> probability_;
  std::vector<std::int32_t> looks_;
  std::vector<std::uint8_t> seen_;  ///< 1 = looked at, by this mission or before it
  std::vector<std::uint8_t> blocked_;
  std::shared_ptr<const TargetMotion> motion_;
  int step_ = 0;
};

/// Predicts a map of existence probabilities (row-major) from time step `step` through step
/// `to`, one step at a time, each clamped at 1 (motion can crowd more than one expected target
/// into a cell, e.g. on a road); `step` ends at `to` (unchanged when already there).
void predictProbabilities(const TargetMotion& motion, std::vector<float>& p, int& step, int to);

/// The map predicted ahead of its current step, for planners scoring a plan's step k on the
/// belief at that step's time: frame j is the map after j more prediction steps (frame 0 = the
/// map now). Without motion every frame is the map itself (no copies). Frames are predicted only
/// near where a plan can look: they are valid within Chebyshev distance `reach` of `center`
/// (frame 0 everywhere), and must not be read elsewhere.
class BeliefForecast {
 public:
  /// Makes frames 0..frames of `world` around `center`.
  void update(const WorldModel& world, int frames, geometry::Cell center, int reach);
  /// Frame j, j clamped to [0, frames()].
  const float* frame(int j) const;
  int frames() const { return frames_; }
  /// The drift shift from frame 0 to frame j (the cell mass at frame j came from, minus this).
  CellShift shift(int j) const;
  /// The frame a look at mission time t_s is scored on: its time step ahead of frame 0, clamped
  /// to [0, frames()] (0 without motion).
  int frameAt(double t_s) const;
  /// The largest probability within `reach` of `center` in frames 0..frames() (the detection
  /// objective's scale).
  double peak() const { return peak_; }

 private:
  const WorldModel* world_ = nullptr;
  int step_ = 0;
  int frames_ = 0;
  double peak_ = 0.0;
  std::vector<std::vector<float>> ahead_;  ///< frames 1..frames_
  std::vector<CellShift> shifts_;          ///< per frame 0..frames_
};

}  // namespace deroa::planner
