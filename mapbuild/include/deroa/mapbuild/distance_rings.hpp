// SPDX-License-Identifier: MIT
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "deroa/geometry/raster.hpp"

namespace deroa::mapbuild {

/// Lost-person distance statistics: P(R ≤ radii_m[i]) = probabilities[i], R the distance from
/// the last known position (LKP) at which subjects were found.
struct RingQuantiles {
  std::vector<double> probabilities;  ///< strictly increasing, in (0, 1)
  std::vector<double> radii_m;        ///< strictly increasing, > 0 [m]
};

/// Throws InputError(source, "key '<key>' ...") unless there are ≥ 2 probabilities, strictly
/// increasing in (0, 1), and as many radii, finite, > 0 and strictly increasing.
void validateRingQuantiles(const RingQuantiles& quantiles, const std::string& source,
                           const std::string& key);

/// The distance-ring model: a smooth radial distribution through the given quantiles, uniform
/// in bearing around the LKP. In the plane u = ln r, z = Φ⁻¹(F) (a lognormal is a straight line
/// there) the knots (ln r_i, Φ⁻¹(q_i)) are joined by a monotone cubic Hermite (Fritsch–Carlson,
/// PCHIP interior slopes, end slopes = the end secants) and continued linearly beyond the end
/// knots, so F is C¹, strictly increasing, exact at the knots, with lognormal tails; two knots
/// give a lognormal exactly.
class DistanceRings {
 public:
  /// @throws cv::Exception unless `quantiles` passes validateRingQuantiles (check it at the
  /// boundary, where the source is known).
  explicit DistanceRings(RingQuantiles quantiles);

  /// F(r) = P(R ≤ r); 0 at r ≤ 0, → 1 as r → ∞.
  double cdf(double r_m) const;
  /// 1 − F(r), without the cancellation of computing it from cdf() in the far tail.
  double survival(double r_m) const;
  /// f(r) = F'(r) [1/m]; 0 at r ≤ 0.
  double radialDensity(double r_m) const;
  /// f(r) / (2πr) [1/m²], the density per unit area at distance r; → 0 as r → 0 (0 at r ≤ 0).
  double areaDensity(double r_m) const;
  /// The radius [m] with F(radius) = p: 0 for p ≤ 0, +∞ for p ≥ 1.
  double radiusAt(double p) const;

  const RingQuantiles& quantiles() const { return quantiles_; }

 private:
  struct Transformed {
    double z;     ///< Φ⁻¹(F) at u = ln r
    double dzdu;  ///< dz/du, > 0
  };
  Transformed transformed(double u) const;

  RingQuantiles quantiles_;
  std::vector<double> u_;      ///< ln radii_m
  std::vector<double> z_;      ///< Φ⁻¹(probabilities)
  std::vector<double> slope_;  ///< dz/du at each knot
};

/// The probability mass of every cell of `grid`: the integral of areaDensity over the cell
/// square for rings centred on `lkp` [m, grid CRS]. Accurate to a relative 1e-4 in every cell
/// holding more than 1e-9 of the mass: n×n Gauss–Legendre (n = 1…8, by the cell's size against
/// its distance and the density's steepness) away from the LKP, the angular integral of F over
/// the cell's edges near it and where a knot circle crosses the cell. The masses sum to the
/// probability of the grid's area, 1 when it covers the rings.
geometry::Raster<double> ringCellMass(const DistanceRings& rings, const geometry::GridSpec& grid,
                                      const Eigen::Vector2d& lkp);

/// One row of a distance table: the quantiles of one subject category in one terrain.
struct RingRow {
  std::string category;  ///< e.g. "hiker"
  std::string terrain;   ///< e.g. "temperate-flat"
  RingQuantiles quantiles;
  std::string source;  ///< the citation of the table the row comes from
};

/// Rows in table order (a file's order; rows added by extendedBy come last).
struct RingTable {
  std::vector<RingRow> rows;
  /// The row of that category and terrain, or nullptr.
  const RingRow* find(const std::string& category, const std::string& terrain) const;
};

/// The built-in table, mapbuild/data/lost-person-distances.yaml, compiled into the library.
RingTable builtinRingTable();

/// A user's table in the same format, read strictly: every error names file:line:col and the
/// key ('categories.hiker.temperate-flat').
RingTable loadRingTable(const std::filesystem::path& yaml);

/// `base` with the rows of `extra` added; a row of the same category and terrain replaces the
/// base's row in place.
RingTable extendedBy(RingTable base, const RingTable& extra);

/// The row of `category` and `terrain`, or InputError(source, "key '<key>' ...") naming the
/// known categories with their terrains, or the category's terrains when only the terrain is
/// unknown.
const RingRow& lookupRing(const RingTable& table, const std::string& category,
                          const std::string& terrain, const std::string& source,
                          const std::string& key);

}  // namespace deroa::mapbuild
