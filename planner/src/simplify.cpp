// SPDX-License-Identifier: MIT
#include "deroa/planner/simplify.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

#include "deroa/geometry/cell_iterators.hpp"

namespace deroa::planner {

namespace {

/// Signed turn sense at waypoint b on a → b → c: +1 clockwise (right), −1 left, 0 straight.
int turnSense(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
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

bool shortcutClear(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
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

/// The part [t0, t1] (t in [0, 1] along a → b) of the segment inside cell c's square.
std::pair<double, double> intervalInCell(const geometry::GridSpec& spec, geometry::Cell c,
                                         const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d centre = geometry::cellCenter(spec, c);
  const Eigen::Vector2d d = b - a;
  double t0 = 0.0;
  double t1 = 1.0;
  for (int axis = 0; axis < 2; ++axis) {
    const double lo = centre[axis] - 0.5 * spec.cell_size;
    const double hi = centre[axis] + 0.5 * spec.cell_size;
    if (d[axis] == 0.0) continue;  // the supercover put the segment inside this slab
    double enter = (lo - a[axis]) / d[axis];
    double leave = (hi - a[axis]) / d[axis];
    if (enter > leave) std::swap(enter, leave);
    t0 = std::max(t0, enter);
    t1 = std::min(t1, leave);
  }
  return {t0, std::max(t0, t1)};
}

}  // namespace

void followTerrain(std::vector<Waypoint>& waypoints, const geometry::Raster<float>& elevation,
                   double tolerance_m) {
  if (elevation.mat().empty() || !(tolerance_m > 0.0) || waypoints.size() < 2) return;
  const geometry::GridSpec& spec = elevation.spec();
  const double span = 0.5 * tolerance_m;
  struct Crossed {
    geometry::Cell cell;
    double t0, t1;  // where the leg is inside the cell
    double z;
    double mid() const { return 0.5 * (t0 + t1); }
  };
  std::vector<Waypoint> out;
  std::vector<Crossed> crossed;
  for (std::size_t k = 0; k + 1 < waypoints.size(); ++k) {
    const Waypoint& a = waypoints[k];
    const Waypoint& b = waypoints[k + 1];
    out.push_back(a);
    crossed.clear();
    // Cells the leg passes through; cells it only touches at a corner are left out (whether a
    // sub-leg's supercover still touches them depends on rounding of the split point).
    const double min_chord = 1e-6 * spec.cell_size / std::max((b.xy - a.xy).norm(), 1e-9);
    for (const geometry::Cell c : geometry::cellsOnSegment(spec, a.xy, b.xy)) {
      if (!spec.contains(c) || std::isnan(elevation(c))) continue;
      const auto [t0, t1] = intervalInCell(spec, c, a.xy, b.xy);
      if (t1 - t0 > min_chord) crossed.push_back({c, t0, t1, elevation(c)});
    }
    std::stable_sort(crossed.begin(), crossed.end(),
                     [](const Crossed& x, const Crossed& y) { return x.mid() < y.mid(); });
    // Grow the current piece of the leg cell by cell; when the next cell would widen its span
    // of ground beyond `span`, end the piece in the middle of the last cell taken, which the
    // next piece then shares.
    double start = 0.0;
    std::size_t first = 0;  // no cell before this one reaches into the current piece
    double lo = INFINITY;
    double hi = -INFINITY;
    for (std::size_t i = 0; i < crossed.size(); ++i) {
      const double z = crossed[i].z;
      if (std::max(hi, z) - std::min(lo, z) > span && i > 0 && crossed[i - 1].mid() > start) {
        const Crossed& shared = crossed[i - 1];
        start = shared.mid();
        Waypoint w;
        w.cell = shared.cell;
        w.xy = a.xy + start * (b.xy - a.xy);
        w.time_s = a.time_s + start * (b.time_s - a.time_s);
        w.track_index = a.track_index;
        w.terrain_following = true;
        out.push_back(w);
        lo = INFINITY;
        hi = -INFINITY;
        std::size_t new_first = i - 1;
        for (std::size_t j = first; j < i; ++j) {
          if (crossed[j].t1 >= start) {
            new_first = std::min(new_first, j);
            lo = std::min(lo, crossed[j].z);
            hi = std::max(hi, crossed[j].z);
          }
        }
        first = new_first;
      }
      lo = std::min(lo, z);
      hi = std::max(hi, z);
    }
  }
  out.push_back(waypoints.back());
  waypoints = std::move(out);
}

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
                             const std::vector<geometry::Polygon>& polygons, int max_zigzag_steps) {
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
    std::optional<double> lowest;
    for (const geometry::Cell c : geometry::cellsOnSegment(spec, w.xy, waypoints[k + 1].xy)) {
      const auto z = ground(c);
      if (z && (!highest || *z > *highest)) highest = z;
      if (z && (!lowest || *z < *lowest)) lowest = z;
    }
    w.leg_max_ground_m = highest;
    w.leg_min_ground_m = lowest;
  }
}

}  // namespace deroa::planner
