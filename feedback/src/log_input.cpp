// SPDX-License-Identifier: MIT
#include "log_input.hpp"

#include <cctype>
#include <charconv>
#include <climits>
#include <cmath>

#include "deroa/geometry/error.hpp"
#include "deroa/geometry/format.hpp"
#include "deroa/geometry/input_file.hpp"
#include "deroa/geometry/iso_time.hpp"

namespace deroa::feedback::detail {

namespace fs = std::filesystem;
using geometry::formatNumber;

namespace {

std::string_view trimmed(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

std::string lowered(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string keyText(const std::string& key) {
  return "key '" + key + "'";
}

}  // namespace

LogFormat formatOf(const fs::path& file, bool gpx_allowed) {
  const std::string ext = lowered(file.extension().string());
  if (ext == ".gpx" && gpx_allowed) return LogFormat::Gpx;
  if (ext == ".geojson" || ext == ".json") return LogFormat::GeoJson;
  if (ext == ".csv") return LogFormat::Csv;
  throw InputError(file.string(), "has the extension " + detail::quoted(ext) + ", expected " +
                                      (gpx_allowed ? ".gpx, " : "") + ".geojson, .json or .csv");
}

DatasetPtr openLog(const fs::path& file, LogFormat format, const char* what,
                   const geometry::GdalScope& gdal) {
  geometry::requireRegularFile(file, what);
  std::error_code ec;
  const auto size = fs::file_size(file, ec);
  if (ec) throw InputError(file.string(), "cannot be read (" + ec.message() + ")");
  if (size == 0) throw InputError(file.string(), std::string("is empty, expected ") + what);
  const char* gpx[] = {"GPX", nullptr};
  const char* geojson[] = {"GeoJSON", nullptr};
  const char* csv[] = {"CSV", nullptr};
  // Arrays and ISO times reach us as the text the file holds: OGR would otherwise turn times
  // into its own date type (dropping the zone's minutes) and mixed arrays into strings anyway.
  const char* geojson_options[] = {"ARRAY_AS_STRING=YES", "DATE_AS_STRING=YES", nullptr};
  // Every column as text, the first line always the header, and a `wkt` column kept as text.
  const char* csv_options[] = {"HEADERS=YES", "AUTODETECT_TYPE=NO", "KEEP_GEOM_COLUMNS=YES",
                               "EMPTY_STRING_AS_NULL=NO", nullptr};
  const char* const* drivers = format == LogFormat::Gpx       ? gpx
                               : format == LogFormat::GeoJson ? geojson
                                                              : csv;
  const char* const* options = format == LogFormat::GeoJson ? geojson_options
                               : format == LogFormat::Csv   ? csv_options
                                                            : nullptr;
  const char* name = format == LogFormat::Gpx       ? "GPX"
                     : format == LogFormat::GeoJson ? "GeoJSON"
                                                    : "CSV";
  DatasetPtr ds(GDALDataset::FromHandle(
      GDALOpenEx(file.c_str(), GDAL_OF_VECTOR | GDAL_OF_READONLY, drivers, options, nullptr)));
  if (!ds) {
    throw InputError(file.string(), std::string("cannot be read as ") + name +
                                        " (malformed or not " + name + ")" + gdal.lastError());
  }
  return ds;
}

OGRLayer& onlyLayer(GDALDataset& ds, const fs::path& file) {
  OGRLayer* layer = ds.GetLayerCount() > 0 ? ds.GetLayer(0) : nullptr;
  if (layer == nullptr) throw InputError(file.string(), "holds no layer of features");
  // GeoJSON of 2008 could name another CRS; RFC 7946 and every log we read are lon/lat.
  const OGRSpatialReference* srs = layer->GetSpatialRef();
  if (srs != nullptr && srs->IsProjected()) {
    throw InputError(file.string(), std::string("declares the projected CRS ") +
                                        detail::quoted(srs->GetName() ? srs->GetName() : "") +
                                        ", expected WGS 84 longitudes and latitudes (RFC 7946)");
  }
  return *layer;
}

std::string geometryName(const OGRGeometry& g) {
  switch (wkbFlatten(g.getGeometryType())) {
    case wkbPoint:
      return "Point";
    case wkbLineString:
      return "LineString";
    case wkbPolygon:
      return "Polygon";
    case wkbMultiPoint:
      return "MultiPoint";
    case wkbMultiLineString:
      return "MultiLineString";
    case wkbMultiPolygon:
      return "MultiPolygon";
    case wkbGeometryCollection:
      return "GeometryCollection";
    default:
      return OGRGeometryTypeToName(g.getGeometryType());
  }
}

std::string quoted(std::string_view text) {
  std::string out = "\"";
  std::size_t n = 0;
  for (char c : text) {
    if (++n > 60) {
      out += "…";
      break;
    }
    out += std::iscntrl(static_cast<unsigned char>(c)) ? '?' : c;
  }
  return out + "\"";
}

std::optional<double> parseNumber(std::string_view text) {
  text = trimmed(text);
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  if (text.empty()) return std::nullopt;
  double v = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return v;
}

std::optional<int> parseUavId(std::string_view text) {
  text = trimmed(text);
  if (text.size() >= 3 && lowered(std::string(text.substr(0, 3))) == "uav") {
    text.remove_prefix(3);
    if (!text.empty() && (text.front() == ' ' || text.front() == '-' || text.front() == '_')) {
      text.remove_prefix(1);
    }
  }
  if (text.empty() || text.front() < '0' || text.front() > '9') return std::nullopt;
  int id = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), id);
  if (ec != std::errc() || end != text.data() + text.size() || id < 1) return std::nullopt;
  return id;
}

std::optional<std::string> Fields::text(const char* key) const {
  const int i = feature_.GetFieldIndex(key);
  if (i < 0 || !feature_.IsFieldSetAndNotNull(i)) return std::nullopt;
  const char* s = feature_.GetFieldAsString(i);
  const std::string_view t = trimmed(s != nullptr ? s : "");
  if (t.empty()) return std::nullopt;
  return std::string(t);
}

std::optional<double> Fields::number(const char* key, const char* expected) const {
  const int i = feature_.GetFieldIndex(key);
  if (i < 0 || !feature_.IsFieldSetAndNotNull(i)) return std::nullopt;
  const OGRFieldDefn* defn = feature_.GetFieldDefnRef(i);
  std::optional<double> v;
  if (defn->GetSubType() == OFSTBoolean) {
    fail(key, std::string("must be ") + expected + ", found " +
                  (feature_.GetFieldAsInteger(i) != 0 ? "true" : "false"));
  }
  switch (defn->GetType()) {
    case OFTInteger:
    case OFTInteger64:
    case OFTReal:
      v = feature_.GetFieldAsDouble(i);
      break;
    default: {
      const auto t = text(key);
      if (!t) return std::nullopt;
      v = parseNumber(*t);
      if (!v) fail(key, std::string("must be ") + expected + ", found " + detail::quoted(*t));
    }
  }
  if (!std::isfinite(*v))
    fail(key, std::string("must be ") + expected + ", found " + formatNumber(*v));
  return v;
}

std::optional<int> Fields::uav(const char* key) const {
  const char* expected = "a UAV id (an integer ≥ 1, or \"UAV <id>\")";
  const int i = feature_.GetFieldIndex(key);
  if (i < 0 || !feature_.IsFieldSetAndNotNull(i)) return std::nullopt;
  const OGRFieldType type = feature_.GetFieldDefnRef(i)->GetType();
  if (type == OFTInteger || type == OFTInteger64 || type == OFTReal) {
    const double v = *number(key, expected);
    if (v < 1 || v > INT_MAX || v != std::floor(v)) {
      fail(key, std::string("must be ") + expected + ", found " + formatNumber(v, 17));
    }
    return static_cast<int>(v);
  }
  const auto t = text(key);
  if (!t) return std::nullopt;
  const auto id = parseUavId(*t);
  if (!id) fail(key, std::string("must be ") + expected + ", found " + detail::quoted(*t));
  return id;
}

std::optional<double> Fields::time(const char* seconds_key, const char* iso_key,
                                   const MissionClock& clock) const {
  if (const auto t = number(seconds_key, "a number of seconds from the mission start")) {
    return missionSeconds(*t, file_, where_, seconds_key);
  }
  if (const auto iso = text(iso_key)) return missionIsoTime(*iso, clock, file_, where_, iso_key);
  return std::nullopt;
}

void Fields::fail(const std::string& key, const std::string& problem) const {
  throw InputError(file_, where_ + ": " + keyText(key) + " " + problem);
}

double missionSeconds(double t, const std::string& file, const std::string& where,
                      const std::string& key) {
  if (!std::isfinite(t)) {
    throw InputError(file, where + ": " + keyText(key) +
                               " must be a finite number of seconds, found " + formatNumber(t));
  }
  if (t < 0) {
    throw InputError(file, where + ": " + keyText(key) + " is " + formatNumber(t, 10) +
                               " s, before the mission start (times are seconds from it)");
  }
  return t;
}

double missionIsoTime(const std::string& text, const MissionClock& clock, const std::string& file,
                      const std::string& where, const std::string& key) {
  const auto unix_s = geometry::parseIsoTime(text);
  if (!unix_s) {
    throw InputError(file, where + ": " + keyText(key) +
                               " must be a valid ISO 8601 date-time with a zone, e.g. "
                               "\"2024-05-01T10:00:00Z\", found " +
                               detail::quoted(text));
  }
  return missionUnixTime(*unix_s, text, clock, file, where, key);
}

double missionUnixTime(double unix_s, const std::string& shown, const MissionClock& clock,
                       const std::string& file, const std::string& where, const std::string& key) {
  if (!clock.start_unix_s) {
    throw InputError(file, where + ": " + keyText(key) + " is an ISO 8601 time (" + shown +
                               "), but the mission has no start_time to count from; set "
                               "mission.start_time or give times in seconds (time_s)");
  }
  const double t = unix_s - *clock.start_unix_s;
  if (!std::isfinite(t) || t < 0) {
    throw InputError(file, where + ": " + keyText(key) + " is " + shown + ", " +
                               formatNumber(-t, 10) + " s before the mission start " +
                               geometry::formatIsoTime(*clock.start_unix_s));
  }
  return t;
}

void checkLonLat(double lon, double lat, const std::string& file, const std::string& where,
                 const std::string& key) {
  const auto bad = [&](const std::string& problem) {
    throw InputError(file, where + ": " + keyText(key) + " " + problem);
  };
  if (!std::isfinite(lon) || !std::isfinite(lat)) bad("has a non-finite coordinate");
  if (lon < -180 || lon > 180) {
    bad("has the longitude " + formatNumber(lon, 10) + ", expected one in [-180, 180] (WGS 84)");
  }
  if (lat < -90 || lat > 90) {
    bad("has the latitude " + formatNumber(lat, 10) + ", expected one in [-90, 90] (WGS 84)");
  }
}

}  // namespace deroa::feedback::detail
