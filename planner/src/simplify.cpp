// SPDX-License-Identifier: MIT
#include "deroa/planner/simplify.hpp"

#include <cmath>
#include <optional>

#include "deroa/geometry/cell_iterators.hpp"

namespace deroa::planner {

namespace {

/// Signed turn sense at waypoint b on a → b → c: +1 clockwise (right), −1 left, 0 straight.
int turnSense(const Eigen::Vector2d& a,
              const Eigen::Vector2d& b,
              const Eigen::Vector2d& c,
              double scale) {
  const Eigen::Vector2d u = b - a;
  const Eigen::Vector2d v = c - b;
  const double cross = u.x() * v.y() - u.y() * v.x();
  const double eps = 1e-9 * scale * scale;
  if (cross > eps) {
    return -1;  // counter-clockwise in x-east/y-north = left
  }
  if (cross < -eps) {
    return 1;
  }
  return 0;
}

bool shortcutClear(const Eigen::Vector2d& a,
                   const Eigen::Vector2d& b,
                   const geometry::Raster<std::uint8_t>& obstacle,
                   const std::vector<geometry::Polygon>& polygons) {
  const geometry::GridSpec& spec = obstacle.spec();
  for (const geometry::Cell c : geometry::cellsOnSegment(spec, a, b)) {
    if (!spec.contains(c) || obstacle(c) != 0) {
      return false;
    }
  }
  return polygons.empty() || geometry::segmentIsClear(polygons, a, b);
}

}  // namespace

int trackTurns(const std::vector<TrackPoint>& track) {
  int turns = 0;  // a turn at the start (first step leaves the start heading) counts too
  for (std::size_t i = 1; i < track.size(); ++i) {
    if (track[i].heading != track[i - 1].heading) {
      ++turns;
    }
  }
  return turns;
}

SimplifiedPath simplifyTrack(const std::vector<TrackPoint>& track,
                             const geometry::Raster<std::uint8_t>& obstacle,
                             const std::vector<geometry::Polygon>& polygons,
                             int max_zigzag_steps) {
  SimplifiedPath out;
  if (track.empty()) {
    return out;
  }
  out.turns_before = trackTurns(track);
  auto make = [&](std::size_t i) {
    Waypoint w;
    w.cell = track[i].cell;
    w.xy = track[i].xy;
    w.time_s = track[i].time_s;
    w.track_index = static_cast<int>(i);
    return w;
  };
  std::vector<Waypoint> w;
  w.push_back(make(0));
  // The heading of point i is the heading of the step that arrived there; the UAV turned at
  // point i − 1 when it differs from the heading of point i − 1.
  for (std::size_t i = 2; i < track.size(); ++i) {
    if (track[i].heading != track[i - 1].heading) {
      w.push_back(make(i - 1));
    }
  }
  if (track.size() > 1) {
    w.push_back(make(track.size() - 1));
  }
  const double scale = obstacle.spec().cell_size > 0.0 ? obstacle.spec().cell_size : 1.0;

  bool changed = true;
  while (changed) {
    changed = false;
    for (std::size_t k = 1; k + 2 < w.size(); ++k) {
      const int s1 = turnSense(w[k - 1].xy, w[k].xy, w[k + 1].xy, scale);
      const int s2 = turnSense(w[k].xy, w[k + 1].xy, w[k + 2].xy, scale);
      if (s1 == 0 || s2 == 0 || s1 == s2) {
        continue;
      }
      if (w[k + 1].track_index - w[k].track_index > max_zigzag_steps) {
        continue;
      }
      if (!shortcutClear(w[k - 1].xy, w[k + 2].xy, obstacle, polygons)) {
        continue;
      }
      w.erase(w.begin() + static_cast<std::ptrdiff_t>(k),
              w.begin() + static_cast<std::ptrdiff_t>(k + 2));
      changed = true;
      break;
    }
  }
  // Drop collinear interior points (no direction change left there).
  std::vector<Waypoint> final_w;
  for (std::size_t k = 0; k < w.size(); ++k) {
    if (k > 0 && k + 1 < w.size() && !final_w.empty() &&
        turnSense(final_w.back().xy, w[k].xy, w[k + 1].xy, scale) == 0 &&
        (w[k].xy - final_w.back().xy).dot(w[k + 1].xy - w[k].xy) > 0.0) {
      continue;
    }
    final_w.push_back(w[k]);
  }
  out.waypoints = std::move(final_w);
  out.turns_after = std::max(0, static_cast<int>(out.waypoints.size()) - 2);
  return out;
}

void attachGround(std::vector<Waypoint>& waypoints, const geometry::Raster<float>& elevation) {
  if (elevation.mat().empty()) return;
  const geometry::GridSpec& spec = elevation.spec();
  auto ground = [&](geometry::Cell c) -> std::optional<double> {
    if (!spec.contains(c)) return std::nullopt;
    const float z = elevation(c);
    return std::isnan(z) ? std::nullopt : std::optional<double>(z);
  };
  for (std::size_t k = 0; k < waypoints.size(); ++k) {
    Waypoint& w = waypoints[k];
    w.ground_m = ground(w.cell);
    if (k + 1 == waypoints.size()) break;
    std::optional<double> highest;
    for (const geometry::Cell c :
         geometry::cellsOnSegment(spec, w.xy, waypoints[k + 1].xy)) {
      const auto z = ground(c);
      if (z && (!highest || *z > *highest)) highest = z;
    }
    w.leg_max_ground_m = highest;
  }
}

}  // namespace deroa::planner
