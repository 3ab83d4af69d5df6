// SPDX-License-Identifier: MIT
#include "deroa/planner/faults.hpp"

#include <set>

#include <gtest/gtest.h>

#include "deroa/planner/metrics.hpp"
#include "deroa/planner/planner.hpp"

#include "planner_test_support.hpp"

namespace deroa::planner {
namespace {

TEST(PlannerFaults, ScheduledFailureStopsTheTrackAndOthersContinue) {
  const PlanningMap map = test::randomMap(40, 40, 5, 6, 3);
  MissionConfig cfg = test::smallConfig(4, 5);
  cfg.fault_mode = FaultMode::Scheduled;
  cfg.scheduled_faults = {{2, 20.0 * 60.0}};
  const MissionResult r = planMission(map, cfg);
  ASSERT_EQ(r.uavs.size(), 4U);
  const UavResult& f = r.uavs[1];
  EXPECT_EQ(f.id, 2);
  EXPECT_EQ(f.status, UavStatus::Faulty);
  ASSERT_TRUE(f.failure_time_s.has_value());
  EXPECT_DOUBLE_EQ(*f.failure_time_s, 1200.0);
  ASSERT_FALSE(f.track.empty());
  EXPECT_LE(f.track.back().time_s, 1200.0);
  EXPECT_GT(f.track.back().time_s, 1200.0 - 2.0 * 1000.0 / cfg.speed_mps);  // flew until then
  for (const int i : {0, 2, 3}) {
    const UavResult& u = r.uavs[static_cast<std::size_t>(i)];
    EXPECT_EQ(u.status, UavStatus::Working);
    EXPECT_FALSE(u.failure_time_s.has_value());
    EXPECT_GT(u.track.back().time_s, r.duration_s - 2.0 * 1000.0 / cfg.speed_mps);
  }
  const Metrics& m = r.metrics;
  EXPECT_EQ(m.faulty_count, 1);
  EXPECT_LE(m.coverage_working, m.coverage);
  EXPECT_LE(m.coverage_working, m.coverage_bound_working + 1e-12);
  EXPECT_GT(m.coverage_working, 0.0);
  // Working coverage recomputed from the working UAVs' tracks.
  const FootprintTables tables(r.footprint, map.prior.spec().cell_size);
  std::set<int> cells;
  for (const auto& u : r.uavs) {
    if (u.status == UavStatus::Working) {
      for (const auto& p : u.track) {
        for (int i : frameCells(tables, map.obstacle, p.cell, p.heading)) {
          cells.insert(i);
        }
      }
    }
  }
  EXPECT_EQ(m.covered_cells_working, static_cast<int>(cells.size()));
  // Reported beside the fleet's, in metrics.json and in the summary.
  const auto j = metricsToJson(r);
  EXPECT_DOUBLE_EQ(j["coverage_eq8"]["working_uavs"].get<double>(), m.coverage_working);
  EXPECT_DOUBLE_EQ(j["coverage_eq8"]["fleet"].get<double>(), m.coverage);
  EXPECT_NE(summaryText(r).find("non-faulty"), std::string::npos);
  const auto mj = test::missionJsonOf(r);
  EXPECT_EQ(mj["uavs"][1]["status"], "Faulty");
  EXPECT_EQ(mj["uavs"][0]["status"], "Working");
}

TEST(PlannerFaults, ReplanningAdaptsAfterAFailure) {
  // Same seed with and without the fault: before the failure the fleet flies identically,
  // afterwards the survivors' plans change (the failed UAV no longer constrains or shares).
  const PlanningMap map = test::randomMap(30, 30, 8, 5, 0);
  MissionConfig cfg = test::smallConfig(3, 8);
  cfg.planner.kind = "deroa";  // auto would compare other planners when nothing fails
  cfg.comm_range_m = 60000.0;
  const MissionResult base = planMission(map, cfg);
  cfg.fault_mode = FaultMode::Scheduled;
  cfg.scheduled_faults = {{1, 10.0 * 60.0}};
  const MissionResult faulty = planMission(map, cfg);
  bool differs_after = false;
  for (std::size_t u = 1; u < 3; ++u) {
    const auto& a = base.uavs[u].track;
    const auto& b = faulty.uavs[u].track;
    for (std::size_t k = 0; k < std::min(a.size(), b.size()); ++k) {
      if (a[k].time_s < 600.0 - 1e-9) {
        ASSERT_EQ(a[k].cell, b[k].cell) << "diverged before the failure";
      } else if (a[k].cell != b[k].cell) {
        differs_after = true;
      }
    }
  }
  EXPECT_TRUE(differs_after);
}

TEST(PlannerFaults, RandomFaultTimesAreSeededExponential) {
  MissionConfig cfg;
  cfg.uav_count = 2000;
  cfg.fault_mode = FaultMode::Random;
  cfg.fault_rate_per_hour = 1.0;
  Rng rng(1);
  const auto t = failureTimes(cfg, 3600.0, rng);
  int failed = 0;
  for (double v : t) {
    failed += std::isfinite(v) ? 1 : 0;
    if (std::isfinite(v)) {
      EXPECT_GE(v, 0.0);
      EXPECT_LT(v, 3600.0);
    }
  }
  // P(fail within 1 h at 1/h) = 1 − e^−1 ≈ 0.632.
  EXPECT_NEAR(failed / 2000.0, 0.632, 0.04);
  Rng rng2(1);
  EXPECT_EQ(failureTimes(cfg, 3600.0, rng2), t);
  cfg.fault_mode = FaultMode::None;
  for (double v : failureTimes(cfg, 3600.0, rng)) {
    EXPECT_TRUE(std::isinf(v));
  }
}

}  // namespace
}  // namespace deroa::planner
