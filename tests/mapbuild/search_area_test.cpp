// SPDX-License-Identifier: MIT
// Search areas and probability-of-area maps: the search-area band against a naive even-odd test
// of every cell centre over random concave polygons with holes; the mass-to-prior rule
// p = m / max m against a hand computation; the note when an existence map looks like mass.
#include "deroa/mapbuild/search_area.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>
#include <ogr_spatialref.h>

#include "deroa/geometry/error.hpp"
#include "deroa/geometry/geotiff.hpp"
#include "deroa/mapbuild/prior_import.hpp"

#include "test_geometry.hpp"
#include "test_support.hpp"

namespace deroa::mapbuild {
namespace {

geometry::GridSpec utmSpec(int rows, int cols, double cell) {
  OGRSpatialReference srs;
  srs.importFromEPSG(32631);
  char* wkt = nullptr;
  srs.exportToWkt(&wkt);
  geometry::GridSpec spec;
  spec.rows = rows;
  spec.cols = cols;
  spec.cell_size = cell;
  spec.origin = {380000.0, 4710000.0};
  spec.crs_wkt = wkt;
  CPLFree(wkt);
  return spec;
}

// A star-shaped (concave) ring around `c`: `n` vertices at radii drawn in [0.4, 1] × r,
// counter-clockwise, or clockwise for a hole.
geometry::Ring star(std::mt19937_64& rng, Eigen::Vector2d c, double r, int n, bool clockwise) {
  std::uniform_real_distribution<double> u(0.4, 1.0);
  geometry::Ring ring;
  for (int k = 0; k < n; ++k) {
    const double a = (clockwise ? -1.0 : 1.0) * 2.0 * M_PI * k / n;
    const double rk = r * u(rng);
    ring.emplace_back(c.x() + rk * std::cos(a), c.y() + rk * std::sin(a));
  }
  return ring;
}

TEST(SearchArea, BandIsTheCellsWhoseCentreAPolygonCoversLessItsHoles) {
  const geometry::GridSpec spec = utmSpec(60, 70, 50.0);
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 8; ++trial) {
    std::vector<geometry::Polygon> polygons;
    const int count = 1 + trial % 3;
    for (int k = 0; k < count; ++k) {
      const Eigen::Vector2d c(spec.minX() + (0.2 + 0.25 * k) * spec.width(),
                              spec.minY() + (0.3 + 0.2 * (trial % 3)) * spec.height());
      geometry::Polygon p;
      p.outer = star(rng, c, 0.3 * spec.height(), 9 + trial, false);
      if (trial % 2 == 0) p.holes.push_back(star(rng, c, 0.1 * spec.height(), 6, true));
      polygons.push_back(p);
    }
    const geometry::Raster<float> band = searchAreaBand(spec, polygons, "area.geojson");
    int inside = 0;
    for (int r = 0; r < spec.rows; ++r) {
      for (int c = 0; c < spec.cols; ++c) {
        const Eigen::Vector2d centre = geometry::cellCenter(spec, {r, c});
        bool want = false;
        for (const auto& p : polygons) {
          std::vector<geometry::Ring> rings{p.outer};
          rings.insert(rings.end(), p.holes.begin(), p.holes.end());
          want = want || test::insideEvenOdd(rings, centre);
        }
        ASSERT_EQ(band(r, c), want ? 1.0f : 0.0f) << "trial " << trial << " cell " << r << "," << c;
        inside += want ? 1 : 0;
      }
    }
    EXPECT_GT(inside, 50);
  }
}

TEST(SearchArea, OffTheMapOrThinnerThanACellIsAnErrorNamingTheFile) {
  const geometry::GridSpec spec = utmSpec(20, 20, 100.0);
  EXPECT_THROW(searchAreaBand(spec, {}, "area.geojson"), InputError);
  // A sliver between cell centres: no centre inside.
  const geometry::Polygon sliver{{{spec.minX() + 110, spec.minY() + 10},
                                  {spec.minX() + 140, spec.minY() + 10},
                                  {spec.minX() + 140, spec.maxY() - 10},
                                  {spec.minX() + 110, spec.maxY() - 10}},
                                 {}};
  try {
    searchAreaBand(spec, {sliver}, "area.geojson");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("area.geojson"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("thinner than a cell"), std::string::npos) << e.what();
  }
}

// A 2 × 3 raster of masses written as a GeoTIFF.
std::filesystem::path massRaster(const test::TempDir& dir, const std::vector<float>& values) {
  const geometry::GridSpec spec = utmSpec(2, 3, 30.0);
  geometry::Raster<float> band(spec);
  for (int i = 0; i < 6; ++i) band(i / 3, i % 3) = values[static_cast<std::size_t>(i)];
  geometry::LayeredGrid grid(spec);
  grid.add("mass", band);
  const auto path = dir.path() / "mass.tif";
  geometry::writeGeoTiff(path, grid);
  return path;
}

TEST(ProbabilityOfArea, MassIsReadAsItsShareOfThePeak) {
  test::TempDir dir;
  const std::vector<float> m = {0.0f, 1e-4f, 3e-4f, 2e-4f, 0.0f, 4e-4f};
  PriorImport in;
  in.prior = massRaster(dir, m);
  in.kind = PriorKind::Mass;
  const ImportedPrior out = importPrior(in);
  const auto& p = out.bundle.layers.at("prior");
  const float want[6] = {0.0f, 0.25f, 0.75f, 0.5f, 0.0f, 1.0f};  // m / 4e-4
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(p(i / 3, i % 3), want[i], 1e-6) << i;
  EXPECT_EQ(out.bundle.manifest["parameters"]["prior_kind"], "mass");
  EXPECT_NEAR(out.bundle.manifest["parameters"]["mass_to_prior"]["mass_sum"].get<double>(), 1e-3,
              1e-9);
  EXPECT_TRUE(out.notes.empty());
}

TEST(ProbabilityOfArea, AnExistenceMapThatLooksLikeMassGetsANote) {
  test::TempDir dir;
  PriorImport in;
  in.prior = massRaster(dir, {0.1f, 0.2f, 0.15f, 0.25f, 0.2f, 0.1f});  // sums to 1, peak 0.25
  EXPECT_TRUE(importPrior(in).notes.empty()) << "a peak of 0.25 is an existence map";
  in.prior = massRaster(dir, {0.01f, 0.2f, 0.29f, 0.2f, 0.2f, 0.1f});
  EXPECT_TRUE(importPrior(in).notes.empty());
  // Many small values summing to 1: mass read as existence.
  test::TempDir big;
  const geometry::GridSpec spec = utmSpec(50, 40, 30.0);
  geometry::Raster<float> band(spec, 1.0f / 2000.0f);
  geometry::LayeredGrid grid(spec);
  grid.add("poa", band);
  in.prior = big.path() / "poa.tif";
  geometry::writeGeoTiff(in.prior, grid);
  const ImportedPrior out = importPrior(in);
  ASSERT_EQ(out.notes.size(), 1u);
  EXPECT_NE(out.notes[0].find("--prior-kind mass"), std::string::npos) << out.notes[0];
  EXPECT_NE(out.notes[0].find("poa.tif"), std::string::npos) << out.notes[0];
  in.kind = PriorKind::Mass;
  const ImportedPrior as_mass = importPrior(in);
  EXPECT_TRUE(as_mass.notes.empty());
  EXPECT_NEAR(as_mass.bundle.layers.at("prior")(10, 10), 1.0f, 1e-6);
}

}  // namespace
}  // namespace deroa::mapbuild
