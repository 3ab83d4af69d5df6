// SPDX-License-Identifier: MIT
// The experiment runner: shards, jobs, CSV round trip, tables; and `deroa experiment` end to end.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "deroa/geometry/error.hpp"
#include "deroa/planner/experiment.hpp"
#include "deroa/planner/statistics.hpp"

#include "../planner/planner_test_support.hpp"

namespace deroa::planner {
namespace {

namespace fs = std::filesystem;

ExperimentConfig smallExperiment() {
  ExperimentConfig c;
  c.kind = ExperimentKind::Robustness;
  c.mission = test::smallConfig(3, 1);
  c.mission_path = "mission.yaml";
  c.base_seed = 40;
  c.planners = {PlannerKind::Deroa, PlannerKind::Pso, PlannerKind::Greedy, PlannerKind::Lawnmower};
  c.fleet_sizes = {3};
  c.times_min = {20, 30};
  c.runs = 3;
  return c;
}

/// Everything but the wall time, which is the one column allowed to vary.
std::string withoutWall(std::vector<RunRecord> r) {
  for (auto& x : r) {
    x.wall_s = 0.0;
  }
  return recordsToCsv(r);
}

TEST(ExperimentRunner, RunListIsSeededByRunIndexAndShardsPartitionIt) {
  const ExperimentConfig c = smallExperiment();
  const auto runs = experimentRuns(c);
  ASSERT_EQ(runs.size(), 4U * 2U * 3U);
  for (const auto& r : runs) {
    EXPECT_EQ(r.seed, c.base_seed + static_cast<std::uint64_t>(r.run));
  }
  std::vector<int> seen(runs.size(), 0);
  for (int i = 0; i < 5; ++i) {
    for (const auto& r : shardRuns(runs, i, 5)) {
      ++seen[static_cast<std::size_t>(r.index)];
    }
  }
  for (const int s : seen) {
    EXPECT_EQ(s, 1);
  }
}

TEST(ExperimentRunner, MergedShardsEqualTheUnshardedRunWhateverTheJobs) {
  const PlanningMap map = test::randomMap(30, 30, 6, 4, 2);
  const ExperimentConfig c = smallExperiment();
  const auto runs = experimentRuns(c);
  const auto whole = runExperiment(map, c, runs, 1);
  const auto parallel = runExperiment(map, c, runs, 3);
  EXPECT_EQ(withoutWall(whole), withoutWall(parallel));
  std::vector<std::vector<RunRecord>> parts;
  for (int i = 0; i < 3; ++i) {
    // Through the CSV text, as `deroa experiment merge` does.
    parts.push_back(recordsFromCsv(recordsToCsv(runExperiment(map, c, shardRuns(runs, i, 3), 2)),
                                   "shard.csv"));
  }
  const auto merged = mergeRecords(parts, "merge");
  EXPECT_EQ(withoutWall(whole), withoutWall(merged));
  auto strip = [](std::vector<RunRecord> r) {
    for (auto& x : r) {
      x.wall_s = 0.0;
    }
    return r;
  };
  EXPECT_EQ(experimentMarkdown(c, strip(whole)), experimentMarkdown(c, strip(merged)));
  EXPECT_THROW(mergeRecords({whole, whole}, "merge"), InputError);
}

TEST(ExperimentRunner, CsvRoundTripsExactlyAndTableAgreesWithIt) {
  const PlanningMap map = test::randomMap(25, 25, 3, 3, 0);
  ExperimentConfig c = smallExperiment();
  c.planners = {PlannerKind::Deroa, PlannerKind::Greedy};
  c.times_min = {20};
  const auto records = runExperiment(map, c, experimentRuns(c), 2);
  const std::string csv = recordsToCsv(records);
  EXPECT_EQ(recordsToCsv(recordsFromCsv(csv, "x.csv")), csv);
  // The table's DEROA coverage cell is the mean ± sample variance of the CSV's rows.
  std::vector<double> cov;
  for (const auto& r : recordsFromCsv(csv, "x.csv")) {
    if (r.spec.planner == PlannerKind::Deroa) {
      cov.push_back(r.coverage);
    }
  }
  char cell[64];
  std::snprintf(cell, sizeof(cell), "%.3f ± (%.2e)", mean(cov), sampleVariance(cov));
  EXPECT_NE(experimentMarkdown(c, records).find(cell), std::string::npos) << cell;
  EXPECT_THROW(recordsFromCsv("bad header\n", "x.csv"), InputError);
}

std::string readFile(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

int sh(const std::string& cmd) {
  return std::system((cmd + " > /dev/null 2>&1").c_str());
}

TEST(ExperimentCli, SmallRobustnessExperimentEndToEndAndShardsMerge) {
  const fs::path dir = fs::temp_directory_path() / "deroa-experiment-cli-test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string deroa = DEROA_BINARY;
  const std::string samples = DEROA_SAMPLES;
  const std::string map = (dir / "s.map").string();
  ASSERT_EQ(sh(deroa + " map build " + samples + "/synth-zhengzhou/region.yaml --out " + map), 0);
  const std::string cfg = samples + "/synth-zhengzhou/experiment.yaml";
  const std::string common = " --map " + map + " --config " + cfg + " --runs 3 --times 20,30";
  ASSERT_EQ(sh(deroa + " experiment robustness" + common + " --jobs 2 --out " +
               (dir / "whole").string()),
            0);
  for (const char* f : {"table.md", "runs.csv", "experiment.yaml", "mission.yaml",
                        "coverage-10uav.png", "wall_time-10uav.png"}) {
    EXPECT_TRUE(fs::exists(dir / "whole" / f)) << f;
  }
  const std::string table = readFile(dir / "whole" / "table.md");
  EXPECT_NE(table.find("Table 1"), std::string::npos);
  EXPECT_NE(table.find("p DEROA vs PSO"), std::string::npos);
  for (int i = 0; i < 2; ++i) {
    ASSERT_EQ(sh(deroa + " experiment robustness" + common + " --jobs 1 --shard " +
                 std::to_string(i) + "/2 --out " + (dir / ("shard" + std::to_string(i))).string()),
              0);
  }
  ASSERT_EQ(sh(deroa + " experiment merge " + (dir / "shard0").string() + " " +
               (dir / "shard1").string() + " --out " + (dir / "merged").string()),
            0);
  auto records = [&](const fs::path& p) {
    auto r = recordsFromCsv(readFile(p / "runs.csv"), p.string());
    for (auto& x : r) {
      x.wall_s = 0.0;
    }
    return recordsToCsv(r);
  };
  EXPECT_EQ(records(dir / "whole"), records(dir / "merged"));
  EXPECT_NE(sh(deroa + " experiment robustness" + common + " --shard 2/2 --out " +
               (dir / "bad").string()),
            0);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace deroa::planner
