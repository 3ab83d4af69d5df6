// SPDX-License-Identifier: MIT
#include <cmath>
#include <random>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "deroa/feedback/flight_log.hpp"
#include "deroa/geometry/crs_transform.hpp"
#include "deroa/geometry/polygon.hpp"

#include "feedback_test_support.hpp"
#include "test_support.hpp"

namespace deroa::feedback {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

const MissionClock kNoStart{};
const MissionClock kStart{1714557600.0};  // 2024-05-01T10:00:00Z

// A regular n-gon around `centre` in the map CRS, counter-clockwise (clockwise for a hole).
geometry::Ring ngon(const Eigen::Vector2d& centre, double radius, int n, bool clockwise) {
  geometry::Ring ring;
  for (int i = 0; i < n; ++i) {
    const double a = (clockwise ? -1.0 : 1.0) * 2.0 * M_PI * i / n;
    ring.push_back(centre + radius * Eigen::Vector2d(std::cos(a), std::sin(a)));
  }
  return ring;
}

std::vector<Report> randomReports(std::mt19937_64& rng) {
  std::vector<Report> reports(static_cast<std::size_t>(test::uniformInt(rng, 1, 8)));
  for (Report& r : reports) {
    r.kind = static_cast<ReportKind>(test::uniformInt(rng, 0, 4));
    r.time_s = std::round(test::uniform(rng, 0.0, 5000.0) * 1000.0) / 1000.0;
    const bool by_uav = r.kind == ReportKind::Lost || r.kind == ReportKind::Landed ||
                        test::uniformInt(rng, 0, 1) == 0;
    if (by_uav) r.uav = test::uniformInt(rng, 1, 9);
    if (!by_uav || test::uniformInt(rng, 0, 3) == 0) r.team = "team \"Bravo\", dogs";
    r.confidence = test::uniformInt(rng, 0, 2) == 0 ? 1.0 : test::uniform(rng, 0.05, 1.0);
    const bool lost = r.kind == ReportKind::Lost || r.kind == ReportKind::Landed;
    const int where = lost ? test::uniformInt(rng, 0, 1) : test::uniformInt(rng, 1, 2);
    if (where == 1) {  // a point
      r.point_lon_lat =
          Eigen::Vector2d(test::uniform(rng, 1.0, 2.0), test::uniform(rng, 42.0, 43.0));
      r.point = geometry::fromLonLat({*r.point_lon_lat}, test::utm31n())[0];
      if (r.kind == ReportKind::Searched || test::uniformInt(rng, 0, 1) == 0) {
        r.radius_m = test::uniform(rng, 1.0, 300.0);
      }
    } else if (where == 2) {  // an area of one or two polygons, some with a hole
      const int polygons = test::uniformInt(rng, 1, 2);
      for (int i = 0; i < polygons; ++i) {
        const Eigen::Vector2d c(test::uniform(rng, 380000, 420000),
                                test::uniform(rng, 4650000, 4750000));
        const double radius = test::uniform(rng, 50.0, 2000.0);
        geometry::Polygon p;
        p.outer = ngon(c, radius, test::uniformInt(rng, 3, 12), false);
        if (test::uniformInt(rng, 0, 2) == 0) p.holes.push_back(ngon(c, radius / 3, 5, true));
        r.area.push_back(geometry::validatedPolygon(p, "test"));
      }
    }
    if (r.kind == ReportKind::Searched || test::uniformInt(rng, 0, 4) == 0) {
      r.p_d = test::uniform(rng, 0.1, 1.0);
    }
  }
  return reports;
}

void expectSameReports(const std::vector<Report>& got, const std::vector<Report>& want,
                       double time_tolerance_s) {
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    const Report& g = got[i];
    const Report& w = want[i];
    EXPECT_EQ(g.kind, w.kind) << i;
    EXPECT_NEAR(g.time_s, w.time_s, time_tolerance_s);
    EXPECT_EQ(g.uav, w.uav);
    EXPECT_EQ(g.team, w.team);
    EXPECT_EQ(g.confidence, w.confidence);
    EXPECT_EQ(g.radius_m, w.radius_m);
    EXPECT_EQ(g.p_d, w.p_d);
    ASSERT_EQ(g.point.has_value(), w.point.has_value()) << i;
    if (w.point) {
      EXPECT_NEAR((*g.point - *w.point).norm(), 0.0, 1e-6);
      EXPECT_NEAR((*g.point_lon_lat - *w.point_lon_lat).norm(), 0.0, 1e-12);
    }
    ASSERT_EQ(g.area.size(), w.area.size()) << i;
    for (std::size_t k = 0; k < w.area.size(); ++k) {
      ASSERT_EQ(g.area[k].outer.size(), w.area[k].outer.size());
      ASSERT_EQ(g.area[k].holes.size(), w.area[k].holes.size());
      for (std::size_t v = 0; v < w.area[k].outer.size(); ++v) {
        EXPECT_LT((g.area[k].outer[v] - w.area[k].outer[v]).norm(), 1e-6);
      }
      for (std::size_t h = 0; h < w.area[k].holes.size(); ++h) {
        ASSERT_EQ(g.area[k].holes[h].size(), w.area[k].holes[h].size());
        for (std::size_t v = 0; v < w.area[k].holes[h].size(); ++v) {
          EXPECT_LT((g.area[k].holes[h][v] - w.area[k].holes[h][v]).norm(), 1e-6);
        }
      }
    }
  }
}

TEST(Reports, GeoJsonWrittenIsReadBackIdenticallyOnRandomReports) {
  test::TempDir dir;
  std::mt19937_64 rng(42);
  for (int round = 0; round < 40; ++round) {
    const auto reports = randomReports(rng);
    const MissionClock& clock = round % 2 == 0 ? kStart : kNoStart;
    test::writeFile(dir / "reports.geojson", reportsGeoJson(reports, test::utm31n(), clock));
    const auto back = readReports(dir / "reports.geojson", test::utm31n(), clock);
    expectSameReports(back, reports, 1e-9);
    for (std::size_t i = 0; i < back.size(); ++i) {
      EXPECT_THAT(back[i].source, AllOf(HasSubstr("reports.geojson"),
                                        HasSubstr("feature " + std::to_string(i + 1))));
    }
  }
}

TEST(Reports, IsoTimesAloneGiveTheTimesToTheMillisecond) {
  test::TempDir dir;
  std::mt19937_64 rng(5);
  const auto reports = randomReports(rng);
  auto doc = nlohmann::json::parse(reportsGeoJson(reports, test::utm31n(), kStart));
  for (auto& f : doc["features"]) {
    ASSERT_TRUE(f["properties"].contains("time"));
    f["properties"].erase("time_s");
  }
  test::writeFile(dir / "iso.json", doc.dump());
  expectSameReports(readReports(dir / "iso.json", test::utm31n(), kStart), reports, 1e-3);
}

TEST(Reports, CsvReportsAreRead) {
  test::TempDir dir;
  test::writeFile(dir / "reports.csv",
                  "kind,time_s,time,uav,team,lat,lon,radius_m,confidence,p_d,wkt\n"
                  "detection,12.5,,2,,42.5,1.5,,0.8,,\n"
                  "clue,,2024-05-01T10:01:00Z,,\"Bravo, dogs\",42.6,1.6,25,,,\n"
                  "searched,100,,,Alpha,,,,,0.7,\"POLYGON ((1.5 42.5, 1.51 42.5, 1.51 42.51, 1.5 "
                  "42.51, 1.5 42.5))\"\n"
                  "lost,200,,3,,,,,,,\n");
  const auto reports = readReports(dir / "reports.csv", test::utm31n(), kStart);
  ASSERT_EQ(reports.size(), 4u);
  EXPECT_EQ(reports[0].kind, ReportKind::Detection);
  EXPECT_EQ(reports[0].time_s, 12.5);
  EXPECT_EQ(reports[0].uav, 2);
  EXPECT_EQ(reports[0].confidence, 0.8);
  ASSERT_TRUE(reports[0].point);
  EXPECT_LT((*reports[0].point - test::osrUtm31n({1.5, 42.5})).norm(), 1e-3);
  EXPECT_EQ(reports[1].kind, ReportKind::Clue);
  EXPECT_NEAR(reports[1].time_s, 60.0, 1e-6);
  EXPECT_EQ(reports[1].team, "Bravo, dogs");
  EXPECT_FALSE(reports[1].uav);
  EXPECT_EQ(reports[1].radius_m, 25.0);
  EXPECT_EQ(reports[2].kind, ReportKind::Searched);
  EXPECT_EQ(reports[2].p_d, 0.7);
  ASSERT_EQ(reports[2].area.size(), 1u);
  ASSERT_EQ(reports[2].area[0].outer.size(), 4u);
  EXPECT_LT((reports[2].area[0].outer[0] - test::osrUtm31n({1.5, 42.5})).norm(), 1e-3);
  EXPECT_NEAR(geometry::area(reports[2].area[0]), 820.0 * 1111.0, 0.05 * 820.0 * 1111.0);
  EXPECT_EQ(reports[3].kind, ReportKind::Lost);
  EXPECT_EQ(reports[3].uav, 3);
  EXPECT_FALSE(reports[3].point);
  EXPECT_THAT(reports[3].source, AllOf(HasSubstr("reports.csv"), HasSubstr("row 4")));
}

TEST(Reports, AHeaderOrAnEmptyCollectionGivesNoReport) {
  test::TempDir dir;
  test::writeFile(dir / "none.csv", "kind,time_s,uav,lat,lon\n");
  test::writeFile(dir / "none.geojson", R"({"type":"FeatureCollection","features":[]})");
  EXPECT_TRUE(readReports(dir / "none.csv", test::utm31n(), kNoStart).empty());
  EXPECT_TRUE(readReports(dir / "none.geojson", test::utm31n(), kNoStart).empty());
}

TEST(Reports, EveryErrorNamesTheFileTheFeatureOrRowAndTheKey) {
  const std::string head = "kind,time_s,time,uav,team,lat,lon,radius_m,confidence,p_d,wkt\n";
  const auto feature = [](const std::string& geometry, const std::string& properties) {
    return R"({"type":"FeatureCollection","features":[{"type":"Feature","geometry":)" + geometry +
           R"(,"properties":)" + properties + "}]}";
  };
  const std::string pt = R"({"type":"Point","coordinates":[1.5,42.5]})";
  struct Case {
    std::string name;
    std::string content;
    std::vector<std::string> expected;
    const MissionClock* clock = &kStart;
  };
  const std::vector<Case> cases = {
      {"a.gpx", "<gpx/>", {"extension", ".geojson"}},
      {"empty.geojson", "", {"is empty"}},
      {"nokind.csv", "time_s,uav\n1,1\n", {"header", "'kind'"}},
      {"kind.csv", head + "Detection,1,,1,,42,1,,,,\n", {"row 1", "'kind'", "\"Detection\""}},
      {"time.csv", head + "detection,,,1,,42,1,,,,\n", {"row 1", "'time_s'", "missing"}},
      {"abc.csv",
       head + "clue,1,,1,,42,1,,,,\nclue,abc,,1,,42,1,,,,\n",
       {"row 2", "'time_s'", "\"abc\""}},
      {"iso.csv",
       head + "clue,,2024-05-01T10:00:00Z,1,,42,1,,,,\n",
       {"row 1", "'time'", "start_time"},
       &kNoStart},
      {"early.csv",
       head + "clue,,2024-05-01T09:59:59Z,1,,42,1,,,,\n",
       {"row 1", "'time'", "before the mission start"}},
      {"who.csv", head + "clue,1,,,,42,1,,,,\n", {"row 1", "'uav'", "'team'"}},
      {"lost.csv", head + "lost,1,,,Alpha,,,,,,\n", {"row 1", "'uav'", "lost"}},
      {"where.csv",
       head + "detection,1,,1,,,,,,,\n",
       {"row 1", "'lat'", "'wkt'", "point or an area"}},
      {"half.csv", head + "detection,1,,1,,42,,,,,\n", {"row 1", "'lon'", "missing"}},
      {"searched.csv", head + "searched,1,,1,,42,1,,,0.5,\n", {"row 1", "radius_m > 0"}},
      {"pd.csv", head + "searched,1,,1,,42,1,10,,,\n", {"row 1", "'p_d'", "missing"}},
      {"pd2.csv", head + "searched,1,,1,,42,1,10,,1.5,\n", {"row 1", "'p_d'", "1.5"}},
      {"conf.csv", head + "clue,1,,1,,42,1,,0,,\n", {"row 1", "'confidence'", "(0, 1]"}},
      {"radius.csv", head + "clue,1,,1,,42,1,-2,,,\n", {"row 1", "'radius_m'", "-2"}},
      {"wkt.csv",
       head + "clue,1,,1,,,,,,,\"LINESTRING (1 42, 2 43)\"\n",
       {"row 1", "'wkt'", "LineString"}},
      {"badwkt.csv", head + "clue,1,,1,,,,,,,POLYGON ((1 42\n", {"row 1", "'wkt'", "POLYGON"}},
      {"bowtie.csv",
       head + "clue,1,,1,,,,,,,\"POLYGON ((1 42, 1.1 42.1, 1.1 42, 1 42.1, 1 42))\"\n",
       {"row 1", "'wkt'", "self-intersecting"}},
      {"lat.csv", head + "clue,1,,1,,-95,1,,,,\n", {"row 1", "'lat'", "latitude -95"}},
      {"garbage.geojson", "[1, 2", {"GeoJSON"}},
      {"utm.geojson",
       R"({"type":"FeatureCollection","crs":{"type":"name","properties":{"name":"EPSG:32631"}},)"
       R"("features":[]})",
       {"projected CRS", "WGS 84"}},
      {"kind.geojson", feature(pt, R"({"time_s":1,"uav":1})"), {"feature 1", "'kind'", "missing"}},
      {"line.geojson",
       feature(R"({"type":"LineString","coordinates":[[1,42],[2,43]]})",
               R"({"kind":"clue","time_s":1,"uav":1})"),
       {"feature 1", "'geometry'", "LineString"}},
      {"null.geojson",
       feature("null", R"({"kind":"detection","time_s":1,"uav":1})"),
       {"feature 1", "'geometry'", "missing"}},
      {"uav.geojson",
       feature(pt, R"({"kind":"clue","time_s":1,"uav":"drone"})"),
       {"feature 1", "'uav'", "\"drone\""}},
      {"time.geojson",
       feature(pt, R"({"kind":"clue","time_s":-5,"uav":1})"),
       {"feature 1", "'time_s'", "before the mission start"}},
      {"tiny.geojson",
       feature(R"({"type":"Polygon","coordinates":[[[1,42],[1.1,42],[1,42]]]})",
               R"({"kind":"searched","time_s":1,"uav":1,"p_d":0.5})"),
       {"feature 1", "'geometry'", "fewer than 3"}},
      {"multi.geojson",
       feature(R"({"type":"MultiPolygon","coordinates":[[[[1,42],[1.1,42],[1.1,42.1],[1,42]]],)"
               R"([[[1,42],[1.1,42.1],[1.1,42],[1,42.1],[1,42]]]]})",
               R"({"kind":"searched","time_s":1,"uav":1,"p_d":0.5})"),
       {"feature 1", "'geometry', polygon 2", "self-intersecting"}},
  };
  test::TempDir dir;
  for (const Case& c : cases) {
    const auto path = dir / c.name;
    test::writeFile(path, c.content);
    const std::string message =
        test::inputErrorOf([&] { readReports(path, test::utm31n(), *c.clock); });
    EXPECT_THAT(message, HasSubstr(c.name)) << c.name;
    for (const auto& e : c.expected) EXPECT_THAT(message, HasSubstr(e)) << c.name;
  }
}

}  // namespace
}  // namespace deroa::feedback
