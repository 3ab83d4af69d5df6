// SPDX-License-Identifier: MIT
#include "deroa/planner/search_patterns.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "deroa/geometry/crs_transform.hpp"

namespace deroa::planner {

namespace {

constexpr double kPi = 3.14159265358979323846;

GridPoint along(GridPoint p, double bearing_deg, double length) {
  const GridPoint u = bearingStep(bearing_deg);
  return {p.row + length * u.row, p.col + length * u.col};
}

/// The largest distance from the datum to the area's edge along a row or column [cells].
double squareReach(const PatternFrame& f) {
  return std::max({f.datum.row - (f.row_min - 0.5), (f.row_max + 0.5) - f.datum.row,
                   f.datum.col - (f.col_min - 0.5), (f.col_max + 0.5) - f.datum.col});
}

/// The largest distance from the datum to a corner of the area [cells].
double cornerReach(const PatternFrame& f) {
  const double dr = std::max(f.datum.row - (f.row_min - 0.5), (f.row_max + 0.5) - f.datum.row);
  const double dc = std::max(f.datum.col - (f.col_min - 0.5), (f.col_max + 0.5) - f.datum.col);
  return std::hypot(dr, dc);
}

/// Clips the line p + t·u to the box [r0, r1] × [c0, c1] (Liang–Barsky); false when it misses.
bool clipLine(GridPoint p, GridPoint u, double r0, double r1, double c0, double c1, double& t0,
              double& t1) {
  t0 = -std::numeric_limits<double>::infinity();
  t1 = std::numeric_limits<double>::infinity();
  const double starts[2] = {p.row, p.col};
  const double dirs[2] = {u.row, u.col};
  const double lo[2] = {r0, c0};
  const double hi[2] = {r1, c1};
  for (int k = 0; k < 2; ++k) {
    if (std::abs(dirs[k]) < 1e-12) {
      if (starts[k] < lo[k] - 1e-9 || starts[k] > hi[k] + 1e-9) return false;
      continue;
    }
    double a = (lo[k] - starts[k]) / dirs[k];
    double b = (hi[k] - starts[k]) / dirs[k];
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
  }
  return t0 <= t1 + 1e-9;
}

}  // namespace

GridPoint bearingStep(double deg) {
  const double rad = deg * kPi / 180.0;
  return {-std::cos(rad), std::sin(rad)};
}

PatternPath expandingSquare(const PatternFrame& f, int part, int parts) {
  const double a = part * f.spacing;
  const double d = parts * f.spacing;
  const double reach = squareReach(f);
  PatternPath path{f.datum};
  GridPoint p = f.datum;
  for (int leg = 0;; ++leg) {
    const int pair = leg / 2;
    const double length = pair == 0 ? a : 2.0 * a + (pair - 1) * d;
    // The legs of pair q lie t = a + ⌊q/2⌋·d out, and the ring they close spans −(t − d)..t
    // across (its corners come with the next ring): stop once t − d passes the area by S/2.
    if (a + (pair / 2 - 1) * d > reach + 0.5 * f.spacing) break;
    p = along(p, f.orientation_deg + 90.0 * (leg % 4), length);
    path.push_back(p);
  }
  return path;
}

std::vector<PatternPath> sectorTriangles(const PatternFrame& f, int triangles,
                                         double rotation_deg) {
  const int sets = (triangles + 2) / 3;
  std::vector<PatternPath> out;
  for (int t = 0; t < triangles; ++t) {
    const int set = t / 3;
    const double first[3] = {0.0, 240.0, 120.0};
    const double beta = f.orientation_deg + rotation_deg + set * 60.0 / sets + first[t % 3];
    out.push_back(
        {f.datum, along(f.datum, beta, f.radius), along(f.datum, beta + 60.0, f.radius), f.datum});
  }
  return out;
}

std::vector<PatternPath> creepingLineLegs(const PatternFrame& f) {
  const GridPoint u = bearingStep(f.orientation_deg);
  const GridPoint v = bearingStep(f.orientation_deg + 90.0);
  const double half = 0.5 * f.spacing;
  const double r0 = f.row_min - 0.5;
  const double r1 = f.row_max + 0.5;
  const double c0 = f.col_min - 0.5;
  const double c1 = f.col_max + 0.5;
  const GridPoint centre{0.5 * (r0 + r1), 0.5 * (c0 + c1)};
  // Cross-track extent of the area: its corners projected on v.
  double b_lo = std::numeric_limits<double>::infinity();
  double b_hi = -b_lo;
  for (const double r : {r0, r1}) {
    for (const double c : {c0, c1}) {
      const double b = (r - centre.row) * v.row + (c - centre.col) * v.col;
      b_lo = std::min(b_lo, b);
      b_hi = std::max(b_hi, b);
    }
  }
  std::vector<double> offsets;
  for (double b = b_lo + half; b <= b_hi - half + 1e-9; b += f.spacing) offsets.push_back(b);
  if (offsets.empty()) offsets.push_back(0.5 * (b_lo + b_hi));
  // Turn points S/2 inside the area's edge (on an area narrower than S, on its middle line).
  const double ir0 = std::min(r0 + half, centre.row);
  const double ir1 = std::max(r1 - half, centre.row);
  const double ic0 = std::min(c0 + half, centre.col);
  const double ic1 = std::max(c1 - half, centre.col);
  std::vector<PatternPath> legs;
  for (const double b : offsets) {
    const GridPoint p{centre.row + b * v.row, centre.col + b * v.col};
    double t0 = 0.0;
    double t1 = 0.0;
    if (!clipLine(p, u, ir0, ir1, ic0, ic1, t0, t1) && !clipLine(p, u, r0, r1, c0, c1, t0, t1)) {
      continue;
    }
    PatternPath leg{{p.row + t0 * u.row, p.col + t0 * u.col},
                    {p.row + t1 * u.row, p.col + t1 * u.col}};
    if (legs.size() % 2 == 1) std::reverse(leg.begin(), leg.end());
    legs.push_back(leg);
  }
  return legs;
}

std::vector<PatternPath> ringLoops(const PatternFrame& f) {
  const double reach = cornerReach(f);
  std::vector<PatternPath> rings;
  for (int k = 1; (k - 1) * f.spacing <= reach; ++k) {
    const double r = k * f.spacing;
    const int n = std::max(8, static_cast<int>(std::ceil(2.0 * kPi * r)));
    PatternPath ring;
    for (int j = 0; j <= n; ++j) {
      ring.push_back(along(f.datum, f.orientation_deg + 360.0 * j / n, r));
    }
    rings.push_back(ring);
  }
  return rings;
}

std::vector<geometry::Cell> rasterizePath(const PatternPath& path) {
  std::vector<geometry::Cell> cells;
  auto add = [&](GridPoint p) {
    const geometry::Cell c{static_cast<int>(std::lround(p.row)),
                           static_cast<int>(std::lround(p.col))};
    if (cells.empty() || !(cells.back() == c)) cells.push_back(c);
  };
  if (!path.empty()) add(path.front());
  for (std::size_t k = 1; k < path.size(); ++k) {
    const GridPoint a = path[k - 1];
    const GridPoint b = path[k];
    const int n = std::max(
        1, static_cast<int>(std::ceil(std::max(std::abs(b.row - a.row), std::abs(b.col - a.col)))));
    for (int i = 1; i <= n; ++i) {
      const double t = static_cast<double>(i) / n;
      add({a.row + t * (b.row - a.row), a.col + t * (b.col - a.col)});
    }
  }
  return cells;
}

std::vector<int> splitContiguous(const std::vector<double>& weights, int parts) {
  const int items = static_cast<int>(weights.size());
  double total = 0.0;
  for (const double w : weights) total += w;
  std::vector<int> part(weights.size(), 0);
  double acc = 0.0;
  for (int i = 0; i < items; ++i) {
    // The part holding the middle of item i's weight, ...
    const double w = weights[static_cast<std::size_t>(i)];
    const double mid = acc + 0.5 * w;
    acc += w;
    const int k = total > 0.0 ? static_cast<int>(std::floor(mid / total * parts))
                              : i * parts / std::max(1, items);
    if (i == 0) continue;
    // ... skipping no part, and leaving an item for every part while there are enough.
    const int prev = part[static_cast<std::size_t>(i) - 1];
    const int lo = std::max(prev, parts - (items - i));
    const int hi = std::min(prev + 1, parts - 1);
    part[static_cast<std::size_t>(i)] = std::clamp(k, std::min(lo, hi), hi);
  }
  return part;
}

double sweepWidthM(double semi_minor_m, double cell_size_m) {
  return std::max(2.0 * semi_minor_m, cell_size_m);
}

double trackSpacingM(const PatternSettings& pattern, double sweep_width_m) {
  return pattern.spacing_m.value_or(sweep_width_m / pattern.coverage_factor);
}

std::optional<Eigen::Vector2d> patternDatumXy(const PatternSettings& pattern,
                                              const geometry::GridSpec& spec) {
  if (pattern.datum_xy) return pattern.datum_xy;
  if (pattern.datum_lat_lon) {
    const Eigen::Vector2d& ll = *pattern.datum_lat_lon;
    return geometry::fromLonLat({Eigen::Vector2d(ll[1], ll[0])}, spec.crs_wkt).front();
  }
  return std::nullopt;
}

std::string patternDatumKey(const PatternSettings& pattern) {
  return pattern.datum_lat_lon ? "planner.pattern.datum_lat_lon" : "planner.pattern.datum_xy";
}

geometry::Cell patternDatumCell(const PatternSettings& pattern,
                                const geometry::Raster<float>& prior, const WorldModel& world) {
  const geometry::GridSpec& spec = world.spec();
  GridPoint centre{0.5 * (spec.rows - 1), 0.5 * (spec.cols - 1)};
  if (const auto xy = patternDatumXy(pattern, spec)) {
    const geometry::Cell c = geometry::cellAtNoBounds(spec, *xy);
    centre = {static_cast<double>(c.row), static_cast<double>(c.col)};
  } else {
    double mass = 0.0;
    double sr = 0.0;
    double sc = 0.0;
    for (int r = 0; r < spec.rows; ++r) {
      for (int c = 0; c < spec.cols; ++c) {
        if (!world.enterable({r, c})) continue;
        const double p = prior(r, c);
        mass += p;
        sr += p * r;
        sc += p * c;
      }
    }
    if (mass > 0.0) centre = {sr / mass, sc / mass};
  }
  const geometry::Cell rounded{static_cast<int>(std::lround(centre.row)),
                               static_cast<int>(std::lround(centre.col))};
  if (world.enterable(rounded)) return rounded;
  geometry::Cell best = rounded;
  double best_d = std::numeric_limits<double>::infinity();
  for (int r = 0; r < spec.rows; ++r) {
    for (int c = 0; c < spec.cols; ++c) {
      if (!world.enterable({r, c})) continue;
      const double d = (r - centre.row) * (r - centre.row) + (c - centre.col) * (c - centre.col);
      if (d < best_d) {
        best_d = d;
        best = {r, c};
      }
    }
  }
  return best;
}

}  // namespace deroa::planner
