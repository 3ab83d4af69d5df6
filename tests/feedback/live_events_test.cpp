// SPDX-License-Identifier: MIT
// The JSON lines of deroa update --follow.
#include "deroa/feedback/live_events.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "deroa/geometry/error.hpp"

#include "feedback_test_support.hpp"

namespace deroa::feedback {
namespace {

using ::testing::HasSubstr;

const MissionClock kClock{1714557600.0};  // 2024-05-01T10:00:00Z

LiveEvent parse(const std::string& line) {
  return parseLiveEvent(line, "stdin line 7", test::utm31n(), kClock);
}

std::string error(const std::string& line) {
  try {
    parse(line);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(LiveEvents, APositionIsConvertedToTheMapCrsWithItsTime) {
  const LiveEvent ev = parse(
      R"({"type": "position", "uav": 3, "time": "2024-05-01T10:10:00Z", "lat": 42.51, "lon": 1.54})");
  ASSERT_TRUE(ev.is_position);
  EXPECT_EQ(ev.position.uav, 3);
  ASSERT_EQ(ev.position.points.size(), 1u);
  EXPECT_DOUBLE_EQ(ev.position.points[0].time_s, 600.0);
  const Eigen::Vector2d expected = test::osrUtm31n({1.54, 42.51});
  EXPECT_LT((ev.position.points[0].xy - expected).norm(), 1e-3);
}

TEST(LiveEvents, ReportsCarryTheirKeys) {
  const LiveEvent s = parse(
      R"({"type": "searched", "team": "dogs", "time_s": 30, "lat": 42.5, "lon": 1.5, "radius_m": 300, "p_d": 0.6, "confidence": 0.5})");
  ASSERT_FALSE(s.is_position);
  EXPECT_EQ(s.report.kind, ReportKind::Searched);
  EXPECT_EQ(s.report.team, "dogs");
  EXPECT_DOUBLE_EQ(*s.report.p_d, 0.6);
  EXPECT_DOUBLE_EQ(s.report.radius_m, 300.0);
  EXPECT_DOUBLE_EQ(s.report.confidence, 0.5);
  ASSERT_TRUE(s.report.point);
  const LiveEvent f = parse(R"({"type": "failure", "uav": 2, "time_s": 900})");
  EXPECT_EQ(f.report.kind, ReportKind::Lost);
  EXPECT_EQ(*f.report.uav, 2);
  EXPECT_FALSE(f.report.point);
}

TEST(LiveEvents, EveryBadLineNamesItsLineAndKey) {
  struct Case {
    const char* line;
    const char* must_contain;
  };
  for (
      const Case& c : {
          Case{"not json", "is not a JSON object"},
          Case{"8e8899", "is not a JSON object"},  // beyond a double (found by the fuzzer)
          Case{"[1, 2]", "is not a JSON object"},
          Case{R"({"uav": 1})", "key 'type' is missing"},
          Case{R"({"type": "sighting", "time_s": 1, "team": "a"})", "key 'type' must be"},
          Case{R"({"type": "position", "time_s": 1, "lat": 42.5, "lon": 1.5})", "key 'uav'"},
          Case{R"({"type": "position", "uav": 0, "time_s": 1, "lat": 42.5, "lon": 1.5})",
               "key 'uav' must be a UAV id"},
          Case{R"({"type": "position", "uav": 1, "lat": 42.5, "lon": 1.5})", "time_s"},
          Case{R"({"type": "position", "uav": 1, "time_s": -5, "lat": 42.5, "lon": 1.5})",
               "before the mission start"},
          Case{R"({"type": "position", "uav": 1, "time_s": 5, "lat": 95, "lon": 1.5})", "latitude"},
          Case{R"({"type": "position", "uav": 1, "time_s": 5, "lon": 1.5})",
               "key 'lat' is missing"},
          Case{R"({"type": "detection", "time_s": 5, "lat": 42.5, "lon": 1.5})", "'team'"},
          Case{R"({"type": "lost", "team": "x", "time_s": 5})", "names its UAV"},
          Case{R"({"type": "detection", "uav": 1, "time_s": 5})", "key 'lat' is missing"},
          Case{
              R"({"type": "clue", "uav": 1, "time_s": 5, "lat": 42.5, "lon": 1.5, "confidence": 2})",
              "key 'confidence'"},
          Case{
              R"({"type": "searched", "uav": 1, "time_s": 5, "lat": 42.5, "lon": 1.5, "radius_m": 9})",
              "key 'p_d'"},
          Case{
              R"({"type": "searched", "uav": 1, "time_s": 5, "lat": 42.5, "lon": 1.5, "p_d": 0.5})",
              "key 'radius_m'"},
          Case{R"({"type": "position", "uav": 1, "time_s": "5", "lat": 42.5, "lon": 1.5})",
               "key 'time_s' must be a finite number"},
      }) {
    const std::string e = error(c.line);
    EXPECT_THAT(e, HasSubstr("stdin line 7")) << c.line;
    EXPECT_THAT(e, HasSubstr(c.must_contain)) << c.line << " -> " << e;
  }
}

}  // namespace
}  // namespace deroa::feedback
