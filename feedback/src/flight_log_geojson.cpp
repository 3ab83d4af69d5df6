// SPDX-License-Identifier: MIT
// The GeoJSON layouts the readers read back: what `deroa fly` writes and the history keeps.
#include <nlohmann/json.hpp>

#include "deroa/feedback/flight_log.hpp"
#include "deroa/geometry/crs_transform.hpp"
#include "deroa/geometry/iso_time.hpp"

namespace deroa::feedback {

using nlohmann::json;

namespace {

// Full double precision (nlohmann prints the shortest text that reads back the same double),
// so a round trip through the file changes no coordinate.
json position(const Eigen::Vector2d& lon_lat) {
  return json::array({lon_lat.x(), lon_lat.y()});
}

json closedRing(const std::vector<Eigen::Vector2d>& lon_lat, std::size_t& n, std::size_t size) {
  json ring = json::array();
  for (std::size_t i = 0; i < size; ++i) ring.push_back(position(lon_lat[n + i]));
  if (size > 0) ring.push_back(position(lon_lat[n]));  // RFC 7946 rings are closed
  n += size;
  return ring;
}

json collection(json features) {
  json fc;
  fc["type"] = "FeatureCollection";
  fc["features"] = std::move(features);
  return fc;
}

}  // namespace

std::string flownTracksGeoJson(const std::vector<FlownTrack>& tracks, const MissionClock& clock) {
  json features = json::array();
  for (const FlownTrack& track : tracks) {
    json coordinates = json::array();
    json times = json::array();
    json iso = json::array();
    for (const FlownPoint& p : track.points) {
      coordinates.push_back(position(p.lon_lat));
      times.push_back(p.time_s);
      if (clock.start_unix_s)
        iso.push_back(geometry::formatIsoTime(*clock.start_unix_s + p.time_s));
    }
    // RFC 7946 LineStrings have two positions or more: a one-vertex track is a Point.
    json geometry = track.points.size() == 1
                        ? json{{"type", "Point"}, {"coordinates", coordinates[0]}}
                        : json{{"type", "LineString"}, {"coordinates", std::move(coordinates)}};
    json props;
    props["uav"] = track.uav;
    props["times_s"] = std::move(times);
    if (clock.start_unix_s) props["coordTimes"] = std::move(iso);
    features.push_back(
        {{"type", "Feature"}, {"geometry", std::move(geometry)}, {"properties", std::move(props)}});
  }
  return collection(std::move(features)).dump(1) + "\n";
}

std::string reportsGeoJson(const std::vector<Report>& reports, const std::string& crs_wkt,
                           const MissionClock& clock) {
  // One PROJ call for every map-CRS position the file needs.
  std::vector<Eigen::Vector2d> xy;
  for (const Report& r : reports) {
    if (r.area.empty() && r.point && !r.point_lon_lat) xy.push_back(*r.point);
    for (const auto& poly : r.area) {
      xy.insert(xy.end(), poly.outer.begin(), poly.outer.end());
      for (const auto& h : poly.holes) xy.insert(xy.end(), h.begin(), h.end());
    }
  }
  const auto lon_lat = xy.empty() ? xy : geometry::toLonLat(xy, crs_wkt);
  std::size_t n = 0;
  json features = json::array();
  for (const Report& r : reports) {
    // A report has one position: its area when it has one, else its point.
    json geometry = nullptr;
    if (!r.area.empty()) {
      json polygons = json::array();
      for (const auto& poly : r.area) {
        json rings = json::array();
        rings.push_back(closedRing(lon_lat, n, poly.outer.size()));
        for (const auto& h : poly.holes) rings.push_back(closedRing(lon_lat, n, h.size()));
        polygons.push_back(std::move(rings));
      }
      geometry = polygons.size() == 1
                     ? json{{"type", "Polygon"}, {"coordinates", std::move(polygons[0])}}
                     : json{{"type", "MultiPolygon"}, {"coordinates", std::move(polygons)}};
    } else if (r.point_lon_lat) {
      geometry = {{"type", "Point"}, {"coordinates", position(*r.point_lon_lat)}};
    } else if (r.point) {
      geometry = {{"type", "Point"}, {"coordinates", position(lon_lat[n++])}};
    }
    json props;
    props["kind"] = reportKindName(r.kind);
    props["time_s"] = r.time_s;
    if (clock.start_unix_s) props["time"] = geometry::formatIsoTime(*clock.start_unix_s + r.time_s);
    if (r.uav) props["uav"] = *r.uav;
    if (!r.team.empty()) props["team"] = r.team;
    props["confidence"] = r.confidence;
    props["radius_m"] = r.radius_m;
    if (r.p_d) props["p_d"] = *r.p_d;
    features.push_back(
        {{"type", "Feature"}, {"geometry", std::move(geometry)}, {"properties", std::move(props)}});
  }
  return collection(std::move(features)).dump(1) + "\n";
}

}  // namespace deroa::feedback
