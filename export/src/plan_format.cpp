// SPDX-License-Identifier: MIT
// QGroundControl .plan (JSON), one per UAV (per sortie with fleet.return_to_base).
#include <array>
#include <cmath>

#include "format_text.hpp"

namespace deroa::exporter::detail {

using nlohmann::json;

namespace {

json params(const std::array<double, 7>& p) {
  json a = json::array();
  for (const double v : p) a.push_back(std::isnan(v) ? json(nullptr) : json(v));
  return a;
}

json simpleItem(int jump_id, int command, const std::array<double, 7>& p, bool has_altitude,
                const ExportOptions& o) {
  json item;
  item["type"] = "SimpleItem";
  item["command"] = command;
  item["frame"] = autopilotFrame(o);
  item["params"] = params(p);
  item["doJumpId"] = jump_id;
  item["autoContinue"] = true;
  if (has_altitude) {  // QGC writes these only for commands that carry an altitude
    item["AMSLAltAboveTerrain"] = nullptr;
    item["Altitude"] = p[6];
    // QGroundControlQmlGlobal::AltMode: 1 = relative to home, 2 = absolute (AMSL)
    item["AltitudeMode"] = o.altitude_frame == AltitudeFrame::Amsl ? 2 : 1;
  }
  return item;
}

json fencePolygon(const geometry::Ring& ring, bool inclusion) {
  json poly = json::array();
  for (const auto& p : ring) {
    poly.push_back({rounded(p.y(), kDegreeDecimals), rounded(p.x(), kDegreeDecimals)});
  }
  return {{"inclusion", inclusion},
          {"polygon", std::move(poly)},
          {"version", 1},
          {"fenceAction", kQgcFenceActionHold}};
}

}  // namespace

std::string planFile(const ExportMission& m, const ExportUav& u, const ExportSortie& f,
                     const ExportOptions& o) {
  const double lat0 = rounded(u.waypoints[f.begin].lon_lat.y(), kDegreeDecimals);
  const double lon0 = rounded(u.waypoints[f.begin].lon_lat.x(), kDegreeDecimals);
  json items = json::array();
  int jump = 1;
  for (const AutopilotItem& it : autopilotItems(m, u, f, o)) {
    const auto& p = it.params;
    items.push_back(
        it.has_position
            ? simpleItem(jump++, it.command,
                         {p[0], p[1], p[2], p[3], rounded(it.lat, kDegreeDecimals),
                          rounded(it.lon, kDegreeDecimals), rounded(it.altitude, 3)},
                         true, o)
            : simpleItem(jump++, it.command, {p[0], p[1], p[2], p[3], 0.0, 0.0, 0.0}, false, o));
  }

  json mission;
  mission["version"] = 2;
  mission["firmwareType"] = o.firmware == Firmware::Px4 ? kAutopilotPx4 : kAutopilotArduPilot;
  mission["vehicleType"] =
      u.vehicle == planner::VehicleType::FixedWing ? kTypeFixedWing : kTypeQuadrotor;
  mission["cruiseSpeed"] = u.speed_mps;
  mission["hoverSpeed"] = u.speed_mps;
  mission["globalPlanAltitudeMode"] = o.altitude_frame == AltitudeFrame::Amsl ? 2 : 1;
  // QGC needs a number here; 0 when the take-off altitude is unknown (no DEM, no --home-alt-m).
  mission["plannedHomePosition"] = {lat0, lon0, rounded(u.home_amsl_m.value_or(0.0), 3)};
  mission["items"] = std::move(items);

  json polygons = json::array();
  // The search area is the inclusion fence; its holes are exclusion polygons (QGC fence
  // polygons have no holes).
  for (const auto& p : m.search_area) {
    polygons.push_back(fencePolygon(p.outer, true));
    for (const auto& h : p.holes) polygons.push_back(fencePolygon(h, false));
  }
  // QGC fence polygons have no holes: a hole in a no-fly zone stays fenced (conservative).
  for (const auto& p : m.no_fly) polygons.push_back(fencePolygon(p.outer, false));

  json plan;
  plan["fileType"] = "Plan";
  plan["version"] = 1;
  plan["groundStation"] = "deroa";
  plan["mission"] = std::move(mission);
  plan["geoFence"] = {
      {"version", 2}, {"polygons", std::move(polygons)}, {"circles", json::array()}};
  plan["rallyPoints"] = {{"version", 2}, {"points", json::array()}};
  return plan.dump(4) + "\n";
}

}  // namespace deroa::exporter::detail
