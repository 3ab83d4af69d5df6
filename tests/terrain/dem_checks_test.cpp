// SPDX-License-Identifier: MIT
// What map build makes of implausible DEMs: values outside Earth's range of elevations are
// refused whichever product reads the DEM, single-cell spikes are a note, a grid larger than
// the DEM counts its cells outside apart from the DEM's voids.
#include <cmath>
#include <functional>

#include <gtest/gtest.h>

#include "deroa/geometry/error.hpp"
#include "deroa/mapbuild/config.hpp"
#include "deroa/mapbuild/map_builder.hpp"

#include "test_gdal.hpp"
#include "test_support.hpp"

namespace deroa::mapbuild {
namespace {

namespace fs = std::filesystem;

// An n × n DEM in UTM 31N with its top-left corner at (400000, 4700000): a valley between two
// ridges, with `edit` applied to the values (row-major).
void writeDem(const fs::path& path, int n, double cell_m,
              const std::function<void(std::vector<float>&)>& edit = {}) {
  std::vector<float> v(static_cast<std::size_t>(n * n));
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < n; ++c) {
      const double x = (c - n / 2.0) / (n / 2.0);
      v[static_cast<std::size_t>(r * n + c)] =
          static_cast<float>(1000.0 + 400.0 * x * x + 20.0 * std::sin(r / 6.0));
    }
  }
  if (edit) edit(v);
  test::writeFloatTiff(path, n, n, {400000.0, cell_m, 0.0, 4700000.0, 0.0, -cell_m},
                       test::epsgWkt(32631), {v}, -9999.0);
}

BuiltMap build(const test::TempDir& dir, const std::string& region, const std::string& more = "") {
  test::writeFile(dir / "region.yaml",
                  "region:\n  crs: EPSG:32631\n  " + region +
                      "\nlayers:\n  dem: {path: dem.tif}\n"
                      "weights: {road: 0, flatness: 1, shelter: 0, vegetation: 0}\n" +
                      more);
  return buildMap(loadRegionConfig(dir / "region.yaml"));
}

const char* kRegion3km = "extent: [400000, 4697000, 403000, 4700000]\n  cell_size_m: 100";

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

std::string notesOf(const BuiltMap& built) {
  std::string all;
  for (const auto& n : built.notes) all += n + "\n";
  return all;
}

TEST(DemChecks, ValuesOutsideEarthsRangeAreRefusedWithTheirCountAndTheFirstPlace) {
  const test::TempDir dir;
  writeDem(dir / "dem.tif", 100, 30.0, [](std::vector<float>& v) {
    v[10 * 100 + 20] = 1e30F;  // centre x 400615, y 4699685: map row 3, col 6
    v[50 * 100 + 50] = -1000.0F;
  });
  for (const char* terrain : {"", "terrain: false\n"}) {  // the slope reads it either way
    const std::string e = errorOf([&] { build(dir, kRegion3km, terrain); });
    EXPECT_NE(e.find((dir / "dem.tif").string() +
                     ": 2 cell(s) inside the region hold values "
                     "outside the range of Earth's surface (-500 to 9000 m); the first, 1e+30 m, "
                     "at x 400615, y 4699685 (map row 3, col 6)"),
              std::string::npos)
        << e;
  }
}

TEST(DemChecks, ValuesOutsideTheRegionAreNotCounted) {
  const test::TempDir dir;
  writeDem(dir / "dem.tif", 100, 30.0, [](std::vector<float>& v) { v[90 * 100 + 90] = 1e30F; });
  EXPECT_NO_THROW(build(dir, "extent: [400000, 4698000, 402000, 4700000]\n  cell_size_m: 100"));
}

TEST(DemChecks, ASingleCellSpikeIsANoteWithItsPlaceAndALowerBumpIsNot) {
  const test::TempDir dir;
  writeDem(dir / "dem.tif", 100, 30.0, [](std::vector<float>& v) {
    v[30 * 100 + 40] += 400.0F;  // centre x 401215, y 4699085: map row 9, col 12
    v[70 * 100 + 70] += 250.0F;  // under the 300 m a spike must stand above its neighbours
  });
  const BuiltMap built = build(dir, kRegion3km);
  const std::string notes = notesOf(built);
  EXPECT_NE(notes.find("elevation: 1 cell(s) of dem.tif stand more than 300 m above all their "
                       "neighbours"),
            std::string::npos)
      << notes;
  EXPECT_NE(notes.find("at x 401215, y 4699085 (map row 9, col 12)"), std::string::npos) << notes;
  EXPECT_EQ(built.bundle.manifest["parameters"]["elevation"]["single_cell_spikes"], 1);
}

TEST(DemChecks, A500MetreHillOnKilometreCellsIsNoSpike) {
  const test::TempDir dir;
  writeDem(dir / "dem.tif", 20, 1000.0, [](std::vector<float>& v) { v[10 * 20 + 10] += 500.0F; });
  const BuiltMap built = build(
      dir, "extent: [400000, 4680000, 420000, 4700000]\n  cell_size_m: 1000", "terrain: false\n");
  EXPECT_EQ(notesOf(built).find("stand more than"), std::string::npos) << notesOf(built);
  EXPECT_EQ(built.bundle.manifest["parameters"]["elevation"]["single_cell_spikes"], 0);
}

// A 250 m grid over a DEM of 800 m × 1000 m on 100 m cells: the last column reaches 200 m past
// its east edge, and no DEM sample of the slope falls inside it.
TEST(DemChecks, AGridGrownPastTheDemSaysSoAndCountsThoseCellsAsOutsideNotVoids) {
  const test::TempDir dir;
  std::vector<float> v(80);
  for (int i = 0; i < 80; ++i)
    v[static_cast<std::size_t>(i)] = 1000.0F + 5.0F * static_cast<float>(i % 8 + i / 8);
  test::writeFloatTiff(dir / "dem.tif", 10, 8, {400000.0, 100.0, 0.0, 4700000.0, 0.0, -100.0},
                       test::epsgWkt(32631), {v}, -9999.0);
  test::writeFile(dir / "region.yaml",
                  "region:\n  extent_of: dem\n  cell_size_m: 250\n"
                  "layers:\n  dem: {path: dem.tif}\n"
                  "weights: {road: 0, flatness: 1, shelter: 0, vegetation: 0}\n");
  const BuiltMap built = buildMap(loadRegionConfig(dir / "region.yaml"));
  const std::string notes = notesOf(built);
  EXPECT_NE(notes.find("region: the extent of dem.tif (extent_of: dem) is not a whole number of "
                       "250 m cells; the grid reaches 200 m further east and 0 m further south, "
                       "past the layer"),
            std::string::npos)
      << notes;
  EXPECT_NE(notes.find("flatness: 4 cells outside dem.tif (the grid reaches past it)"),
            std::string::npos)
      << notes;
  EXPECT_EQ(notes.find("voids"), std::string::npos) << notes;
  const auto& flatness = built.bundle.manifest["parameters"]["flatness"];
  EXPECT_EQ(flatness["cells_outside_layer_set_to_0"], 4);
  EXPECT_EQ(flatness["void_cells_set_to_0"], 0);
}

TEST(DemChecks, VoidsInsideTheDemAndCellsOutsideItAreCountedApart) {
  const test::TempDir dir;
  writeDem(dir / "dem.tif", 100, 30.0, [](std::vector<float>& v) {
    for (int r = 40; r < 60; ++r) {
      for (int c = 40; c < 60; ++c) v[static_cast<std::size_t>(r * 100 + c)] = -9999.0F;
    }
  });
  const BuiltMap built = build(
      dir, "extent: [399000, 4697000, 403000, 4700000]\n  cell_size_m: 100", "terrain: false\n");
  const auto& elevation = built.bundle.manifest["parameters"]["elevation"];
  // The 1 km west of the DEM: 10 columns, of which the warp may fill the one touching the DEM.
  const long outside = elevation["cells_outside_dem"].get<long>();
  EXPECT_GE(outside, 9 * 30);
  EXPECT_LE(outside, 10 * 30);
  EXPECT_GT(elevation["void_cells"].get<long>(), 0);
  const std::string notes = notesOf(built);
  EXPECT_NE(notes.find("on voids of dem.tif and " + std::to_string(outside) + " cells outside it"),
            std::string::npos)
      << notes;
}

}  // namespace
}  // namespace deroa::mapbuild
