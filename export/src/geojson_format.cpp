// SPDX-License-Identifier: MIT
// RFC 7946 GeoJSON for the fleet.
#include <cmath>

#include "format_text.hpp"

namespace deroa::exporter::detail {

using nlohmann::json;

namespace {

json lonLatRing(const geometry::Ring& r) {
  json a = json::array();
  for (const auto& p : r) {
    a.push_back({rounded(p.x(), kDegreeDecimals), rounded(p.y(), kDegreeDecimals)});
  }
  a.push_back(a.front());  // RFC 7946 rings are closed
  return a;
}

json polygonGeometry(const LonLatPolygon& p) {
  json rings = json::array();
  rings.push_back(lonLatRing(p.outer));
  for (const auto& h : p.holes) rings.push_back(lonLatRing(h));
  return {{"type", "Polygon"}, {"coordinates", std::move(rings)}};
}

}  // namespace

std::string geoJsonFile(const ExportMission& m) {
  const bool with_z = allAmslKnown(m);
  json features = json::array();
  for (const ExportUav& u : m.uavs) {
    json coords = json::array();
    for (const ExportWaypoint& w : linePoints(u)) {
      json position = {rounded(w.lon_lat.x(), kDegreeDecimals),
                       rounded(w.lon_lat.y(), kDegreeDecimals)};
      if (with_z) position.push_back(rounded(*w.altitude_amsl_m, 3));
      coords.push_back(std::move(position));
    }
    json times = json::array();
    for (const ExportWaypoint& w : linePoints(u)) times.push_back(rounded(w.time_s, 3));
    json props;
    props["kind"] = "uav_path";
    props["uav"] = u.id;
    props["status"] = u.status;
    props["failure_time_s"] = u.failure_time_s ? json(*u.failure_time_s) : json(nullptr);
    props["altitude_m"] = u.altitude_m;
    props["altitude_reference"] =
        m.altitude_is_amsl ? "above mean sea level" : "above ground level";
    props["z"] = with_z ? json("flown altitude above mean sea level [m]") : json(nullptr);
    props["home_altitude_amsl_m"] = optionalJson(u.home_amsl_m);
    props["min_ground_clearance_m"] = optionalJson(u.min_ground_clearance_m);
    props["max_height_above_ground_m"] = optionalJson(u.max_height_above_ground_m);
    props["turns"] = u.turns;
    props["turns_before_simplification"] = u.turns_before_simplification;
    props["waypoints"] = u.waypoints.size();
    props["path_length_m"] = u.path_length_m;
    props["min_clearance_m"] =
        std::isinf(u.min_clearance_m) ? json(nullptr) : json(rounded(u.min_clearance_m, 3));
    // mission.json has no per-UAV value: this is the fleet's Eq. 9 figure, named as such.
    props["fleet_discovery_probability_eq9"] =
        m.fleet_discovery_probability ? json(*m.fleet_discovery_probability) : json(nullptr);
    props["times_s"] = std::move(times);  // planned arrival per vertex [s from the start]
    props["stroke"] = webColor(u.id);
    if (!m.groups.empty()) {
      props["group"] = groupOf(m, u).name;
      props["vehicle"] = planner::vehicleTypeName(u.vehicle);
      props["speed_mps"] = u.speed_mps;
    }
    if (m.return_to_base) {
      json sortie = json::array();  // per vertex, like times_s
      for (std::size_t f = 0; f < u.sorties.size(); ++f) {
        for (std::size_t k = u.sorties[f].begin; k < u.sorties[f].end; ++k) sortie.push_back(f + 1);
      }
      if (sortie.size() == 1) sortie.push_back(sortie.front());
      props["sortie_per_vertex"] = std::move(sortie);
      props["sorties"] = u.sorties.size();
    }
    features.push_back({{"type", "Feature"},
                        {"geometry", {{"type", "LineString"}, {"coordinates", std::move(coords)}}},
                        {"properties", std::move(props)}});
  }
  for (std::size_t i = 0; i < m.no_fly.size(); ++i) {
    features.push_back({{"type", "Feature"},
                        {"geometry", polygonGeometry(m.no_fly[i])},
                        {"properties",
                         {{"kind", "no_fly"},
                          {"index", i + 1},
                          {"safety_margin_m", m.margin_m},
                          {"fill", "#808080"}}}});
  }
  for (const auto& p : m.search_area) {
    features.push_back({{"type", "Feature"},
                        {"geometry", polygonGeometry(p)},
                        {"properties", {{"kind", "search_area"}, {"fill-opacity", 0.0}}}});
  }
  json fc;
  fc["type"] = "FeatureCollection";
  fc["name"] = title(m);
  fc["features"] = std::move(features);
  return fc.dump(1) + "\n";
}

}  // namespace deroa::exporter::detail
