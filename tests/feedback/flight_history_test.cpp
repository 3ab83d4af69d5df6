// SPDX-License-Identifier: MIT
// Replaying flown tracks and reports into the map (applyUpdate), and re-planning from the
// reported states.
#include "deroa/feedback/flight_history.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "deroa/planner/planner.hpp"
#include "deroa/planner/sensor_frame.hpp"

#include "../planner/planner_test_support.hpp"

namespace deroa::feedback {
namespace {

using planner::test::randomMap;

/// A small operational mission on 100 m cells with a circular footprint (so that a frame's
/// heading does not change what it sees).
planner::MissionConfig loopConfig(std::uint64_t seed) {
  planner::MissionConfig c = planner::test::smallConfig(3, seed);
  c.simulate = false;
  c.sensor_radius_m = 180.0;
  c.speed_mps = 15.0;
  c.separation_m = 150.0;
  c.comm_range_m = 5000.0;
  c.duration_s = 12.0 * 60.0;
  return c;
}

struct Fixture {
  planner::PlanningMap map;
  planner::MissionConfig config;
  planner::MissionSetup setup;
  planner::WorldModel geometry_world;
  planner::FootprintTables tables;
  UpdateContext context() const {
    UpdateContext ctx;
    ctx.map = &geometry_world;
    ctx.no_fly = &map.obstacles;
    ctx.footprints.assign(static_cast<std::size_t>(config.uav_count), &tables);
    ctx.detection = config.detection;
    ctx.duration_s = setup.duration_s;
    return ctx;
  }
};

Fixture makeFixture(std::uint64_t seed) {
  Fixture f;
  f.map = randomMap(40, 40, seed, 5, 2, 100.0);
  f.config = loopConfig(seed);
  f.setup = planner::setUpMission(f.config, f.map, "m.yaml");
  f.geometry_world = planner::WorldModel(f.map.prior, f.map.obstacle, f.config.detection);
  f.tables = planner::FootprintTables(f.setup.footprint, 100.0);
  return f;
}

std::vector<FlownTrack> tracksOf(const planner::MissionResult& r, double until_s = 1e18) {
  std::vector<FlownTrack> out;
  for (const auto& u : r.uavs) {
    FlownTrack t;
    t.uav = u.id;
    t.source = "plan";
    for (const auto& p : u.track) {
      if (p.time_s <= until_s) t.points.push_back({p.time_s, p.xy, {0, 0}});
    }
    if (!t.points.empty()) out.push_back(t);
  }
  return out;
}

TEST(FlightHistory, FramesOfAPlannedTrackAreItsTrackPoints) {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    Fixture f = makeFixture(seed);
    const planner::MissionResult r = planner::planMission(f.setup);
    for (const auto& u : r.uavs) {
      FlownTrack t;
      for (const auto& p : u.track) t.points.push_back({p.time_s, p.xy, {0, 0}});
      const auto frames = flownFrames(t, f.map.prior.spec(), u.track.front().heading);
      ASSERT_EQ(frames.size(), u.track.size()) << "seed " << seed << ", UAV " << u.id;
      for (std::size_t k = 0; k < frames.size(); ++k) {
        EXPECT_EQ(frames[k].pose.cell.row, u.track[k].cell.row);
        EXPECT_EQ(frames[k].pose.cell.col, u.track[k].cell.col);
        if (k > 0) {
          EXPECT_EQ(frames[k].pose.heading, u.track[k].heading) << "step " << k;
        }
      }
    }
  }
}

TEST(FlightHistory, TracksEqualToThePlanGiveThePlansExpectedMap) {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    Fixture f = makeFixture(seed);
    const planner::MissionResult r = planner::planMission(f.setup);
    SearchState state = initialState(f.map.prior, r.uavs);
    const UpdateSummary s =
        applyUpdate(state, f.context(), tracksOf(r), {}, r.duration_s, f.config.uav_count);
    EXPECT_TRUE(s.warnings.empty()) << s.warnings.front();
    const auto& spec = f.map.prior.spec();
    int differing = 0;
    for (int row = 0; row < spec.rows; ++row) {
      for (int col = 0; col < spec.cols; ++col) {
        EXPECT_EQ(state.looks(row, col), r.looks(row, col)) << row << "," << col;
        differing += std::abs(state.belief(row, col) - r.posterior(row, col)) > 1e-6 ? 1 : 0;
      }
    }
    EXPECT_EQ(differing, 0) << "seed " << seed;
    // The prior handed in stays as it was.
    EXPECT_NE(state.belief.mat().data, f.map.prior.mat().data);
  }
}

TEST(FlightHistory, MovingTargetsArePredictedBetweenTheLooksAsThePlannerDoes) {
  // Every UAV flies one step per time step (uniform step time: no look lags the map), so
  // replaying the plan's tracks with the motion must give nearly the plan's own map.
  for (std::uint64_t seed = 1; seed <= 2; ++seed) {
    Fixture f = makeFixture(seed);
    f.config.step_time = planner::StepTime::Uniform;
    f.config.motion.drift = {{0.0, 4.0, -1.5}};
    f.config.motion.diffusion_speed_mps = 1.0;
    f.setup = planner::setUpMission(f.config, f.map, "m.yaml");
    const planner::MissionResult r = planner::planMission(f.setup);
    double last = 0.0;
    for (const auto& u : r.uavs) last = std::max(last, u.track.back().time_s);
    SearchState state = initialState(f.map.prior, r.uavs);
    UpdateContext ctx = f.context();
    ctx.motion = f.setup.motion.get();
    applyUpdate(state, ctx, tracksOf(r), {}, last, f.config.uav_count);
    // Without the motion the looks land on the wrong mass.
    SearchState unmoved = initialState(f.map.prior, r.uavs);
    applyUpdate(unmoved, f.context(), tracksOf(r), {}, last, f.config.uav_count);
    double off_moving = 0.0;
    double off_static = 0.0;
    for (int i = 0; i < 40 * 40; ++i) {
      off_moving += std::abs(state.belief(i / 40, i % 40) - r.posterior(i / 40, i % 40));
      off_static += std::abs(unmoved.belief(i / 40, i % 40) - r.posterior(i / 40, i % 40));
    }
    // A flown frame is timed when the track enters the cell, half a step before the plan's
    // frame at its centre: a look can fall one prediction step earlier, nothing more.
    EXPECT_LT(off_moving, 0.2 * off_static) << "seed " << seed;
  }
}

TEST(FlightHistory, AnUpdateInTwoPartsEqualsOneWithEverything) {
  Fixture f = makeFixture(4);
  const planner::MissionResult r = planner::planMission(f.setup);
  SearchState whole = initialState(f.map.prior, r.uavs);
  applyUpdate(whole, f.context(), tracksOf(r), {}, r.duration_s, 3);
  SearchState parts = initialState(f.map.prior, r.uavs);
  applyUpdate(parts, f.context(), tracksOf(r, 300.0), {}, 300.0, 3);
  // The second log repeats the first part, as a full GPS log would: nothing is looked twice.
  applyUpdate(parts, f.context(), tracksOf(r), {}, r.duration_s, 3);
  for (int i = 0; i < 40 * 40; ++i) {
    ASSERT_EQ(parts.looks(i / 40, i % 40), whole.looks(i / 40, i % 40)) << "cell " << i;
  }
}

/// The naive reference: every event in time order, each cell updated on its own.
TEST(FlightHistory, MatchesANaivePerCellBayesReferenceOnRandomTracksAndReports) {
  std::mt19937 gen(11);
  for (int round = 0; round < 20; ++round) {
    Fixture f = makeFixture(static_cast<std::uint64_t>(round + 1));
    const auto& spec = f.map.prior.spec();
    std::uniform_real_distribution<double> ux(spec.minX() + 1, spec.maxX() - 1);
    std::uniform_real_distribution<double> uy(spec.minY() + 1, spec.maxY() - 1);
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    std::vector<FlownTrack> tracks;
    for (int uav = 1; uav <= 3; ++uav) {
      FlownTrack t;
      t.uav = uav;
      double time = 10.0 * u01(gen);
      for (int k = 0; k < 6; ++k, time += 5.0 + 30.0 * u01(gen)) {
        t.points.push_back({time, {ux(gen), uy(gen)}, {0, 0}});
      }
      tracks.push_back(t);
    }
    std::vector<Report> reports;
    for (int k = 0; k < 8; ++k) {
      Report r;
      r.kind = k % 3 == 0   ? ReportKind::Detection
               : k % 3 == 1 ? ReportKind::Clue
                            : ReportKind::Searched;
      r.time_s = 200.0 * u01(gen);
      r.team = "team " + std::to_string(k);
      r.point = Eigen::Vector2d(ux(gen), uy(gen));
      r.radius_m = k % 2 == 0 ? 0.0 : 50.0 + 300.0 * u01(gen);
      r.confidence = 0.2 + 0.8 * u01(gen);
      if (r.kind == ReportKind::Searched) {
        r.p_d = 0.3 + 0.6 * u01(gen);
        r.radius_m = 100.0 + 200.0 * u01(gen);
      }
      reports.push_back(r);
    }
    SearchState state = initialState(f.map.prior, {});
    state.uavs.resize(3);
    applyUpdate(state, f.context(), tracks, reports, 400.0, 3);

    // Reference: events (look of a frame, report) sorted by time; per cell the Eq. 3 update.
    struct Event {
      double t;
      int order;  // looks before reports at equal times, then as listed
      const planner::Pose* look;
      const Report* report;
    };
    std::vector<std::vector<FlownFrame>> frames;
    for (const auto& t : tracks) frames.push_back(flownFrames(t, spec, 0));
    std::vector<Event> events;
    for (const auto& fr : frames) {
      for (const auto& x : fr) events.push_back({x.pose.time_s, 0, &x.pose, nullptr});
    }
    for (const auto& r : reports) events.push_back({r.time_s, 1, nullptr, &r});
    std::stable_sort(events.begin(), events.end(), [](const Event& a, const Event& b) {
      return a.t != b.t ? a.t < b.t : a.order < b.order;
    });
    std::vector<double> p(static_cast<std::size_t>(spec.cellCount()));
    for (int i = 0; i < spec.rows * spec.cols; ++i) p[i] = f.map.prior(i / 40, i % 40);
    const double pd = f.config.detection.p_d, pfa = f.config.detection.p_fa;
    for (const Event& e : events) {
      if (e.look) {
        planner::forEachObservedCell(f.geometry_world, f.tables, nullptr, *e.look,
                                     [&](geometry::Cell, int i) {
                                       const double q = p[i];
                                       p[i] = (1 - pd) * q / ((1 - pd) * q + (1 - pfa) * (1 - q));
                                     });
        continue;
      }
      const Report& r = *e.report;
      for (int i = 0; i < spec.rows * spec.cols; ++i) {
        if (f.map.obstacle(i / 40, i % 40) != 0) continue;
        const geometry::Cell c{i / 40, i % 40};
        const Eigen::Vector2d centre = geometry::cellCenter(spec, c);
        const bool named = r.radius_m > 0 ? (centre - *r.point).norm() <= r.radius_m
                                          : geometry::cellAt(spec, *r.point)->row == c.row &&
                                                geometry::cellAt(spec, *r.point)->col == c.col;
        if (!named) continue;
        const double q = p[i];
        const double d = r.kind == ReportKind::Searched ? *r.p_d : pd;
        const double post = r.kind == ReportKind::Searched
                                ? (1 - d) * q / ((1 - d) * q + (1 - pfa) * (1 - q))
                                : d * q / (d * q + pfa * (1 - q));
        p[i] = r.confidence * post + (1 - r.confidence) * q;
      }
    }
    for (int i = 0; i < spec.rows * spec.cols; ++i) {
      ASSERT_NEAR(state.belief(i / 40, i % 40), p[i], 2e-5) << "round " << round << ", cell " << i;
    }
  }
}

TEST(FlightHistory, ARePlanStartsExactlyAtTheReportedStates) {
  Fixture f = makeFixture(5);
  const planner::MissionResult r = planner::planMission(f.setup);
  SearchState state = initialState(f.map.prior, r.uavs);
  const double now = 240.0;
  Report lost;
  lost.kind = ReportKind::Lost;
  lost.uav = 2;
  lost.time_s = 200.0;
  applyUpdate(state, f.context(), tracksOf(r, now), {lost}, now, 3);
  planner::PlanningMap map = f.map;
  map.prior = state.belief;
  const planner::MissionSetup setup =
      planner::setUpReplan(f.config, map, "m.yaml", state.uavs, state.looks);
  const planner::MissionResult again = planner::planMission(setup);
  ASSERT_EQ(again.uavs.size(), 3u);
  for (const int id : {1, 3}) {
    const auto& u = again.uavs[static_cast<std::size_t>(id - 1)];
    const planner::UavStart& s = state.uavs[static_cast<std::size_t>(id - 1)];
    ASSERT_FALSE(u.track.empty());
    EXPECT_EQ(u.status, planner::UavStatus::Working);
    EXPECT_EQ(u.track.front().cell.row, s.pose.cell.row);
    EXPECT_EQ(u.track.front().cell.col, s.pose.cell.col);
    EXPECT_EQ(u.track.front().heading, s.pose.heading);
    EXPECT_DOUBLE_EQ(u.track.front().time_s, s.pose.time_s);
    EXPECT_LE(s.pose.time_s, now);
    EXPECT_GT(s.pose.time_s, now - 20.0);  // the last flown vertex
    EXPECT_LE(u.track.back().time_s, again.duration_s + 1e-9);
  }
  const auto& lost_uav = again.uavs[1];
  EXPECT_EQ(lost_uav.status, planner::UavStatus::Faulty);
  EXPECT_TRUE(lost_uav.track.empty());
  ASSERT_TRUE(lost_uav.failure_time_s);
  EXPECT_DOUBLE_EQ(*lost_uav.failure_time_s, 200.0);
}

TEST(FlightHistory, RefusesWhatTheMissionCannotHave) {
  Fixture f = makeFixture(6);
  const planner::MissionResult r = planner::planMission(f.setup);
  auto error = [&](std::vector<FlownTrack> tracks, std::vector<Report> reports,
                   std::optional<double> now) {
    SearchState state = initialState(f.map.prior, r.uavs);
    try {
      applyUpdate(state, f.context(), std::move(tracks), std::move(reports), now, 3);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  auto tracks = tracksOf(r, 300.0);
  auto unknown = tracks;
  unknown[0].uav = 7;
  EXPECT_NE(error(unknown, {}, 300.0).find("UAV 7 is not in the mission"), std::string::npos);
  auto off = tracks;
  off[0].points.back().xy.x() += 1e6;
  EXPECT_NE(error(off, {}, 300.0).find("off the map"), std::string::npos);
  EXPECT_NE(error(tracks, {}, 100.0).find("in the future of the update time"), std::string::npos);
  Report future;
  future.kind = ReportKind::Detection;
  future.team = "ground";
  future.point = tracks[0].points[0].xy;
  future.time_s = 400.0;
  EXPECT_NE(error(tracks, {future}, 300.0).find("in the future"), std::string::npos);
  Report outside = future;
  outside.time_s = 100.0;
  outside.point->y() += 1e6;
  EXPECT_NE(error(tracks, {outside}, 300.0).find("outside it"), std::string::npos);
}

TEST(FlightHistory, WarnsOfTheSameEventTwiceAndOfANoFlyEntry) {
  Fixture f = makeFixture(7);
  const planner::MissionResult r = planner::planMission(f.setup);
  SearchState state = initialState(f.map.prior, r.uavs);
  Report det;
  det.kind = ReportKind::Detection;
  det.uav = 1;
  det.point = r.uavs[0].track[3].xy;
  det.time_s = r.uavs[0].track[3].time_s;
  // A track through the centre of the first no-fly box.
  const auto& box = f.map.obstacles.front().outer;
  FlownTrack t;
  t.uav = 1;
  t.source = "flown.csv";
  const Eigen::Vector2d centre = 0.5 * (box[0] + box[2]);
  t.points = {{0.0, r.uavs[0].track[0].xy, {0.0, 0.0}}, {60.0, centre, {0.0, 0.0}}};
  const UpdateSummary s = applyUpdate(state, f.context(), {t}, {det, det}, 120.0, 3);
  EXPECT_EQ(s.reports.size(), 1u);
  bool twice = false, zone = false;
  for (const auto& w : s.warnings) {
    twice = twice || w.find("given twice") != std::string::npos;
    zone = zone || (w.find("UAV 1 enters no-fly zone 1") != std::string::npos &&
                    w.find("still used") != std::string::npos);
  }
  EXPECT_TRUE(twice);
  EXPECT_TRUE(zone);
  // Given again in a later update, it is not applied again.
  const UpdateSummary again = applyUpdate(state, f.context(), {}, {det}, 130.0, 3);
  EXPECT_TRUE(again.reports.empty());
}

}  // namespace
}  // namespace deroa::feedback
