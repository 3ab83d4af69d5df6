// SPDX-License-Identifier: MIT
#include "deroa/mapbuild/distance_rings.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>

#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <boost/math/special_functions/erf.hpp>
#include <boost/math/special_functions/legendre.hpp>
#include <boost/math/tools/roots.hpp>
#include <opencv2/core.hpp>

#include "deroa/geometry/error.hpp"
#include "deroa/geometry/format.hpp"
#include "deroa/geometry/yaml_section.hpp"

#include "builtin_ring_table.hpp"

namespace deroa::mapbuild {

namespace {

using geometry::formatNumber;
using geometry::YamlSection;

constexpr double kSqrt2 = 1.4142135623730951;
constexpr double kTwoPi = 6.283185307179586;
constexpr double kInvSqrtTwoPi = 0.3989422804014327;
constexpr double kInf = std::numeric_limits<double>::infinity();

double normalCdf(double z) {
  return 0.5 * std::erfc(-z / kSqrt2);
}

// Φ⁻¹(p) for p in (0, 1), from the side where erfc_inv's argument is exact.
double normalQuantile(double p) {
  return p < 0.5 ? -kSqrt2 * boost::math::erfc_inv(2.0 * p)
                 : kSqrt2 * boost::math::erfc_inv(2.0 * (1.0 - p));
}

std::string km(double r_m) {
  return formatNumber(r_m / 1000.0) + " km";
}
std::string at(std::size_t i) {
  return "[" + std::to_string(i) + "]";
}

// The checks of validateRingQuantiles, worded for "key '<key>' <problem>"; split so that the
// table loader can point at the quantiles list and at each row separately.
std::optional<std::string> probabilitiesProblem(const std::vector<double>& p) {
  if (p.size() < 2) {
    return "needs at least 2 quantile probabilities, found " + std::to_string(p.size());
  }
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!(p[i] > 0.0 && p[i] < 1.0)) {
      return "has quantile probability " + at(i) + " = " + formatNumber(p[i]) +
             "; each must lie strictly between 0 and 1";
    }
    if (i > 0 && !(p[i] > p[i - 1])) {
      return "has quantile probabilities that do not increase strictly: " + at(i) + " = " +
             formatNumber(p[i]) + " after " + at(i - 1) + " = " + formatNumber(p[i - 1]);
    }
  }
  return std::nullopt;
}

std::optional<std::string> radiiProblem(const std::vector<double>& p,
                                        const std::vector<double>& r_m) {
  if (r_m.size() != p.size()) {
    std::string listed;
    for (double q : p) listed += (listed.empty() ? "" : ", ") + formatNumber(q);
    return "gives " + std::to_string(r_m.size()) + " radii for " + std::to_string(p.size()) +
           " quantiles (" + listed + "); give one radius per quantile";
  }
  for (std::size_t i = 0; i < r_m.size(); ++i) {
    if (!(r_m[i] > 0.0 && std::isfinite(r_m[i]))) {
      return "has radius " + at(i) + " = " + km(r_m[i]) + "; each must be a finite number > 0";
    }
    if (i > 0 && !(r_m[i] > r_m[i - 1])) {
      return "has radii that do not increase strictly: " + at(i) + " = " + km(r_m[i]) + " after " +
             at(i - 1) + " = " + km(r_m[i - 1]);
    }
  }
  return std::nullopt;
}

std::optional<std::string> quantilesProblem(const RingQuantiles& q) {
  if (auto problem = probabilitiesProblem(q.probabilities)) return problem;
  return radiiProblem(q.probabilities, q.radii_m);
}

// Fritsch–Carlson monotone slopes at the knots: at interior knots the weighted harmonic mean of
// the neighbouring secants (Fritsch & Butland 1984, as in PCHIP), which keeps each cubic within
// the monotonicity region, strictly inside it when all secants are > 0. At the end knots the end
// secant: PCHIP's three-point end formula can reach 0, which would flatten the tail and leave F
// below 1 forever.
std::vector<double> monotoneSlopes(const std::vector<double>& u, const std::vector<double>& z) {
  const std::size_t n = u.size();
  std::vector<double> h(n - 1), secant(n - 1), slope(n);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    h[i] = u[i + 1] - u[i];
    secant[i] = (z[i + 1] - z[i]) / h[i];
  }
  slope.front() = secant.front();
  slope.back() = secant.back();
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double w1 = 2.0 * h[i] + h[i - 1], w2 = h[i] + 2.0 * h[i - 1];
    slope[i] = (w1 + w2) / (w1 / secant[i - 1] + w2 / secant[i]);
  }
  return slope;
}

}  // namespace

void validateRingQuantiles(const RingQuantiles& quantiles, const std::string& source,
                           const std::string& key) {
  if (auto problem = quantilesProblem(quantiles)) {
    throw InputError(source, "key '" + key + "' " + *problem);
  }
}

DistanceRings::DistanceRings(RingQuantiles quantiles) : quantiles_(std::move(quantiles)) {
  if (auto problem = quantilesProblem(quantiles_)) CV_Error(cv::Error::StsBadArg, *problem);
  for (std::size_t i = 0; i < quantiles_.radii_m.size(); ++i) {
    u_.push_back(std::log(quantiles_.radii_m[i]));
    z_.push_back(normalQuantile(quantiles_.probabilities[i]));
  }
  slope_ = monotoneSlopes(u_, z_);
}

DistanceRings::Transformed DistanceRings::transformed(double u) const {
  if (u <= u_.front()) return {z_.front() + slope_.front() * (u - u_.front()), slope_.front()};
  if (u >= u_.back()) return {z_.back() + slope_.back() * (u - u_.back()), slope_.back()};
  const std::size_t i =
      static_cast<std::size_t>(std::upper_bound(u_.begin(), u_.end(), u) - u_.begin()) - 1;
  const double h = u_[i + 1] - u_[i];
  const double t = (u - u_[i]) / h;
  const double d0 = slope_[i] * h, d1 = slope_[i + 1] * h, dz = z_[i + 1] - z_[i];
  // Cubic Hermite on [u_i, u_i+1] in t ∈ [0, 1], values and slopes matching at both ends.
  const double z = z_[i] + t * (d0 + t * ((3.0 * dz - 2.0 * d0 - d1) + t * (d0 + d1 - 2.0 * dz)));
  const double dzdt = d0 + t * (2.0 * (3.0 * dz - 2.0 * d0 - d1) + 3.0 * t * (d0 + d1 - 2.0 * dz));
  return {z, dzdt / h};
}

double DistanceRings::cdf(double r_m) const {
  if (!(r_m > 0.0)) return 0.0;
  return normalCdf(transformed(std::log(r_m)).z);
}

double DistanceRings::survival(double r_m) const {
  if (!(r_m > 0.0)) return 1.0;
  return normalCdf(-transformed(std::log(r_m)).z);
}

double DistanceRings::radialDensity(double r_m) const {
  if (!(r_m > 0.0)) return 0.0;
  const double u = std::log(r_m);
  const Transformed t = transformed(u);
  // F = Φ(z(ln r)) ⇒ f = φ(z)·z'/r; in one exponential so that tiny r gives 0, not 0·∞.
  return kInvSqrtTwoPi * t.dzdu * std::exp(-0.5 * t.z * t.z - u);
}

double DistanceRings::areaDensity(double r_m) const {
  if (!(r_m > 0.0)) return 0.0;
  const double u = std::log(r_m);
  const Transformed t = transformed(u);
  return kInvSqrtTwoPi / kTwoPi * t.dzdu * std::exp(-0.5 * t.z * t.z - 2.0 * u);
}

double DistanceRings::radiusAt(double p) const {
  if (!(p > 0.0)) return 0.0;
  if (p >= 1.0) return kInf;
  const double z = normalQuantile(p);
  if (z <= z_.front()) return std::exp(u_.front() + (z - z_.front()) / slope_.front());
  if (z >= z_.back()) return std::exp(u_.back() + (z - z_.back()) / slope_.back());
  const std::size_t i =
      static_cast<std::size_t>(std::upper_bound(z_.begin(), z_.end(), z) - z_.begin()) - 1;
  if (z == z_[i]) return quantiles_.radii_m[i];
  std::uintmax_t max_iterations = 200;
  const auto [lo, hi] = boost::math::tools::toms748_solve(
      [&](double u) { return transformed(u).z - z; }, u_[i], u_[i + 1], z_[i] - z, z_[i + 1] - z,
      boost::math::tools::eps_tolerance<double>(), max_iterations);
  return std::exp(0.5 * (lo + hi));
}

// ---- Cell masses ----------------------------------------------------------------------------

namespace {

constexpr int kMaxGaussPoints = 8;

struct GaussRule {
  std::vector<double> x, w;  // nodes and weights on [−1, 1]
};

const GaussRule& gaussLegendre(int n) {
  static const std::array<GaussRule, kMaxGaussPoints + 1> rules = [] {
    std::array<GaussRule, kMaxGaussPoints + 1> out;
    for (int m = 1; m <= kMaxGaussPoints; ++m) {
      for (double x : boost::math::legendre_p_zeros<double>(m)) {  // the zeros ≥ 0
        const double dp = boost::math::legendre_p_prime(m, x);
        const double w = 2.0 / ((1.0 - x * x) * dp * dp);
        out[m].x.push_back(x);
        out[m].w.push_back(w);
        if (x > 0.0) {
          out[m].x.push_back(-x);
          out[m].w.push_back(w);
        }
      }
    }
    return out;
  }();
  return rules[n];
}

// λ = K·s / d_min (K the steepness bound below, s the cell size, d_min the cell's distance from
// the LKP) measures how much the area density changes over a cell. An n×n Gauss–Legendre rule
// is used while λ ≤ kGaussLambda[n]. The bounds were measured against the exact integral (a
// sweep, not kept, over 4000 random tables of 2–6 knots, cell sizes from 1e-3 to 10 median radii
// and 3000 random cells each): up to them the relative error stayed below 1e-5, 10× below what
// the doc promises. Cells within one cell size of the LKP, and cells a knot circle crosses (the
// density has a kink there, where Gauss–Legendre is only first order), get the exact integral.
constexpr std::array<double, kMaxGaussPoints + 1> kGaussLambda = {0.0, 0.0125, 0.25, 1.0, 2.0,
                                                                  5.0, 7.9,    12.5, 19.0};

// Beyond |z| = 8 the rings hold less than 1e-15 of their mass.
constexpr double kZSpan = 8.0;

// The integrals behind the cell masses, set up once per grid.
class CellIntegrator {
 public:
  CellIntegrator(const DistanceRings& rings, const geometry::GridSpec& grid,
                 const Eigen::Vector2d& lkp)
      : rings_(rings), cell_size_(grid.cell_size) {
    for (double r : rings.quantiles().radii_m) knot_radii2_.push_back(r * r);
    // Panel ends for the angular integrals: the knots (where F'' jumps) and every half step
    // of z, so that each panel is smooth and F changes little within it.
    break_radii_ = rings.quantiles().radii_m;
    for (double z = -kZSpan; z <= kZSpan; z += 0.5) {
      break_radii_.push_back(rings.radiusAt(normalCdf(z)));
    }
    // Gauss–Legendre serves cells at d_min ≥ s, all within the farthest grid corner.
    const double reach = std::hypot(std::max(lkp.x() - grid.minX(), grid.maxX() - lkp.x()),
                                    std::max(lkp.y() - grid.minY(), grid.maxY() - lkp.y()));
    steepness_ = steepness(rings, grid.cell_size, reach);
  }

  /// Mass of the cell whose centre lies at (x, y) from the LKP [m].
  double cellMass(double x, double y) const {
    const double h = 0.5 * cell_size_;
    const double ax = std::abs(x), ay = std::abs(y);
    const double dx = std::max(0.0, ax - h), dy = std::max(0.0, ay - h);
    const double d_min2 = dx * dx + dy * dy;
    const double d_max2 = (ax + h) * (ax + h) + (ay + h) * (ay + h);
    const bool kinked = std::any_of(knot_radii2_.begin(), knot_radii2_.end(),
                                    [&](double r2) { return d_min2 <= r2 && r2 <= d_max2; });
    const double d_min = std::sqrt(d_min2);
    if (d_min < cell_size_ || kinked) return exactMass(x - h, x + h, y - h, y + h, d_min);
    const double lambda = steepness_ * cell_size_ / d_min;
    int n = 1;
    while (n <= kMaxGaussPoints && lambda > kGaussLambda[n]) ++n;
    if (n > kMaxGaussPoints) return exactMass(x - h, x + h, y - h, y + h, d_min);
    return gaussMass(x, y, n);
  }

 private:
  // Edges passing closer than this (times the cell size) to the LKP give a triangle of
  // negligible width (its mass is about the offset times the mean of 1/(2πR)), and only the
  // F form meets them: the survival form is used only when the LKP is farther from the cell.
  static constexpr double kNegligibleOffset = 1e-12;
  // Per panel of an edge; the panels are smooth, so this is met after a bisection or two.
  static constexpr double kRelativeTolerance = 1e-11;
  static constexpr unsigned kMaxBisections = 10;

  /// n×n Gauss–Legendre over the cell centred at (x, y) from the LKP.
  double gaussMass(double x, double y, int n) const {
    const GaussRule& g = gaussLegendre(n);
    const double h = 0.5 * cell_size_;
    double sum = 0.0;
    for (int i = 0; i < n; ++i) {
      const double px = x + h * g.x[i];
      double row = 0.0;
      for (int j = 0; j < n; ++j) {
        const double py = y + h * g.x[j];
        row += g.w[j] * rings_.areaDensity(std::sqrt(px * px + py * py));
      }
      sum += g.w[i] * row;
    }
    return sum * h * h;
  }

  /// The mass of [x0, x1] × [y0, y1] (relative to the LKP) from F alone. Split into the
  /// triangles spanned by the LKP and each edge, counter-clockwise: the triangle on an edge seen
  /// under angles θ ∈ [θa, θb] holds (1/2π)∫ F(ρ(θ)) dθ, ρ(θ) the distance to the edge, and the
  /// signed sum over the four edges is the cell. When F is near 1 over the cell the same sum is
  /// taken over −(1 − F) (the angles of a cell that does not hold the LKP sum to 0), so that
  /// the small mass of a tail cell is not lost in the cancellation of terms near 1.
  double exactMass(double x0, double x1, double y0, double y1, double d_min) const {
    const double d_max = std::hypot(std::max(-x0, x1), std::max(-y0, y1));
    const bool from_cdf =
        d_min <= kNegligibleOffset * cell_size_ || rings_.cdf(d_max) <= rings_.survival(d_min);
    auto cells = [&](auto&& g) {
      return edgeMass(g, x1, y0, y1) - edgeMass(g, x0, y0, y1) + edgeMass(g, y1, x0, x1) -
             edgeMass(g, y0, x0, x1);
    };
    if (from_cdf) return cells([&](double r) { return rings_.cdf(r); });
    return -cells([&](double r) { return rings_.survival(r); });
  }

  /// (1/2π)∫ G(√(c² + t²)) c / (c² + t²) dt over t ∈ [a, b]: the signed triangle term of the
  /// edge {c} × [a, b] in edge coordinates (c its offset from the LKP). Integrated in
  /// t = |c| sinh w, where ρ = |c| cosh w and dθ = dw / cosh w: w follows ln ρ far out and stays
  /// smooth at the foot of the perpendicular, so a panel between two break radii is smooth.
  template <typename G>
  double edgeMass(const G& g, double c, double a, double b) const {
    const double ac = std::abs(c);
    if (ac <= kNegligibleOffset * cell_size_) return 0.0;
    const double wa = std::asinh(a / ac), wb = std::asinh(b / ac);
    std::vector<double> cuts{wa, wb};
    for (double r : break_radii_) {
      if (r <= ac) continue;
      const double w = std::acosh(r / ac);
      if (wa < w && w < wb) cuts.push_back(w);
      if (wa < -w && -w < wb) cuts.push_back(-w);
    }
    std::sort(cuts.begin(), cuts.end());
    double sum = 0.0;
    for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
      // Each panel mapped onto [−1, 1] here: Boost 1.74 floors its error estimate at 2ε of the
      // unscaled [−1, 1] integral but scales the tolerance by the interval, so on a short
      // interval the test can never pass and it bisects to its depth limit.
      const double mid = 0.5 * (cuts[i] + cuts[i + 1]), half = 0.5 * (cuts[i + 1] - cuts[i]);
      const auto integrand = [&](double x) {
        const double ch = std::cosh(mid + half * x);
        return g(ac * ch) / ch;
      };
      sum += half * boost::math::quadrature::gauss_kronrod<double, 15>::integrate(
                        integrand, -1.0, 1.0, kMaxBisections, kRelativeTolerance);
    }
    return std::copysign(sum, c) / kTwoPi;
  }

  /// K = max |d ln g / d ln r| of the area density g over [r_lo, r_hi] ∩ {|z| ≤ 7} (all but
  /// 1.3e-12 of the mass lies within |z| ≤ 7 on each side), sampled finely: g changes by a
  /// factor e^(K·δr/r) over a step δr, so K·s/d bounds how far g is from constant over a cell.
  static double steepness(const DistanceRings& rings, double r_lo, double r_hi) {
    const double u0 = std::max(std::log(r_lo), std::log(rings.radiusAt(normalCdf(-7.0))));
    const double u1 = std::min(std::log(r_hi), std::log(rings.radiusAt(normalCdf(7.0))));
    if (!(u1 > u0)) return 0.0;
    constexpr int kSamples = 2000;
    const double du = (u1 - u0) / kSamples;
    double k = 0.0;
    double prev = std::log(rings.areaDensity(std::exp(u0)));
    for (int i = 1; i <= kSamples; ++i) {
      const double next = std::log(rings.areaDensity(std::exp(u0 + i * du)));
      k = std::max(k, std::abs(next - prev) / du);
      prev = next;
    }
    return k;
  }

  const DistanceRings& rings_;
  double cell_size_;
  std::vector<double> knot_radii2_;  // [m²]
  std::vector<double> break_radii_;  // [m]
  double steepness_ = 0.0;
};

}  // namespace

geometry::Raster<double> ringCellMass(const DistanceRings& rings, const geometry::GridSpec& grid,
                                      const Eigen::Vector2d& lkp) {
  const CellIntegrator integrator(rings, grid, lkp);
  geometry::Raster<double> mass(grid, 0.0);
  cv::parallel_for_(cv::Range(0, grid.rows), [&](const cv::Range& range) {
    for (int r = range.start; r < range.end; ++r) {
      double* out = mass.mat()[r];
      for (int c = 0; c < grid.cols; ++c) {
        const Eigen::Vector2d offset = geometry::cellCenter(grid, {r, c}) - lkp;
        out[c] = integrator.cellMass(offset.x(), offset.y());
      }
    }
  });
  return mass;
}

// ---- The table ------------------------------------------------------------------------------

namespace {

// ISRID tables give these; a user's table without `quantiles` uses them too.
const std::vector<double> kIsridProbabilities{0.25, 0.50, 0.75, 0.95};

std::string scalarKey(const YamlSection& section, const YAML::Node& key) {
  if (!key.IsScalar() || key.Scalar().empty()) {
    section.failAt(key, section.keyPath("(a key)"), "must be a plain name");
  }
  return key.Scalar();
}

RingTable ringTableFrom(const YamlSection& root) {
  const std::string source = root.text("source").value_or("");
  if (source.empty()) {
    root.failKey("source", "is required: the citation of the distances (author, year, title)");
  }
  std::vector<double> probabilities = kIsridProbabilities;
  if (root.has("quantiles")) {
    probabilities.clear();
    for (const YAML::Node& n : root.list("quantiles", "probabilities")) {
      probabilities.push_back(root.numberAt(n, "quantiles" + at(probabilities.size())));
    }
    if (auto problem = probabilitiesProblem(probabilities)) root.failKey("quantiles", *problem);
  }
  if (!root.has("categories")) {
    root.failKey("categories", "is required: category → terrain → radii [km]");
  }
  const YamlSection categories = root.child("categories");
  RingTable table;
  for (const auto& category : categories.node()) {
    const std::string name = scalarKey(categories, category.first);
    const YamlSection terrains(category.second, root.source(), categories.keyPath(name));
    for (const auto& terrain : terrains.node()) {
      const std::string key = scalarKey(terrains, terrain.first);
      RingRow row{name, key, {probabilities, {}}, source};
      for (const YAML::Node& n : terrains.list(key, "radii [km]")) {
        const std::string where = terrains.keyPath(key) + at(row.quantiles.radii_m.size());
        row.quantiles.radii_m.push_back(1000.0 * terrains.numberAt(n, where));
      }
      if (auto problem = radiiProblem(probabilities, row.quantiles.radii_m)) {
        terrains.failKey(key, *problem);
      }
      table.rows.push_back(std::move(row));
    }
    if (terrains.node().size() == 0) terrains.fail("lists no terrain (terrain: [radii in km])");
  }
  if (table.rows.empty()) root.failKey("categories", "lists no category");
  root.finish();
  return table;
}

RingTable parsedRingTable(const YamlSection& root) {
  // yaml-cpp throws from lookups in unusual documents (a mapping used as a key); still the
  // user's file to fix, so an InputError with the position.
  try {
    return ringTableFrom(root);
  } catch (const YAML::Exception& e) {
    throw InputError(root.source() + ":" + std::to_string(e.mark.line + 1) + ":" +
                         std::to_string(e.mark.column + 1),
                     "unexpected YAML structure (" + e.msg + ")");
  }
}

}  // namespace

const RingRow* RingTable::find(const std::string& category, const std::string& terrain) const {
  for (const RingRow& row : rows) {
    if (row.category == category && row.terrain == terrain) return &row;
  }
  return nullptr;
}

RingTable builtinRingTable() {
  return parsedRingTable(
      YamlSection::parse(detail::kBuiltinRingTableYaml, "lost-person-distances.yaml (built in)"));
}

RingTable loadRingTable(const std::filesystem::path& yaml) {
  return parsedRingTable(YamlSection::load(yaml));
}

RingTable extendedBy(RingTable base, const RingTable& extra) {
  for (const RingRow& row : extra.rows) {
    const auto same = std::find_if(base.rows.begin(), base.rows.end(), [&](const RingRow& b) {
      return b.category == row.category && b.terrain == row.terrain;
    });
    if (same != base.rows.end()) {
      *same = row;
    } else {
      base.rows.push_back(row);
    }
  }
  return base;
}

const RingRow& lookupRing(const RingTable& table, const std::string& category,
                          const std::string& terrain, const std::string& source,
                          const std::string& key) {
  if (const RingRow* row = table.find(category, terrain)) return *row;
  // Categories in table order, each with its terrains: "hiker (temperate-flat, ...)".
  std::vector<std::pair<std::string, std::string>> known;
  for (const RingRow& row : table.rows) {
    auto it = std::find_if(known.begin(), known.end(),
                           [&](const auto& k) { return k.first == row.category; });
    if (it == known.end()) {
      known.emplace_back(row.category, row.terrain);
    } else {
      it->second += ", " + row.terrain;
    }
  }
  for (const auto& [name, terrains] : known) {
    if (name == category) {
      throw InputError(source, "key '" + key + "' names terrain '" + terrain +
                                   "', which the distance table does not give for category '" +
                                   category + "' (known: " + terrains + ")");
    }
  }
  std::string listed;
  for (const auto& [name, terrains] : known) {
    listed += (listed.empty() ? "" : "; ") + name + " (" + terrains + ")";
  }
  throw InputError(source, "key '" + key + "' names an unknown category '" + category +
                               "' (known: " + listed + ")");
}

}  // namespace deroa::mapbuild
