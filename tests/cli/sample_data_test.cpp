// SPDX-License-Identifier: MIT
// Generated sample data: the Andorra history files are what tools/andorra-history.py writes,
// byte for byte, and read back by GDAL/OGR (independently of the script) their track points lie
// inside the sample box in time order before as_of, and their sightings inside the box.
#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>

#include <gdal.h>
#include <gtest/gtest.h>
#include <ogr_api.h>
#include <ogr_srs_api.h>

#include "test_cli.hpp"
#include "test_gdal.hpp"

namespace deroa::test {
namespace {

namespace fs = std::filesystem;
const fs::path kAndorra = fs::path(DEROA_SAMPLES) / "andorra";

// The sample box in EPSG:32631 [m] (samples/andorra/README.md) and the script's 200 m margin,
// less 0.05 m for the 7-decimal lat/lon (about 1 cm).
constexpr double kXMin = 371000, kYMin = 4698000, kXMax = 389000, kYMax = 4716000;
constexpr double kTrackMarginM = 200 - 0.05;

/// WGS 84 (lon, lat) → EPSG:32631 (x, y) by OSR, in place.
class ToUtm31n {
 public:
  ToUtm31n() {
    registerGdal();
    wgs84_ = OSRNewSpatialReference(nullptr);
    utm_ = OSRNewSpatialReference(nullptr);
    OSRImportFromEPSG(wgs84_, 4326);
    OSRImportFromEPSG(utm_, 32631);
    OSRSetAxisMappingStrategy(wgs84_, OAMS_TRADITIONAL_GIS_ORDER);
    OSRSetAxisMappingStrategy(utm_, OAMS_TRADITIONAL_GIS_ORDER);
    ct_ = OCTNewCoordinateTransformation(wgs84_, utm_);
  }
  ~ToUtm31n() {
    if (ct_) OCTDestroyCoordinateTransformation(ct_);
    OSRDestroySpatialReference(wgs84_);
    OSRDestroySpatialReference(utm_);
  }
  ToUtm31n(const ToUtm31n&) = delete;
  ToUtm31n& operator=(const ToUtm31n&) = delete;
  bool operator()(double& x, double& y) const {
    return ct_ != nullptr && OCTTransform(ct_, 1, &x, &y, nullptr) != 0;
  }

 private:
  OGRSpatialReferenceH wgs84_ = nullptr;
  OGRSpatialReferenceH utm_ = nullptr;
  OGRCoordinateTransformationH ct_ = nullptr;
};

/// Seconds since 1970-01-01T00:00:00Z of a proleptic Gregorian UTC date and time.
std::int64_t unixSeconds(int y, int m, int d, int hh, int mm, int ss) {
  y -= m <= 2 ? 1 : 0;  // days from civil (H. Hinnant)
  const std::int64_t era = (y >= 0 ? y : y - 399) / 400;
  const std::int64_t yoe = y - era * 400;
  const std::int64_t doy = (153 * (m + (m > 2 ? -3 : 9)) + 2) / 5 + d - 1;
  const std::int64_t doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  return (era * 146097 + doe - 719468) * 86400 + hh * 3600 + mm * 60 + ss;
}

const std::int64_t kFirstDay = unixSeconds(2024, 6, 1, 0, 0, 0);
const std::int64_t kAsOf = unixSeconds(2026, 6, 1, 0, 0, 0);  // the history layers' as_of

/// The UTC time of field `name`, or nullopt when it is missing, unset or not UTC.
std::optional<std::int64_t> utcTime(const Feature& f, const char* name) {
  const int i = f.index(name);
  if (i < 0 || !OGR_F_IsFieldSetAndNotNull(f.h, i)) return std::nullopt;
  int y = 0, m = 0, d = 0, hh = 0, mm = 0, tz = 0;
  float ss = 0;
  if (!OGR_F_GetFieldAsDateTimeEx(f.h, i, &y, &m, &d, &hh, &mm, &ss, &tz) || tz != 100) {
    return std::nullopt;
  }
  return unixSeconds(y, m, d, hh, mm, static_cast<int>(ss));
}

TEST(SampleData, AndorraHistoriesAreWhatTheirScriptWrites) {
  TempDir dir;
  const fs::path script = fs::path(DEROA_SAMPLES).parent_path() / "tools/andorra-history.py";
  const RunResult r = runCommand(
      {"/usr/bin/env", "python3", script.string(), (dir.path() / "a").string()}, dir.path());
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  for (const char* name : {"history-tracks.gpx", "history-sightings.geojson"}) {
    ASSERT_TRUE(fs::exists(kAndorra / name)) << kAndorra / name;
    const std::string made = readFile(dir.path() / "a" / name);
    const std::string kept = readFile(kAndorra / name);
    const auto first = std::mismatch(made.begin(), made.end(), kept.begin(), kept.end());
    EXPECT_TRUE(made == kept) << kAndorra / name << " (" << kept.size() << " bytes) differs from "
                              << "what the script writes (" << made.size() << " bytes) from byte "
                              << (first.first - made.begin()) << " on";
  }
}

TEST(SampleData, AndorraTrackPointsLieInTheBoxInTimeOrderBeforeAsOf) {
  Dataset ds(kAndorra / "history-tracks.gpx");
  ASSERT_NE(ds.h, nullptr);
  OGRLayerH tracks = GDALDatasetGetLayerByName(ds.h, "tracks");
  ASSERT_NE(tracks, nullptr);
  const GIntBig walks = OGR_L_GetFeatureCount(tracks, TRUE);
  EXPECT_GE(walks, 12);
  EXPECT_LE(walks, 20);
  OGRLayerH points = GDALDatasetGetLayerByName(ds.h, "track_points");
  ASSERT_NE(points, nullptr);
  const ToUtm31n toUtm;
  std::map<int, std::pair<std::int64_t, int>> last;  // track → (time [s], points so far)
  OGR_L_ResetReading(points);
  for (OGRFeatureH fh; (fh = OGR_L_GetNextFeature(points)) != nullptr;) {
    Feature f(fh);
    const int track = OGR_F_GetFieldAsInteger(f.h, f.index("track_fid"));
    EXPECT_EQ(OGR_F_GetFieldAsInteger(f.h, f.index("track_seg_id")), 0) << "one <trkseg>";
    OGRGeometryH g = OGR_F_GetGeometryRef(f.h);
    ASSERT_NE(g, nullptr);
    double x = OGR_G_GetX(g, 0), y = OGR_G_GetY(g, 0);
    ASSERT_TRUE(toUtm(x, y));
    EXPECT_GE(x, kXMin + kTrackMarginM) << "track " << track;
    EXPECT_LE(x, kXMax - kTrackMarginM) << "track " << track;
    EXPECT_GE(y, kYMin + kTrackMarginM) << "track " << track;
    EXPECT_LE(y, kYMax - kTrackMarginM) << "track " << track;
    const auto t = utcTime(f, "time");
    ASSERT_TRUE(t.has_value()) << "a track point of track " << track << " without a UTC time";
    EXPECT_GE(*t, kFirstDay);
    EXPECT_LT(*t, kAsOf);
    auto it = last.find(track);
    if (it != last.end()) {
      EXPECT_GT(*t, it->second.first) << "track " << track << " point " << it->second.second;
      it->second = {*t, it->second.second + 1};
    } else {
      last[track] = {*t, 1};
    }
  }
  EXPECT_EQ(static_cast<GIntBig>(last.size()), walks) << "every track has points";
  for (const auto& [track, seen] : last) EXPECT_GE(seen.second, 10) << "track " << track;
}

TEST(SampleData, AndorraSightingsLieInTheBoxBeforeAsOf) {
  Dataset ds(kAndorra / "history-sightings.geojson");
  ASSERT_NE(ds.h, nullptr);
  OGRLayerH layer = GDALDatasetGetLayer(ds.h, 0);
  ASSERT_NE(layer, nullptr);
  const ToUtm31n toUtm;
  int n = 0;
  OGR_L_ResetReading(layer);
  for (OGRFeatureH fh; (fh = OGR_L_GetNextFeature(layer)) != nullptr; ++n) {
    Feature f(fh);
    OGRGeometryH g = OGR_F_GetGeometryRef(f.h);
    ASSERT_NE(g, nullptr);
    ASSERT_EQ(wkbFlatten(OGR_G_GetGeometryType(g)), wkbPoint);
    double x = OGR_G_GetX(g, 0), y = OGR_G_GetY(g, 0);
    ASSERT_TRUE(toUtm(x, y));
    EXPECT_GE(x, kXMin) << "sighting " << n;
    EXPECT_LE(x, kXMax) << "sighting " << n;
    EXPECT_GE(y, kYMin) << "sighting " << n;
    EXPECT_LE(y, kYMax) << "sighting " << n;
    const auto t = utcTime(f, "time");
    ASSERT_TRUE(t.has_value()) << "sighting " << n << " without a UTC time";
    EXPECT_GE(*t, kFirstDay);
    EXPECT_LT(*t, kAsOf);
    const double confidence = OGR_F_GetFieldAsDouble(f.h, f.index("confidence"));
    EXPECT_GE(confidence, 0.3) << "sighting " << n;
    EXPECT_LE(confidence, 1.0) << "sighting " << n;
    const std::string kind = OGR_F_GetFieldAsString(f.h, f.index("kind"));
    EXPECT_TRUE(kind == "sighting" || kind == "incident") << kind;
  }
  EXPECT_GE(n, 30);
  EXPECT_LE(n, 50);
}

}  // namespace
}  // namespace deroa::test
