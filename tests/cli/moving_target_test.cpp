// SPDX-License-Identifier: MIT
// Moving targets end to end: the benchmark set is what its script writes, a benchmark case plans
// with grid-world moves and an honest P(T), and the Andorra walking person is found sooner by
// the default planner than by a lawnmower.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "test_cli.hpp"

namespace deroa::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
const fs::path kSamples = DEROA_SAMPLES;

json readJson(const fs::path& p) {
  return json::parse(readFile(p));
}

/// P(t) never falls, never passes its bound, and ends at the reported P(T).
void expectHonestCurve(const json& metrics) {
  const json& curve = metrics.at("pos_over_time");
  const auto& pos = curve.at("pos");
  const auto& bound = curve.at("bound_best_cells_mass");
  ASSERT_FALSE(pos.empty());
  for (std::size_t k = 0; k < pos.size(); ++k) {
    EXPECT_LE(pos[k].get<double>(), bound[k].get<double>() + 1e-9) << "minute " << k;
    if (k > 0) {
      EXPECT_GE(pos[k].get<double>(), pos[k - 1].get<double>() - 1e-12);
    }
  }
  const json& d = metrics.at("detection");
  EXPECT_NEAR(pos.back().get<double>(), d.at("cumulative_probability").get<double>(), 1e-9);
  EXPECT_GE(d.at("expected_time_to_detection_s").get<double>(), 0.0);
  EXPECT_LE(d.at("expected_time_to_detection_s").get<double>(),
            d.at("expected_time_bound_mission_s").get<double>() + 1e-9);
}

TEST(MovingTargetCli, TheBenchmarkSetIsWhatItsScriptWrites) {
  TempDir dir;
  const fs::path script =
      fs::path(DEROA_SAMPLES).parent_path() / "tools/moving-target-benchmark.py";
  const RunResult r = runCommand(
      {"/usr/bin/env", "python3", script.string(), (dir.path() / "set").string()}, dir.path());
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  int cases = 0;
  for (const auto& e : fs::directory_iterator(kSamples / "moving-targets")) {
    if (!e.is_directory()) continue;
    ++cases;
    const fs::path made = dir.path() / "set" / e.path().filename();
    EXPECT_EQ(readFile(made / "mission.yaml"), readFile(e.path() / "mission.yaml"))
        << e.path().filename();
    EXPECT_EQ(readFile(made / "belief.tif"), readFile(e.path() / "belief.tif"))
        << e.path().filename();
  }
  EXPECT_EQ(cases, 16);
}

TEST(MovingTargetCli, ABenchmarkCaseFliesGridMovesAndReportsAnHonestDetectionProbability) {
  TempDir dir;
  const fs::path c = kSamples / "moving-targets/case-04-5uav";
  RunResult r = deroa(dir, {"map", "import", (c / "belief.tif").string(), "--out",
                            (dir.path() / "b.map").string()});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  r = deroa(dir, {"plan", "--map", (dir.path() / "b.map").string(), "--mission",
                  (c / "mission.yaml").string(), "--out", (dir.path() / "m").string()});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  EXPECT_NE(r.out.find("cumulative detection probability of the moving target"), std::string::npos)
      << r.out;
  const json mission = readJson(dir.path() / "m/mission.json");
  ASSERT_EQ(mission.at("uavs").size(), 5u);
  for (const json& u : mission.at("uavs")) {
    const json& track = u.at("track");
    ASSERT_EQ(track.size(), 21u);  // the start and 20 steps of one cell each
    for (std::size_t k = 1; k < track.size(); ++k) {
      const int dr = std::abs(track[k].at("row").get<int>() - track[k - 1].at("row").get<int>());
      const int dc = std::abs(track[k].at("col").get<int>() - track[k - 1].at("col").get<int>());
      EXPECT_EQ(std::max(dr, dc), 1);
      EXPECT_NEAR(track[k].at("t_s").get<double>() - track[k - 1].at("t_s").get<double>(), 10.0,
                  1e-9);  // fleet.step_time uniform: diagonals take one step too
    }
  }
  const json metrics = readJson(dir.path() / "m/metrics.json");
  EXPECT_TRUE(metrics.at("detection").at("targets_move").get<bool>());
  expectHonestCurve(metrics);
  EXPECT_GT(metrics.at("detection").at("cumulative_probability").get<double>(), 0.2);
}

TEST(MovingTargetCli, TheAndorraWalkingPersonIsFoundSoonerThanByALawnmower) {
  TempDir dir;
  RunResult r = deroa(dir, {"map", "build", (kSamples / "andorra/region.yaml").string(), "--out",
                            (dir.path() / "a.map").string()});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  json found;
  for (const std::string planner : {"deroa", "lawnmower"}) {
    r = deroa(dir, {"plan", "--map", (dir.path() / "a.map").string(), "--mission",
                    (kSamples / "andorra/walking-person.yaml").string(), "--planner", planner,
                    "--out", (dir.path() / planner).string()});
    ASSERT_EQ(r.exit_code, 0) << describe(r);
    const json metrics = readJson(dir.path() / planner / "metrics.json");
    expectHonestCurve(metrics);
    found[planner] = metrics.at("detection");
  }
  EXPECT_GT(found["deroa"]["cumulative_probability"].get<double>(),
            found["lawnmower"]["cumulative_probability"].get<double>() + 0.3);
  EXPECT_LT(found["deroa"]["expected_time_to_detection_s"].get<double>(),
            found["lawnmower"]["expected_time_to_detection_s"].get<double>());
}

}  // namespace
}  // namespace deroa::test
