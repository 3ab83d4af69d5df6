// SPDX-License-Identifier: MIT
// The default planner `auto`: against each of its candidates planned on its own, it flies the
// plan of the highest (P + D) / 2 (the first of equal ones), reports every candidate's scores
// as those runs give them, keeps the mission's config, and plans DEROA alone when UAVs can fail.
#include "deroa/planner/portfolio.hpp"

#include <algorithm>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "deroa/planner/planner.hpp"
#include "deroa/planner/planner_registry.hpp"

#include "planner_test_support.hpp"

namespace deroa::planner {
namespace {

bool sameCells(const std::vector<geometry::Cell>& a, const std::vector<geometry::Cell>& b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end(),
                    [](geometry::Cell x, geometry::Cell y) { return x == y; });
}

TEST(Portfolio, IsTheDefaultAndFliesTheBestCandidateAsPlannedAlone) {
  EXPECT_EQ(defaultPlannerName(), "auto");
  EXPECT_EQ(MissionConfig{}.planner.kind, "auto");
  std::vector<std::string> flown;
  for (const std::uint64_t seed : {3u, 11u, 29u}) {
    const PlanningMap map = test::randomMap(30, 30, seed, 1 + static_cast<int>(seed % 4), 2);
    MissionConfig cfg = test::smallConfig(1 + static_cast<int>(seed % 3), seed);
    cfg.planner.kind = "auto";
    const MissionResult r = planMission(map, cfg);
    const std::vector<std::string> kinds = portfolioKinds(cfg);
    ASSERT_EQ(r.portfolio.size(), kinds.size());
    std::size_t best = 0;
    std::vector<MissionResult> alone;
    for (std::size_t i = 0; i < kinds.size(); ++i) {
      alone.push_back(planMission(map, candidateConfig(cfg, kinds[i])));
      const Metrics& m = alone.back().metrics;
      EXPECT_EQ(r.portfolio[i].kind, kinds[i]);
      EXPECT_EQ(r.portfolio[i].probability, m.cumulative_detection_probability) << kinds[i];
      EXPECT_EQ(r.portfolio[i].discounted, m.discounted_detection) << kinds[i];
      EXPECT_DOUBLE_EQ(r.portfolio[i].score,
                       0.5 * (m.cumulative_detection_probability + m.discounted_detection));
      if (r.portfolio[i].score > r.portfolio[best].score) best = i;
    }
    ASSERT_EQ(r.portfolio_choice, static_cast<int>(best));
    flown.push_back(kinds[best]);
    EXPECT_TRUE(sameCells(test::trackCells(r), test::trackCells(alone[best]))) << kinds[best];
    EXPECT_EQ(r.metrics.discovery_probability, alone[best].metrics.discovery_probability);
    // The mission's own config, so mission.json replays as auto.
    EXPECT_EQ(r.config.planner.kind, "auto");
    EXPECT_EQ(r.config.planner.objective, Objective::Auto);
    const nlohmann::json planner = metricsToJson(r)["planner"];
    EXPECT_EQ(planner["kind"], "auto");
    EXPECT_EQ(planner["flew"], kinds[best]);
    EXPECT_EQ(planner["candidates"].size(), kinds.size());
    EXPECT_NE(summaryText(r).find("planner auto flew " + plannerEntry(kinds[best]).title),
              std::string::npos);
    // Same seed, same choice and the same plan.
    EXPECT_EQ(test::missionJsonOf(planMission(map, cfg)).dump(), test::missionJsonOf(r).dump());
  }
}

TEST(Portfolio, DeroaCandidatesPlanTheDetectionObjectiveUnlessTheMissionSaysOtherwise) {
  MissionConfig cfg;
  EXPECT_EQ(candidateConfig(cfg, "deroa").planner.objective, Objective::Pos);
  EXPECT_EQ(candidateConfig(cfg, "deroa-spiral").planner.objective, Objective::Pos);
  EXPECT_EQ(candidateConfig(cfg, "deroa").planner.de.generations, kPortfolioGenerations);
  cfg.planner.de.generations = 30;
  EXPECT_EQ(candidateConfig(cfg, "deroa").planner.de.generations, 30);
  EXPECT_EQ(candidateConfig(cfg, "expanding-square").planner.objective, Objective::Auto);
  EXPECT_EQ(candidateConfig(cfg, "rings").planner.kind, "rings");
  cfg.planner.objective = Objective::Reward;
  EXPECT_EQ(candidateConfig(cfg, "deroa").planner.objective, Objective::Reward);
}

TEST(Portfolio, ChoosesOnlyForGroupsWithoutAPlannerOfTheirOwn) {
  MissionConfig cfg;
  cfg.groups.resize(2);
  cfg.groups[0].planner = "greedy";
  EXPECT_GT(portfolioKinds(cfg).size(), 1u);
  cfg.groups[1].planner = "lawnmower";
  EXPECT_EQ(portfolioKinds(cfg), std::vector<std::string>{"deroa"});
}

TEST(Portfolio, PlansDeroaAloneWhenUavsCanFail) {
  const PlanningMap map = test::randomMap(25, 25, 7, 3, 0);
  MissionConfig cfg = test::smallConfig(3, 7);
  cfg.planner.kind = "auto";
  cfg.fault_mode = FaultMode::Scheduled;
  cfg.scheduled_faults = {{2, 600.0}};
  EXPECT_EQ(portfolioKinds(cfg), std::vector<std::string>{"deroa"});
  const MissionResult r = planMission(map, cfg);
  ASSERT_EQ(r.portfolio.size(), 1u);
  EXPECT_EQ(r.portfolio[0].kind, "deroa");
  // deroa exactly as the mission configures it: the same mission.json as planner.kind deroa
  // but for the planner's name.
  EXPECT_EQ(candidateConfig(cfg, "deroa").planner.objective, Objective::Auto);
  EXPECT_EQ(candidateConfig(cfg, "deroa").planner.de.generations, cfg.planner.de.generations);
  MissionConfig deroa = cfg;
  deroa.planner.kind = "deroa";
  nlohmann::json alone = test::missionJsonOf(planMission(map, deroa));
  alone["scenario"].erase("planner");
  EXPECT_EQ(test::missionJsonOf(r).dump(), alone.dump());
  EXPECT_EQ(r.metrics.faulty_count, 1);
}

}  // namespace
}  // namespace deroa::planner
