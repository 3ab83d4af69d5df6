// SPDX-License-Identifier: MIT
// The experiment runner: shards, jobs, CSV round trip, tables; and `deroa experiment` end to end.
#include "deroa/planner/experiment.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include "deroa/geometry/error.hpp"
#include "deroa/planner/experiment_report.hpp"
#include "deroa/planner/planner_registry.hpp"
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
  c.planners = {"deroa", "pso", "greedy", "lawnmower"};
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
    parts.push_back(
        recordsFromCsv(recordsToCsv(runExperiment(map, c, shardRuns(runs, i, 3), 2)), "shard.csv"));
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

TEST(ExperimentRunner, EveryPlannerOfTheRegistryRunsInAnExperiment) {
  const PlanningMap map = test::randomMap(25, 25, 3, 3, 1);
  ExperimentConfig c = smallExperiment();
  c.planners = plannerNames();
  c.times_min = {20};
  c.runs = 1;
  const auto records = runExperiment(map, c, experimentRuns(c), 2);
  ASSERT_EQ(records.size(), plannerRegistry().size());
  const std::string md = experimentMarkdown(c, records);
  for (const PlannerEntry& e : plannerRegistry()) {
    const auto r = std::find_if(records.begin(), records.end(),
                                [&](const RunRecord& x) { return x.spec.planner == e.name; });
    ASSERT_NE(r, records.end()) << e.name;
    EXPECT_GT(r->coverage, 0.0) << e.name;
    EXPECT_NE(md.find(e.title + " (ours)"), std::string::npos) << e.title;
  }
}

TEST(ExperimentRunner, CsvRoundTripsExactlyAndTableAgreesWithIt) {
  const PlanningMap map = test::randomMap(25, 25, 3, 3, 0);
  ExperimentConfig c = smallExperiment();
  c.planners = {"deroa", "greedy"};
  c.times_min = {20};
  const auto records = runExperiment(map, c, experimentRuns(c), 2);
  const std::string csv = recordsToCsv(records);
  EXPECT_EQ(recordsToCsv(recordsFromCsv(csv, "x.csv")), csv);
  // The table's DEROA coverage cell is the mean ± sample variance of the CSV's rows.
  std::vector<double> cov;
  for (const auto& r : recordsFromCsv(csv, "x.csv")) {
    if (r.spec.planner == "deroa") {
      cov.push_back(r.coverage);
    }
  }
  char cell[64];
  std::snprintf(cell, sizeof(cell), "%.3f ± (%.2e)", mean(cov), sampleVariance(cov));
  EXPECT_NE(experimentMarkdown(c, records).find(cell), std::string::npos) << cell;
  EXPECT_THROW(recordsFromCsv("bad header\n", "x.csv"), InputError);
}

TEST(ExperimentRunner, TiesAreListedWhereDeroaDoesNotComeOutAhead) {
  const PlanningMap map = test::randomMap(25, 25, 3, 3, 0);
  ExperimentConfig c = smallExperiment();
  c.planners = {"deroa"};
  c.times_min = {20};
  auto records = runExperiment(map, c, experimentRuns(c), 2);
  // GS runs identical to DEROA's: every cell of every table is a tie.
  const std::size_t n = records.size();
  for (std::size_t i = 0; i < n; ++i) {
    RunRecord r = records[i];
    r.spec.planner = "greedy";
    records.push_back(r);
  }
  c.planners = {"deroa", "greedy"};
  const std::string md = experimentMarkdown(c, records);
  const std::string section = md.substr(md.find("## Where DEROA does not come out ahead"));
  EXPECT_EQ(section.find("Nowhere in these tables."), std::string::npos) << section;
  std::vector<double> cov;
  for (std::size_t i = 0; i < n; ++i) cov.push_back(records[i].coverage);
  char tie[64];
  std::snprintf(tie, sizeof(tie), "DEROA %.4g = GS %.4g (tie)", mean(cov), mean(cov));
  EXPECT_NE(section.find(tie), std::string::npos) << tie << " not in:\n" << section;
}

/// The cells of the first row of `table_heading`'s table that starts with `row_start`.
std::vector<std::string> tableRow(const std::string& md, const std::string& table_heading,
                                  const std::string& row_start) {
  const auto at = md.find("### " + table_heading);
  const auto row = md.find("\n" + row_start, at);
  if (at == std::string::npos || row == std::string::npos) return {};
  std::vector<std::string> cells;
  std::stringstream line(md.substr(row + 1, md.find('\n', row + 1) - row - 1));
  std::string cell;
  std::getline(line, cell, '|');  // before the first bar
  while (std::getline(line, cell, '|')) {
    cells.push_back(cell.substr(cell.find_first_not_of(' '),
                                cell.find_last_not_of(' ') - cell.find_first_not_of(' ') + 1));
  }
  return cells;
}

TEST(ExperimentRunner, EveryRunStaysWithinItsLimitsAndTheTableShowsTheirMaximum) {
  const PlanningMap map = test::randomMap(25, 25, 3, 3, 0);
  ExperimentConfig c = smallExperiment();
  c.times_min = {20};
  const auto records =
      recordsFromCsv(recordsToCsv(runExperiment(map, c, experimentRuns(c), 2)), "x.csv");
  double cov_limit = 0.0;
  double disc_limit = 0.0;
  for (const auto& r : records) {
    EXPECT_GT(r.coverage_swath_bound, 0.0);
    EXPECT_LE(r.coverage, r.coverage_swath_bound + 1e-12) << r.spec.planner;
    EXPECT_LE(r.discovery_probability, r.discovery_best_cells_bound + 1e-12) << r.spec.planner;
    cov_limit = std::max(cov_limit, r.coverage_swath_bound);
    disc_limit = std::max(disc_limit, r.discovery_best_cells_bound);
  }
  char expected[32];
  // Robustness: Table 1 has the swath limit right after the planners' columns.
  const auto row = tableRow(experimentMarkdown(c, records), "Table 1", "| 3 | 20 |");
  ASSERT_GT(row.size(), 2 + c.planners.size());
  std::snprintf(expected, sizeof(expected), "%.3f", cov_limit);
  EXPECT_EQ(row[2 + c.planners.size()], expected);
  // Quality: Table 2 has the best-cells limit there.
  c.kind = ExperimentKind::Quality;
  const auto row2 = tableRow(experimentMarkdown(c, records), "Table 2", "| 3 | 20 |");
  ASSERT_GT(row2.size(), 2 + c.planners.size());
  std::snprintf(expected, sizeof(expected), "%.3f", disc_limit);
  EXPECT_EQ(row2[2 + c.planners.size()], expected);
}

ExperimentConfig smallScaling() {
  ExperimentConfig c = smallExperiment();
  c.kind = ExperimentKind::Scaling;
  c.planners = {"deroa", "lawnmower"};
  c.fleet_sizes = {2, 3};
  c.times_min = {20};
  c.bases = {1, 4};
  c.runs = 2;
  return c;
}

TEST(ExperimentScaling, RunsSweepTheBasesAndTheirMissionsSpreadThem) {
  const ExperimentConfig c = smallScaling();
  const auto runs = experimentRuns(c);
  ASSERT_EQ(runs.size(), 2U * 1U * 2U * 2U * 2U);
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const RunSpec& r = runs[i];
    EXPECT_EQ(r.index, static_cast<int>(i));
    // Fleet size, time, bases, run, planner (innermost): bases change every runs x planners.
    EXPECT_EQ(r.bases, c.bases[(i / 4) % 2]) << i;
    EXPECT_EQ(r.uav_count, c.fleet_sizes[i / 8]) << i;
    const MissionConfig m = runMission(c, r);
    EXPECT_EQ(m.uav_count, r.uav_count);
    EXPECT_EQ(m.spread_bases, r.bases > 1 ? r.bases : c.mission.spread_bases);
    if (r.bases > 1) {
      EXPECT_TRUE(m.starts.empty());
      EXPECT_TRUE(m.bases.empty());
    }
  }
  // Bases are a dimension of the scaling experiment alone.
  ExperimentConfig rob = smallExperiment();
  rob.bases = {1, 4};
  EXPECT_THROW(validateExperimentConfig(rob, "--bases"), InputError);
  ExperimentConfig bad = c;
  bad.bases = {4, 4};
  EXPECT_THROW(validateExperimentConfig(bad, "--bases"), InputError);
  bad.bases = {0};
  EXPECT_THROW(validateExperimentConfig(bad, "--bases"), InputError);
  bad.bases.clear();
  EXPECT_THROW(validateExperimentConfig(bad, "--bases"), InputError);
  EXPECT_NO_THROW(validateExperimentConfig(c, "--bases"));
}

TEST(ExperimentScaling, TheCsvKeepsTheBasesAndReadsFilesWithoutTheColumn) {
  const PlanningMap map = test::randomMap(30, 30, 6, 4, 2);
  const ExperimentConfig c = smallScaling();
  const auto records = runExperiment(map, c, experimentRuns(c), 2);
  const std::string csv = recordsToCsv(records);
  const auto back = recordsFromCsv(csv, "x.csv");
  ASSERT_EQ(back.size(), records.size());
  for (std::size_t i = 0; i < back.size(); ++i) {
    EXPECT_EQ(back[i].spec.bases, records[i].spec.bases);
  }
  EXPECT_EQ(recordsToCsv(back), csv);
  // A runs.csv of an older deroa: the same columns without the trailing bases.
  std::istringstream in(csv);
  std::string line;
  std::string old;
  while (std::getline(in, line)) {
    old += line.substr(0, line.rfind(',')) + "\n";
  }
  for (const RunRecord& r : recordsFromCsv(old, "old.csv")) {
    EXPECT_EQ(r.spec.bases, 1);
  }
  std::string zero = csv;
  zero.replace(zero.rfind(',') + 1, std::string::npos, "0\n");
  EXPECT_THROW(recordsFromCsv(zero, "zero.csv"), InputError);
  // The tables have a bases column, one row per (bases, fleet, time).
  const std::string md = experimentMarkdown(c, records);
  EXPECT_NE(md.find("| Bases | UAVs | Time [min] |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 4 | 3 | 20 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 1 | 2 | 20 |"), std::string::npos) << md;
  // Different bases give different missions: not every run the same as its one-base twin.
  int differ = 0;
  for (std::size_t i = 0; i + 4 < records.size(); ++i) {
    if (records[i].spec.bases == 1 && records[i + 4].spec.bases == 4 &&
        records[i].coverage != records[i + 4].coverage) {
      ++differ;
    }
  }
  EXPECT_GT(differ, 0);
}

TEST(ExperimentScaling, AFleetTheMapCannotFlyIsRefusedBeforeAnyRunNamingItsEntry) {
  const PlanningMap map = test::randomMap(30, 30, 6, 4, 2);
  ExperimentConfig c = smallScaling();
  c.fleet_sizes = {2, 100000};
  c.positions["scaling.fleet_sizes[1]"] = "e.yaml:4:20";
  try {
    checkExperimentMissions(c, map, 1);
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind("e.yaml:4:20: ", 0), 0U) << msg;
    EXPECT_NE(msg.find("fleet size 100000"), std::string::npos) << msg;
    EXPECT_NE(msg.find("scaling.fleet_sizes[1]"), std::string::npos) << msg;
  }
  c.fleet_sizes = {2, 3};
  EXPECT_NO_THROW(checkExperimentMissions(c, map, 1));
}

// ---------------------------------------------------------------------------------------------
// experiment.yaml: every bad file ends with one InputError naming the file, the position and
// the key (strict like mission.yaml).

class ExperimentYaml : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("deroa-experiment-yaml-" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    std::ofstream(dir_ / "mission.yaml")
        << "seed: 1\nfleet: {count: 4, endurance_h: 2}\nmission: {duration_min: 60}\n";
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path write(const std::string& text) const {
    const fs::path p = dir_ / "experiment.yaml";
    std::ofstream(p) << text;
    return p;
  }

  /// Expects loadExperimentConfig(`text`, kind) to throw one InputError whose message starts
  /// with the file's path followed by `where` (":line:col: " or ": ") and contains every needle.
  void expectBad(const std::string& text, ExperimentKind kind, const std::string& where,
                 const std::vector<std::string>& needles) const {
    const fs::path p = write(text);
    try {
      (void)loadExperimentConfig(p, kind);
      ADD_FAILURE() << "no InputError for:\n" << text;
    } catch (const InputError& e) {
      const std::string msg = e.what();
      EXPECT_EQ(msg.rfind(p.string() + where, 0), 0U)
          << "message '" << msg << "' does not start with '" << p.string() + where << "'";
      for (const auto& n : needles) {
        EXPECT_NE(msg.find(n), std::string::npos) << "message '" << msg << "' lacks '" << n << "'";
      }
      EXPECT_EQ(msg.find('\n'), std::string::npos) << "one line: " << msg;
    }
  }

  fs::path dir_;
};

constexpr ExperimentKind kRob = ExperimentKind::Robustness;
constexpr ExperimentKind kFeas = ExperimentKind::Feasibility;

TEST_F(ExperimentYaml, SampleFileLoadsWithItsValuesForEveryKind) {
  const fs::path sample = fs::path(DEROA_SAMPLES) / "synth-zhengzhou" / "experiment.yaml";
  const ExperimentConfig f = loadExperimentConfig(sample, kFeas);
  EXPECT_EQ(f.fleet_sizes, (std::vector<int>{2, 5, 10}));
  EXPECT_EQ(f.times_min, (std::vector<double>{50}));
  EXPECT_EQ(f.runs, 10);
  ASSERT_TRUE(f.fault_rate_per_hour.has_value());
  EXPECT_DOUBLE_EQ(*f.fault_rate_per_hour, 0.2);
  const ExperimentConfig r = loadExperimentConfig(sample, kRob);
  EXPECT_EQ(r.base_seed, 5000U);
  EXPECT_EQ(r.fleet_sizes, (std::vector<int>{10}));
  EXPECT_EQ(r.times_min.size(), 6U);
  EXPECT_EQ(r.runs, 25);
  EXPECT_FALSE(r.fault_rate_per_hour.has_value());
  EXPECT_EQ(r.planners.size(), 5U);
  EXPECT_EQ(r.mission.fault_mode, FaultMode::Scheduled);
  EXPECT_EQ(loadExperimentConfig(sample, ExperimentKind::Runtime).times_min.back(), 290.0);
  EXPECT_EQ(loadExperimentConfig(sample, ExperimentKind::Quality).times_min.front(), 50.0);
}

TEST_F(ExperimentYaml, TheResolvedFileNamesItsKindAndReadsBackTheSame) {
  const fs::path sample = fs::path(DEROA_SAMPLES) / "synth-zhengzhou" / "experiment.yaml";
  for (const ExperimentKind kind :
       {kFeas, kRob, ExperimentKind::Quality, ExperimentKind::Runtime}) {
    ExperimentConfig c = loadExperimentConfig(sample, kind);
    c.runs = 3;
    const std::string yaml = resolvedExperimentYaml(c);
    fs::copy_file(c.mission_path, dir_ / "mission.yaml", fs::copy_options::overwrite_existing);
    const ExperimentConfig back = loadExperimentConfig(write(yaml), std::nullopt);
    EXPECT_EQ(back.kind, kind);
    EXPECT_EQ(back.runs, 3);
    EXPECT_EQ(back.times_min, c.times_min);
    EXPECT_EQ(back.fleet_sizes, c.fleet_sizes);
    EXPECT_EQ(back.planners, c.planners);
    EXPECT_EQ(back.base_seed, c.base_seed);
    EXPECT_EQ(back.fault_rate_per_hour, c.fault_rate_per_hour);
    EXPECT_EQ(resolvedExperimentYaml(back), yaml);
  }
  expectBad("kind: quality\nmission: mission.yaml\nrobustness: {times_min: [30]}\n", kRob,
            ":1:7:", {"key 'kind' is 'quality', but the command runs robustness"});
  expectBad("kind: fast\nmission: mission.yaml\n", kRob, ":1:7:", {"key 'kind'", "'fast'"});
  try {
    (void)loadExperimentConfig(write("mission: mission.yaml\nrobustness: {times_min: [30]}\n"),
                               std::nullopt);
    ADD_FAILURE() << "a file without kind loaded without one asked for";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("key 'kind' is missing"), std::string::npos) << e.what();
  }
}

TEST_F(ExperimentYaml, UnknownKeysAreErrorsInEverySection) {
  expectBad("mission: mission.yaml\nplannerz: [deroa]\nrobustness: {times_min: [30]}\n", kRob,
            ":2:1: ", {"key 'plannerz' is unknown", "planners"});
  expectBad("mission: mission.yaml\nrobustness:\n  times_min: [30]\n  run: 3\n", kRob,
            ":4:3: ", {"key 'robustness.run' is unknown", "runs"});
  // A section of another experiment is checked too: a typo there is not silently ignored.
  expectBad("mission: mission.yaml\nrobustness: {times_min: [30]}\nquality: {time: [50]}\n", kRob,
            ":3:11: ", {"key 'quality.time' is unknown"});
  expectBad("mission: mission.yaml\nquality: {times_min: [50]}\n", kRob, ": ",
            {"section 'robustness' is missing"});
}

TEST_F(ExperimentYaml, ADirectoryIsRefusedNamingIt) {
  fs::create_directories(dir_ / "experiment.d");
  try {
    (void)loadExperimentConfig(dir_ / "experiment.d", kRob);
    ADD_FAILURE() << "a directory loaded as experiment.yaml";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              (dir_ / "experiment.d").string() + ": is a directory, expected a YAML file");
  }
}

TEST_F(ExperimentYaml, AKeyGivenTwiceNamesTheSecondAndTheFirstLine) {
  expectBad("mission: mission.yaml\nrobustness: {times_min: [30]}\nrobustness: {times_min: [40]}\n",
            kRob, ":3:1: ", {"key 'robustness' is given twice (first at line 2)"});
  expectBad("mission: mission.yaml\nrobustness:\n  times_min: [30]\n  runs: 2\n  runs: 5\n", kRob,
            ":5:3: ", {"key 'robustness.runs' is given twice (first at line 4)"});
}

TEST_F(ExperimentYaml, WrongTypesNameTheKeyAndPosition) {
  const std::string head = "mission: mission.yaml\n";
  expectBad(head + "base_seed: abc\nrobustness: {times_min: [30]}\n", kRob,
            ":2:12: ", {"key 'base_seed'", "non-negative integer"});
  expectBad(head + "base_seed: -1\nrobustness: {times_min: [30]}\n", kRob,
            ":2:12: ", {"key 'base_seed'", "non-negative integer"});
  expectBad(head + "fleet_size: [10]\nrobustness: {times_min: [30]}\n", kRob,
            ":2:13: ", {"key 'fleet_size'", "integer"});
  expectBad(head + "robustness: {times_min: 30}\n", kRob,
            ":2:25: ", {"key 'robustness.times_min'", "non-empty list"});
  expectBad(head + "robustness: {times_min: [30, x]}\n", kRob,
            ":2:30: ", {"key 'robustness.times_min[1]'", "must be a number"});
  expectBad(head + "robustness: {times_min: [30], runs: three}\n", kRob,
            ":2:37: ", {"key 'robustness.runs'", "integer"});
  expectBad(head + "robustness: {times_min: [30], runs: 2.5}\n", kRob,
            ":2:37: ", {"key 'robustness.runs'", "integer"});
  expectBad(head + "robustness: [30, 40]\n", kRob,
            ":2:13: ", {"key 'robustness' must be a mapping"});
  expectBad(head + "robustness: {times_min: [30], fault_rate_per_hour: high}\n", kRob,
            ":2:52: ", {"key 'robustness.fault_rate_per_hour'", "number"});
  expectBad(head + "planners: deroa\nrobustness: {times_min: [30]}\n", kRob,
            ":2:11: ", {"key 'planners'", "non-empty list"});
  expectBad("- mission.yaml\n- 30\n", kRob, ": ", {"must be a YAML mapping"});
  expectBad("", kRob, ": ", {"is empty"});
  // A mapping used as a key makes yaml-cpp throw from inside the loader: still an InputError.
  expectBad(head + "? [a, b]\n: 1\nrobustness: {times_min: [30]}\n", kRob, ":", {"is unknown"});
  expectBad(head + "robustness: {times_min: [30]\n", kRob, ":", {"YAML syntax error"});
}

TEST_F(ExperimentYaml, PlannerListsMustNameDistinctKnownPlanners) {
  const std::string tail = "robustness: {times_min: [30]}\n";
  expectBad("mission: mission.yaml\nplanners: []\n" + tail, kRob,
            ":2:11: ", {"key 'planners'", "non-empty list"});
  expectBad("mission: mission.yaml\nplanners: [deroa, rrt]\n" + tail, kRob,
            ":2:19: ", {"key 'planners[1]'", "found 'rrt'", plannerNameList()});
  expectBad("mission: mission.yaml\nplanners: [deroa, pso, deroa]\n" + tail, kRob,
            ":2:24: ", {"key 'planners[2]' repeats 'planners[0]'"});
  expectBad("mission: mission.yaml\nrobustness: {times_min: [30], planners: []}\n", kRob,
            ":2:41: ", {"key 'robustness.planners'", "non-empty list"});
  expectBad("mission: mission.yaml\nrobustness: {times_min: [30], planners: [gs]}\n", kRob,
            ":2:42: ", {"key 'robustness.planners[0]'", "found 'gs'"});
}

TEST_F(ExperimentYaml, RunsTimesFleetSizesAndFaultRatesMustBePositive) {
  const std::string head = "mission: mission.yaml\n";
  expectBad(head + "robustness: {times_min: [30], runs: 0}\n", kRob,
            ":2:37: ", {"key 'robustness.runs' must be an integer >= 1, found 0"});
  expectBad(head + "robustness: {times_min: [30], runs: -2}\n", kRob,
            ":2:37: ", {"key 'robustness.runs' must be an integer >= 1, found -2"});
  expectBad(head + "robustness: {times_min: [30, 0]}\n", kRob,
            ":2:30: ", {"key 'robustness.times_min[1]' must be > 0", "found 0"});
  expectBad(head + "robustness: {times_min: [-10]}\n", kRob,
            ":2:26: ", {"key 'robustness.times_min[0]'", "found -10"});
  expectBad(head + "feasibility: {time_min: 0, fleet_sizes: [2]}\n", kFeas,
            ":2:25: ", {"key 'feasibility.time_min' must be > 0", "found 0"});
  // mission.yaml gives a 2 h endurance: 121 minutes cannot be flown.
  expectBad(head + "robustness: {times_min: [30, 121]}\n", kRob,
            ":2:30: ", {"key 'robustness.times_min[1]'", "endurance", "120 min", "found 121"});
  expectBad(head + "robustness: {times_min: [30, .nan]}\n", kRob,
            ":2:30: ", {"key 'robustness.times_min[1]'"});
  expectBad(head + "robustness: {times_min: [30, 40, 30]}\n", kRob,
            ":2:34: ", {"key 'robustness.times_min[2]' repeats 'robustness.times_min[0]'"});
  expectBad(head + "feasibility: {time_min: 50, times_min: [50]}\n", kFeas,
            ":2:25: ", {"'feasibility.time_min' and 'feasibility.times_min'", "not both"});
  expectBad(head + "fleet_size: 0\nrobustness: {times_min: [30]}\n", kRob,
            ":2:13: ", {"key 'fleet_size' must be an integer >= 1, found 0"});
  expectBad(head + "feasibility: {time_min: 50, fleet_sizes: [2, 0]}\n", kFeas,
            ":2:46: ", {"key 'feasibility.fleet_sizes[1]' must be >= 1, found 0"});
  expectBad(head + "feasibility: {time_min: 50, fleet_sizes: [2, 5, 2]}\n", kFeas,
            ":2:49: ", {"key 'feasibility.fleet_sizes[2]' repeats 'feasibility.fleet_sizes[0]'"});
  expectBad(head + "feasibility: {time_min: 50, fault_rate_per_hour: -0.2}\n", kFeas,
            ":2:50: ", {"key 'feasibility.fault_rate_per_hour'", "> 0", "found -0.2"});
  expectBad(head + "feasibility: {time_min: 50, fault_rate_per_hour: 0}\n", kFeas,
            ":2:50: ", {"key 'feasibility.fault_rate_per_hour'", "found 0"});
}

TEST_F(ExperimentYaml, ScalingNeedsFleetSizesAndOnlyItTakesBases) {
  const std::string head = "mission: mission.yaml\n";
  const ExperimentConfig c = loadExperimentConfig(
      write(head + "scaling: {fleet_sizes: [2, 10], times_min: [30], bases: [1, 4], runs: 3}\n"),
      ExperimentKind::Scaling);
  EXPECT_EQ(c.fleet_sizes, (std::vector<int>{2, 10}));
  EXPECT_EQ(c.bases, (std::vector<int>{1, 4}));
  EXPECT_EQ(c.runs, 3);
  EXPECT_EQ(loadExperimentConfig(write(head + "scaling: {fleet_sizes: [2], times_min: [30]}\n"),
                                 ExperimentKind::Scaling)
                .bases,
            (std::vector<int>{1}));
  expectBad(head + "scaling: {times_min: [30]}\n", ExperimentKind::Scaling,
            ":2:", {"'scaling.fleet_sizes'", "required"});
  expectBad(head + "scaling: {fleet_sizes: [2], times_min: [30], bases: [1, 0]}\n",
            ExperimentKind::Scaling, ":2:", {"'scaling.bases[1]'", "found 0"});
  expectBad(head + "scaling: {fleet_sizes: [2], times_min: [30], bases: [4, 4]}\n",
            ExperimentKind::Scaling, ":2:", {"'scaling.bases[1]' repeats"});
  expectBad(head + "robustness: {times_min: [30], bases: [4]}\n", kRob, ":2:", {"bases"});
}

TEST_F(ExperimentYaml, MissionFileMustExist) {
  expectBad("mission: nope.yaml\nrobustness: {times_min: [30]}\n", kRob,
            ":1:10: ", {"key 'mission' = 'nope.yaml'", (dir_ / "nope.yaml").string()});
  expectBad("mission: ''\nrobustness: {times_min: [30]}\n", kRob, ":1:10: ", {"key 'mission'"});
  expectBad("robustness: {times_min: [30]}\n", kRob, ": ", {"key 'mission'", "required"});
  // The experiment file itself missing.
  try {
    (void)loadExperimentConfig(dir_ / "absent.yaml", kRob);
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find((dir_ / "absent.yaml").string()), std::string::npos);
  }
  // A bad mission file is reported by the mission loader, naming that file, line and key.
  std::ofstream(dir_ / "bad-mission.yaml") << "fleet: {count: 0}\n";
  try {
    (void)loadExperimentConfig(write("mission: bad-mission.yaml\nrobustness: {times_min: [30]}\n"),
                               kRob);
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind((dir_ / "bad-mission.yaml").string() + ":1:", 0), 0U) << msg;
    EXPECT_NE(msg.find("fleet.count"), std::string::npos) << msg;
  }
}

TEST(ExperimentConfigCheck, OverridesAfterLoadingAreCheckedLikeTheFile) {
  const fs::path sample = fs::path(DEROA_SAMPLES) / "synth-zhengzhou" / "experiment.yaml";
  const ExperimentConfig good = loadExperimentConfig(sample, ExperimentKind::Robustness);
  EXPECT_NO_THROW(validateExperimentConfig(good, "--times"));
  auto expectBad = [&](ExperimentConfig c, const std::string& needle) {
    try {
      validateExperimentConfig(c, "--times");
      ADD_FAILURE() << "no InputError for " << needle;
    } catch (const InputError& e) {
      const std::string msg = e.what();
      EXPECT_EQ(msg.rfind("--times: ", 0), 0U) << msg;
      EXPECT_NE(msg.find(needle), std::string::npos) << msg;
    }
  };
  ExperimentConfig c = good;
  c.runs = 0;
  expectBad(c, "'robustness.runs' must be >= 1, found 0");
  c = good;
  c.times_min = {20, 400};  // only the second is beyond the 5 h endurance
  expectBad(c, "found 400");
  c.times_min = {20, 0};
  expectBad(c, "found 0");
  c.times_min = {20, 30, 20};
  expectBad(c, "twice");
  c.times_min.clear();
  expectBad(c, "at least one mission time");
  c = good;
  c.fleet_sizes = {0};
  expectBad(c, "'robustness.fleet_sizes' must be >= 1, found 0");
  c.fleet_sizes = {5, 5};
  expectBad(c, "twice");
  c = good;
  c.planners = {"deroa", "deroa"};
  expectBad(c, "'planners' lists entry 0 twice");
  c.planners.clear();
  expectBad(c, "at least one planner");
  c = good;
  c.fault_rate_per_hour = -1.0;
  expectBad(c, "fault_rate_per_hour");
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
  ASSERT_EQ(
      sh(deroa + " experiment robustness" + common + " --jobs 2 --out " + (dir / "whole").string()),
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

/// Runs `cmd` with stdout and stderr into one string; returns the exit status (-1 if killed).
int shOut(const std::string& cmd, std::string& output) {
  // One file per test process: ctest runs the tests of this binary side by side.
  const fs::path log = fs::temp_directory_path() /
                       ("deroa-experiment-cli-output-" + std::to_string(::getpid()) + ".txt");
  const int status = std::system((cmd + " > " + log.string() + " 2>&1").c_str());
  output = readFile(log);
  fs::remove(log);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(ExperimentCli, ThePaperPlannerReproducesTheCommittedDeroaRuns) {
  // samples/synth-zhengzhou/results/robustness holds the paper's DEROA (deroa-paper), whose
  // rows equal those it gave when it was the default: it must give them again, to the last digit.
  const fs::path dir = fs::temp_directory_path() / "deroa-experiment-paper-test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string deroa = DEROA_BINARY;
  const fs::path sample = fs::path(DEROA_SAMPLES) / "synth-zhengzhou";
  const std::string map = (dir / "s.map").string();
  ASSERT_EQ(sh(deroa + " --quiet map build " + (sample / "region.yaml").string() + " --out " + map),
            0);
  std::string yaml = readFile(sample / "experiment.yaml");
  const auto at = yaml.find("planners: [");
  ASSERT_NE(at, std::string::npos);
  yaml.replace(at, yaml.find(']', at) - at + 1, "planners: [deroa-paper]");
  std::ofstream(dir / "experiment.yaml") << yaml;
  fs::copy_file(sample / "mission.yaml", dir / "mission.yaml");
  ASSERT_EQ(sh(deroa + " --quiet experiment robustness --map " + map + " --config " +
               (dir / "experiment.yaml").string() + " --runs 2 --times 30,40 --jobs 2 --out " +
               (dir / "paper").string()),
            0);
  const auto committed =
      recordsFromCsv(readFile(sample / "results/robustness/runs.csv"), "committed");
  const auto now = recordsFromCsv(readFile(dir / "paper/runs.csv"), "now");
  ASSERT_EQ(now.size(), 4U);
  for (RunRecord r : now) {
    const auto same = std::find_if(committed.begin(), committed.end(), [&](const RunRecord& c) {
      return c.spec.planner == "deroa-paper" && c.spec.uav_count == r.spec.uav_count &&
             c.spec.time_min == r.spec.time_min && c.spec.run == r.spec.run;
    });
    ASSERT_NE(same, committed.end());
    RunRecord expected = *same;
    expected.spec.index = r.spec.index;
    expected.spec.planner = r.spec.planner;
    expected.wall_s = r.wall_s = 0.0;
    EXPECT_EQ(recordsToCsv({r}), recordsToCsv({expected}))
        << "run " << r.spec.run << " at " << r.spec.time_min << " min";
  }
  fs::remove_all(dir);
}

TEST(ExperimentCli, ScalingShardsRunByGnuParallelMergeIntoTheWholeExperiment) {
  if (sh("command -v parallel") != 0) {
    GTEST_SKIP() << "GNU parallel is not installed (tools/install-deps.sh installs it)";
  }
  const fs::path dir = fs::temp_directory_path() / "deroa-experiment-scaling-cli";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string deroa = DEROA_BINARY;
  const fs::path sample = fs::path(DEROA_SAMPLES) / "synth-zhengzhou";
  const std::string map = (dir / "s.map").string();
  ASSERT_EQ(sh(deroa + " --quiet map build " + (sample / "region.yaml").string() + " --out " + map),
            0);
  const std::string cfg = (sample / "scaling.yaml").string();
  const std::string small = " --runs 2 --times 20 --fleet-sizes 2,4 --bases 1,4";
  ASSERT_EQ(sh(deroa + " --quiet experiment scaling --map " + map + " --config " + cfg + small +
               " --jobs 2 --out " + (dir / "whole").string()),
            0);
  const std::string script =
      (fs::path(DEROA_SAMPLES).parent_path() / "tools" / "cluster" / "scaling-parallel.sh")
          .string();
  ASSERT_EQ(sh("DEROA=" + deroa + " JOBS=2 bash " + script + " " + map + " " + cfg + " " +
               (dir / "sharded").string() + " 3" + small),
            0);
  auto records = [&](const fs::path& p) {
    auto r = recordsFromCsv(readFile(p / "runs.csv"), p.string());
    for (auto& x : r) {
      x.wall_s = 0.0;
    }
    return r;
  };
  const auto whole = records(dir / "whole");
  ASSERT_EQ(whole.size(), 5U * 2U * 2U * 2U);  // planners x fleet sizes x bases x runs
  EXPECT_EQ(recordsToCsv(whole), recordsToCsv(records(dir / "sharded")));
  const std::string table = readFile(dir / "whole" / "table.md");
  EXPECT_NE(table.find("| Bases | UAVs |"), std::string::npos) << table;
  for (const char* f :
       {"coverage-20min-1base.png", "coverage-20min-4bases.png", "wall_time-20min-4bases.png"}) {
    EXPECT_TRUE(fs::exists(dir / "whole" / f)) << f;
  }
  std::string out;
  EXPECT_EQ(shOut(deroa + " experiment robustness --map " + map + " --config " +
                      (sample / "experiment.yaml").string() +
                      " --runs 1 --times 5 --bases 4 --out " + (dir / "bad").string(),
                  out),
            2)
      << "--bases is an option of scaling only: " << out;
  EXPECT_FALSE(fs::exists(dir / "sharded.shards"));
  fs::remove_all(dir);
}

TEST(ExperimentCli, BadShardSpecsAndShardsOfDifferentConfigurationsAreRefused) {
  const fs::path dir = fs::temp_directory_path() / "deroa-experiment-cli-refusals";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string deroa = DEROA_BINARY;
  const std::string samples = DEROA_SAMPLES;
  const std::string map = (dir / "s.map").string();
  ASSERT_EQ(sh(deroa + " map build " + samples + "/synth-zhengzhou/region.yaml --out " + map), 0);
  const std::string common = " --map " + map + " --config " + samples +
                             "/synth-zhengzhou/experiment.yaml --times 5 --jobs 1";
  std::string out;
  for (const char* spec : {"0/0", "-1/2", "2/2", "a/b", "1", "3/2", "1/2x", "0/2/3", " 0/2"}) {
    const fs::path target = dir / "bad-shard";
    EXPECT_EQ(shOut(deroa + " experiment robustness" + common + " --runs 1 --shard '" + spec +
                        "' --out " + target.string(),
                    out),
              2)
        << "a usage error: " << spec;
    EXPECT_NE(out.find("--shard"), std::string::npos) << spec << ": " << out;
    EXPECT_NE(out.find(spec), std::string::npos) << "names what it found: " << out;
    EXPECT_FALSE(fs::exists(target)) << spec;
  }
  // Command-line overrides are checked like the file, before any run.
  for (const char* times : {"5,5", "5,100000"}) {
    const fs::path target = dir / "bad-times";
    EXPECT_EQ(shOut(deroa + " experiment robustness --map " + map + " --config " + samples +
                        "/synth-zhengzhou/experiment.yaml --jobs 1 --runs 1 --times " + times +
                        " --out " + target.string(),
                    out),
              1)
        << times << ": " << out;
    EXPECT_NE(out.find("--runs/--times"), std::string::npos) << out;
    EXPECT_FALSE(fs::exists(target)) << times;
  }
  // Two halves of different experiments (2 runs vs 3 runs per cell) must not be merged.
  ASSERT_EQ(sh(deroa + " experiment robustness" + common + " --runs 2 --shard 0/2 --out " +
               (dir / "a").string()),
            0);
  ASSERT_EQ(sh(deroa + " experiment robustness" + common + " --runs 3 --shard 1/2 --out " +
               (dir / "b").string()),
            0);
  EXPECT_NE(shOut(deroa + " experiment merge " + (dir / "a").string() + " " + (dir / "b").string() +
                      " --out " + (dir / "merged").string(),
                  out),
            0);
  EXPECT_NE(out.find("different experiment configuration"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(dir / "merged"));
  // Two halves with the same experiment.yaml but another mission.yaml neither.
  ASSERT_EQ(sh(deroa + " experiment robustness" + common + " --runs 2 --shard 1/2 --out " +
               (dir / "c").string()),
            0);
  std::ofstream(dir / "c" / "mission.yaml", std::ios::app) << "# edited\n";
  EXPECT_NE(shOut(deroa + " experiment merge " + (dir / "a").string() + " " + (dir / "c").string() +
                      " --out " + (dir / "merged").string(),
                  out),
            0);
  EXPECT_NE(out.find("different mission.yaml"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(dir / "merged"));
  // The same shard twice: its runs would be counted twice.
  EXPECT_NE(shOut(deroa + " experiment merge " + (dir / "a").string() + " " + (dir / "a").string() +
                      " --out " + (dir / "merged").string(),
                  out),
            0);
  EXPECT_NE(out.find("more than one shard"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(dir / "merged"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace deroa::planner
