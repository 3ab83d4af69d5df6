// SPDX-License-Identifier: MIT
#include "deroa/mapbuild/bundle.hpp"

#include <cstring>

#include <gtest/gtest.h>

#include "deroa/geometry/error.hpp"
#include "deroa/geometry/geotiff.hpp"
#include "deroa/mapbuild/layer_reader.hpp"

#include "test_gdal.hpp"
#include "test_geometry.hpp"
#include "test_support.hpp"

namespace deroa::mapbuild {
namespace {

namespace fs = std::filesystem;
using geometry::GridSpec;
using geometry::Polygon;
using geometry::Raster;

GridSpec bundleSpec() {
  GridSpec spec;
  spec.origin = {371000.0, 4716000.0};
  spec.cell_size = 100.0;
  spec.rows = 23;
  spec.cols = 31;
  spec.crs_wkt = test::epsgWkt(32631);
  return spec;
}

MapBundle handMadeBundle(std::uint64_t seed) {
  const GridSpec spec = bundleSpec();
  std::mt19937_64 rng(seed);
  Raster<float> obstacle(spec, 0.0f);
  for (int r = 2; r < 6; ++r) {
    for (int c = 3; c < 9; ++c) obstacle(r, c) = 1.0f;
  }
  geometry::LayeredGrid layers(spec);
  Raster<float> prior(spec);
  for (int r = 0; r < spec.rows; ++r) {
    for (int c = 0; c < spec.cols; ++c) {
      prior(r, c) = obstacle(r, c) ? 0.0f : static_cast<float>(test::uniform01(rng));
    }
  }
  layers.add("prior", prior);
  for (const char* name : {"road_buffer", "flatness", "shelter", "vegetation"}) {
    Raster<float> f(spec);
    for (int r = 0; r < spec.rows; ++r) {
      for (int c = 0; c < spec.cols; ++c) f(r, c) = static_cast<float>(test::uniform01(rng));
    }
    layers.add(name, f);
  }
  layers.add("obstacle", obstacle);

  Polygon a;
  a.outer = {{371312.3456, 4715204.1234},
             {371905.5, 4715198.25},
             {371870.0625, 4715655.875},
             {371300.125, 4715700.5}};
  Polygon b;
  b.outer = {
      {373000.0, 4713000.0}, {374000.0, 4713000.0}, {374000.0, 4714000.0}, {373000.0, 4714000.0}};
  b.holes = {{{373400.25, 4713400.75},
              {373400.25, 4713600.5},
              {373600.125, 4713600.5},
              {373600.125, 4713400.75}}};  // clockwise
  nlohmann::json manifest = {
      {"format", "deroa-map-bundle"},
      {"format_version", 1},
      {"inputs", nlohmann::json::array({{{"role", "roads"}, {"sha256", "00ff"}}})},
      {"parameters", {{"sigma_m", 500.0}, {"name", "Zürich – ü"}}}};
  return {std::move(layers), {a, b}, manifest};
}

void expectSameRings(const geometry::Ring& got, const geometry::Ring& want) {
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_NEAR(got[i].x(), want[i].x(), 1e-3) << "vertex " << i;
    EXPECT_NEAR(got[i].y(), want[i].y(), 1e-3) << "vertex " << i;
  }
}

TEST(Bundle, WrittenAndReadBackGivesTheSameValuesGeoreferenceObstaclesAndManifest) {
  test::TempDir dir;
  const MapBundle bundle = handMadeBundle(1);
  const auto out = dir / "nested" / "x.map";
  const std::vector<unsigned char> png = {0x89, 'P', 'N', 'G', 1, 2, 3};
  writeBundle(out, bundle, png);
  ASSERT_TRUE(fs::is_directory(out));
  for (const char* f : {"layers.tif", "obstacles.geojson", "manifest.json", "preview.png"}) {
    EXPECT_TRUE(fs::exists(out / f)) << f;
  }
  EXPECT_TRUE(test::tmpSiblings(out).empty());
  EXPECT_EQ(test::readFile(out / "preview.png"), std::string(png.begin(), png.end()));

  const MapBundle back = readBundle(out);
  const GridSpec& s = back.layers.spec();
  const GridSpec want = bundle.layers.spec();
  EXPECT_EQ(s.origin, want.origin);
  EXPECT_EQ(s.cell_size, want.cell_size);
  EXPECT_EQ(s.rows, want.rows);
  EXPECT_EQ(s.cols, want.cols);
  EXPECT_TRUE(test::sameCrs(s.crs_wkt, want.crs_wkt));
  EXPECT_EQ(back.layers.names(), kBundleBands);
  for (const auto& band : kBundleBands) {
    const cv::Mat_<float>& a = bundle.layers.at(band).mat();
    const cv::Mat_<float>& b = back.layers.at(band).mat();
    for (int r = 0; r < s.rows; ++r) {
      ASSERT_EQ(std::memcmp(a[r], b[r], sizeof(float) * s.cols), 0) << band << " row " << r;
    }
  }
  ASSERT_EQ(back.obstacles.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    expectSameRings(back.obstacles[i].outer, bundle.obstacles[i].outer);
    ASSERT_EQ(back.obstacles[i].holes.size(), bundle.obstacles[i].holes.size());
    for (std::size_t h = 0; h < back.obstacles[i].holes.size(); ++h) {
      expectSameRings(back.obstacles[i].holes[h], bundle.obstacles[i].holes[h]);
    }
  }
  nlohmann::json recorded = back.manifest;
  EXPECT_EQ(recorded["grid"], gridRecord(bundle.layers.spec()));
  EXPECT_EQ(recorded["layers"]["sha256"], sha256File(out / "layers.tif"));
  EXPECT_EQ(recorded["layers"]["size_bytes"], fs::file_size(out / "layers.tif"));
  recorded.erase("grid");
  recorded.erase("layers");
  EXPECT_EQ(recorded, bundle.manifest);
}

TEST(Bundle, WritingAgainReplacesTheOldBundle) {
  test::TempDir dir;
  const auto out = dir / "x.map";
  writeBundle(out, handMadeBundle(1), {});
  test::writeFile(out / "stale.txt", "from an older run");
  writeBundle(out, handMadeBundle(2), {});
  EXPECT_FALSE(fs::exists(out / "stale.txt"));
  EXPECT_FALSE(fs::exists(out / "preview.png"));
  const MapBundle back = readBundle(out);
  const MapBundle want = handMadeBundle(2);
  EXPECT_EQ(cv::norm(back.layers.at("prior").mat(), want.layers.at("prior").mat(), cv::NORM_INF),
            0.0);
  EXPECT_EQ(test::entriesStartingWith(dir.path(), "").size(), 1u);
}

void expectReadError(const fs::path& dir, const std::string& must_name) {
  try {
    readBundle(dir);
    ADD_FAILURE() << "no InputError for " << dir << " (expected one naming " << must_name << ")";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(must_name), std::string::npos) << e.what();
  }
}

TEST(Bundle, ReadingAFolderWithoutLayersTifIsAnInputErrorNamingIt) {
  test::TempDir dir;
  const auto folder = dir / "empty.map";
  fs::create_directory(folder);
  expectReadError(folder, (folder / "layers.tif").string());
  expectReadError(dir / "absent.map", (dir / "absent.map").string());
}

TEST(Bundle, ReadingLayersWithoutThePriorBandIsAnInputErrorNamingFileAndBand) {
  test::TempDir dir;
  const auto folder = dir / "noprior.map";
  fs::create_directory(folder);
  const GridSpec spec = bundleSpec();
  geometry::LayeredGrid layers(spec);
  layers.add("probability", Raster<float>(spec, 0.5f));
  layers.add("obstacle", Raster<float>(spec, 0.0f));
  geometry::writeGeoTiff(folder / "layers.tif", layers);
  expectReadError(folder, (folder / "layers.tif").string());
  expectReadError(folder, "prior");
}

TEST(Bundle, ReadingAPriorOutsideUnitIntervalOrNaNIsAnInputError) {
  test::TempDir dir;
  const GridSpec spec = bundleSpec();
  for (float bad : {1.5f, -0.1f, std::nanf("")}) {
    const auto folder = dir / "bad.map";
    fs::remove_all(folder);
    fs::create_directory(folder);
    geometry::LayeredGrid layers(spec);
    Raster<float> prior(spec, 0.5f);
    prior(3, 4) = bad;
    layers.add("prior", prior);
    layers.add("obstacle", Raster<float>(spec, 0.0f));
    geometry::writeGeoTiff(folder / "layers.tif", layers);
    SCOPED_TRACE(testing::Message() << "prior cell value " << bad);
    expectReadError(folder, (folder / "layers.tif").string());
  }
}

// Two bundles of different grids, and a bundle whose layers.tif was replaced by the other's.
class MixedBundle : public ::testing::Test {
 protected:
  void SetUp() override {
    writeBundle(a_, handMadeBundle(1), {});
    MapBundle other = handMadeBundle(2);
    GridSpec moved = other.layers.spec();
    moved.origin = {500000.0, 3900000.0};
    geometry::LayeredGrid layers(moved);
    for (const auto& name : other.layers.names())
      layers.add(name, Raster<float>(moved, other.layers.at(name).mat()));
    other.layers = std::move(layers);
    writeBundle(b_, other, {});
  }
  std::string errorReading(const fs::path& dir) {
    try {
      readBundle(dir);
    } catch (const InputError& e) {
      return e.what();
    }
    return "(no InputError)";
  }
  test::TempDir dir_;
  const fs::path a_ = dir_ / "a.map";
  const fs::path b_ = dir_ / "b.map";
};

TEST_F(MixedBundle, LayersOfAnotherGridAreRefusedNamingBothFiles) {
  fs::copy_file(b_ / "layers.tif", a_ / "layers.tif", fs::copy_options::overwrite_existing);
  EXPECT_EQ(errorReading(a_),
            (a_ / "manifest.json").string() +
                ": states a grid of 23 x 31 cells of 100 m from (371000, 4716000), WGS 84 / UTM "
                "zone 31N (EPSG:32631), but " +
                (a_ / "layers.tif").string() +
                " has 23 x 31 cells of 100 m from (500000, 3900000), WGS 84 / UTM zone 31N "
                "(EPSG:32631): the files come from different bundles; rebuild the bundle with "
                "'deroa map build' or 'deroa map import'");
}

TEST_F(MixedBundle, LayersOfTheSameGridButOtherValuesFailTheChecksum) {
  MapBundle rebuilt = handMadeBundle(3);  // same grid as a.map, other values
  writeBundle(dir_ / "c.map", rebuilt, {});
  fs::copy_file(dir_ / "c.map" / "layers.tif", a_ / "layers.tif",
                fs::copy_options::overwrite_existing);
  const std::string e = errorReading(a_);
  EXPECT_NE(e.find((a_ / "layers.tif").string() + ": "), std::string::npos) << e;
  EXPECT_NE(e.find((a_ / "manifest.json").string()), std::string::npos) << e;
  EXPECT_NE(e.find("(damaged, or from another bundle)"), std::string::npos) << e;
}

TEST_F(MixedBundle, ABundleWrittenBeforeTheChecksumWasRecordedIsReadOnTheGridCheck) {
  nlohmann::json m = nlohmann::json::parse(test::readFile(a_ / "manifest.json"));
  m.erase("layers");
  test::writeFile(a_ / "manifest.json", m.dump());
  EXPECT_NO_THROW(readBundle(a_));
  fs::copy_file(b_ / "layers.tif", a_ / "layers.tif", fs::copy_options::overwrite_existing);
  EXPECT_NE(errorReading(a_).find("the files come from different bundles"), std::string::npos);
}

TEST_F(MixedBundle, AManifestWithoutAGridIsRefused) {
  nlohmann::json m = nlohmann::json::parse(test::readFile(a_ / "manifest.json"));
  m.erase("grid");
  test::writeFile(a_ / "manifest.json", m.dump());
  EXPECT_EQ(errorReading(a_), (a_ / "manifest.json").string() +
                                  ": has no 'grid' section; rebuild the bundle with 'deroa map "
                                  "build' or 'deroa map import'");
}

}  // namespace
}  // namespace deroa::mapbuild
