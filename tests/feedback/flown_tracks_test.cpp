// SPDX-License-Identifier: MIT
#include <random>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "deroa/feedback/flight_log.hpp"
#include "deroa/geometry/crs_transform.hpp"

#include "feedback_test_support.hpp"
#include "test_support.hpp"

namespace deroa::feedback {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

const MissionClock kNoStart{};
const MissionClock kStart{1714557600.0};  // 2024-05-01T10:00:00Z

std::vector<FlownTrack> randomTracks(std::mt19937_64& rng) {
  std::vector<FlownTrack> tracks(static_cast<std::size_t>(test::uniformInt(rng, 1, 4)));
  std::vector<Eigen::Vector2d> lon_lat;
  for (FlownTrack& t : tracks) {
    t.uav = test::uniformInt(rng, 1, 12);
    double time = test::uniform(rng, 0.0, 600.0);
    const int n = test::uniformInt(rng, 1, 30);
    for (int k = 0; k < n; ++k) {
      FlownPoint p;
      // Equal times are allowed (a hover logged twice).
      time += test::uniformInt(rng, 0, 5) == 0 ? 0.0 : test::uniform(rng, 0.001, 20.0);
      p.time_s = std::round(time * 1000.0) / 1000.0;
      p.lon_lat = {test::uniform(rng, 1.0, 2.0), test::uniform(rng, 42.0, 43.0)};
      t.points.push_back(p);
      lon_lat.push_back(p.lon_lat);
    }
  }
  const auto xy = geometry::fromLonLat(lon_lat, test::utm31n());
  std::size_t n = 0;
  for (FlownTrack& t : tracks) {
    for (FlownPoint& p : t.points) p.xy = xy[n++];
  }
  return tracks;
}

void expectSameTracks(const std::vector<FlownTrack>& got, const std::vector<FlownTrack>& want,
                      double time_tolerance_s) {
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_EQ(got[i].uav, want[i].uav);
    ASSERT_EQ(got[i].points.size(), want[i].points.size());
    for (std::size_t k = 0; k < got[i].points.size(); ++k) {
      const FlownPoint& g = got[i].points[k];
      const FlownPoint& w = want[i].points[k];
      EXPECT_NEAR(g.time_s, w.time_s, time_tolerance_s);
      EXPECT_NEAR(g.lon_lat.x(), w.lon_lat.x(), 1e-9);
      EXPECT_NEAR(g.lon_lat.y(), w.lon_lat.y(), 1e-9);
      EXPECT_NEAR((g.xy - w.xy).norm(), 0.0, 1e-6);
    }
  }
}

TEST(FlownTracks, GeoJsonWrittenIsReadBackIdenticallyOnRandomTracks) {
  test::TempDir dir;
  std::mt19937_64 rng(7);
  for (int round = 0; round < 40; ++round) {
    const auto tracks = randomTracks(rng);
    const MissionClock& clock = round % 2 == 0 ? kStart : kNoStart;
    const auto path = dir / "flown.geojson";
    const std::string text = flownTracksGeoJson(tracks, clock);
    test::writeFile(path, text);
    const auto back = readFlownTracks(path, test::utm31n(), clock);
    expectSameTracks(back, tracks, 1e-9);
    for (std::size_t i = 0; i < back.size(); ++i) {
      EXPECT_THAT(back[i].source, HasSubstr("feature " + std::to_string(i + 1)));
    }
    const auto doc = nlohmann::json::parse(text);
    EXPECT_EQ(doc["features"][0]["properties"].contains("coordTimes"),
              clock.start_unix_s.has_value());
  }
}

TEST(FlownTracks, CoordTimesAloneGiveTheTimesToTheMillisecond) {
  test::TempDir dir;
  std::mt19937_64 rng(11);
  for (int round = 0; round < 10; ++round) {
    const auto tracks = randomTracks(rng);
    auto doc = nlohmann::json::parse(flownTracksGeoJson(tracks, kStart));
    for (auto& f : doc["features"]) f["properties"].erase("times_s");
    test::writeFile(dir / "iso.json", doc.dump());
    expectSameTracks(readFlownTracks(dir / "iso.json", test::utm31n(), kStart), tracks, 1e-3);
  }
}

TEST(FlownTracks, HandwrittenGpxGivesMissionTimesAndUavIds) {
  test::TempDir dir;
  test::writeFile(dir / "flight.gpx", R"(<?xml version="1.0" encoding="UTF-8"?>
<gpx version="1.1" creator="handwritten" xmlns="http://www.topografix.com/GPX/1/1">
<trk><name>UAV 2</name><trkseg>
<trkpt lat="42.5" lon="1.5"><ele>2100</ele><time>2024-05-01T10:00:05Z</time></trkpt>
<trkpt lat="42.501" lon="1.502"><time>2024-05-01T10:00:12.500Z</time></trkpt>
</trkseg><trkseg>
<trkpt lat="42.502" lon="1.504"><time>2024-05-01T12:00:20+02:00</time></trkpt>
</trkseg></trk>
<trk><name>uav-7</name><trkseg>
<trkpt lat="42.6" lon="1.6"><time>2024-05-01T10:01:00Z</time></trkpt>
</trkseg></trk>
</gpx>
)");
  const auto tracks = readFlownTracks(dir / "flight.gpx", test::utm31n(), kStart);
  ASSERT_EQ(tracks.size(), 2u);
  EXPECT_EQ(tracks[0].uav, 2);
  EXPECT_EQ(tracks[1].uav, 7);
  ASSERT_EQ(tracks[0].points.size(), 3u);
  ASSERT_EQ(tracks[1].points.size(), 1u);
  EXPECT_NEAR(tracks[0].points[0].time_s, 5.0, 1e-6);
  EXPECT_NEAR(tracks[0].points[1].time_s, 12.5, 1e-5);
  EXPECT_NEAR(tracks[0].points[2].time_s, 20.0, 1e-6);
  EXPECT_NEAR(tracks[1].points[0].time_s, 60.0, 1e-6);
  EXPECT_EQ(tracks[0].points[1].lon_lat, Eigen::Vector2d(1.502, 42.501));
  EXPECT_THAT(tracks[1].source, AllOf(HasSubstr("flight.gpx"), HasSubstr("track 2")));
  // GPX times are ISO 8601: without a mission start they cannot be read.
  EXPECT_THAT(
      test::inputErrorOf([&] { readFlownTracks(dir / "flight.gpx", test::utm31n(), kNoStart); }),
      AllOf(HasSubstr("flight.gpx"), HasSubstr("track 1, point 1"), HasSubstr("'time'"),
            HasSubstr("start_time")));
}

TEST(FlownTracks, CsvOfTheExportLayoutIsRead) {
  test::TempDir dir;
  test::writeFile(dir / "export.csv",
                  "uav,seq,time_s,x,y,lat,lon,alt_amsl_m,alt_above_home_m,ground_m\n"
                  "1,0,0.000,1,2,42.500000000,1.500000000,2100.0,50.0,2050.0\n"
                  "1,1,12.250,1,2,42.510000000,1.510000000,,,\n"
                  "\"2\",0,3.000,1,2,\"42.400000000\",1.400000000,,,\n");
  const auto tracks = readFlownTracks(dir / "export.csv", test::utm31n(), kNoStart);
  ASSERT_EQ(tracks.size(), 2u);
  EXPECT_EQ(tracks[0].uav, 1);
  EXPECT_EQ(tracks[1].uav, 2);
  ASSERT_EQ(tracks[0].points.size(), 2u);
  EXPECT_EQ(tracks[0].points[1].time_s, 12.25);
  EXPECT_EQ(tracks[0].points[1].lon_lat, Eigen::Vector2d(1.51, 42.51));
  EXPECT_EQ(tracks[1].points[0].lon_lat, Eigen::Vector2d(1.4, 42.4));
  EXPECT_THAT(tracks[1].source, AllOf(HasSubstr("export.csv"), HasSubstr("rows 3-3")));
}

TEST(FlownTracks, CsvIsoTimesCountFromTheMissionStart) {
  test::TempDir dir;
  test::writeFile(dir / "iso.csv",
                  "time,lon,lat,uav\n"
                  "2024-05-01T10:00:30Z,1.5,42.5,UAV 3\n"
                  "\"2024-05-01 10:01:00.5+00:00\",1.6,42.6,UAV 3\n");
  const auto tracks = readFlownTracks(dir / "iso.csv", test::utm31n(), kStart);
  ASSERT_EQ(tracks.size(), 1u);
  EXPECT_EQ(tracks[0].uav, 3);
  EXPECT_NEAR(tracks[0].points[0].time_s, 30.0, 1e-6);
  EXPECT_NEAR(tracks[0].points[1].time_s, 60.5, 1e-6);
}

TEST(FlownTracks, PositionsMatchAnIndependentProjConversionToUtm31n) {
  test::TempDir dir;
  std::mt19937_64 rng(3);
  std::string csv = "uav,time_s,lat,lon\n";
  std::vector<Eigen::Vector2d> lon_lat;
  for (int k = 0; k < 50; ++k) {
    lon_lat.emplace_back(test::uniform(rng, 0.0, 6.0), test::uniform(rng, 40.0, 45.0));
    char row[128];
    std::snprintf(row, sizeof row, "1,%d,%.12f,%.12f\n", k, lon_lat.back().y(), lon_lat.back().x());
    csv += row;
  }
  test::writeFile(dir / "utm.csv", csv);
  const auto tracks = readFlownTracks(dir / "utm.csv", test::utm31n(), kNoStart);
  ASSERT_EQ(tracks.size(), 1u);
  ASSERT_EQ(tracks[0].points.size(), lon_lat.size());
  for (std::size_t k = 0; k < lon_lat.size(); ++k) {
    const Eigen::Vector2d want = test::osrUtm31n(tracks[0].points[k].lon_lat);
    EXPECT_LT((tracks[0].points[k].xy - want).norm(), 1e-3) << k;
    EXPECT_NEAR(tracks[0].points[k].lon_lat.x(), lon_lat[k].x(), 1e-11);
  }
}

struct BadCase {
  std::string name;                    ///< file name, its extension picks the reader
  std::optional<std::string> content;  ///< nullopt: a folder of that name
  std::vector<std::string> expected;   ///< substrings of the message besides the file name
  const MissionClock* clock = &kStart;
};

TEST(FlownTracks, EveryErrorNamesTheFileTheTrackOrRowAndTheKey) {
  const std::string line = R"({"type":"FeatureCollection","features":[{"type":"Feature",)";
  const std::vector<BadCase> cases = {
      {"a.txt", "x", {"extension", ".gpx"}},
      {"empty.csv", "", {"is empty"}},
      {"dir.csv", std::nullopt, {"is a directory"}},
      {"header.csv", "uav,time_s,lat,lon\n", {"no flown track"}},
      {"nolat.csv", "uav,time_s,lon\n1,0,1\n", {"header", "'lat'"}},
      {"notime.csv", "uav,lat,lon\n1,42,1\n", {"header", "'time_s'"}},
      {"abc.csv",
       "uav,time_s,lat,lon\n1,0,42,1\n1,abc,42,1\n",
       {"row 2", "'time_s'", "number of seconds", "\"abc\""}},
      {"inf.csv", "uav,time_s,lat,lon\n1,inf,42,1\n", {"row 1", "'time_s'", "inf"}},
      {"neg.csv",
       "uav,time_s,lat,lon\n1,-1,42,1\n",
       {"row 1", "'time_s'", "before the mission start"}},
      {"back.csv",
       "uav,time_s,lat,lon\n1,5,42,1\n1,4,42,1\n",
       {"row 2", "'time_s'", "backwards", "row 1"}},
      {"uav0.csv", "uav,time_s,lat,lon\n0,0,42,1\n", {"row 1", "'uav'", "\"0\""}},
      {"uavx.csv", "uav,time_s,lat,lon\n1,0,42,1\nfoo,1,42,1\n", {"row 2", "'uav'", "\"foo\""}},
      {"nouav.csv", "uav,time_s,lat,lon\n,0,42,1\n", {"row 1", "'uav'", "missing"}},
      {"lat.csv", "uav,time_s,lat,lon\n1,0,91,1\n", {"row 1", "'lat'", "latitude 91"}},
      {"lon.csv", "uav,time_s,lat,lon\n1,0,42,181\n", {"row 1", "'lon'", "longitude 181"}},
      {"iso.csv",
       "uav,time,lat,lon\n1,2024-05-01T10:00:00Z,42,1\n",
       {"row 1", "'time'", "start_time"},
       &kNoStart},
      {"badiso.csv",
       "uav,time,lat,lon\n1,2024-02-30T10:00:00Z,42,1\n",
       {"row 1", "'time'", "ISO 8601", "2024-02-30"}},
      {"nothing.geojson", R"({"type":"FeatureCollection","features":[]})", {"no flown track"}},
      {"garbage.geojson", "{not json", {"GeoJSON"}},
      {"null.geojson",
       (line + R"("geometry":null,"properties":{"uav":1,"times_s":[0]}}]})"),
       {"feature 1", "'geometry'", "null"}},
      {"nouav.geojson",
       (line +
        R"("geometry":{"type":"Point","coordinates":[1,42]},"properties":{"times_s":[0]}}]})"),
       {"feature 1", "'uav'", "missing"}},
      {"count.geojson",
       (line + R"("geometry":{"type":"LineString","coordinates":[[1,42],[1,42.1]]},)" +
        R"("properties":{"uav":1,"times_s":[0]}}]})"),
       {"feature 1", "'times_s'", "1 times for 2 vertices"}},
      {"text.geojson",
       (line + R"("geometry":{"type":"LineString","coordinates":[[1,42],[1,42.1]]},)" +
        R"("properties":{"uav":1,"times_s":[0,"x"]}}]})"),
       {"feature 1", "'times_s'", "vertex 2"}},
      {"notimes.geojson",
       (line + R"("geometry":{"type":"Point","coordinates":[1,42]},"properties":{"uav":2}}]})"),
       {"feature 1", "'times_s'", "missing"}},
      {"lon.geojson",
       (line +
        R"("geometry":{"type":"Point","coordinates":[200,42]},"properties":{"uav":2,"times_s":[1]}}]})"),
       {"feature 1, vertex 1", "'coordinates'", "longitude 200"}},
      {"uav.geojson",
       (line +
        R"("geometry":{"type":"Point","coordinates":[1,42]},"properties":{"uav":1.5,"times_s":[1]}}]})"),
       {"feature 1", "'uav'", "1.5"}},
      {"isotime.geojson",
       (line + R"("geometry":{"type":"Point","coordinates":[1,42]},)" +
        R"("properties":{"uav":1,"coordTimes":["2024-05-01T09:00:00Z"]}}]})"),
       {"feature 1, vertex 1", "'coordTimes'", "before the mission start"}},
      {"name.gpx",
       "<gpx version=\"1.1\" xmlns=\"http://www.topografix.com/GPX/1/1\"><trk><name>drone</name>"
       "<trkseg><trkpt lat=\"42\" lon=\"1\"><time>2024-05-01T10:00:00Z</time></trkpt></trkseg>"
       "</trk></gpx>",
       {"track 1", "'name'", "\"drone\""}},
      {"notime.gpx",
       "<gpx version=\"1.1\" xmlns=\"http://www.topografix.com/GPX/1/1\"><trk><name>UAV 1</name>"
       "<trkseg><trkpt lat=\"42\" lon=\"1\"><time>2024-05-01T10:00:00Z</time></trkpt>"
       "<trkpt lat=\"42\" lon=\"1\"></trkpt></trkseg></trk></gpx>",
       {"track 1, point 2", "'time'", "missing"}},
      {"zone.gpx",
       "<gpx version=\"1.1\" xmlns=\"http://www.topografix.com/GPX/1/1\"><trk><name>UAV 1</name>"
       "<trkseg><trkpt lat=\"42\" lon=\"1\"><time>2024-05-01T10:00:00</time></trkpt></trkseg>"
       "</trk></gpx>",
       {"track 1, point 1", "'time'", "zone"}},
      {"back.gpx",
       "<gpx version=\"1.1\" xmlns=\"http://www.topografix.com/GPX/1/1\"><trk><name>3</name>"
       "<trkseg><trkpt lat=\"42\" lon=\"1\"><time>2024-05-01T10:00:09Z</time></trkpt>"
       "<trkpt lat=\"42\" lon=\"1\"><time>2024-05-01T10:00:08Z</time></trkpt></trkseg></trk></gpx>",
       {"track 1, point 2", "'time'", "backwards"}},
      {"waypoints.gpx",
       "<gpx version=\"1.1\" xmlns=\"http://www.topografix.com/GPX/1/1\"><wpt lat=\"42\" "
       "lon=\"1\"/></gpx>",
       {"no flown track"}},
  };
  test::TempDir dir;
  for (const BadCase& c : cases) {
    const auto path = dir / c.name;
    if (!c.content) {
      std::filesystem::create_directory(path);
    } else {
      test::writeFile(path, *c.content);
    }
    const std::string message =
        test::inputErrorOf([&] { readFlownTracks(path, test::utm31n(), *c.clock); });
    EXPECT_THAT(message, HasSubstr(c.name)) << c.name;
    for (const auto& e : c.expected) EXPECT_THAT(message, HasSubstr(e)) << c.name;
  }
}

}  // namespace
}  // namespace deroa::feedback
