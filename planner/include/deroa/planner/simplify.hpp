// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <vector>

#include "deroa/geometry/polygon.hpp"
#include "deroa/geometry/raster.hpp"
#include "deroa/planner/mission_result.hpp"

namespace deroa::planner {

/// The simplified path of one track and its turn counts.
struct SimplifiedPath {
  std::vector<Waypoint> waypoints;
  int turns_before = 0;  ///< heading changes along the track (any size)
  int turns_after = 0;   ///< interior waypoints left (each a direction change)
};

/// Path simplification for export to an autopilot.
///
/// 1. Waypoints only at inflection points: the start, every cell where the heading changes,
///    and the end.
/// 2. Zig-zag merge: two consecutive interior waypoints whose turns have opposite sense and that
///    are at most `max_zigzag_steps` track steps apart (a sideways jog) are both dropped when
///    the straight shortcut between the waypoints before and after them is clear: it meets no
///    obstacle polygon (geometry::segmentIsClear) and every cell it passes through
///    (geometry::cellsOnSegment, supercover) is on the map and not an obstacle. Repeated until
///    nothing changes.
/// 3. Interior waypoints that no longer change direction (collinear) are dropped.
/// The simplified path is for flying/export; metrics are computed on the cell track.
SimplifiedPath simplifyTrack(const std::vector<TrackPoint>& track,
                             const geometry::Raster<std::uint8_t>& obstacle,
                             const std::vector<geometry::Polygon>& polygons,
                             int max_zigzag_steps = 3);

/// Terrain following for missions flown at a height above the ground: splits legs so that the
/// ground under each leg (the elevation band's cells it passes through; attachGround also
/// counts cells touched only at a corner, which can only raise the flown altitude) spans at
/// most `tolerance_m` / 2 from its lowest to its highest cell. Each new waypoint
/// lies on the leg at the centre of a crossed cell, so consecutive legs share that cell; an
/// exporter that flies each waypoint h above the highest ground of its two legs then keeps the
/// UAV between h and h + tolerance_m above every crossed cell, except where neighbouring cells
/// of a leg differ by more than tolerance_m / 2 (a straight leg cannot climb a cliff). A leg is
/// split only where keeping it whole would break that span. New waypoints carry
/// `terrain_following` = true, the time interpolated along the leg and the track index of the
/// leg's first waypoint. Nothing changes when `elevation` is empty or `tolerance_m` <= 0.
void followTerrain(std::vector<Waypoint>& waypoints, const geometry::Raster<float>& elevation,
                   double tolerance_m);

/// Fills Waypoint::ground_m, leg_max_ground_m and leg_min_ground_m from `elevation` [m AMSL];
/// leaves them empty when `elevation` is empty (no DEM). NaN cells (nodata) are skipped.
void attachGround(std::vector<Waypoint>& waypoints, const geometry::Raster<float>& elevation);

/// Heading changes along a track (the turn count before simplification).
int trackTurns(const std::vector<TrackPoint>& track);

}  // namespace deroa::planner
