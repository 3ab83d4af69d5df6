// SPDX-License-Identifier: MIT
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "deroa/geometry/grid_spec.hpp"
#include "deroa/planner/mission_config.hpp"
#include "deroa/planner/world_model.hpp"

namespace deroa::planner {

/// The geometry of the IAMSAR search patterns (planner/README.md, "Search patterns"), in grid
/// units: a point is (row, col) as real numbers, cell (r, c)'s centre at (r, c), so one unit is
/// one cell and row grows southwards. Bearings are degrees clockwise from north (0 = north =
/// row − 1, 90 = east = col + 1), as fleet.start_heading_deg.
struct GridPoint {
  double row = 0.0;
  double col = 0.0;
};

/// A pattern's turn points in flight order; its legs are the straight lines between them.
using PatternPath = std::vector<GridPoint>;

/// One unit step along bearing `deg` in grid units: (−cos, sin).
GridPoint bearingStep(double deg);

/// What every pattern is laid out from [grid units].
struct PatternFrame {
  GridPoint datum;               ///< the datum (commence search point of square, sector, rings)
  double spacing = 1.0;          ///< track spacing S [cells]
  double orientation_deg = 0.0;  ///< bearing of the first leg (creeping line: of the legs)
  double radius = 5.0;           ///< sector search radius R [cells]
  /// The search area, inclusive cell bounds (the enterable cells' bounding box): the creeping
  /// line's legs span it, the expanding square and the rings grow until they cover it.
  int row_min = 0;
  int row_max = 0;
  int col_min = 0;
  int col_max = 0;
};

/// Expanding square (IAMSAR "SS") from the datum, every turn 90° to the right: legs S, S, 2S,
/// 2S, 3S, 3S, … until the square covers the area (its rings, corners included, pass the area's
/// farthest edge from the datum by S/2). Part k of n (1-based) is the interleaved
/// spiral of UAV k in a team of n: its tracks lie k·S, (k + n)·S, (k + 2n)·S, … from the datum
/// on every side (legs a, a, 2a, 2a, 2a + d, 2a + d, 2a + 2d, … with a = k·S, d = n·S), so the
/// n spirals together fly the tracks of the single one (n = 1: the IAMSAR legs).
PatternPath expandingSquare(const PatternFrame& frame, int part = 1, int parts = 1);

/// Sector search (IAMSAR "VS"): `triangles` equilateral triangles of side R, each flown datum →
/// P(β) → P(β + 60°) → datum with 120° right turns, P(β) the point R from the datum on bearing β.
/// Triangles come in sets of three whose β are θ, θ + 240°, θ + 120° (θ = orientation +
/// `rotation_deg`), so each set is the standard nine-leg pattern: six radials 60° apart, every
/// return leg through the datum continuing as the next triangle's first leg. Set j (of
/// triangles / 3, rounded up) is turned a further j·60°/(sets) so the sets' radials interleave.
std::vector<PatternPath> sectorTriangles(const PatternFrame& frame, int triangles,
                                         double rotation_deg = 0.0);

/// Creeping line / parallel track (IAMSAR "CS"/"PS"): legs along the orientation, S apart across
/// the area, the first S/2 in from its edge, each clipped to the area shrunk by S/2 (so the turn
/// points lie S/2 inside its edge); leg j is flown forwards for even j, backwards for odd j.
std::vector<PatternPath> creepingLineLegs(const PatternFrame& frame);

/// Rings: circles of radius S, 2S, … around the datum until they cover the area, each a closed
/// polygon (vertices ≤ 1 cell apart, at least 8) flown clockwise from the bearing of the
/// orientation; consecutive rings are joined by the radial between their first points.
std::vector<PatternPath> ringLoops(const PatternFrame& frame);

/// The cells along a path in flight order: each leg sampled at most one cell apart and rounded
/// to the nearest cell, repeated cells dropped (8-connected within a leg). Cells may lie off
/// the map.
std::vector<geometry::Cell> rasterizePath(const PatternPath& path);

/// Contiguous parts of about equal weight: part[i] for item i, from 0 up in steps of 0 or 1 to at
/// most `parts` − 1, item i in the part its weight's middle falls in (running weight over
/// total × parts); every part has an item when there are at least `parts` items.
std::vector<int> splitContiguous(const std::vector<double>& weights, int parts);

/// The sweep width W of a footprint: its swath 2·semi-minor, at least one cell [m].
double sweepWidthM(double semi_minor_m, double cell_size_m);

/// Track spacing S [m]: planner.pattern.spacing_m, or W / C (C = coverage_factor).
double trackSpacingM(const PatternSettings& pattern, double sweep_width_m);

/// The explicit datum (planner.pattern.datum_xy or datum_lat_lon) in map metres; nullopt when
/// neither is given.
std::optional<Eigen::Vector2d> patternDatumXy(const PatternSettings& pattern,
                                              const geometry::GridSpec& spec);

/// The key that gave the datum, for messages ("planner.pattern.datum_xy" or "…datum_lat_lon").
std::string patternDatumKey(const PatternSettings& pattern);

/// The datum cell: the explicit one, or the probability-weighted centroid of the prior over the
/// enterable cells, moved to the nearest enterable cell (squared distance, ties: lower row, then
/// col) when it is not enterable; the map centre's nearest enterable cell on an all-zero prior.
geometry::Cell patternDatumCell(const PatternSettings& pattern,
                                const geometry::Raster<float>& prior, const WorldModel& world);

}  // namespace deroa::planner
