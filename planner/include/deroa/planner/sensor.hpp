// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <vector>

#include "deroa/planner/kinematics.hpp"

namespace deroa::planner {

/// A cell offset (Δrow, Δcol) relative to the UAV's cell.
struct Offset {
  int drow = 0;
  int dcol = 0;
  friend bool operator==(Offset a, Offset b) { return a.drow == b.drow && a.dcol == b.dcol; }
  friend bool operator<(Offset a, Offset b) {
    return a.drow != b.drow ? a.drow < b.drow : a.dcol < b.dcol;
  }
};

/// Footprint geometry on the ground (paper 2.2.3, Figure 1).
///
/// Circular footprint: radius R = h·tan θ. With a gimbal tilt α the footprint becomes an
/// ellipse centred under the UAV with semi-major a = h·tan(θ + |α|) along the heading and
/// semi-minor b = h·tan θ across it (the cross-track half-width does not change with a pitch
/// tilt; the centre offset is 0, as in the paper's figure — an exact tilted cone would shift
/// the centre forward, which we leave out).
struct FootprintShape {
  double semi_major_m = 0.0;  ///< along the heading [m]
  double semi_minor_m = 0.0;  ///< across the heading [m]
  /// The height h above the ground the shape was computed from [m]; 0 when sensor.radius_m
  /// gives R directly.
  double height_m = 0.0;
  /// True when height_m is the mean height above the ground of an AMSL mission over an
  /// elevation band (footprintShape(config, map)), false when it is fleet.altitude_m itself.
  bool height_is_mean_above_ground = false;
};

/// R = h·tan θ, and the tilted ellipse. Angles in degrees. Throws std::invalid_argument when
/// θ + |α| ≥ 90° (the footprint would reach the horizon).
FootprintShape footprintFromOptics(double altitude_m, double half_angle_deg, double tilt_deg);

/// Precomputed per-heading cell-offset tables of a footprint on a grid of `cell_size_m` cells.
///
/// A cell belongs to the footprint when its centre lies inside the (closed) ellipse. The UAV's
/// own cell is always included, so a footprint smaller than half a cell is the cell under
/// the UAV.
///
/// Leading edges: for the step from heading h with turn τ (new heading h' = h + τ), the
/// offsets, relative to the new cell, of cells in footprint(h') that were not in footprint(h)
/// at the old cell. The footprint after a step is (footprint before) ∪ (leading edge) minus
/// what fell behind, so summing leading edges visits every newly observed cell exactly once
/// per step — that is what the reward evaluation uses. They are kept for the turns of `turns`
/// only, per (heading before, heading after).
class FootprintTables {
 public:
  FootprintTables() = default;
  FootprintTables(const FootprintShape& shape, double cell_size_m, TurnSet turns = TurnSet());

  const std::vector<Offset>& footprint(int heading) const { return footprint_[heading]; }
  /// Turn τ ∈ turns() from `heading_before`.
  const std::vector<Offset>& leadingEdge(int heading_before, Turn turn) const {
    return leading_[heading_before][turnedHeading(heading_before, turn)];
  }
  /// The turns the leading edges are kept for.
  const TurnSet& turns() const { return turns_; }
  /// Largest leading-edge size over all headings and the turns of turns() [cells].
  int maxLeadingEdge() const { return max_leading_; }
  /// Largest footprint size over all headings [cells].
  int maxFootprint() const { return max_footprint_; }
  /// Largest distance from the UAV's cell centre to a footprint cell centre [m].
  double maxReach() const { return max_reach_m_; }
  const FootprintShape& shape() const { return shape_; }
  double cellSize() const { return cell_size_m_; }

 private:
  FootprintShape shape_;
  double cell_size_m_ = 1.0;
  std::array<std::vector<Offset>, kHeadingCount> footprint_;
  TurnSet turns_;
  /// [heading before][heading after]; empty for heading changes not in turns_.
  std::array<std::array<std::vector<Offset>, kHeadingCount>, kHeadingCount> leading_;
  int max_leading_ = 0;
  int max_footprint_ = 0;
  double max_reach_m_ = 0.0;
};

/// True when the centre of the cell at `offset` lies in the footprint of `shape` flown along
/// `heading` (the per-cell test the tables are built from; also the tests' reference).
bool offsetInFootprint(const FootprintShape& shape, double cell_size_m, int heading, Offset offset);

}  // namespace deroa::planner
