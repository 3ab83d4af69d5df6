// SPDX-License-Identifier: MIT
// End to end: the built `deroa` binary on the sample region.
#include <cmath>

#include <gtest/gtest.h>

#include "test_cli.hpp"
#include "test_gdal.hpp"
#include "test_support.hpp"

namespace deroa::test {
namespace {

namespace fs = std::filesystem;
const fs::path kSampleConfig = fs::path(DEROA_SAMPLES) / "andorra" / "region.yaml";

// Builds the sample into dir/name and checks the exit code.
fs::path buildSample(const TempDir& dir, const std::string& name) {
  const fs::path out = dir / name;
  const RunResult r = deroa(dir, {"map", "build", kSampleConfig.string(), "--out", out.string()});
  EXPECT_EQ(r.exit_code, 0) << describe(r);
  return out;
}

TEST(MapBuildCli, SampleRegionProducesABundleThatGdalOpens) {
  TempDir dir;
  const fs::path out = buildSample(dir, "x.map");
  for (const char* f : {"layers.tif", "obstacles.geojson", "manifest.json", "preview.png"}) {
    EXPECT_TRUE(fs::is_regular_file(out / f)) << f;
  }
  EXPECT_TRUE(tmpSiblings(out).empty());
  EXPECT_EQ(readFile(out / "preview.png").substr(0, 4), "\x89PNG");

  const auto info = readTiff(out / "layers.tif");
  ASSERT_TRUE(info.has_value()) << "GDAL cannot open layers.tif";
  EXPECT_EQ(info->bands, 7);  // the region has a DEM: "elevation" follows the six
  EXPECT_EQ(info->descriptions,
            (std::vector<std::string>{"prior", "road_buffer", "flatness", "shelter", "vegetation",
                                      "obstacle", "elevation"}));
  EXPECT_TRUE(fs::exists(out / "terrain.bt"));
  // region.yaml: extent [371000, 4698000, 389000, 4716000], 100 m cells.
  ASSERT_TRUE(info->has_gt);
  EXPECT_EQ(info->gt[0], 371000.0);
  EXPECT_EQ(info->gt[1], 100.0);
  EXPECT_EQ(info->gt[2], 0.0);
  EXPECT_EQ(info->gt[3], 4716000.0);
  EXPECT_EQ(info->gt[4], 0.0);
  EXPECT_EQ(info->gt[5], -100.0);
  EXPECT_EQ(info->cols, 180);
  EXPECT_EQ(info->rows, 180);
  EXPECT_FALSE(info->wkt.empty());
  EXPECT_TRUE(sameCrs(info->wkt, epsgWkt(32631))) << info->wkt;
  // prior in [0,1] and 0 on obstacles.
  const auto& prior = info->data[0];
  const auto& obstacle = info->data[5];
  int blocked = 0;
  for (std::size_t i = 0; i < prior.size(); ++i) {
    ASSERT_TRUE(prior[i] >= 0.0f && prior[i] <= 1.0f) << prior[i];
    if (obstacle[i] == 1.0f) {
      ++blocked;
      ASSERT_EQ(prior[i], 0.0f);
    }
  }
  EXPECT_GT(blocked, 0);
}

TEST(MapInfoCli, PrintsTheHighPriorShareAndTheCrsName) {
  TempDir dir;
  const fs::path out = buildSample(dir, "x.map");
  const RunResult r = deroa(dir, {"map", "info", out.string()});
  EXPECT_EQ(r.exit_code, 0) << describe(r);
  EXPECT_NE(r.out.find("p > 0.6"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("WGS 84 / UTM zone 31N"), std::string::npos) << r.out;
  EXPECT_TRUE(r.err.empty()) << r.err;
}

TEST(MapImportCli, PriorBandWithNoFlyPolygonsMakesABundleMapInfoReads) {
  TempDir dir;
  const fs::path built = buildSample(dir, "x.map");
  const auto info = readTiff(built / "layers.tif");
  ASSERT_TRUE(info.has_value());
  const fs::path prior = dir / "prior.tif";
  writeFloatTiff(prior, info->rows, info->cols, info->gt, info->wkt, {info->data[0]});

  const fs::path out = dir / "imported.map";
  const fs::path no_fly = fs::path(DEROA_SAMPLES) / "andorra" / "no_fly.geojson";
  const RunResult r = deroa(dir, {"map", "import", prior.string(), "--obstacles", no_fly.string(),
                                  "--out", out.string()});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  const RunResult i = deroa(dir, {"map", "info", out.string()});
  EXPECT_EQ(i.exit_code, 0) << describe(i);
  EXPECT_NE(i.out.find("WGS 84 / UTM zone 31N"), std::string::npos) << i.out;

  const auto imported = readTiff(out / "layers.tif");
  ASSERT_TRUE(imported.has_value());
  ASSERT_GE(imported->bands, 2);
  EXPECT_EQ(imported->descriptions[0], "prior");
  EXPECT_EQ(imported->gt, info->gt);
  int blocked = 0;
  const auto& obstacle = imported->data[imported->bands - 1];
  EXPECT_EQ(imported->descriptions[imported->bands - 1], "obstacle");
  for (std::size_t k = 0; k < obstacle.size(); ++k) {
    if (obstacle[k] == 1.0f) {
      ++blocked;
      EXPECT_EQ(imported->data[0][k], 0.0f);
    } else {
      EXPECT_EQ(imported->data[0][k], info->data[0][k]);
    }
  }
  EXPECT_GT(blocked, 0) << "the no-fly polygons marked no cell";
}

TEST(MapSynthCli, PaperSizedRegionBuildsA121By118GridOf1000mCells) {
  TempDir dir;
  const RunResult s = deroa(dir, {"map", "synth", "--out", (dir / "s").string()});
  ASSERT_EQ(s.exit_code, 0) << describe(s);
  ASSERT_TRUE(fs::exists(dir / "s" / "region.yaml"));
  const fs::path out = dir / "s.map";
  const RunResult b =
      deroa(dir, {"map", "build", (dir / "s" / "region.yaml").string(), "--out", out.string()});
  ASSERT_EQ(b.exit_code, 0) << describe(b);
  const auto info = readTiff(out / "layers.tif");
  ASSERT_TRUE(info.has_value());
  EXPECT_EQ(info->rows, 121);
  EXPECT_EQ(info->cols, 118);
  EXPECT_EQ(info->gt[1], 1000.0);
  EXPECT_EQ(info->gt[5], -1000.0);
  EXPECT_EQ(info->bands, 7);  // six factor bands + elevation (the synthetic region has a DEM)
  EXPECT_TRUE(sameCrs(info->wkt, epsgWkt(32649))) << info->wkt;
}

TEST(MapBuildCli, SameInputTwiceGivesIdenticalLayers) {
  TempDir dir;
  const fs::path a = buildSample(dir, "a.map");
  const fs::path b = buildSample(dir, "b.map");
  const std::string ta = readFile(a / "layers.tif");
  ASSERT_FALSE(ta.empty());
  EXPECT_TRUE(ta == readFile(b / "layers.tif")) << "layers.tif differs between two runs";
  EXPECT_TRUE(readFile(a / "obstacles.geojson") == readFile(b / "obstacles.geojson"));
}

TEST(MapBuildCli, RebuildingReplacesTheOldBundle) {
  TempDir dir;
  const fs::path out = buildSample(dir, "x.map");
  writeFile(out / "stale.txt", "old");
  buildSample(dir, "x.map");
  EXPECT_FALSE(fs::exists(out / "stale.txt"));
  EXPECT_TRUE(fs::exists(out / "layers.tif"));
  EXPECT_TRUE(tmpSiblings(out).empty());
}

TEST(UsageCli, HelpAndVersionExitZero) {
  TempDir dir;
  const RunResult h = deroa(dir, {"--help"});
  EXPECT_EQ(h.exit_code, 0) << describe(h);
  EXPECT_NE(h.out.find("map"), std::string::npos);
  const RunResult mh = deroa(dir, {"map", "build", "--help"});
  EXPECT_EQ(mh.exit_code, 0) << describe(mh);
}

TEST(UsageCli, UnknownSubcommandOrOptionExitsTwo) {
  TempDir dir;
  for (const auto& args : std::vector<std::vector<std::string>>{
           {"map", "frobnicate"},
           {"map", "build", kSampleConfig.string(), "--out", (dir / "o.map").string(), "--bogus"},
           {"map", "build", kSampleConfig.string()},  // --out missing
           {"mapp"},
           {}}) {
    const RunResult r = deroa(dir, args);
    EXPECT_EQ(r.exit_code, 2) << describe(r);
  }
  EXPECT_FALSE(fs::exists(dir / "o.map"));
}

}  // namespace
}  // namespace deroa::test
