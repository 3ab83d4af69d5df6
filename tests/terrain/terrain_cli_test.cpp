// SPDX-License-Identifier: MIT
// End to end: map build writes terrain.bt, map info reports it, plan models occlusion; bad
// terrain input fails cleanly (one stderr line naming the file, exit 1, no output).
#include <algorithm>
#include <cmath>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "test_cli.hpp"
#include "test_gdal.hpp"

namespace deroa::test {
namespace {

namespace fs = std::filesystem;

void writeValleyDem(const fs::path& path) {
  const int n = 100;
  std::vector<float> v(static_cast<std::size_t>(n * n));
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < n; ++c) {
      const double x = (c - 50) / 50.0;
      v[static_cast<std::size_t>(r * n + c)] =
          static_cast<float>(1000.0 + 600.0 * x * x + 60.0 * std::sin(c / 3.0));
    }
  }
  writeFloatTiff(path, n, n, {400000.0, 30.0, 0.0, 4700000.0, 0.0, -30.0}, epsgWkt(32631), {v});
}

fs::path region(const TempDir& dir, const std::string& terrain) {
  writeValleyDem(dir.path() / "dem.tif");
  const fs::path yaml = dir.path() / "region.yaml";
  writeFile(yaml,
            "region:\n  crs: EPSG:32631\n  extent: [400000, 4697000, 403000, 4700000]\n"
            "  cell_size_m: 100\nlayers:\n  dem: {path: dem.tif}\n"
            "weights: {road: 0, flatness: 1, shelter: 0, vegetation: 0}\n" +
                terrain);
  return yaml;
}

bool sameMissionJson(const fs::path& a, const fs::path& b) {
  return readFile(a / "mission.json") == readFile(b / "mission.json");
}

TEST(TerrainCli, MapBuildInfoAndPlanWithOcclusion) {
  const TempDir dir;
  const fs::path yaml = region(dir, "terrain: {resolution_m: 30}\n");
  const fs::path map = dir.path() / "v.map";
  RunResult r = deroa(dir, {"map", "build", yaml.string(), "--out", map.string()});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  EXPECT_TRUE(fs::exists(map / "terrain.bt"));
  r = deroa(dir, {"map", "info", map.string()});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  EXPECT_NE(r.out.find("terrain model         terrain.bt: OctoMap voxels of 30.0 m"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("nodes"), std::string::npos) << r.out;

  const fs::path mission = dir.path() / "mission.yaml";
  writeFile(mission,
            "seed: 2\nfleet: {count: 2, speed_kmh: 54, altitude_m: 60, endurance_h: 1,"
            " base_xy: [401500, 4698500]}\nsensor: {half_angle_deg: 80}\n"
            "mission: {duration_min: 10, separation_m: 150, comm_range_m: 3000, targets: 2}\n");
  r = deroa(dir, {"plan", "--map", map.string(), "--mission", mission.string(), "--out",
                  (dir.path() / "out").string()});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  EXPECT_NE(r.out.find("terrain occlusion: modelled (altitude AGL)"), std::string::npos) << r.out;
  std::ifstream in(dir.path() / "out" / "metrics.json");
  const auto metrics = nlohmann::json::parse(in);
  EXPECT_TRUE(metrics["terrain_occlusion"]["modelled"].get<bool>());
  EXPECT_GT(metrics["terrain_occlusion"]["hidden_footprint_cells_over_all_frames"].get<long>(), 0);
  EXPECT_NE(r.err.find("deroa: warning: the flight altitude (60 m AGL) "),
            std::string::npos)
      << r.err;  // 60 m < 100 m margin

  writeFile(mission,
            "seed: 2\nfleet: {count: 2, speed_kmh: 54, altitude_m: 60, endurance_h: 1,"
            " base_xy: [401500, 4698500]}\nsensor: {half_angle_deg: 80, occlusion: false}\n"
            "mission: {duration_min: 10, separation_m: 150, comm_range_m: 3000, targets: 2}\n");
  r = deroa(dir, {"plan", "--map", map.string(), "--mission", mission.string(), "--out",
                  (dir.path() / "out2").string()});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  EXPECT_NE(r.out.find("terrain occlusion: not modelled"), std::string::npos) << r.out;
}

TEST(TerrainCli, ShowVisibilityDrawsTheChosenUavAndStep) {
  const TempDir dir;
  const fs::path map = dir.path() / "v.map";
  ASSERT_EQ(deroa(dir, {"map", "build", region(dir, "terrain: {resolution_m: 30}\n").string(),
                        "--out", map.string()})
                .exit_code,
            0);
  const fs::path mission = dir.path() / "mission.yaml";
  writeFile(mission,
            "seed: 2\nfleet: {count: 2, speed_kmh: 54, altitude_m: 60, endurance_h: 1,"
            " base_xy: [401500, 4698500]}\nsensor: {half_angle_deg: 80}\n"
            "mission: {duration_min: 10, separation_m: 150, comm_range_m: 3000, targets: 2}\n");
  auto pathsPng = [&](const std::string& name, std::vector<std::string> extra) {
    std::vector<std::string> args{"plan",
                                  "--map",
                                  map.string(),
                                  "--mission",
                                  mission.string(),
                                  "--out",
                                  (dir.path() / name).string()};
    args.insert(args.end(), extra.begin(), extra.end());
    const RunResult r = deroa(dir, args);
    EXPECT_EQ(r.exit_code, 0) << describe(r);
    return readFile(dir.path() / name / "paths.png");
  };
  const std::string by_default = pathsPng("default", {});
  EXPECT_EQ(pathsPng("uav1", {"--show-visibility", "1"}), by_default)
      << "the default is UAV 1 where terrain hides most";
  const std::string early = pathsPng("early", {"--show-visibility", "2:3"});
  const std::string late = pathsPng("late", {"--show-visibility", "2:8"});
  EXPECT_NE(early, late) << "another step draws another footprint";
  EXPECT_NE(early, by_default);
  EXPECT_TRUE(sameMissionJson(dir.path() / "early", dir.path() / "default"))
      << "the picture option does not change the plan";

  const fs::path out = dir.path() / "bad";
  for (const auto& [value, words] : std::vector<std::pair<std::string, std::vector<std::string>>>{
           {"3", {"--show-visibility", "UAV 3 does not exist", "1 to 2"}},
           {"2:100000", {"--show-visibility", "UAV 2 has track steps 0 to"}}}) {
    expectCleanFailure(deroa(dir, {"plan", "--map", map.string(), "--mission", mission.string(),
                                   "--out", out.string(), "--show-visibility", value}),
                       words, out);
  }
  for (const std::string value : {"0", "x", "1:", "1:-2"}) {
    const RunResult r = deroa(dir, {"plan", "--map", map.string(), "--mission", mission.string(),
                                    "--out", out.string(), "--show-visibility", value});
    EXPECT_EQ(r.exit_code, 2) << value << ": " << describe(r);
    EXPECT_FALSE(fs::exists(out)) << value;
  }
  // Without terrain occlusion there is nothing to show: refused before planning.
  writeFile(mission,
            "seed: 2\nfleet: {count: 2, speed_kmh: 54, altitude_m: 60, endurance_h: 1,"
            " base_xy: [401500, 4698500]}\nsensor: {half_angle_deg: 80, occlusion: false}\n"
            "mission: {duration_min: 10, separation_m: 150, comm_range_m: 3000, targets: 2}\n");
  expectCleanFailure(deroa(dir, {"plan", "--map", map.string(), "--mission", mission.string(),
                                 "--out", out.string(), "--show-visibility", "1"}),
                     {"--show-visibility", "terrain occlusion"}, out);
}

// deroa experiment models occlusion like deroa plan: a run of the experiment and the plan of
// the same mission and seed measure the same coverage.
TEST(TerrainCli, ExperimentRunsMatchPlanWithOcclusion) {
  const TempDir dir;
  const fs::path map = dir.path() / "v.map";
  ASSERT_EQ(deroa(dir, {"map", "build", region(dir, "terrain: {resolution_m: 30}\n").string(),
                        "--out", map.string()})
                .exit_code,
            0);
  writeFile(dir.path() / "mission.yaml",
            "seed: 2\nfleet: {count: 2, speed_kmh: 54, altitude_m: 60, endurance_h: 1,"
            " base_xy: [401500, 4698500]}\nsensor: {half_angle_deg: 80}\n"
            "mission: {duration_min: 10, separation_m: 150, comm_range_m: 3000, targets: 2}\n");
  writeFile(dir.path() / "experiment.yaml",
            "mission: mission.yaml\nbase_seed: 2\nplanners: [deroa]\nfleet_size: 2\n"
            "robustness:\n  times_min: [10]\n  runs: 1\n");
  RunResult r = deroa(dir, {"experiment", "robustness", "--map", map.string(), "--config",
                            (dir.path() / "experiment.yaml").string(), "--out",
                            (dir.path() / "exp").string(), "--jobs", "1"});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  EXPECT_NE(r.out.find("terrain occlusion modelled"), std::string::npos) << r.out;
  // --simulate: the experiments fly the simulated ground truth.
  r = deroa(dir, {"plan", "--simulate", "--planner", "deroa", "--map", map.string(), "--mission",
                  (dir.path() / "mission.yaml").string(), "--out", (dir.path() / "plan").string()});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  std::ifstream in(dir.path() / "plan" / "metrics.json");
  const auto metrics = nlohmann::json::parse(in);
  ASSERT_TRUE(metrics["terrain_occlusion"]["modelled"].get<bool>());
  const auto rows = splitLines(readFile(dir.path() / "exp" / "runs.csv"));
  ASSERT_EQ(rows.size(), 2u) << "header + one run";
  const auto header = splitFields(rows[0]);
  const auto row = splitFields(rows[1]);
  const auto column = std::find(header.begin(), header.end(), "coverage") - header.begin();
  ASSERT_LT(static_cast<std::size_t>(column), row.size());
  const double experiment_coverage = std::stod(row[static_cast<std::size_t>(column)]);
  EXPECT_NEAR(experiment_coverage, metrics["coverage_eq8"]["fleet"].get<double>(), 1e-12);
  // Occlusion matters here: the same plan without it covers more, so the equality above
  // could not hold if the experiment ignored terrain.bt.
  writeFile(dir.path() / "flat.yaml",
            "seed: 2\nfleet: {count: 2, speed_kmh: 54, altitude_m: 60, endurance_h: 1,"
            " base_xy: [401500, 4698500]}\nsensor: {half_angle_deg: 80, occlusion: false}\n"
            "mission: {duration_min: 10, separation_m: 150, comm_range_m: 3000, targets: 2}\n");
  r = deroa(dir, {"plan", "--simulate", "--planner", "deroa", "--map", map.string(), "--mission",
                  (dir.path() / "flat.yaml").string(), "--out", (dir.path() / "flat").string()});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  std::ifstream flat_in(dir.path() / "flat" / "metrics.json");
  const auto flat = nlohmann::json::parse(flat_in);
  EXPECT_GT(std::abs(flat["coverage_eq8"]["fleet"].get<double>() - experiment_coverage), 1e-6);
}

TEST(TerrainCli, BadTerrainInputFailsCleanly) {
  const TempDir dir;
  const fs::path map = dir.path() / "v.map";
  expectCleanFailure(
      deroa(dir, {"map", "build", region(dir, "terrain: {resolution_m: -5}\n").string(), "--out",
                  map.string()}),
      {"region.yaml", "terrain.resolution_m"}, map);
  expectCleanFailure(
      deroa(dir, {"map", "build",
                  region(dir, "terrain: {resolution_m: 0.2, max_memory_mb: 100}\n").string(),
                  "--out", map.string()}),
      {"region.yaml", "MiB", "max_memory_mb"}, map);
  writeFile(
      dir.path() / "b.geojson",
      R"({"type": "FeatureCollection", "crs": {"type": "name", "properties": {"name": "EPSG:32631"}},
  "features": [{"type": "Feature", "properties": {"height": -3},
    "geometry": {"type": "Polygon", "coordinates": [[[401000, 4698000], [401300, 4698000], [401300, 4698300], [401000, 4698000]]]}}]})");
  expectCleanFailure(
      deroa(dir, {"map", "build", region(dir, "terrain: {buildings: {path: b.geojson}}\n").string(),
                  "--out", map.string()}),
      {"b.geojson", "height"}, map);
  // A bundle whose terrain.bt was damaged: plan refuses it, naming the file.
  const fs::path good = dir.path() / "good.map";
  ASSERT_EQ(
      deroa(dir, {"map", "build", region(dir, "").string(), "--out", good.string()}).exit_code, 0);
  {
    std::ofstream f(good / "terrain.bt", std::ios::binary | std::ios::trunc);
    f << "junk";
  }
  const fs::path mission = dir.path() / "m.yaml";
  writeFile(mission,
            "fleet: {count: 1, speed_kmh: 54, altitude_m: 100, endurance_h: 1}\n"
            "mission: {duration_min: 5, separation_m: 150, comm_range_m: 3000}\n");
  const fs::path out = dir.path() / "out";
  expectCleanFailure(deroa(dir, {"plan", "--map", good.string(), "--mission", mission.string(),
                                 "--out", out.string()}),
                     {"terrain.bt"}, out);
}

}  // namespace
}  // namespace deroa::test
