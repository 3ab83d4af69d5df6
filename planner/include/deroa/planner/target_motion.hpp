// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "deroa/geometry/raster.hpp"
#include "deroa/planner/rng.hpp"

namespace deroa::planner {

/// From `from_s` on (until the next segment) the target drifts at this velocity.
struct DriftSegment {
  double from_s = 0.0;    ///< mission time [s]; the first segment starts at 0
  double east_mps = 0.0;  ///< [m/s]
  double north_mps = 0.0;
};

/// Motion along the road network: road cells are those with road_buffer ≥ min_buffer.
struct RoadMotion {
  double speed_mps = 1.4;     ///< walking/driving speed along the road [m/s]
  double leave_per_km = 0.0;  ///< probability of leaving the road per km travelled on it
  double min_buffer = 0.9;    ///< road_buffer band value from which a cell is a road cell
};

/// mission.yaml `targets.motion` (planner/README.md, "Moving targets"). Empty = static.
struct MotionConfig {
  std::vector<DriftSegment> drift;  ///< piecewise-constant drift; empty = none
  double diffusion_m2_per_s = 0.0;  ///< D of the random walk; 0 = none
  /// Or the random walk of a walker at this speed turning at random every time step:
  /// D = v²·dt / 4 (per-axis variance (v·dt)²/2 per step).
  std::optional<double> diffusion_speed_mps;
  std::optional<RoadMotion> roads;  ///< motion along roads; none = no road motion
  std::optional<double> step_s;     ///< time resolution; default the straight-step time
  bool isStatic() const {
    return drift.empty() && diffusion_m2_per_s == 0.0 && !diffusion_speed_mps && !roads;
  }
};

/// A displacement by whole cells.
struct CellShift {
  int drow = 0;
  int dcol = 0;
  friend bool operator==(CellShift a, CellShift b) { return a.drow == b.drow && a.dcol == b.dcol; }
};

/// Rows [row0, row1) × columns [col0, col1) of a grid.
struct CellRect {
  int row0 = 0;
  int col0 = 0;
  int row1 = 0;
  int col1 = 0;
  int width() const { return col1 - col0; }
  int height() const { return row1 - row0; }
};

/// The Markov transition of a target's position on the grid over one time step dt, and the
/// same motion for a simulated target. One prediction step applies, in this order:
///   1. roads: on road cells, the share leaving the road (1 − (1 − leave_per_km)^(v·dt/1 km))
///      moves evenly to the off-road neighbours (8-connected), and of the rest a share
///      v·dt/cell moves evenly to the road neighbours (in ⌈v·dt/cell⌉ sub-steps when > 1);
///   2. diffusion: off road cells (all cells without roads), a separable discrete Gaussian of
///      variance σ² = 2·D·dt per axis ([σ²/2, 1 − σ², σ²/2] in cells² when σ² ≤ 2/3 cell², else
///      the sampled Gaussian truncated at 3σ, normalized);
///   3. drift: the whole map moves by whole cells, round(X(t_k)/cell) − round(X(t_{k−1})/cell)
///      per axis with X the integrated drift, so the belief never spreads from drifting and is
///      exact for drift by whole cells per step.
/// Mass carried off the map is dropped and counted as escaped; obstacles do not stop targets
/// (a no-fly zone restricts aircraft, not people or boats). Linear, non-negative and
/// mass-conserving except for what escapes.
class TargetMotion {
 public:
  TargetMotion() = default;
  /// `road_buffer` is needed (non-empty, same grid, with road cells) only for road motion;
  /// `default_step_s` is the step when config.step_s is unset.
  TargetMotion(const MotionConfig& config, const geometry::GridSpec& spec,
               const geometry::Raster<float>& road_buffer, double default_step_s);

  bool isStatic() const { return static_; }
  double stepS() const { return step_s_; }
  /// The number of whole time steps in [0, t]: the prediction step a look at time t is made in.
  int stepAt(double t_s) const;
  /// The drift shift of step k (k ≥ 1): from the belief at step k − 1 to step k.
  CellShift driftShift(int k) const;
  /// The total drift shift from step `from` to step `to` (to ≥ from).
  CellShift driftShift(int from, int to) const;

  /// One step k (≥ 1) of prediction of `mass` (row-major, spec's size) in place. Returns the
  /// mass that left the map.
  double predict(std::vector<float>& mass, int k) const;
  /// The same on the cells of `window` only, as if the map ended at its edges: exact on the
  /// window shrunk by reachPerStep() on every side (what lies beyond is not read or written).
  void predict(std::vector<float>& mass, int k, const CellRect& window) const;
  /// The farthest a step moves mass [cells, Chebyshev].
  int reachPerStep() const { return reach_per_step_; }
  /// A simulated target at `cell` through step k: its cell after, or nullopt when it left the
  /// map.
  std::optional<geometry::Cell> move(geometry::Cell cell, int k, Rng& rng) const;

  /// Road cells (row-major 0/1), empty without road motion.
  const std::vector<std::uint8_t>& roadCells() const { return road_; }

 private:
  /// One step on `local`, the window's cells (row-major, window.width() wide).
  void step(std::vector<double>& local, int k, const CellRect& window) const;
  /// Integrated drift X(t) [m] east, north.
  void driftAt(double t_s, double& east_m, double& north_m) const;

  bool static_ = true;
  geometry::GridSpec spec_;
  MotionConfig config_;
  double step_s_ = 1.0;
  std::vector<double> kernel_;  ///< 1-D diffusion kernel, centre at index kernel_.size() / 2
  std::vector<std::uint8_t> road_;
  /// Per road cell, its road and off-road neighbours (grid indices); built once.
  std::vector<std::vector<int>> road_next_;
  std::vector<std::vector<int>> off_road_next_;
  int road_substeps_ = 0;
  double road_move_ = 0.0;   ///< share moving to road neighbours per sub-step
  double road_leave_ = 0.0;  ///< share leaving the road per step
  int reach_per_step_ = 0;
};

}  // namespace deroa::planner
