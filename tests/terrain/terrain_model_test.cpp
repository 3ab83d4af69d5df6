// SPDX-License-Identifier: MIT
// geometry::TerrainModel (OctoMap): ridge, flat ground, brute-force line of sight, .bt round
// trip, memory estimate.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "deroa/geometry/error.hpp"
#include "deroa/geometry/terrain.hpp"

#include "test_support.hpp"

namespace deroa::geometry {
namespace {

constexpr std::int64_t kBudget = std::int64_t{1} << 30;

GridSpec gridOf(int rows, int cols, double cell) {
  GridSpec s;
  s.origin = {500000.0, 4700000.0};  // UTM-like magnitudes: float precision must hold
  s.cell_size = cell;
  s.rows = rows;
  s.cols = cols;
  return s;
}

// Flat at 100 m with a north–south ridge of `ridge_m` over columns 19..20.
Raster<float> ridge(double ridge_m) {
  Raster<float> h(gridOf(20, 40, 10.0), 100.0F);
  for (int r = 0; r < 20; ++r) {
    h(r, 19) = h(r, 20) = static_cast<float>(ridge_m);
  }
  return h;
}

Eigen::Vector3d at(const Raster<float>& h, Cell c, double z) {
  const Eigen::Vector2d xy = cellCenter(h.spec(), c);
  return {xy.x(), xy.y(), z};
}

TEST(TerrainModel, RidgeHidesTheFarSideFromALowUavButNotFromAHighOne) {
  const Raster<float> h = ridge(200.0);
  const TerrainModel t = TerrainModel::build(h, {}, kBudget, "ridge");
  const Eigen::Vector3d target = at(h, {10, 30}, 100.0);
  EXPECT_FALSE(t.isVisible(at(h, {10, 5}, 150.0), target));                 // below the ridge top
  EXPECT_TRUE(t.isVisible(at(h, {10, 5}, 2000.0), target));                 // far above it
  EXPECT_TRUE(t.isVisible(at(h, {10, 5}, 150.0), at(h, {10, 10}, 100.0)));  // same side
  EXPECT_TRUE(t.isVisible(at(h, {10, 25}, 150.0), target));  // from the far side itself
}

TEST(TerrainModel, FlatTerrainHidesNothing) {
  const Raster<float> h(gridOf(30, 30, 25.0), 321.0F);
  const TerrainModel t = TerrainModel::build(h, {}, kBudget, "flat");
  std::mt19937_64 rng(5);
  for (int k = 0; k < 500; ++k) {
    const Cell e{test::uniformInt(rng, 0, 29), test::uniformInt(rng, 0, 29)};
    const Cell g{test::uniformInt(rng, 0, 29), test::uniformInt(rng, 0, 29)};
    // At least one voxel up: heights are rounded to whole voxels (321 → 325 m here).
    ASSERT_TRUE(t.isVisible(at(h, e, 321.0 + test::uniform(rng, 25.0, 500.0)), at(h, g, 321.0)))
        << "eye " << e.row << "," << e.col << " target " << g.row << "," << g.col;
  }
  EXPECT_NEAR(*t.surfaceHeight(cellCenter(h.spec(), {3, 3})), 325.0, 1e-9);  // round(321/25)·25
}

TEST(TerrainModel, BuildingsAreExtrudedOnTheGround) {
  const Raster<float> h(gridOf(20, 40, 10.0), 100.0F);
  Building b;
  const Eigen::Vector2d c0 = cellCenter(h.spec(), {0, 19}) + Eigen::Vector2d(-4, 4);
  const Eigen::Vector2d c1 = cellCenter(h.spec(), {19, 20}) + Eigen::Vector2d(4, -4);
  b.footprint.outer = {{c0.x(), c1.y()}, {c1.x(), c1.y()}, {c1.x(), c0.y()}, {c0.x(), c0.y()}};
  b.height_m = 60.0;
  const TerrainModel t = TerrainModel::build(h, {b}, kBudget, "city");
  EXPECT_FALSE(t.isVisible(at(h, {10, 5}, 130.0), at(h, {10, 30}, 100.0)));
  EXPECT_NEAR(*t.surfaceHeight(cellCenter(h.spec(), {10, 19})), 160.0, 1e-9);
  Building bad = b;
  bad.height_m = 0.0;
  EXPECT_THROW(TerrainModel::build(h, {bad}, kBudget, "city"), InputError);
}

TEST(TerrainModel, EyeInsideTheTerrainSeesNothing) {
  const Raster<float> h = ridge(200.0);
  const TerrainModel t = TerrainModel::build(h, {}, kBudget, "ridge");
  EXPECT_FALSE(t.isVisible(at(h, {10, 19}, 150.0), at(h, {10, 30}, 100.0)));
}

// Brute-force line of sight on a cell-constant DEM: sample the segment finely and return the
// smallest clearance z(segment) − h(cell) over the samples [m] (< 0 = blocked).
double bruteClearance(const Raster<float>& h, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const double len = (b - a).head<2>().norm();
  const int n = std::max(2, static_cast<int>(std::ceil(len / (0.02 * h.spec().cell_size))));
  double lowest = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= n; ++i) {
    const Eigen::Vector3d p = a + (b - a) * (static_cast<double>(i) / n);
    const auto c = cellAt(h.spec(), p.head<2>());
    if (!c) continue;
    lowest = std::min(lowest, p.z() - static_cast<double>(h(*c)));
  }
  return lowest;
}

TEST(TerrainModel, RayCastingAgreesWithBruteForceLineOfSight) {
  // Rolling hills with noise on 30 m cells, 2 km × 2 km.
  const double s = 30.0;
  Raster<float> h(gridOf(70, 70, s));
  std::mt19937_64 rng(17);
  for (int r = 0; r < 70; ++r) {
    for (int c = 0; c < 70; ++c) {
      h(r, c) =
          static_cast<float>(800.0 + 60.0 * std::sin(r / 7.0) * std::cos(c / 9.0) +
                             40.0 * std::sin((r + 2 * c) / 5.0) + test::uniform(rng, 0.0, 8.0));
    }
  }
  const TerrainModel t = TerrainModel::build(h, {}, kBudget, "hills");
  // The voxel model's convention: cell-constant heights rounded to whole voxels, round(h/s)·s.
  Raster<float> hq(h.spec());
  for (int r = 0; r < 70; ++r) {
    for (int c = 0; c < 70; ++c) hq(r, c) = static_cast<float>(std::round(h(r, c) / s) * s);
  }
  const int kPairs = 4000;
  int agree_raw = 0;
  int agree = 0;
  int hidden = 0;
  for (int k = 0; k < kPairs; ++k) {
    const Cell e{test::uniformInt(rng, 0, 69), test::uniformInt(rng, 0, 69)};
    const Cell g{test::uniformInt(rng, 0, 69), test::uniformInt(rng, 0, 69)};
    const Eigen::Vector3d eye = at(h, e, h(e) + test::uniform(rng, 5.0, 150.0));
    const Eigen::Vector3d ground = at(h, g, h(g));
    const bool model = t.isVisible(eye, ground);
    // The model lifts the ground point by half a voxel (+1 mm); so does the reference.
    const Eigen::Vector3d lifted = ground + Eigen::Vector3d(0, 0, 0.5 * s + 1e-3);
    const double clearance = bruteClearance(hq, eye, lifted);
    const bool brute = clearance >= 0.0;
    const double clearance_raw = bruteClearance(h, eye, lifted);
    agree_raw += model == (clearance_raw >= 0.0) ? 1 : 0;
    if (model != (clearance_raw >= 0.0)) {
      // Against the unrounded DEM, a disagreement is a ray within one voxel of grazing.
      EXPECT_LT(std::abs(clearance_raw), s) << "pair " << k << ": raw clearance " << clearance_raw;
    }
    hidden += brute ? 0 : 1;
    if (model == brute) {
      ++agree;
    } else {
      // The ray walks voxel faces, the reference samples every 0.02 cell: only grazing rays differ.
      EXPECT_LT(std::abs(clearance), s)
          << "pair " << k << ": model " << model << ", clearance " << clearance << " m";
    }
  }
  std::cout << "[ info ] terrain vs brute force: " << agree << " of " << kPairs << " agree, "
            << hidden << " hidden by the brute force; against the unrounded DEM " << agree_raw
            << " agree\n";
  EXPECT_GE(agree, 0.99 * kPairs);
  EXPECT_GT(hidden, kPairs / 20);  // the case is not trivially all-visible
}

TEST(TerrainModel, BinaryFileRoundTripsWithItsGeoreference) {
  const Raster<float> h = ridge(260.0);
  const TerrainModel t = TerrainModel::build(h, {}, kBudget, "ridge");
  const test::TempDir dir;
  const auto bt = dir.path() / "terrain.bt";
  t.save(bt);
  ASSERT_TRUE(std::filesystem::exists(bt));
  const TerrainModel back = TerrainModel::load(bt, t.georef());
  EXPECT_EQ(back.nodeCount(), t.nodeCount());
  EXPECT_DOUBLE_EQ(back.minZ(), t.minZ());
  EXPECT_DOUBLE_EQ(back.maxZ(), t.maxZ());
  std::mt19937_64 rng(3);
  for (int k = 0; k < 500; ++k) {
    const Cell e{test::uniformInt(rng, 0, 19), test::uniformInt(rng, 0, 39)};
    const Cell g{test::uniformInt(rng, 0, 19), test::uniformInt(rng, 0, 39)};
    const Eigen::Vector3d eye = at(h, e, test::uniform(rng, 120.0, 600.0));
    const Eigen::Vector3d ground = at(h, g, h(g));
    ASSERT_EQ(back.isVisible(eye, ground), t.isVisible(eye, ground)) << k;
  }
}

TEST(TerrainModel, LoadRejectsMissingOrDamagedFilesNamingThem) {
  const test::TempDir dir;
  const TerrainModel t = TerrainModel::build(ridge(200.0), {}, kBudget, "ridge");
  const auto missing = dir.path() / "none.bt";
  try {
    TerrainModel::load(missing, t.georef());
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("none.bt"), std::string::npos) << e.what();
  }
  const auto junk = dir.path() / "junk.bt";
  test::writeFile(junk, "# not an octree\nhello\n");
  EXPECT_THROW(TerrainModel::load(junk, t.georef()), InputError);
  const auto bt = dir.path() / "terrain.bt";
  t.save(bt);
  TerrainGeoref wrong = t.georef();
  wrong.resolution_m *= 2;
  EXPECT_THROW(TerrainModel::load(bt, wrong), InputError);
}

TEST(TerrainModel, MemoryEstimateBoundsTheTreeAndRefusesOverBudget) {
  Raster<float> h(gridOf(120, 120, 10.0));
  std::mt19937_64 rng(9);
  for (int r = 0; r < 120; ++r) {
    for (int c = 0; c < 120; ++c) h(r, c) = static_cast<float>(test::uniform(rng, 0.0, 200.0));
  }
  const TerrainEstimate est = TerrainModel::estimate(h);
  const TerrainModel t = TerrainModel::build(h, {}, kBudget, "rough");
  std::cout << "[ info ] " << est.voxels << " voxels: estimate " << est.memory_bytes
            << " B, tree after pruning " << t.memoryBytes() << " B, " << t.nodeCount()
            << " nodes\n";
  EXPECT_GE(est.memory_bytes, static_cast<std::int64_t>(t.memoryBytes()));
  EXPECT_LE(est.memory_bytes, 4 * static_cast<std::int64_t>(t.memoryBytes()));
  try {
    TerrainModel::build(h, {}, est.memory_bytes / 2, "region.yaml: terrain");
    FAIL() << "no throw";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("region.yaml"), std::string::npos) << m;
    EXPECT_NE(m.find(std::to_string(est.voxels) + " voxels"), std::string::npos) << m;
    EXPECT_NE(m.find("max_memory_mb"), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace deroa::geometry
