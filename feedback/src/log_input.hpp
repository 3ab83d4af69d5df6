// SPDX-License-Identifier: MIT
// Shared by the flight-log readers: opening a log with one OGR driver, reading a feature's
// fields as the user wrote them, and the checks every reader applies (UAV ids, positions,
// times), so that all formats word their errors alike. GDAL types stay in feedback/src.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <gdal_priv.h>
#include <ogrsf_frmts.h>

#include "deroa/feedback/flight_log.hpp"
#include "deroa/geometry/gdal_scope.hpp"

namespace deroa::feedback::detail {

struct DatasetCloser {
  void operator()(GDALDataset* ds) const { GDALClose(GDALDataset::ToHandle(ds)); }
};
using DatasetPtr = std::unique_ptr<GDALDataset, DatasetCloser>;

struct FeatureDeleter {
  void operator()(OGRFeature* f) const { OGRFeature::DestroyFeature(f); }
};
using FeaturePtr = std::unique_ptr<OGRFeature, FeatureDeleter>;

/// The log formats, told by the extension (case-insensitive).
enum class LogFormat { Gpx, GeoJson, Csv };
/// @throws InputError naming `file` for any other extension (and for `.gpx` unless
///         `gpx_allowed`: reports have no GPX layout).
LogFormat formatOf(const std::filesystem::path& file, bool gpx_allowed);

/// Opens `file` with the OGR driver of `format` only (content that another driver would take is
/// refused, not guessed), after refusing special files and empty ones.
DatasetPtr openLog(const std::filesystem::path& file, LogFormat format, const char* what,
                   const geometry::GdalScope& gdal);

/// The first layer of a GeoJSON or CSV log. @throws InputError when there is none.
OGRLayer& onlyLayer(GDALDataset& ds, const std::filesystem::path& file);

/// The GeoJSON name of a geometry's type ("LineString"), for messages.
std::string geometryName(const OGRGeometry& g);

/// `text` in double quotes for messages, cut after 60 characters, control bytes as '?'.
std::string quoted(std::string_view text);

/// A strict decimal number ("12", "-3.5", "1e3"; spaces around allowed), nullopt otherwise.
std::optional<double> parseNumber(std::string_view text);

/// A UAV id ≥ 1 from "3", "UAV 3", "uav-3", "uav_3" or "UAV3" (any case), nullopt otherwise.
std::optional<int> parseUavId(std::string_view text);

/// Reads the fields of one feature (or CSV row) by name, as the user wrote them, and words
/// errors as "<file>: <where>: key '<key>' must be …, found …".
class Fields {
 public:
  Fields(const OGRFeature& feature, std::string file, std::string where)
      : feature_(feature), file_(std::move(file)), where_(std::move(where)) {}

  /// The text of a field; nullopt when it is absent, null or blank.
  std::optional<std::string> text(const char* key) const;
  /// A number field (or text holding one); nullopt when absent. Throws when it is not a finite
  /// number; `expected` says what it stands for ("a number of seconds").
  std::optional<double> number(const char* key, const char* expected) const;
  /// A UAV id (an integer ≥ 1, or text such as "UAV 3"); nullopt when absent.
  std::optional<int> uav(const char* key) const;
  /// The mission time of `time_s` [s] or, when it is absent, of `time` (ISO 8601); nullopt when
  /// both are absent.
  std::optional<double> time(const char* seconds_key, const char* iso_key,
                             const MissionClock& clock) const;

  [[noreturn]] void fail(const std::string& key, const std::string& problem) const;
  const std::string& where() const { return where_; }
  const std::string& file() const { return file_; }

 private:
  const OGRFeature& feature_;
  std::string file_;
  std::string where_;
};

/// Mission time of a time in seconds from the mission start, checked finite and ≥ 0.
double missionSeconds(double t, const std::string& file, const std::string& where,
                      const std::string& key);
/// Mission time of an ISO 8601 text. Throws when it does not parse, when the clock has no start,
/// or when the time is before the mission start.
double missionIsoTime(const std::string& text, const MissionClock& clock, const std::string& file,
                      const std::string& where, const std::string& key);
/// Mission time of a Unix time: `shown` is how the file wrote it, for messages.
double missionUnixTime(double unix_s, const std::string& shown, const MissionClock& clock,
                       const std::string& file, const std::string& where, const std::string& key);

/// Throws unless (lon, lat) is finite and within [-180, 180] × [-90, 90].
void checkLonLat(double lon, double lat, const std::string& file, const std::string& where,
                 const std::string& key);

}  // namespace deroa::feedback::detail
