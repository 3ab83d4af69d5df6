// SPDX-License-Identifier: MIT
// Flown tracks from GPX (OGR's tracks / track_points layers), GeoJSON and CSV.
#include <map>

#include <nlohmann/json.hpp>

#include "deroa/feedback/flight_log.hpp"
#include "deroa/geometry/crs_transform.hpp"
#include "deroa/geometry/error.hpp"
#include "deroa/geometry/format.hpp"
#include "deroa/geometry/iso_time.hpp"

#include "log_input.hpp"

namespace deroa::feedback {

namespace fs = std::filesystem;
using detail::Fields;
using geometry::formatNumber;

namespace {

// A track as read, with where each vertex came from (for the time-order message).
struct PendingTrack {
  FlownTrack track;
  std::vector<std::string> where;  ///< per vertex, e.g. "track 2, point 5" or "row 17"
  std::vector<std::string> key;    ///< per vertex, the key its time came from
};

void addVertex(PendingTrack& p, double lon, double lat, double t, std::string where,
               std::string key) {
  FlownPoint point;
  point.time_s = t;
  point.lon_lat = {lon, lat};
  p.track.points.push_back(point);
  p.where.push_back(std::move(where));
  p.key.push_back(std::move(key));
}

// The checks every format shares, then one PROJ call for the whole file.
std::vector<FlownTrack> finished(std::vector<PendingTrack> pending, const fs::path& file,
                                 const std::string& crs_wkt) {
  if (pending.empty()) throw InputError(file.string(), "holds no flown track");
  std::vector<Eigen::Vector2d> lon_lat;
  for (const PendingTrack& p : pending) {
    const auto& pts = p.track.points;
    for (std::size_t k = 0; k < pts.size(); ++k) {
      lon_lat.push_back(pts[k].lon_lat);
      if (k > 0 && pts[k].time_s < pts[k - 1].time_s) {
        throw InputError(file.string(), p.where[k] + ": key '" + p.key[k] + "' gives " +
                                            formatNumber(pts[k].time_s, 10) + " s, before the " +
                                            formatNumber(pts[k - 1].time_s, 10) + " s of " +
                                            p.where[k - 1] +
                                            "; a track's times must not go backwards");
      }
    }
  }
  const auto xy = geometry::fromLonLat(lon_lat, crs_wkt, file.string());
  std::vector<FlownTrack> out;
  std::size_t n = 0;
  for (PendingTrack& p : pending) {
    for (FlownPoint& point : p.track.points) point.xy = xy[n++];
    out.push_back(std::move(p.track));
  }
  return out;
}

std::vector<PendingTrack> gpxTracks(GDALDataset& ds, const fs::path& file,
                                    const MissionClock& clock) {
  const std::string name = file.string();
  OGRLayer* tracks = ds.GetLayerByName("tracks");
  OGRLayer* points = ds.GetLayerByName("track_points");
  if (tracks == nullptr || points == nullptr) {
    throw InputError(name, "is a GPX file without the tracks and track points OGR expects");
  }
  std::vector<PendingTrack> pending;
  std::map<GIntBig, std::size_t> by_fid;
  int number = 0;
  tracks->ResetReading();
  while (detail::FeaturePtr f{tracks->GetNextFeature()}) {
    const std::string where = "track " + std::to_string(++number);
    const Fields fields(*f, name, where);
    const auto track_name = fields.text("name");
    const char* expected = "name a UAV, as \"UAV <id>\" or \"<id>\" with an integer id ≥ 1";
    if (!track_name) fields.fail("name", std::string("is missing; the <trk> must ") + expected);
    const auto uav = detail::parseUavId(*track_name);
    if (!uav)
      fields.fail("name",
                  std::string("must ") + expected + ", found " + detail::quoted(*track_name));
    PendingTrack p;
    p.track.uav = *uav;
    p.track.source = name + ": " + where;
    by_fid[f->GetFID()] = pending.size();
    pending.push_back(std::move(p));
  }
  points->ResetReading();
  while (detail::FeaturePtr f{points->GetNextFeature()}) {
    const int fid_index = f->GetFieldIndex("track_fid");
    if (fid_index < 0 || !f->IsFieldSetAndNotNull(fid_index)) continue;
    const auto it = by_fid.find(f->GetFieldAsInteger64(fid_index));
    if (it == by_fid.end()) continue;
    PendingTrack& p = pending[it->second];
    const std::string where = "track " + std::to_string(it->second + 1) + ", point " +
                              std::to_string(p.track.points.size() + 1);
    const OGRGeometry* g = f->GetGeometryRef();
    if (g == nullptr || wkbFlatten(g->getGeometryType()) != wkbPoint || g->IsEmpty()) {
      throw InputError(name, where + ": key 'lat'/'lon' missing");
    }
    const auto* pt = g->toPoint();
    detail::checkLonLat(pt->getX(), pt->getY(), name, where, "lat'/'lon");
    const int ti = f->GetFieldIndex("time");
    if (ti < 0 || !f->IsFieldSetAndNotNull(ti)) {
      throw InputError(name, where +
                                 ": key 'time' is missing or not an ISO 8601 date-time; every "
                                 "<trkpt> needs a <time>");
    }
    int y = 0, mo = 0, d = 0, h = 0, mi = 0, tz = 0;
    float s = 0.0f;
    f->GetFieldAsDateTime(ti, &y, &mo, &d, &h, &mi, &s, &tz);
    const std::string shown = f->GetFieldAsString(ti);
    // OGR's zone flag: 0 unknown, 1 local time, 100 UTC, 100 ± n for n quarter hours.
    if (tz < 2) {
      throw InputError(
          name, where + ": key 'time' has no zone (Z or ±hh:mm), found " + detail::quoted(shown));
    }
    const auto unix_s =
        geometry::unixFromCivil(y, mo, d, h, mi, static_cast<double>(s), (tz - 100) * 15);
    if (!unix_s) {
      throw InputError(
          name, where + ": key 'time' is not a valid date-time, found " + detail::quoted(shown));
    }
    const double t = detail::missionUnixTime(*unix_s, shown, clock, name, where, "time");
    addVertex(p, pt->getX(), pt->getY(), t, where, "time");
  }
  for (std::size_t i = 0; i < pending.size(); ++i) {
    if (pending[i].track.points.empty()) {
      throw InputError(name, "track " + std::to_string(i + 1) + ": has no <trkpt>");
    }
  }
  return pending;
}

// A JSON array that OGR hands over as text (ARRAY_AS_STRING).
nlohmann::json arrayOf(const Fields& fields, const char* key, const std::string& text,
                       std::size_t vertices) {
  nlohmann::json a = nlohmann::json::parse(text, nullptr, false);
  if (a.is_discarded() || !a.is_array()) {
    fields.fail(key, "must be an array with a time per vertex, found " + detail::quoted(text));
  }
  if (a.size() != vertices) {
    fields.fail(key, "has " + std::to_string(a.size()) + " times for " + std::to_string(vertices) +
                         " vertices, expected one per vertex");
  }
  return a;
}

std::vector<PendingTrack> geoJsonTracks(GDALDataset& ds, const fs::path& file,
                                        const MissionClock& clock) {
  const std::string name = file.string();
  OGRLayer& layer = detail::onlyLayer(ds, file);
  std::vector<PendingTrack> pending;
  int number = 0;
  layer.ResetReading();
  while (detail::FeaturePtr f{layer.GetNextFeature()}) {
    const std::string where = "feature " + std::to_string(++number);
    const Fields fields(*f, name, where);
    const OGRGeometry* g = f->GetGeometryRef();
    if (g == nullptr) fields.fail("geometry", "is null, expected a LineString (a flown track)");
    const OGRwkbGeometryType type = wkbFlatten(g->getGeometryType());
    // The search area and no-fly zones of a `deroa export` file are not tracks.
    if (type == wkbPolygon || type == wkbMultiPolygon) continue;
    std::vector<Eigen::Vector2d> vertices;
    if (type == wkbLineString) {
      const auto* line = g->toLineString();
      for (int i = 0; i < line->getNumPoints(); ++i)
        vertices.emplace_back(line->getX(i), line->getY(i));
    } else if (type == wkbPoint && !g->IsEmpty()) {
      vertices.emplace_back(g->toPoint()->getX(), g->toPoint()->getY());
    } else {
      fields.fail("geometry", std::string("is a ") + detail::geometryName(*g) +
                                  ", expected a LineString (or a Point for a one-vertex track)");
    }
    if (vertices.empty()) fields.fail("geometry", "has no vertex");
    const auto uav = fields.uav("uav");
    if (!uav) fields.fail("uav", "is missing; expected the UAV id (an integer ≥ 1)");
    PendingTrack p;
    p.track.uav = *uav;
    p.track.source = name + ": " + where;
    const auto vertex = [&](std::size_t k) { return where + ", vertex " + std::to_string(k + 1); };
    for (std::size_t k = 0; k < vertices.size(); ++k) {
      detail::checkLonLat(vertices[k].x(), vertices[k].y(), name, vertex(k), "coordinates");
    }
    if (const auto seconds = fields.text("times_s")) {
      const auto a = arrayOf(fields, "times_s", *seconds, vertices.size());
      for (std::size_t k = 0; k < a.size(); ++k) {
        if (!a[k].is_number()) {
          fields.fail("times_s", "must hold numbers of seconds, found " +
                                     a[k].dump().substr(0, 60) + " for vertex " +
                                     std::to_string(k + 1));
        }
        const double t = detail::missionSeconds(a[k].get<double>(), name, vertex(k), "times_s");
        addVertex(p, vertices[k].x(), vertices[k].y(), t, vertex(k), "times_s");
      }
    } else if (const auto iso = fields.text("coordTimes")) {
      const auto a = arrayOf(fields, "coordTimes", *iso, vertices.size());
      for (std::size_t k = 0; k < a.size(); ++k) {
        if (!a[k].is_string()) {
          fields.fail("coordTimes", "must hold ISO 8601 date-times, found " +
                                        a[k].dump().substr(0, 60) + " for vertex " +
                                        std::to_string(k + 1));
        }
        const double t =
            detail::missionIsoTime(a[k].get<std::string>(), clock, name, vertex(k), "coordTimes");
        addVertex(p, vertices[k].x(), vertices[k].y(), t, vertex(k), "coordTimes");
      }
    } else {
      fields.fail("times_s", "is missing (and so is 'coordTimes'); expected a time per vertex");
    }
    pending.push_back(std::move(p));
  }
  return pending;
}

std::vector<PendingTrack> csvTracks(GDALDataset& ds, const fs::path& file,
                                    const MissionClock& clock) {
  const std::string name = file.string();
  OGRLayer& layer = detail::onlyLayer(ds, file);
  const OGRFeatureDefn* defn = layer.GetLayerDefn();
  const auto has = [&](const char* column) { return defn->GetFieldIndex(column) >= 0; };
  for (const char* column : {"uav", "lat", "lon"}) {
    if (!has(column)) {
      throw InputError(name,
                       std::string("header: key '") + column +
                           "' missing; expected the columns uav, lat, lon and time_s or time");
    }
  }
  if (!has("time_s") && !has("time")) {
    throw InputError(name,
                     "header: key 'time_s' missing (and so is 'time'); expected the columns "
                     "uav, lat, lon and time_s or time");
  }
  std::vector<PendingTrack> pending;
  std::vector<int> first_row;
  int row = 0;
  layer.ResetReading();
  while (detail::FeaturePtr f{layer.GetNextFeature()}) {
    const std::string where = "row " + std::to_string(++row);
    const Fields fields(*f, name, where);
    const auto uav = fields.uav("uav");
    if (!uav) fields.fail("uav", "is missing; expected the UAV id (an integer ≥ 1)");
    const auto lat = fields.number("lat", "a latitude in degrees");
    const auto lon = fields.number("lon", "a longitude in degrees");
    if (!lat) fields.fail("lat", "is missing; expected a latitude in degrees (WGS 84)");
    if (!lon) fields.fail("lon", "is missing; expected a longitude in degrees (WGS 84)");
    detail::checkLonLat(*lon, *lat, name, where, "lat'/'lon");
    const auto t = fields.time("time_s", "time", clock);
    if (!t) fields.fail("time_s", "is missing (and so is 'time'); expected the vertex's time");
    // Consecutive rows of one UAV make a track; another UAV's row starts the next.
    if (pending.empty() || pending.back().track.uav != *uav) {
      pending.emplace_back();
      pending.back().track.uav = *uav;
      first_row.push_back(row);
    }
    addVertex(pending.back(), *lon, *lat, *t, where, fields.text("time_s") ? "time_s" : "time");
  }
  for (std::size_t i = 0; i < pending.size(); ++i) {
    const int last = first_row[i] + static_cast<int>(pending[i].track.points.size()) - 1;
    pending[i].track.source = name + ": rows " + std::to_string(first_row[i]) + "-" +
                              std::to_string(last) + " (UAV " +
                              std::to_string(pending[i].track.uav) + ")";
  }
  return pending;
}

}  // namespace

std::vector<FlownTrack> readFlownTracks(const fs::path& file, const std::string& crs_wkt,
                                        const MissionClock& clock) {
  const detail::LogFormat format = detail::formatOf(file, true);
  geometry::GdalScope gdal;
  const auto ds = detail::openLog(file, format, "a flown-track log (GPX, GeoJSON or CSV)", gdal);
  std::vector<PendingTrack> pending;
  switch (format) {
    case detail::LogFormat::Gpx:
      pending = gpxTracks(*ds, file, clock);
      break;
    case detail::LogFormat::GeoJson:
      pending = geoJsonTracks(*ds, file, clock);
      break;
    case detail::LogFormat::Csv:
      pending = csvTracks(*ds, file, clock);
      break;
  }
  return finished(std::move(pending), file, crs_wkt);
}

}  // namespace deroa::feedback
