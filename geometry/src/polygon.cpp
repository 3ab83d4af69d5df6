// SPDX-License-Identifier: MIT
// The only translation unit of deroa_geometry that includes CGAL.
#include "deroa/geometry/polygon.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_set_2.h>
#include <CGAL/Polygon_with_holes_2.h>
#include <CGAL/minkowski_sum_2.h>

#include "deroa/geometry/cell_iterators.hpp"
#include "deroa/geometry/error.hpp"

namespace deroa::geometry {
namespace {

using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
using Epeck = CGAL::Exact_predicates_exact_constructions_kernel;

template <typename K>
CGAL::Polygon_2<K> toCgal(const Ring& ring) {
  CGAL::Polygon_2<K> p;
  for (const auto& v : ring) p.push_back(typename K::Point_2(v.x(), v.y()));
  return p;
}

template <typename K>
Ring fromCgal(const CGAL::Polygon_2<K>& p) {
  Ring ring;
  ring.reserve(p.size());
  for (auto it = p.vertices_begin(); it != p.vertices_end(); ++it) {
    ring.emplace_back(CGAL::to_double(it->x()), CGAL::to_double(it->y()));
  }
  return ring;
}

Ring withoutRepeats(const Ring& ring) {
  Ring out;
  for (const auto& v : ring) {
    if (out.empty() || v != out.back()) out.push_back(v);
  }
  while (out.size() > 1 && out.front() == out.back()) out.pop_back();
  return out;
}

CGAL::Polygon_2<Epick> checkedRing(const Ring& ring, const std::string& what,
                                   const std::string& source) {
  for (const auto& v : ring) {
    if (!std::isfinite(v.x()) || !std::isfinite(v.y())) {
      throw InputError(source, what + " has a non-finite coordinate");
    }
  }
  if (ring.size() < 3) {
    throw InputError(source, what + " has fewer than 3 distinct vertices");
  }
  auto p = toCgal<Epick>(ring);
  if (!p.is_simple()) throw InputError(source, what + " is self-intersecting (not a simple ring)");
  if (p.area() == 0) throw InputError(source, what + " has zero area");
  return p;
}

CGAL::Polygon_with_holes_2<Epeck> toExact(const Polygon& polygon) {
  CGAL::Polygon_with_holes_2<Epeck> pwh(toCgal<Epeck>(polygon.outer));
  for (const auto& hole : polygon.holes) pwh.add_hole(toCgal<Epeck>(hole));
  return pwh;
}

// Calls f(a, b) for every edge of every ring of a polygon, in world coordinates.
template <typename F>
void forEachEdge(const Polygon& polygon, F&& f) {
  auto ring_edges = [&](const Ring& ring) {
    for (std::size_t i = 0; i < ring.size(); ++i) f(ring[i], ring[(i + 1) % ring.size()]);
  };
  ring_edges(polygon.outer);
  for (const auto& h : polygon.holes) ring_edges(h);
}

template <typename F>
void forEachEdge(const std::vector<Polygon>& polygons, F&& f) {
  for (const auto& p : polygons) forEachEdge(p, f);
}

bool pointInside(const Polygon& polygon, const Epick::Point_2& pt) {
  if (toCgal<Epick>(polygon.outer).bounded_side(pt) == CGAL::ON_UNBOUNDED_SIDE) return false;
  for (const auto& hole : polygon.holes) {
    if (toCgal<Epick>(hole).bounded_side(pt) == CGAL::ON_BOUNDED_SIDE) return false;
  }
  return true;
}

}  // namespace

Polygon validatedPolygon(Polygon polygon, const std::string& source) {
  polygon.outer = withoutRepeats(polygon.outer);
  auto outer = checkedRing(polygon.outer, "polygon exterior ring", source);
  if (outer.is_clockwise_oriented()) std::reverse(polygon.outer.begin(), polygon.outer.end());
  for (auto& hole : polygon.holes) {
    hole = withoutRepeats(hole);
    auto h = checkedRing(hole, "polygon hole", source);
    if (h.is_counterclockwise_oriented()) std::reverse(hole.begin(), hole.end());
    for (const auto& v : hole) {
      if (outer.bounded_side(Epick::Point_2(v.x(), v.y())) == CGAL::ON_UNBOUNDED_SIDE) {
        throw InputError(source, "polygon hole lies outside its exterior ring");
      }
    }
  }
  return polygon;
}

std::vector<Polygon> bufferedUnion(const std::vector<Polygon>& polygons, double distance_m) {
  CGAL::Polygon_2<Epeck> disc;
  if (distance_m > 0) {
    // Circumscribed regular polygon: its inscribed circle has radius distance_m.
    constexpr int kSides = 32;
    const double r = distance_m / std::cos(M_PI / kSides);
    for (int k = 0; k < kSides; ++k) {
      const double a = 2.0 * M_PI * k / kSides;
      disc.push_back(Epeck::Point_2(r * std::cos(a), r * std::sin(a)));
    }
  }
  CGAL::Polygon_set_2<Epeck> set;
  for (const auto& polygon : polygons) {
    auto pwh = toExact(polygon);
    set.join(distance_m > 0 ? CGAL::minkowski_sum_2(pwh, disc) : pwh);
  }
  std::vector<CGAL::Polygon_with_holes_2<Epeck>> parts;
  set.polygons_with_holes(std::back_inserter(parts));
  std::vector<Polygon> out;
  for (const auto& part : parts) {
    Polygon p;
    p.outer = fromCgal(part.outer_boundary());
    for (auto h = part.holes_begin(); h != part.holes_end(); ++h) p.holes.push_back(fromCgal(*h));
    out.push_back(std::move(p));
  }
  return out;
}

Raster<std::uint8_t> rasterizePolygons(const GridSpec& spec, const std::vector<Polygon>& polygons) {
  Raster<std::uint8_t> mask(spec, 0);
  // Cells the boundary passes through.
  forEachEdge(polygons, [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    for (Cell c : cellsOnSegment(spec, a, b)) {
      if (spec.contains(c)) mask(c) = 1;
    }
  });
  // Cells whose centre is inside (even-odd over all rings of a polygon): together with the
  // boundary cells these are exactly the cells whose closed square meets the polygon.
  std::vector<double> crossings;
  for (const auto& polygon : polygons) {
    double y_min = std::numeric_limits<double>::infinity();
    double y_max = -y_min;
    for (const auto& v : polygon.outer) {
      y_min = std::min(y_min, v.y());
      y_max = std::max(y_max, v.y());
    }
    const int r0 =
        std::max(0, static_cast<int>(std::floor((spec.origin.y() - y_max) / spec.cell_size)));
    const int r1 = std::min(
        spec.rows - 1, static_cast<int>(std::ceil((spec.origin.y() - y_min) / spec.cell_size)));
    for (int r = r0; r <= r1; ++r) {
      const double y = spec.origin.y() - (r + 0.5) * spec.cell_size;
      crossings.clear();
      forEachEdge(polygon, [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
        if ((a.y() > y) != (b.y() > y)) {
          crossings.push_back(a.x() + (y - a.y()) * (b.x() - a.x()) / (b.y() - a.y()));
        }
      });
      std::sort(crossings.begin(), crossings.end());
      for (std::size_t k = 0; k + 1 < crossings.size(); k += 2) {
        const double c_from = std::ceil((crossings[k] - spec.origin.x()) / spec.cell_size - 0.5);
        const double c_to = std::floor((crossings[k + 1] - spec.origin.x()) / spec.cell_size - 0.5);
        const int c0 = static_cast<int>(std::max(0.0, c_from));
        const int c1 = static_cast<int>(std::min(static_cast<double>(spec.cols - 1), c_to));
        for (int c = c0; c <= c1; ++c) mask(r, c) = 1;
      }
    }
  }
  return mask;
}

bool segmentIsClear(const std::vector<Polygon>& polygons, const Eigen::Vector2d& a,
                    const Eigen::Vector2d& b) {
  const Epick::Segment_2 s({a.x(), a.y()}, {b.x(), b.y()});
  bool clear = true;
  forEachEdge(polygons, [&](const Eigen::Vector2d& p, const Eigen::Vector2d& q) {
    if (clear && CGAL::do_intersect(s, Epick::Segment_2({p.x(), p.y()}, {q.x(), q.y()}))) {
      clear = false;
    }
  });
  if (!clear) return false;
  // No boundary crossing: the segment is wholly inside or wholly outside each polygon.
  for (const auto& polygon : polygons) {
    if (pointInside(polygon, s.source())) return false;
  }
  return true;
}

double segmentClearance(const std::vector<Polygon>& polygons, const Eigen::Vector2d& a,
                        const Eigen::Vector2d& b) {
  if (!segmentIsClear(polygons, a, b)) return 0.0;
  const Epick::Segment_2 s({a.x(), a.y()}, {b.x(), b.y()});
  double best = std::numeric_limits<double>::infinity();
  forEachEdge(polygons, [&](const Eigen::Vector2d& p, const Eigen::Vector2d& q) {
    const Epick::Segment_2 e({p.x(), p.y()}, {q.x(), q.y()});
    best = std::min(best, std::sqrt(CGAL::to_double(CGAL::squared_distance(s, e))));
  });
  return best;
}

bool covers(const Polygon& polygon, const Eigen::Vector2d& p) {
  auto side = [&](const Ring& ring) {
    CGAL::Polygon_2<Epick> poly;
    for (const auto& v : ring) poly.push_back({v.x(), v.y()});
    return poly.bounded_side({p.x(), p.y()});
  };
  if (side(polygon.outer) == CGAL::ON_UNBOUNDED_SIDE) return false;
  return std::none_of(polygon.holes.begin(), polygon.holes.end(), [&](const Ring& h) {
    return side(h) == CGAL::ON_BOUNDED_SIDE;  // strictly inside a hole
  });
}

double area(const Polygon& polygon) {
  auto ring_area = [](const Ring& ring) {
    double twice = 0.0;
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const auto& p = ring[i];
      const auto& q = ring[(i + 1) % ring.size()];
      twice += p.x() * q.y() - q.x() * p.y();
    }
    return std::abs(twice) / 2.0;
  };
  double a = ring_area(polygon.outer);
  for (const auto& h : polygon.holes) a -= ring_area(h);
  return a;
}

}  // namespace deroa::geometry
