// SPDX-License-Identifier: MIT
// map build with layers.prior: a probability raster (existence or mass) fused as one more
// factor, converted by the rule map import uses, through region.yaml as a user writes it.
#include <cmath>
#include <optional>

#include <gtest/gtest.h>

#include "deroa/geometry/crs_transform.hpp"
#include "deroa/geometry/error.hpp"
#include "deroa/mapbuild/layer_reader.hpp"
#include "deroa/mapbuild/map_builder.hpp"
#include "deroa/mapbuild/prior_import.hpp"

#include "test_gdal.hpp"
#include "test_support.hpp"

namespace deroa::mapbuild {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr double kX0 = 380000, kY1 = 4703000;  // north-west corner of every region below

// A region of rows × cols cells of `cell_m` metres (EPSG:32631) from (kX0, kY1), and `more`.
std::string region(int rows, int cols, double cell_m, const std::string& more) {
  return "name: prior\nregion:\n  crs: EPSG:32631\n  extent: [" + std::to_string(kX0) + ", " +
         std::to_string(kY1 - rows * cell_m) + ", " + std::to_string(kX0 + cols * cell_m) + ", " +
         std::to_string(kY1) + "]\n  cell_size_m: " + std::to_string(cell_m) + "\n" + more;
}

// A raster over the same corner in EPSG:32631, `values` row-major.
fs::path utmRaster(const fs::path& path, int rows, int cols, double cell_m,
                   const std::vector<float>& values, std::optional<double> nodata = std::nullopt) {
  test::writeFloatTiff(path, rows, cols, {kX0, cell_m, 0, kY1, 0, -cell_m}, test::epsgWkt(32631),
                       {values}, nodata);
  return path;
}

const char* kPriorOnly = "weights: {road: 0, flatness: 0, shelter: 0, vegetation: 0, prior: 1}\n";

BuiltMap build(const test::TempDir& dir, const std::string& yaml) {
  test::writeFile(dir / "region.yaml", yaml);
  return buildMap(loadRegionConfig(dir / "region.yaml"));
}

std::string buildError(const test::TempDir& dir, const std::string& yaml) {
  try {
    build(dir, yaml);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError for\n" << yaml;
  return "";
}

TEST(PriorLayer, AHandComputedMassRasterBecomesItsShareOfThePeak) {
  test::TempDir dir;
  // Masses summing to 1; the peak is 0.32, so p = m / 0.32.
  const std::vector<float> m = {0.0f, 0.08f, 0.16f, 0.04f, 0.32f, 0.12f, 0.0f, 0.2f, 0.08f};
  utmRaster(dir / "poa.tif", 3, 3, 100, m);
  const BuiltMap built =
      build(dir, region(3, 3, 100, "layers:\n  prior: {path: poa.tif, kind: mass}\n") + kPriorOnly);
  const float want[9] = {0.0f, 0.25f, 0.5f, 0.125f, 1.0f, 0.375f, 0.0f, 0.625f, 0.25f};
  const auto& prior = built.bundle.layers.at("prior");
  const auto& factor = built.bundle.layers.at(kPriorLayerBand);
  for (int i = 0; i < 9; ++i) {
    EXPECT_NEAR(prior(i / 3, i % 3), want[i], 1e-6) << i;
    EXPECT_NEAR(factor(i / 3, i % 3), want[i], 1e-6) << i;
  }
  const json& manifest = built.bundle.manifest;
  const json& p = manifest["parameters"]["prior_layer"];
  EXPECT_EQ(p["prior_kind"], "mass");
  EXPECT_NEAR(p["mass_to_prior"]["mass_max"].get<double>(), 0.32, 1e-6);
  EXPECT_NEAR(p["mass_to_prior"]["mass_sum"].get<double>(), 1.0, 1e-6);
  EXPECT_EQ(manifest["parameters"]["weights_used"]["prior"], 1.0);
  bool recorded = false;
  for (const json& input : manifest["inputs"]) {
    if (input["role"] != "prior") continue;
    recorded = true;
    EXPECT_EQ(input["sha256"], sha256File(dir / "poa.tif"));
    EXPECT_EQ(input["kind"], "mass");
    EXPECT_EQ(input["band"], 1);
  }
  EXPECT_TRUE(recorded) << manifest["inputs"].dump();
  EXPECT_NE(manifest["fusion"].get<std::string>().find("prior*prior_layer"), std::string::npos);
  EXPECT_TRUE(built.notes.empty());
}

// A 20 × 15 raster of random values in [0, 1) (times `scale`), a few cells nodata (-9999).
std::vector<float> randomValues(std::mt19937_64& rng, double scale) {
  std::vector<float> v(20 * 15);
  for (float& x : v)
    x = test::uniform01(rng) < 0.05 ? -9999.0f : float(scale * test::uniform01(rng));
  v[7] = -9999.0f;
  return v;
}

TEST(PriorLayer, APriorOnlyRegionEqualsMapImportOfTheSameRaster) {
  std::mt19937_64 rng(41);
  for (const PriorKind kind : {PriorKind::Existence, PriorKind::Mass}) {
    test::TempDir dir;
    const bool mass = kind == PriorKind::Mass;
    const fs::path tif =
        utmRaster(dir / "p.tif", 20, 15, 50, randomValues(rng, mass ? 7.0 : 1.0), -9999.0);
    const BuiltMap built = build(dir, region(20, 15, 50,
                                             std::string("layers:\n  prior: {path: p.tif, kind: ") +
                                                 (mass ? "mass" : "existence") + "}\n") +
                                          kPriorOnly);
    PriorImport in;
    in.prior = tif;
    in.kind = kind;
    const ImportedPrior imported = importPrior(in);
    ASSERT_EQ(built.bundle.layers.spec().rows, 20);
    ASSERT_EQ(built.bundle.layers.spec().cols, 15);
    int obstacles = 0;
    for (int r = 0; r < 20; ++r) {
      for (int c = 0; c < 15; ++c) {
        EXPECT_EQ(built.bundle.layers.at("prior")(r, c), imported.bundle.layers.at("prior")(r, c))
            << r << "," << c;
        EXPECT_EQ(built.bundle.layers.at("obstacle")(r, c),
                  imported.bundle.layers.at("obstacle")(r, c))
            << r << "," << c;
        obstacles += built.bundle.layers.at("obstacle")(r, c) > 0.0f ? 1 : 0;
      }
    }
    EXPECT_GT(obstacles, 0) << "the nodata cells are obstacles, as in map import";
    EXPECT_EQ(built.bundle.layers.at("obstacle")(0, 7), 1.0f);
    const json& p = built.bundle.manifest["parameters"]["prior_layer"];
    EXPECT_EQ(p["void_cells_as_obstacles"], obstacles);
    EXPECT_EQ(p["prior_kind"], imported.bundle.manifest["parameters"]["prior_kind"]);
    ASSERT_EQ(built.notes.size(), 1u);
    EXPECT_NE(built.notes[0].find("obstacles"), std::string::npos) << built.notes[0];
  }
}

TEST(PriorLayer, AnExistenceLayerThatLooksLikeMassGetsTheImportsNote) {
  test::TempDir dir;
  utmRaster(dir / "poa.tif", 40, 50, 50, std::vector<float>(40 * 50, 1.0f / 2000.0f));
  const BuiltMap built =
      build(dir, region(40, 50, 50, "layers:\n  prior: {path: poa.tif}\n") + kPriorOnly);
  ASSERT_EQ(built.notes.size(), 1u);
  EXPECT_NE(built.notes[0].find("poa.tif"), std::string::npos) << built.notes[0];
  EXPECT_NE(built.notes[0].find("looks like a probability-of-area map"), std::string::npos);
  EXPECT_NE(built.notes[0].find("set layers.prior.kind: mass"), std::string::npos)
      << built.notes[0];
  EXPECT_NEAR(built.bundle.layers.at("prior")(3, 3), 1.0 / 2000.0, 1e-9) << "read as is";
  const BuiltMap as_mass = build(
      dir, region(40, 50, 50, "layers:\n  prior: {path: poa.tif, kind: mass}\n") + kPriorOnly);
  EXPECT_TRUE(as_mass.notes.empty());
  EXPECT_NEAR(as_mass.bundle.layers.at("prior")(3, 3), 1.0, 1e-6);
  // The same map at 10 m cells averaged onto 50 m cells: the means sum to 1/25, the layer to 1.
  test::TempDir fine;
  utmRaster(fine / "poa.tif", 200, 250, 10, std::vector<float>(200 * 250, 1.0f / 50000.0f));
  const BuiltMap averaged =
      build(fine, region(40, 50, 50, "layers:\n  prior: {path: poa.tif}\n") + kPriorOnly);
  ASSERT_EQ(averaged.notes.size(), 1u);
  EXPECT_NE(averaged.notes[0].find("the values sum to 1 "), std::string::npos) << averaged.notes[0];
}

TEST(PriorLayer, MassIsAveragedOntoCoarserCellsAndKeepsItsRelativeMap) {
  test::TempDir dir;
  // 10 m layer cells, 100 m map cells: map cell (0, 0) holds 100 cells of 0.01 (its mass 1),
  // cell (0, 1) 50 cells of 0.01 and 50 of 0 (mass 0.5), the rest 0.
  std::vector<float> m(20 * 40, 0.0f);
  for (int r = 0; r < 10; ++r) {
    for (int c = 0; c < 15; ++c) m[static_cast<std::size_t>(r * 40 + c)] = 0.01f;
  }
  utmRaster(dir / "poa.tif", 20, 40, 10, m);
  const BuiltMap built =
      build(dir, region(2, 4, 100, "layers:\n  prior: {path: poa.tif, kind: mass}\n") + kPriorOnly);
  const auto& p = built.bundle.layers.at("prior");
  EXPECT_NEAR(p(0, 0), 1.0, 1e-6);
  EXPECT_NEAR(p(0, 1), 0.5, 1e-6);
  EXPECT_EQ(p(1, 0), 0.0f);
  EXPECT_EQ(p(0, 3), 0.0f);
}

TEST(PriorLayer, AReprojectedLayerLandsInTheRightCells) {
  test::TempDir dir;
  // A 3 km × 3 km region of 100 m cells; the layer is in WGS 84 (EPSG:4326) at 0.0002°
  // (about 16 × 22 m), mass 1 in the cells whose centre lies in x 381000–381500,
  // y 4701000–4701300: map rows 17–19, cols 10–14.
  const std::string utm = projectedMetricCrsWkt("EPSG:32631", "test");
  const auto corners = geometry::toLonLat({{kX0 - 500, kY1 - 3500}, {kX0 + 3500, kY1 + 500}}, utm);
  const double step = 0.0002;
  const double lon0 = corners[0].x(), lat1 = corners[1].y();
  const int cols = static_cast<int>((corners[1].x() - lon0) / step);
  const int rows = static_cast<int>((lat1 - corners[0].y()) / step);
  std::vector<Eigen::Vector2d> centres;
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c)
      centres.emplace_back(lon0 + (c + 0.5) * step, lat1 - (r + 0.5) * step);
  }
  const auto xy = geometry::fromLonLat(centres, utm);
  std::vector<float> m(xy.size(), 0.0f);
  for (std::size_t i = 0; i < xy.size(); ++i) {
    const bool in =
        xy[i].x() > 381000 && xy[i].x() < 381500 && xy[i].y() > 4701000 && xy[i].y() < 4701300;
    m[i] = in ? 1.0f : 0.0f;
  }
  test::writeFloatTiff(dir / "poa.tif", rows, cols, {lon0, step, 0, lat1, 0, -step},
                       test::epsgWkt(4326), {m});
  const BuiltMap built = build(
      dir, region(30, 30, 100, "layers:\n  prior: {path: poa.tif, kind: mass}\n") + kPriorOnly);
  const auto& p = built.bundle.layers.at("prior");
  double best = -1.0;
  geometry::Cell at{0, 0};
  for (int r = 0; r < 30; ++r) {
    for (int c = 0; c < 30; ++c) {
      const bool block = r >= 17 && r <= 19 && c >= 10 && c <= 14;
      const bool near = r >= 16 && r <= 20 && c >= 9 && c <= 15;
      if (block) {
        EXPECT_GT(p(r, c), 0.7f) << r << "," << c;
      }
      if (!near) {
        EXPECT_EQ(p(r, c), 0.0f) << r << "," << c;
      }
      if (p(r, c) > best) {
        best = p(r, c);
        at = {r, c};
      }
    }
  }
  EXPECT_TRUE(at.row >= 17 && at.row <= 19 && at.col >= 10 && at.col <= 14)
      << at.row << "," << at.col;
  EXPECT_NEAR(best, 1.0, 1e-6);
  EXPECT_GT(p(18, 12), 0.95f);
}

TEST(PriorLayer, SumsWithTheOtherFactorsByItsWeight) {
  test::TempDir dir;
  std::vector<float> v(9);
  for (int i = 0; i < 9; ++i) v[static_cast<std::size_t>(i)] = 0.1f * static_cast<float>(i);
  utmRaster(dir / "p.tif", 3, 3, 100, v);
  utmRaster(dir / "veg.tif", 3, 3, 100, std::vector<float>(9, 0.5f));
  const BuiltMap built = build(
      dir, region(3, 3, 100,
                  "layers:\n  prior: {path: p.tif}\n  vegetation: {path: veg.tif}\n"
                  "weights: {road: 0, flatness: 0, shelter: 0, vegetation: 0.4, prior: 0.6}\n"));
  for (int i = 0; i < 9; ++i) {
    EXPECT_NEAR(built.bundle.layers.at("prior")(i / 3, i % 3), 0.4 * 0.5 + 0.6 * 0.1 * i, 1e-6);
  }
}

TEST(PriorLayer, TheProductRaisesItToItsWeightAndRescalesToTheBestCell) {
  test::TempDir dir;
  // p_prior = 0.1·i, vegetation 0.5 except 1 in cell 4: p ∝ veg · p_prior², best cell 8.
  std::vector<float> v(9), veg(9, 0.5f);
  for (int i = 0; i < 9; ++i) v[static_cast<std::size_t>(i)] = 0.1f * static_cast<float>(i);
  veg[4] = 1.0f;
  utmRaster(dir / "p.tif", 3, 3, 100, v);
  utmRaster(dir / "veg.tif", 3, 3, 100, veg);
  const BuiltMap built =
      build(dir, region(3, 3, 100,
                        "layers:\n  prior: {path: p.tif}\n  vegetation: {path: veg.tif}\n"
                        "combine: product\n"
                        "weights: {road: 0, flatness: 0, shelter: 0, vegetation: 1, prior: 2}\n"));
  const double best = 0.5 * 0.8 * 0.8;
  for (int i = 0; i < 9; ++i) {
    const double want = veg[static_cast<std::size_t>(i)] * std::pow(0.1 * i, 2.0) / best;
    EXPECT_NEAR(built.bundle.layers.at("prior")(i / 3, i % 3), want, 1e-5) << i;
  }
  const std::string fusion = built.bundle.manifest["fusion"];
  EXPECT_EQ(fusion.rfind("prior = prior_layer_band^prior * (road*road_buffer", 0), 0u) << fusion;
  // The prior layer alone is no product.
  const std::string e = buildError(
      dir, region(3, 3, 100,
                  "layers:\n  prior: {path: p.tif}\ncombine: product\n"
                  "weights: {road: 0, flatness: 0, shelter: 0, vegetation: 0, prior: 1}\n"));
  EXPECT_NE(e.find("multiplies the prior layer with the other factors, but no other factor"),
            std::string::npos)
      << e;
}

TEST(PriorLayer, ItsExtentCanBeTheRegion) {
  test::TempDir dir;
  utmRaster(dir / "p.tif", 4, 6, 100, std::vector<float>(24, 0.5f));
  const BuiltMap built = build(dir,
                               "region:\n  extent_of: prior\n  cell_size_m: 200\n"
                               "layers:\n  prior: {path: p.tif}\n" +
                                   std::string(kPriorOnly));
  EXPECT_EQ(built.bundle.layers.spec().rows, 2);
  EXPECT_EQ(built.bundle.layers.spec().cols, 3);
  EXPECT_NEAR(built.bundle.layers.at("prior")(1, 2), 0.5, 1e-6);
}

TEST(PriorLayer, BadInputNamesTheFileTheKeyAndTheProblem) {
  test::TempDir dir;
  utmRaster(dir / "p.tif", 3, 3, 100, {0.1f, 0.2f, 1.5f, 0.0f, 0.3f, 0.2f, 0.1f, 0.0f, 0.4f});
  utmRaster(dir / "neg.tif", 3, 3, 100, {1, 2, -3, 0, 1, 0, 0, 0, 1});
  utmRaster(dir / "zero.tif", 3, 3, 100, std::vector<float>(9, 0.0f));
  const auto yaml = [](const std::string& layer, const std::string& weights = kPriorOnly) {
    return region(3, 3, 100, "layers:\n  prior: " + layer + "\n") + weights;
  };
  std::string m = buildError(dir, yaml("{path: p.tif}"));
  for (const char* s : {"p.tif", "key 'layers.prior'", "1 cells hold values outside [0,1]",
                        "set layers.prior.kind: mass"}) {
    EXPECT_NE(m.find(s), std::string::npos) << s << " not in " << m;
  }
  m = buildError(dir, yaml("{path: neg.tif, kind: mass}"));
  EXPECT_NE(m.find("neg.tif: key 'layers.prior': 1 cells hold negative"), std::string::npos) << m;
  m = buildError(dir, yaml("{path: zero.tif, kind: mass}"));
  EXPECT_NE(m.find("zero.tif: key 'layers.prior': holds no mass"), std::string::npos) << m;
  m = buildError(dir, yaml("{path: p.tif, band: 2}"));
  EXPECT_NE(m.find("p.tif: key 'layers.prior': has no band 2"), std::string::npos) << m;
  m = buildError(dir, yaml("{path: missing.tif}"));
  EXPECT_NE(m.find("missing.tif: key 'layers.prior': "), std::string::npos) << m;
  m = buildError(dir, yaml("{path: p.tif, kind: density}"));
  EXPECT_NE(m.find("key 'layers.prior.kind'"), std::string::npos) << m;
  EXPECT_NE(m.find("'density'"), std::string::npos) << m;
  // A prior layer without a weight, and a weight without a prior layer.
  m = buildError(dir, yaml("{path: zero.tif}", ""));
  EXPECT_NE(m.find("'layers.prior' is given but weights.prior is 0"), std::string::npos) << m;
  m = buildError(dir, region(3, 3, 100, kPriorOnly));
  EXPECT_NE(m.find("weights.prior is 1 but no layer feeds that factor"), std::string::npos) << m;
}

TEST(PriorLayer, ANegativeCellIsFoundEvenWhereTheMeanHidesIt) {
  test::TempDir dir;
  // One −0.001 among 0.01s in the 10 × 10 layer cells of map cell (0, 0): its mean is positive.
  std::vector<float> m(10 * 20, 0.01f);
  m[5] = -0.001f;
  utmRaster(dir / "poa.tif", 10, 20, 10, m);
  const std::string e = buildError(
      dir, region(1, 2, 100, "layers:\n  prior: {path: poa.tif, kind: mass}\n") + kPriorOnly);
  EXPECT_NE(e.find("poa.tif: key 'layers.prior': 1 cells hold negative"), std::string::npos) << e;
}

TEST(PriorLayer, DroppedItIsNotRead) {
  test::TempDir dir;
  utmRaster(dir / "veg.tif", 3, 3, 100, std::vector<float>(9, 0.5f));
  const BuiltMap built =
      build(dir, region(3, 3, 100,
                        "layers:\n  prior: {path: nowhere.tif}\n  vegetation: {path: veg.tif}\n"
                        "weights: {road: 0, flatness: 0, shelter: 0, vegetation: 1}\n"
                        "drop_factors: [prior]\n"));
  EXPECT_FALSE(built.bundle.layers.contains(kPriorLayerBand));
  EXPECT_NEAR(built.bundle.layers.at("prior")(1, 1), 0.5, 1e-6);
}

}  // namespace
}  // namespace deroa::mapbuild
