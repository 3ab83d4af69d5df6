// SPDX-License-Identifier: MIT
#include "deroa/geometry/geotiff.hpp"

#include <cstring>

#include <gtest/gtest.h>

#include "deroa/geometry/error.hpp"

#include "test_gdal.hpp"
#include "test_support.hpp"

namespace deroa::geometry {
namespace {

GridSpec utmSpec() {
  GridSpec spec;
  spec.origin = {371000.5, 4716000.25};
  spec.cell_size = 12.5;
  spec.rows = 37;
  spec.cols = 53;
  spec.crs_wkt = test::epsgWkt(32631);
  return spec;
}

TEST(GeoTiff, ThreeNamedRandomBandsRoundTrip) {
  test::TempDir dir;
  const GridSpec spec = utmSpec();
  LayeredGrid grid(spec);
  const std::vector<std::string> names = {"zeta", "alpha", "road_buffer"};  // not sorted
  std::mt19937_64 rng(3);
  for (const auto& name : names) {
    Raster<float> layer(spec);
    for (int r = 0; r < spec.rows; ++r) {
      for (int c = 0; c < spec.cols; ++c) {
        layer(r, c) = static_cast<float>(test::uniform(rng, -1e4, 1e4));
      }
    }
    grid.add(name, layer);
  }
  const auto path = dir / "layers.tif";
  writeGeoTiff(path, grid);
  ASSERT_TRUE(std::filesystem::exists(path));
  EXPECT_TRUE(test::tmpSiblings(path).empty());

  const LayeredGrid back = readGeoTiff(path);
  EXPECT_EQ(back.spec().origin, spec.origin);
  EXPECT_EQ(back.spec().cell_size, spec.cell_size);
  EXPECT_EQ(back.spec().rows, spec.rows);
  EXPECT_EQ(back.spec().cols, spec.cols);
  EXPECT_TRUE(test::sameCrs(back.spec().crs_wkt, spec.crs_wkt)) << back.spec().crs_wkt;
  EXPECT_EQ(back.names(), names);
  for (const auto& name : names) {
    const cv::Mat_<float>& a = grid.at(name).mat();
    const cv::Mat_<float>& b = back.at(name).mat();
    ASSERT_EQ(a.size(), b.size());
    for (int r = 0; r < spec.rows; ++r) {
      ASSERT_EQ(std::memcmp(a[r], b[r], sizeof(float) * spec.cols), 0)
          << "band " << name << " row " << r;
    }
  }
  // Independently of our reader: GDAL sees the georeference and the descriptions.
  const auto info = test::readTiff(path);
  ASSERT_TRUE(info.has_value());
  EXPECT_EQ(info->descriptions, names);
  EXPECT_EQ(info->gt[0], spec.origin.x());
  EXPECT_EQ(info->gt[1], spec.cell_size);
  EXPECT_EQ(info->gt[3], spec.origin.y());
  EXPECT_EQ(info->gt[5], -spec.cell_size);
}

TEST(GeoTiff, RasterNeedingMoreThanTheMemoryBudgetIsRefusedBeforeReading) {
  test::TempDir dir;
  const GridSpec spec = utmSpec();
  LayeredGrid grid(spec);
  grid.add("a", Raster<float>(spec, 1.0f));
  grid.add("b", Raster<float>(spec, 2.0f));
  const auto path = dir / "two-bands.tif";
  writeGeoTiff(path, grid);
  const double bytes = 2.0 * spec.rows * spec.cols * sizeof(float);
  EXPECT_EQ(readGeoTiff(path, bytes).names().size(), 2u);  // exactly the budget is enough
  try {
    readGeoTiff(path, bytes - 1.0);
    FAIL() << "no exception";
  } catch (const InputError& e) {
    const std::string what = e.what();
    for (const std::string& word :
         {path.string(), std::string("37 x 53 cells x 2 bands"), std::string("GB of memory")}) {
      EXPECT_NE(what.find(word), std::string::npos) << word << " not in: " << what;
    }
  }
}

TEST(GeoTiff, ReadingAMissingFileThrowsInputErrorNamingIt) {
  test::TempDir dir;
  const auto path = dir / "no-such-raster.tif";
  try {
    readGeoTiff(path);
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
  }
}

TEST(GeoTiff, ReadingAGarbageFileThrowsInputErrorNamingIt) {
  test::TempDir dir;
  const auto path = dir / "garbage.tif";
  std::string bytes("II*\0 this is not a tiff", 24);
  for (int i = 0; i < 200; ++i) bytes += static_cast<char>((i * 37) & 0xff);
  test::writeFile(path, bytes);
  try {
    readGeoTiff(path);
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
  }
}

TEST(GeoTiff, RasterWithoutGeoreferenceIsAnInputError) {
  test::TempDir dir;
  const auto path = dir / "plain.tif";
  test::registerGdal();
  GDALDatasetH ds =
      GDALCreate(GDALGetDriverByName("GTiff"), path.c_str(), 4, 3, 1, GDT_Float32, nullptr);
  ASSERT_NE(ds, nullptr);
  GDALClose(ds);
  try {
    readGeoTiff(path);
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace deroa::geometry
