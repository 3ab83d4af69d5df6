// SPDX-License-Identifier: MIT
#include <fstream>

#include <gtest/gtest.h>

#include "deroa/geometry/error.hpp"
#include "deroa/planner/planner.hpp"

#include "planner_test_support.hpp"

namespace deroa::planner {
namespace {

/// Expects parseMissionConfig to throw InputError whose message contains every `needle`.
void expectBad(const std::string& yaml, const std::vector<std::string>& needles) {
  try {
    validateConfig(parseMissionConfig(yaml, "mission.yaml"), "mission.yaml");
    ADD_FAILURE() << "no InputError for:\n" << yaml;
  } catch (const InputError& e) {
    const std::string msg = e.what();
    for (const auto& n : needles) {
      EXPECT_NE(msg.find(n), std::string::npos) << "message '" << msg << "' lacks '" << n << "'";
    }
    EXPECT_EQ(msg.find('\n'), std::string::npos) << "one line";
  }
}

TEST(PlannerConfig, DefaultsFollowThePaper) {
  const MissionConfig c = parseMissionConfig("{}\n", "defaults.yaml");
  EXPECT_EQ(c.uav_count, 10);
  EXPECT_NEAR(c.speed_mps * 3.6, 80.0, 1e-12);
  EXPECT_NEAR(footprintShape(c).semi_minor_m, 5000.0, 1e-6);  // 5000 m · tan 45°
  EXPECT_NEAR(footprintShape(c).semi_major_m, 5000.0, 1e-6);
  EXPECT_NEAR(c.endurance_s, 5 * 3600.0, 1e-9);
  EXPECT_DOUBLE_EQ(c.detection.p_d, 0.9);
  EXPECT_DOUBLE_EQ(c.detection.p_fa, 0.05);
  EXPECT_DOUBLE_EQ(c.high_probability_threshold, 0.6);
  EXPECT_DOUBLE_EQ(c.planner.weights_inside.beta3, 0.3);
  EXPECT_DOUBLE_EQ(c.planner.weights_outside.beta4, 0.7);
  EXPECT_EQ(c.fault_mode, FaultMode::None);
  EXPECT_EQ(c.turns.maxTurnDeg(), 45);
  EXPECT_EQ(c.step_time, StepTime::Distance);
}

TEST(PlannerConfig, ReadsTheVehicleKeys) {
  for (const int deg : {45, 90, 135, 180}) {
    const MissionConfig c = parseMissionConfig(
        "fleet: {max_turn_deg: " + std::to_string(deg) + ", step_time: uniform}\n", "m.yaml");
    EXPECT_EQ(c.turns.maxTurnDeg(), deg);
    EXPECT_EQ(c.step_time, StepTime::Uniform);
  }
  EXPECT_EQ(parseMissionConfig("fleet: {step_time: distance}\n", "m.yaml").step_time,
            StepTime::Distance);
  EXPECT_EQ(parseMissionConfig("mission: {separation_m: 0}\n", "m.yaml").separation_m, 0.0);
}

TEST(PlannerConfig, ReadsEveryKey) {
  const std::string yaml = R"(
seed: 42
fleet:
  count: 3
  starts: [[1, 2], [5, 6], [9, 9]]
  start_heading_deg: 90
  speed_kmh: 72
  altitude_m: 3000
  endurance_h: 4
sensor:
  half_angle_deg: 30
  tilt_deg: 15
  p_d: 0.8
  p_fa: 0.1
mission:
  duration_steps: 120
  separation_m: 1500
  comm_range_m: 30000
  targets: 7
  high_probability_threshold: 0.5
planner:
  horizon: 10
  population: 20
  generations: 15
  mutation_factor: 0.6
  crossover_rate: 0.8
  steps_per_cycle: 2
  weights:
    inside: {communication: 0.1, energy: 0.4, coverage: 0.5}
    outside: {communication: 0.3, energy: 0.1, coverage: 0.6}
faults:
  mode: scheduled
  scheduled: [{uav: 3, minute: 20}, {uav: 1, minute: 5.5}]
)";
  const MissionConfig c = parseMissionConfig(yaml, "m.yaml");
  EXPECT_EQ(c.seed, 42U);
  EXPECT_EQ(c.uav_count, 3);
  ASSERT_EQ(c.starts.size(), 3U);
  EXPECT_EQ(c.starts[1], (geometry::Cell{5, 6}));
  EXPECT_EQ(c.start_heading, 2);
  EXPECT_NEAR(c.speed_mps, 20.0, 1e-12);
  EXPECT_NEAR(c.endurance_s, 4 * 3600.0, 1e-9);
  EXPECT_FALSE(c.sensor_radius_m.has_value());
  EXPECT_DOUBLE_EQ(c.tilt_deg, 15.0);
  EXPECT_FALSE(c.duration_s.has_value());
  EXPECT_EQ(c.duration_steps.value_or(0), 120);
  EXPECT_EQ(c.planner.horizon, 10);
  EXPECT_EQ(c.planner.steps_per_cycle, 2);
  EXPECT_DOUBLE_EQ(c.planner.weights_outside.beta2, 0.3);
  EXPECT_EQ(c.fault_mode, FaultMode::Scheduled);
  ASSERT_EQ(c.scheduled_faults.size(), 2U);
  EXPECT_EQ(c.scheduled_faults[0].uav, 3);
  EXPECT_DOUBLE_EQ(c.scheduled_faults[0].time_s, 1200.0);
  EXPECT_DOUBLE_EQ(c.scheduled_faults[1].time_s, 330.0);
  const MissionConfig r = parseMissionConfig(
      "sensor: {radius_m: 800}\nfaults: {mode: random, rate_per_hour: 0.3}\n", "m.yaml");
  EXPECT_NEAR(footprintShape(r).semi_major_m, 800.0, 1e-12);
  EXPECT_EQ(r.fault_mode, FaultMode::Random);
}

TEST(PlannerConfig, TerrainFollowingDefaultsToAFifthOfTheAltitudeAndIsOffForAmsl) {
  EXPECT_DOUBLE_EQ(terrainFollowingM(parseMissionConfig("fleet: {altitude_m: 250}\n", "m.yaml")),
                   50.0);
  EXPECT_DOUBLE_EQ(terrainFollowingM(parseMissionConfig(
                       "fleet: {altitude_m: 250, terrain_following_m: 30}\n", "m.yaml")),
                   30.0);
  EXPECT_DOUBLE_EQ(terrainFollowingM(parseMissionConfig(
                       "fleet: {altitude_m: 250, terrain_following_m: 0}\n", "m.yaml")),
                   0.0);
  EXPECT_DOUBLE_EQ(
      terrainFollowingM(parseMissionConfig("fleet: {altitude_m: 2500, altitude_reference: amsl, "
                                           "terrain_following_m: 30}\n",
                                           "m.yaml")),
      0.0);
  expectBad("fleet: {terrain_following_m: -1}\n", {"fleet.terrain_following_m", ">= 0"});
  expectBad("fleet: {terrain_following_m: high}\n", {"fleet.terrain_following_m", "number"});
}

TEST(PlannerConfig, UnknownKeysAreErrorsWithPosition) {
  expectBad("fleet:\n  count: 3\n  colour: red\n", {"mission.yaml:3:3", "fleet.colour", "unknown"});
  expectBad("seeed: 3\n", {"mission.yaml:1:1", "'seeed'", "unknown"});
  expectBad("planner:\n  weights:\n    inside: {comm: 0.2}\n", {"planner.weights.inside.comm"});
  expectBad("faults:\n  scheduled: [{uav: 1, minute: 2, when: 3}]\n", {"faults.scheduled[0].when"});
}

TEST(PlannerConfig, BadValuesNameTheKey) {
  expectBad("fleet: {count: 0}\n", {"mission.yaml:1:16", "fleet.count", ">= 1"});
  expectBad("fleet: {count: -2}\n", {"fleet.count"});
  expectBad("fleet: {count: many}\n", {"fleet.count", "integer", "many"});
  expectBad("mission: {duration_min: 0}\n", {"mission.duration_min"});
  expectBad("mission: {duration_min: -5}\n", {"mission.duration_min"});
  expectBad("mission: {duration_steps: 0}\n", {"mission.duration_steps"});
  expectBad("mission: {duration_min: 301}\n", {"mission.duration_min", "endurance"});
  expectBad("fleet: {endurance_h: 1}\nmission: {duration_min: 90}\n",
            {"mission.duration_min", "fleet.endurance_h"});
  expectBad("mission: {separation_m: 5000, comm_range_m: 5000}\n",
            {"mission.separation_m", "comm_range_m"});
  expectBad("mission: {separation_m: 6000, comm_range_m: 5000}\n", {"mission.separation_m"});
  expectBad("sensor: {p_d: 1.2}\n", {"sensor.p_d", "1.2"});
  expectBad("sensor: {p_fa: -0.1}\n", {"sensor.p_fa"});
  // A sensor that carries no information: the posterior would equal the prior everywhere.
  expectBad("sensor: {p_d: 1, p_fa: 1}\n", {"sensor.p_d", "(1)", "greater than 'sensor.p_fa' (1)"});
  expectBad("sensor: {p_d: 0, p_fa: 0}\n", {"sensor.p_d", "greater than 'sensor.p_fa'"});
  expectBad("sensor: {p_d: 0.3, p_fa: 0.5}\n", {"sensor.p_d", "(0.3)", "(0.5)"});
  expectBad("mission: {high_probability_threshold: 2}\n", {"mission.high_probability_threshold"});
  expectBad("planner: {crossover_rate: 1.5}\n", {"planner.crossover_rate"});
  expectBad("planner: {horizon: 0}\n", {"planner.horizon"});
  expectBad("planner: {population: 0}\n", {"planner.population"});
  expectBad("planner: {steps_per_cycle: 9}\n", {"planner.steps_per_cycle"});
  expectBad("sensor: {radius_m: 100, half_angle_deg: 30}\n", {"sensor.half_angle_deg", "radius_m"});
  expectBad("sensor: {half_angle_deg: 60, tilt_deg: 40}\n", {"sensor.tilt_deg", "90"});
  expectBad("fleet: {start_heading_deg: 30}\n", {"fleet.start_heading_deg", "45"});
  expectBad("fleet: {max_climb_deg: 0}\n", {"fleet.max_climb_deg", "> 0 and <= 90"});
  expectBad("fleet: {max_climb_deg: 95}\n", {"fleet.max_climb_deg", "found 95"});
  expectBad("fleet: {max_turn_deg: 60}\n", {"mission.yaml:1:23", "fleet.max_turn_deg", "found 60"});
  expectBad("fleet: {max_turn_deg: 0}\n", {"fleet.max_turn_deg", "45, 90, 135 or 180"});
  expectBad("fleet: {max_turn_deg: 225}\n", {"fleet.max_turn_deg"});
  expectBad("fleet: {max_turn_deg: left}\n", {"fleet.max_turn_deg", "number"});
  expectBad("fleet: {step_time: fast}\n", {"fleet.step_time", "distance", "uniform", "'fast'"});
  expectBad("mission: {separation_m: -1}\n", {"mission.separation_m"});
  expectBad("fleet: {count: 2, starts: [[1, 1]]}\n", {"fleet.starts", "fleet.count"});
  expectBad("fleet: {starts: [[1, 1], [2]]}\n", {"fleet.starts[1]"});
  expectBad("faults: {mode: sometimes}\n", {"faults.mode", "sometimes"});
  expectBad("faults: {mode: random}\n", {"faults.rate_per_hour"});
  expectBad("fleet: {count: 2}\nfaults: {scheduled: [{uav: 3, minute: 1}]}\n",
            {"faults.scheduled[0].uav"});
  expectBad("fleet: [1, 2]\n", {"fleet", "mapping"});
  expectBad("fleet: {count: 3\n", {"mission.yaml:", "YAML"});
}

TEST(PlannerConfig, MissingFileNamesIt) {
  try {
    loadMissionConfig("/nonexistent/dir/mission.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/mission.yaml"), std::string::npos);
  }
  const auto path = std::filesystem::path(::testing::TempDir()) / "planner_mission.yaml";
  {
    std::ofstream out(path);
    out << "fleet:\n  count: 2\n  wings: 4\n";
  }
  try {
    loadMissionConfig(path);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path.string() + ":3:3"), std::string::npos) << e.what();
  }
}

TEST(PlannerConfig, ADirectoryIsRefusedNotPlannedWithDefaults) {
  const auto dir = std::filesystem::path(::testing::TempDir()) / "planner_mission_dir.yaml";
  std::filesystem::create_directories(dir);
  try {
    loadMissionConfig(dir);
    FAIL() << "a directory loaded as a mission";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), dir.string() + ": is a directory, expected a YAML file");
  }
}

TEST(PlannerConfig, AnEmptyFileIsRefusedNotPlannedWithDefaults) {
  for (const char* text : {"", "\n", "# only a comment\n", "---\n"}) {
    expectBad(text, {"mission.yaml", "is empty", "'{}' takes every default"});
  }
  EXPECT_EQ(parseMissionConfig("{}\n", "m.yaml").uav_count, 10) << "{} still means the defaults";
}

TEST(PlannerConfig, AKeyGivenTwiceNamesTheSecondAndTheFirstLine) {
  expectBad("fleet: {count: 2}\nfleet: {count: 3}\n",
            {"mission.yaml:2:1:", "key 'fleet' is given twice (first at line 1)"});
  expectBad("seed: 1\nfleet:\n  count: 2\n  speed_kmh: 80\n  count: 3\n",
            {"mission.yaml:5:3:", "key 'fleet.count' is given twice (first at line 3)"});
  expectBad(
      "faults:\n  scheduled:\n    - {uav: 1, at_min: 5, at_min: 6}\n",
      {"mission.yaml:3:", "key 'faults.scheduled[0].at_min' is given twice (first at line 3)"});
}

TEST(PlannerConfig, ValidateMissionChecksTheMap) {
  PlanningMap map = test::randomMap(10, 12, 1);
  map.obstacle(4, 4) = 1;
  MissionConfig c = test::smallConfig(2);
  auto expectInvalid = [&](const MissionConfig& cfg, const std::string& needle) {
    try {
      setUpMission(cfg, map, "m.yaml");
      ADD_FAILURE() << "accepted; expected " << needle;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("m.yaml"), std::string::npos);
    }
  };
  c.starts = {{1, 1}, {4, 4}};
  expectInvalid(c, "fleet.starts[1]");
  c.starts = {{1, 1}, {10, 4}};
  expectInvalid(c, "off the map");
  c.starts = {{1, 1}, {-1, 4}};
  expectInvalid(c, "fleet.starts[1]");
  c.starts = {{1, 1}, {1, 2}};  // 1 km apart, d_1 = 1.5 km
  expectInvalid(c, "mission.separation_m");
  c.starts = {{1, 1}, {6, 6}};
  EXPECT_NO_THROW(setUpMission(c, map, "m.yaml"));
  c.starts.clear();
  c.bases = {Eigen::Vector2d(0.0, 0.0)};
  expectInvalid(c, "fleet.base_xy");
  c.bases.clear();
  c.uav_count = 0;
  expectInvalid(c, "fleet.count");
  c.uav_count = 2;
  c.comm_range_m = 2000.0;  // d_1 = 1500 m: too small a margin for one step
  expectInvalid(c, "mission.comm_range_m");
  c.uav_count = 1;  // ... which a single UAV never needs
  c.starts = {{6, 6}};
  EXPECT_NO_THROW(setUpMission(c, map, "m.yaml"));
  c.uav_count = 2;
  c.starts.clear();
  c.comm_range_m = 20000.0;
  c.duration_s.reset();
  c.duration_steps = 1000;  // 1000 · 45 s > 5 h
  expectInvalid(c, "mission.duration_steps");
  c.duration_steps = 100;
  EXPECT_NO_THROW(setUpMission(c, map, "m.yaml"));
  map.prior(3, 3) = std::numeric_limits<float>::quiet_NaN();
  expectInvalid(c, "[3, 3]");
}

TEST(PlannerConfig, StartsSpreadFromBaseOnFreeCells) {
  PlanningMap map = test::randomMap(20, 20, 2);
  for (int r = 8; r <= 11; ++r) {
    for (int c = 8; c <= 11; ++c) {
      map.obstacle(r, c) = 1;
    }
  }
  MissionConfig c = test::smallConfig(5);
  c.separation_m = 2000.0;
  const auto starts = setUpMission(c, map, "m.yaml").starts;
  ASSERT_EQ(starts.size(), 5U);
  for (std::size_t i = 0; i < starts.size(); ++i) {
    EXPECT_EQ(map.obstacle(starts[i]), 0);
    for (std::size_t j = 0; j < i; ++j) {
      EXPECT_GE((geometry::cellCenter(map.prior.spec(), starts[i]) -
                 geometry::cellCenter(map.prior.spec(), starts[j]))
                    .norm(),
                2000.0);
    }
  }
}

}  // namespace
}  // namespace deroa::planner
