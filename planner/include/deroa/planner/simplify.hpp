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
  int turns_before = 0;  ///< heading changes along the track (each ±45°)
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

/// Fills Waypoint::ground_m and Waypoint::leg_max_ground_m from `elevation` [m AMSL]; leaves
/// them empty when `elevation` is empty (no DEM). NaN cells (nodata) are skipped.
void attachGround(std::vector<Waypoint>& waypoints, const geometry::Raster<float>& elevation);

/// Heading changes along a track (the turn count before simplification).
int trackTurns(const std::vector<TrackPoint>& track);

}  // namespace deroa::planner
