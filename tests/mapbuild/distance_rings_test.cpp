// SPDX-License-Identifier: MIT
// The distance-ring model against independent quadrature: its density integrates back to the
// quantiles it was built from, its cell masses match brute-force sums, and bad tables are refused
// with the file, line and key.
#include "deroa/mapbuild/distance_rings.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "deroa/geometry/error.hpp"

#include "test_support.hpp"

namespace deroa::mapbuild {
namespace {

namespace fs = std::filesystem;

double normalCdf(double z) {
  return 0.5 * std::erfc(-z / std::sqrt(2.0));
}

// A random valid table: 2–6 knots, probabilities at least 0.05 apart in [0.02, 0.98], radii from
// 50 m – 5 km on, each 1.2–5× the one before.
RingQuantiles randomQuantiles(std::mt19937_64& rng) {
  const int n = test::uniformInt(rng, 2, 6);
  std::vector<double> p;
  for (bool spaced = false; !spaced;) {
    p.clear();
    for (int i = 0; i < n; ++i) p.push_back(test::uniform(rng, 0.02, 0.98));
    std::sort(p.begin(), p.end());
    spaced = true;
    for (int i = 1; i < n; ++i) spaced = spaced && p[i] - p[i - 1] >= 0.05;
  }
  RingQuantiles q{p, {}};
  double r = std::exp(test::uniform(rng, std::log(50.0), std::log(5000.0)));
  for (int i = 0; i < n; ++i, r *= test::uniform(rng, 1.2, 5.0)) q.radii_m.push_back(r);
  return q;
}

// The two built-in rows and `random_count` random tables (seeded).
std::vector<RingQuantiles> someQuantiles(int random_count, std::uint64_t seed) {
  std::vector<RingQuantiles> out;
  for (const RingRow& row : builtinRingTable().rows) out.push_back(row.quantiles);
  std::mt19937_64 rng(seed);
  for (int i = 0; i < random_count; ++i) out.push_back(randomQuantiles(rng));
  return out;
}

std::string describe(const RingQuantiles& q) {
  std::string s;
  for (std::size_t i = 0; i < q.radii_m.size(); ++i) {
    s += " (" + std::to_string(q.probabilities[i]) + ", " + std::to_string(q.radii_m[i]) + " m)";
  }
  return s;
}

// Composite Simpson of g over [a, b] with n (even) intervals.
template <typename G>
double simpson(const G& g, double a, double b, int n) {
  const double h = (b - a) / n;
  double sum = g(a) + g(b);
  for (int i = 1; i < n; ++i) sum += (i % 2 == 1 ? 4.0 : 2.0) * g(a + i * h);
  return sum * h / 3.0;
}

// ∫₀^r f(ρ) dρ = ∫ f(e^u) e^u du on a log-spaced grid: fine pieces between the knots and graded
// ones down the lower tail (to 400 below ln r₀, where no tail reaches), so that narrow and wide
// tails are both resolved.
double integratedDensity(const DistanceRings& rings, double r) {
  const auto g = [&](double u) { return rings.radialDensity(std::exp(u)) * std::exp(u); };
  std::vector<double> ends{std::log(rings.quantiles().radii_m.front()) - 400.0};
  for (double step : {390.0, 9.0, 0.9, 0.1}) ends.push_back(ends.back() + step);
  for (double knot : rings.quantiles().radii_m) {
    if (knot < r) ends.push_back(std::log(knot));
  }
  ends.push_back(std::log(r));
  double sum = 0.0;
  for (std::size_t i = 0; i + 1 < ends.size(); ++i) sum += simpson(g, ends[i], ends[i + 1], 4000);
  return sum;
}

TEST(DistanceRings, IntegratedDensityRecoversEveryQuantile) {
  for (const RingQuantiles& q : someQuantiles(40, 11)) {
    const DistanceRings rings(q);
    for (std::size_t i = 0; i < q.radii_m.size(); ++i) {
      EXPECT_NEAR(integratedDensity(rings, q.radii_m[i]), q.probabilities[i],
                  1e-4 * q.probabilities[i])
          << "quantile " << i << " of" << describe(q);
    }
  }
}

TEST(DistanceRings, CdfIsExactAtTheKnotsAndRadiusAtInvertsIt) {
  std::mt19937_64 rng(12);
  for (const RingQuantiles& q : someQuantiles(40, 13)) {
    const DistanceRings rings(q);
    for (std::size_t i = 0; i < q.radii_m.size(); ++i) {
      EXPECT_NEAR(rings.cdf(q.radii_m[i]), q.probabilities[i], 1e-14) << describe(q);
      EXPECT_NEAR(rings.survival(q.radii_m[i]), 1.0 - q.probabilities[i], 1e-14) << describe(q);
      EXPECT_NEAR(rings.radiusAt(q.probabilities[i]), q.radii_m[i], 1e-12 * q.radii_m[i]);
    }
    for (int k = 0; k < 50; ++k) {
      const double p = normalCdf(test::uniform(rng, -6.0, 6.0));
      EXPECT_NEAR(rings.cdf(rings.radiusAt(p)), p, 1e-12) << describe(q);
    }
  }
}

TEST(DistanceRings, CdfIsStrictlyIncreasingFromZeroToOne) {
  for (const RingQuantiles& q : someQuantiles(40, 14)) {
    const DistanceRings rings(q);
    const double u0 = std::log(q.radii_m.front()) - 8.0, u1 = std::log(q.radii_m.back()) + 8.0;
    double prev = 0.0;
    for (int i = 0; i <= 20000; ++i) {
      const double r = std::exp(u0 + (u1 - u0) * i / 20000.0);
      const double f = rings.cdf(r);
      if (prev > 1e-300 && f < 1.0 - 1e-9) {
        ASSERT_GT(f, prev) << "at r = " << r << " m of" << describe(q);
        ASSERT_GT(rings.radialDensity(r), 0.0) << "at r = " << r << " m of" << describe(q);
      }
      ASSERT_GE(f, prev) << "at r = " << r << " m of" << describe(q);
      prev = f;
    }
    EXPECT_EQ(rings.cdf(0.0), 0.0);
    EXPECT_EQ(rings.cdf(std::numeric_limits<double>::infinity()), 1.0);
  }
}

// C¹: the one-sided difference quotients at each knot agree with each other and with f.
TEST(DistanceRings, CdfHasAContinuousDerivativeAtTheKnots) {
  for (const RingQuantiles& q : someQuantiles(40, 15)) {
    const DistanceRings rings(q);
    for (double r : q.radii_m) {
      const double h = 1e-8 * r;
      const double left = (rings.cdf(r) - rings.cdf(r - h)) / h;
      const double right = (rings.cdf(r + h) - rings.cdf(r)) / h;
      EXPECT_NEAR(left, right, 1e-5 * right) << "at " << r << " m of" << describe(q);
      EXPECT_NEAR(rings.radialDensity(r), right, 1e-5 * right) << "at " << r << " m";
    }
  }
}

TEST(DistanceRings, TwoKnotsGiveALognormal) {
  const double mu = std::log(2500.0), sigma = 0.8;
  const DistanceRings rings({{normalCdf(-0.7), normalCdf(1.3)},
                             {std::exp(mu - 0.7 * sigma), std::exp(mu + 1.3 * sigma)}});
  for (double r = 10.0; r < 1e6; r *= 1.1) {
    const double z = (std::log(r) - mu) / sigma;
    EXPECT_NEAR(rings.cdf(r), normalCdf(z), 1e-12) << r;
    const double pdf = std::exp(-0.5 * z * z) / (r * sigma * std::sqrt(2.0 * M_PI));
    EXPECT_NEAR(rings.radialDensity(r), pdf, 1e-9 * pdf) << r;
    EXPECT_NEAR(rings.areaDensity(r), pdf / (2.0 * M_PI * r), 1e-9 * pdf / r) << r;
  }
  EXPECT_NEAR(rings.radiusAt(0.5), 2500.0, 1e-9);
}

TEST(DistanceRings, DensitiesVanishAtTheLkpWithoutNan) {
  for (const RingRow& row : builtinRingTable().rows) {
    const DistanceRings rings(row.quantiles);
    EXPECT_EQ(rings.areaDensity(0.0), 0.0);
    EXPECT_EQ(rings.radialDensity(0.0), 0.0);
    for (double r : {1e-300, 1e-100, 1e-6, 1e300}) {
      EXPECT_TRUE(std::isfinite(rings.areaDensity(r))) << r;
      EXPECT_GE(rings.areaDensity(r), 0.0) << r;
    }
    EXPECT_LT(rings.areaDensity(1e-6), 1e-9 * rings.areaDensity(row.quantiles.radii_m[0]));
    EXPECT_EQ(rings.radiusAt(0.0), 0.0);
    EXPECT_EQ(rings.radiusAt(1.0), std::numeric_limits<double>::infinity());
  }
}

// ---- Cell masses ----------------------------------------------------------------------------

// A rows × cols grid of cell size s whose cell (rows/2, cols/2) has its centre at the origin.
geometry::GridSpec centredGrid(int rows, int cols, double s) {
  geometry::GridSpec g;
  g.cell_size = s;
  g.rows = rows;
  g.cols = cols;
  g.origin = {-(cols / 2 + 0.5) * s, (rows / 2 + 0.5) * s};
  return g;
}

// Nodes and weights along one axis of a cell, [a, b] relative to the LKP: 2-point Gauss on
// sub-intervals of at most 1/50 cell, shrinking geometrically (15 % steps) towards the LKP's
// coordinate, down to `finest`, when it lies within a cell size of [a, b]. The density changes
// on the scale of the distance from the LKP, which the other coordinate keeps above 1e3·finest.
std::vector<std::pair<double, double>> axisRule(double a, double b, double s, double finest) {
  std::vector<std::pair<double, double>> rule;
  const double g = 0.5 / std::sqrt(3.0);
  const auto add = [&](double p, double q) {
    const double lo = std::min(p, q), hi = std::max(p, q);
    const double mid = 0.5 * (lo + hi), w = 0.5 * (hi - lo);
    rule.emplace_back(mid - g * (hi - lo), w);
    rule.emplace_back(mid + g * (hi - lo), w);
  };
  // Steps over distances [lo, hi] from the LKP's coordinate, on the side `sign`.
  const auto graded = [&](double lo, double hi, double sign) {
    double d = std::max(lo, finest);
    if (d > lo) add(sign * lo, sign * d);
    while (d < hi) {
      const double next = std::min({hi, 1.15 * d, d + s / 50.0});
      add(sign * d, sign * next);
      d = next;
    }
  };
  if (a < 0.0 && b > 0.0) {
    graded(0.0, -a, -1.0);
    graded(0.0, b, 1.0);
  } else if (std::min(std::abs(a), std::abs(b)) < s) {
    graded(std::min(std::abs(a), std::abs(b)), std::max(std::abs(a), std::abs(b)),
           a < 0.0 ? -1.0 : 1.0);
  } else {
    for (int i = 0; i < 50; ++i) add(a + (b - a) * i / 50, a + (b - a) * (i + 1) / 50);
  }
  return rule;
}

// Brute force. The cell holding the LKP: (1/2π)∮ F(ρ(θ)) dθ, ρ(θ) the distance from the LKP to
// the cell's boundary, by the midpoint rule over 20000 bearings (its area density can peak
// within micrometres of the LKP, which no grid of samples resolves cheaply). Any other cell:
// the area density summed over the product of the two axis rules.
double bruteForceMass(const DistanceRings& rings, const geometry::GridSpec& grid,
                      const Eigen::Vector2d& lkp, geometry::Cell cell) {
  const Eigen::Vector2d centre = geometry::cellCenter(grid, cell) - lkp;
  const double s = grid.cell_size, h = 0.5 * s;
  const double x0 = centre.x() - h, x1 = centre.x() + h, y0 = centre.y() - h, y1 = centre.y() + h;
  const double gap_x = std::max({0.0, x0, -x1}), gap_y = std::max({0.0, y0, -y1});
  if (gap_x == 0.0 && gap_y == 0.0) {
    constexpr int kBearings = 20000;
    double sum = 0.0;
    for (int k = 0; k < kBearings; ++k) {
      const double theta = 2.0 * M_PI * (k + 0.5) / kBearings;
      const double cx = std::cos(theta), cy = std::sin(theta);
      const double to_x = cx > 0.0 ? x1 / cx : x0 / cx, to_y = cy > 0.0 ? y1 / cy : y0 / cy;
      sum += rings.cdf(std::min(to_x, to_y));
    }
    return sum / kBearings;
  }
  const auto xs = axisRule(x0, x1, s, std::max(1e-20 * s, 1e-3 * gap_y));
  const auto ys = axisRule(y0, y1, s, std::max(1e-20 * s, 1e-3 * gap_x));
  double sum = 0.0;
  for (const auto& [x, wx] : xs) {
    for (const auto& [y, wy] : ys) sum += wx * wy * rings.areaDensity(std::hypot(x, y));
  }
  return sum;
}

TEST(RingCellMass, QuantileDiscsHoldTheirProbability) {
  std::vector<RingQuantiles> tables = someQuantiles(0, 0);
  std::mt19937_64 rng(21);
  while (tables.size() < 5) {  // random ones narrow enough for a fine grid
    const RingQuantiles q = randomQuantiles(rng);
    if (q.radii_m.back() < 15.0 * q.radii_m.front()) tables.push_back(q);
  }
  for (const RingQuantiles& q : tables) {
    const DistanceRings rings(q);
    const double s = q.radii_m.front() / 12.0;
    const int half = static_cast<int>(std::ceil(1.05 * q.radii_m.back() / s));
    const geometry::GridSpec grid = centredGrid(2 * half + 1, 2 * half + 1, s);
    const Eigen::Vector2d lkp(test::uniform(rng, -0.5, 0.5) * s, test::uniform(rng, -0.5, 0.5) * s);
    const cv::Mat_<double> mass = ringCellMass(rings, grid, lkp).mat();
    for (std::size_t k = 0; k < q.radii_m.size(); ++k) {
      double inside = 0.0;
      for (int r = 0; r < grid.rows; ++r) {
        for (int c = 0; c < grid.cols; ++c) {
          if ((geometry::cellCenter(grid, {r, c}) - lkp).norm() <= q.radii_m[k])
            inside += mass(r, c);
        }
      }
      EXPECT_NEAR(inside, q.probabilities[k], 0.01 * q.probabilities[k])
          << "quantile " << k << " of" << describe(q);
    }
  }
}

TEST(RingCellMass, SumsToOneOnAGridCoveringTheRings) {
  std::mt19937_64 rng(22);
  for (const RingQuantiles& q : someQuantiles(6, 23)) {
    const DistanceRings rings(q);
    const double reach = rings.radiusAt(1.0 - 1e-6);
    const int n = 301;
    const geometry::GridSpec grid = centredGrid(n, n, 2.0 * reach / (n - 1));
    const Eigen::Vector2d lkp(test::uniform(rng, -0.5, 0.5) * grid.cell_size,
                              test::uniform(rng, -0.5, 0.5) * grid.cell_size);
    const geometry::Raster<double> mass = ringCellMass(rings, grid, lkp);
    EXPECT_NEAR(cv::sum(mass.mat())[0], 1.0, 1e-4) << describe(q);
    double smallest = 1.0;
    cv::minMaxLoc(mass.mat(), &smallest);
    EXPECT_GE(smallest, 0.0);
  }
}

// ringCellMass against the brute force on random cells: the LKP's cell, its neighbours, cells a
// knot circle crosses and cells farther out, for cell sizes from 1/100 to 3 median radii.
TEST(RingCellMass, CellsMatchABruteForceSum) {
  std::mt19937_64 rng(24);
  double worst = 0.0;
  for (const RingQuantiles& q : someQuantiles(8, 25)) {
    const DistanceRings rings(q);
    const double s = rings.radiusAt(0.5) * std::pow(10.0, test::uniform(rng, -2.0, 0.5));
    const geometry::GridSpec grid = centredGrid(61, 61, s);
    const Eigen::Vector2d lkp(test::uniform(rng, -0.5, 0.5) * s, test::uniform(rng, -0.5, 0.5) * s);
    const geometry::Raster<double> mass = ringCellMass(rings, grid, lkp);
    std::vector<geometry::Cell> cells;
    for (int dr = -1; dr <= 1; ++dr) {
      for (int dc = -1; dc <= 1; ++dc) cells.push_back({30 + dr, 30 + dc});
    }
    for (int k = 0; k < 8; ++k) {
      cells.push_back({test::uniformInt(rng, 0, 60), test::uniformInt(rng, 0, 60)});
    }
    for (double r : q.radii_m) {  // cells a knot circle crosses, where the density has a kink
      const double angle = test::uniform(rng, 0.0, 2.0 * M_PI);
      const auto c =
          geometry::cellAt(grid, lkp + r * Eigen::Vector2d(std::cos(angle), std::sin(angle)));
      if (c) cells.push_back(*c);
    }
    for (const geometry::Cell c : cells) {
      const double reference = bruteForceMass(rings, grid, lkp, c);
      if (reference < 1e-9) continue;
      const double error = std::abs(mass(c) / reference - 1.0);
      worst = std::max(worst, error);
      EXPECT_LT(error, 1e-4) << "cell (" << c.row << ", " << c.col << "), cell size " << s
                             << " m, of" << describe(q);
    }
  }
  RecordProperty("worst_relative_error", std::to_string(worst));
}

// ---- The table ------------------------------------------------------------------------------

const char* kUserTable = R"(source: "Test data, not real"
quantiles: [0.5, 0.9]
categories:
  hiker:
    temperate-flat: [2, 8]
  dog:
    urban: [0.5, 3]
)";

TEST(RingTable, BuiltinHasTheTwoCitedHikerRows) {
  const RingTable table = builtinRingTable();
  ASSERT_EQ(table.rows.size(), 2u);
  const RingRow& flat = lookupRing(table, "hiker", "temperate-flat", "test", "subject");
  EXPECT_EQ(flat.quantiles.probabilities, (std::vector<double>{0.25, 0.5, 0.75, 0.95}));
  EXPECT_EQ(flat.quantiles.radii_m, (std::vector<double>{600, 1800, 3200, 9900}));
  const RingRow& mountains = lookupRing(table, "hiker", "temperate-mountainous", "test", "subject");
  EXPECT_EQ(mountains.quantiles.radii_m, (std::vector<double>{1100, 3100, 5800, 18300}));
  for (const RingRow& row : table.rows) {
    EXPECT_NE(row.source.find("Koester"), std::string::npos) << row.source;
    EXPECT_NE(row.source.find("Lost Person Behavior"), std::string::npos) << row.source;
  }
}

TEST(RingTable, BuiltinIsTheDataFileOfTheSourceTree) {
  const fs::path file =
      fs::path(DEROA_SAMPLES).parent_path() / "mapbuild" / "data" / "lost-person-distances.yaml";
  const RingTable from_file = loadRingTable(file), builtin = builtinRingTable();
  ASSERT_EQ(from_file.rows.size(), builtin.rows.size());
  for (std::size_t i = 0; i < builtin.rows.size(); ++i) {
    EXPECT_EQ(from_file.rows[i].category, builtin.rows[i].category);
    EXPECT_EQ(from_file.rows[i].terrain, builtin.rows[i].terrain);
    EXPECT_EQ(from_file.rows[i].quantiles.radii_m, builtin.rows[i].quantiles.radii_m);
    EXPECT_EQ(from_file.rows[i].source, builtin.rows[i].source);
  }
}

TEST(RingTable, UserTableAddsRowsAndReplacesTheSameCategoryAndTerrain) {
  test::TempDir dir;
  test::writeFile(dir / "mine.yaml", kUserTable);
  const RingTable table = extendedBy(builtinRingTable(), loadRingTable(dir / "mine.yaml"));
  ASSERT_EQ(table.rows.size(), 3u);
  const RingRow* flat = table.find("hiker", "temperate-flat");
  ASSERT_NE(flat, nullptr);
  EXPECT_EQ(flat->quantiles.probabilities, (std::vector<double>{0.5, 0.9}));
  EXPECT_EQ(flat->quantiles.radii_m, (std::vector<double>{2000, 8000}));
  EXPECT_EQ(flat->source, "Test data, not real");
  const RingRow* mountains = table.find("hiker", "temperate-mountainous");
  ASSERT_NE(mountains, nullptr);
  EXPECT_NE(mountains->source.find("Koester"), std::string::npos);
  EXPECT_EQ(mountains->quantiles.probabilities.size(), 4u);
  const RingRow* dog = table.find("dog", "urban");
  ASSERT_NE(dog, nullptr);
  EXPECT_EQ(dog->quantiles.radii_m, (std::vector<double>{500, 3000}));
  EXPECT_EQ(table.find("dog", "temperate-flat"), nullptr);
}

TEST(RingTable, QuantilesDefaultToTheIsridOnes) {
  test::TempDir dir;
  test::writeFile(dir / "mine.yaml",
                  "source: mine\ncategories:\n  child:\n    park: [0.1, 0.2, 0.4, 0.9]\n");
  const RingTable table = loadRingTable(dir / "mine.yaml");
  ASSERT_EQ(table.rows.size(), 1u);
  EXPECT_EQ(table.rows[0].quantiles.probabilities, (std::vector<double>{0.25, 0.5, 0.75, 0.95}));
}

struct BadTable {
  std::string name;
  std::string yaml;
  std::vector<std::string> parts;  ///< each must occur in the message, besides the file name
};

// What ctest shows after the test name, instead of the struct's bytes.
void PrintTo(const BadTable& t, std::ostream* os) {
  *os << t.name;
}

class BadRingTable : public ::testing::TestWithParam<BadTable> {};

TEST_P(BadRingTable, IsRefusedNamingFileLineAndKey) {
  test::TempDir dir;
  const fs::path file = dir / "table.yaml";
  test::writeFile(file, GetParam().yaml);
  try {
    loadRingTable(file);
    ADD_FAILURE() << "no InputError for:\n" << GetParam().yaml;
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind(file.string() + ":", 0), 0u) << msg;
    for (const auto& p : GetParam().parts)
      EXPECT_NE(msg.find(p), std::string::npos) << "'" << p << "' not in: " << msg;
  }
}

std::string table(const std::string& quantiles, const std::string& flat) {
  return "source: test\nquantiles: " + quantiles +
         "\ncategories:\n  hiker:\n    temperate-flat: " + flat + "\n";
}

INSTANTIATE_TEST_SUITE_P(
    AllFailureModes, BadRingTable,
    ::testing::Values(
        BadTable{"RadiiNotIncreasing",
                 table("[0.25, 0.5, 0.75]", "[0.6, 1.8, 1.2]"),
                 {":5:", "key 'categories.hiker.temperate-flat'", "do not increase",
                  "[2] = 1.2 km after [1] = 1.8 km"}},
        BadTable{"RadiusZero",
                 table("[0.25, 0.5]", "[0, 1.8]"),
                 {":5:", "categories.hiker.temperate-flat", "[0] = 0 km",
                  "must be a finite number > 0"}},
        BadTable{"RadiusNegative",
                 table("[0.25, 0.5]", "[-1, 1.8]"),
                 {"categories.hiker.temperate-flat", "must be a finite number > 0"}},
        BadTable{"FewerRadiiThanQuantiles",
                 table("[0.25, 0.5, 0.75, 0.95]", "[0.6, 1.8, 3.2]"),
                 {":5:", "categories.hiker.temperate-flat",
                  "gives 3 radii for 4 quantiles (0.25, 0.5, 0.75, 0.95)"}},
        BadTable{"MoreRadiiThanQuantiles",
                 table("[0.25, 0.5]", "[0.6, 1.8, 3.2]"),
                 {"categories.hiker.temperate-flat", "gives 3 radii for 2 quantiles"}},
        BadTable{"QuantileOne",
                 table("[0.25, 0.5, 1.0]", "[0.6, 1.8, 3.2]"),
                 {":2:", "key 'quantiles'", "[2] = 1", "strictly between 0 and 1"}},
        BadTable{"QuantileZero",
                 table("[0, 0.5]", "[0.6, 1.8]"),
                 {":2:", "key 'quantiles'", "strictly between 0 and 1"}},
        BadTable{"QuantilesNotIncreasing",
                 table("[0.5, 0.25]", "[0.6, 1.8]"),
                 {":2:", "key 'quantiles'", "do not increase strictly", "[1] = 0.25"}},
        BadTable{"SingleQuantile", table("[0.5]", "[0.6]"), {"key 'quantiles'", "at least 2"}},
        BadTable{"RadiusNotANumber",
                 table("[0.25, 0.5]", "[0.6, abc]"),
                 {":5:", "key 'categories.hiker.temperate-flat[1]'", "must be a number", "abc"}},
        BadTable{"QuantileNotANumber",
                 table("[0.25, half]", "[0.6, 1.8]"),
                 {":2:", "key 'quantiles[1]'", "must be a number", "half"}},
        BadTable{"RadiiNotAList",
                 table("[0.25, 0.5]", "3"),
                 {":5:", "categories.hiker.temperate-flat", "list of radii"}},
        BadTable{"UnknownTopLevelKey",
                 table("[0.25, 0.5]", "[0.6, 1.8]") + "colour: red\n",
                 {":6:", "key 'colour'", "is unknown"}},
        BadTable{"MissingSource",
                 "categories:\n  hiker:\n    temperate-flat: [0.6, 1.8, 3.2, 9.9]\n",
                 {"key 'source'", "is required"}},
        BadTable{"MissingCategories", "source: test\n", {"key 'categories'", "is required"}},
        BadTable{"CategoryNotAMapping",
                 "source: test\ncategories:\n  hiker: [0.6, 1.8, 3.2, 9.9]\n",
                 {":3:", "key 'categories.hiker'", "mapping"}},
        BadTable{"CategoryWithoutTerrains",
                 "source: test\ncategories:\n  hiker: {}\n",
                 {"key 'categories.hiker'", "lists no terrain"}},
        BadTable{"TerrainGivenTwice",
                 table("[0.25, 0.5]", "[0.6, 1.8]") + "    temperate-flat: [1, 2]\n",
                 {":6:", "categories.hiker.temperate-flat", "given twice"}}),
    [](const ::testing::TestParamInfo<BadTable>& p) { return p.param.name; });

TEST(RingTable, UnknownCategoryListsTheKnownOnesWithTheirTerrains) {
  try {
    lookupRing(builtinRingTable(), "dog", "urban", "region.yaml", "subject");
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "region.yaml: key 'subject' names an unknown category 'dog' (known: hiker "
                 "(temperate-flat, temperate-mountainous))");
  }
}

TEST(RingTable, UnknownTerrainListsTheCategorysTerrains) {
  try {
    lookupRing(builtinRingTable(), "hiker", "desert", "region.yaml", "subject");
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("region.yaml: key 'subject'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("'desert'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("(known: temperate-flat, temperate-mountainous)"), std::string::npos) << msg;
  }
}

TEST(RingQuantiles, ValidationNamesSourceAndKey) {
  const auto message = [](const RingQuantiles& q) {
    try {
      validateRingQuantiles(q, "mission.yaml", "rings");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(message({{0.25, 0.5}, {600, 1800}}), "");
  EXPECT_NE(message({{0.25, 0.5}, {600, 600}}).find("mission.yaml: key 'rings' has radii"),
            std::string::npos);
  EXPECT_NE(message({{0.25}, {600}}).find("at least 2"), std::string::npos);
  EXPECT_NE(message({{0.25, 0.5}, {600, std::nan("")}}).find("must be a finite number > 0"),
            std::string::npos);
  EXPECT_NE(message({{0.25, 0.5}, {600, std::numeric_limits<double>::infinity()}}).find("[1]"),
            std::string::npos);
  EXPECT_NE(message({{0.5, 0.25}, {600, 1800}}).find("do not increase"), std::string::npos);
}

}  // namespace
}  // namespace deroa::mapbuild
