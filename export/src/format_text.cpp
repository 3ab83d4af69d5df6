// SPDX-License-Identifier: MIT
#include "format_text.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>

#include "deroa/export/palette.hpp"
#include "deroa/geometry/error.hpp"
#include "deroa/geometry/format.hpp"

namespace deroa::exporter::detail {

std::string deg(double v) {
  return geometry::formatFixed(v, kDegreeDecimals);
}

std::string metres(double v) {
  return geometry::formatFixed(v, 3);
}

double rounded(double v, int decimals) {
  const double f = std::pow(10.0, decimals);
  return std::round(v * f) / f;
}

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (const char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

namespace {

std::string hex2(std::uint8_t v) {
  static const char* digits = "0123456789abcdef";
  return {digits[v / 16], digits[v % 16]};
}

}  // namespace

std::string kmlColor(int id) {
  const Rgb c = uavColour(id);
  return "ff" + hex2(c.b) + hex2(c.g) + hex2(c.r);
}

std::string webColor(int id) {
  const Rgb c = uavColour(id);
  return "#" + hex2(c.r) + hex2(c.g) + hex2(c.b);
}

std::string title(const ExportMission& m) {
  return "deroa mission (seed " + std::to_string(m.seed) + ")";
}

std::vector<ExportWaypoint> linePoints(const ExportUav& u) {
  std::vector<ExportWaypoint> p = u.waypoints;
  if (p.size() == 1) p.push_back(p.front());
  return p;
}

std::vector<ExportWaypoint> linePoints(const ExportUav& u, const ExportSortie& f) {
  const auto at = [&](std::size_t k) {
    return u.waypoints.begin() + static_cast<std::ptrdiff_t>(k);
  };
  std::vector<ExportWaypoint> p(at(f.begin), at(f.end));
  if (p.size() == 1) p.push_back(p.front());
  return p;
}

const planner::GroupSummary& groupOf(const ExportMission& m, const ExportUav& u) {
  return m.groups.at(static_cast<std::size_t>(u.group));
}

double acceptanceRadiusM(const ExportMission& m) {
  return 0.5 * m.spec.cell_size;
}

double autopilotAltitude(const ExportWaypoint& w, const ExportOptions& o) {
  return o.altitude_frame == AltitudeFrame::Amsl ? w.altitude_amsl_m.value_or(kNaN)
                                                 : w.altitude_above_home_m.value_or(kNaN);
}

int autopilotFrame(const ExportOptions& o) {
  return o.altitude_frame == AltitudeFrame::Amsl ? kFrameGlobal : kFrameGlobalRelativeAlt;
}

void requireAutopilotAltitudes(const ExportMission& m, const ExportOptions& o) {
  const std::string mission_file = (std::filesystem::path(m.source) / "mission.json").string();
  for (const ExportUav& u : m.uavs) {
    for (const ExportWaypoint& w : u.waypoints) {
      if (o.altitude_frame == AltitudeFrame::RelativeToHome && !w.altitude_above_home_m) {
        throw InputError(
            mission_file,
            "UAV " + std::to_string(u.id) +
                (u.airborne_start ? ": its plan starts in the air (re-planned), so altitudes "
                                    "above its take-off point need that point's altitude: give "
                                    "--home-alt-m (the launch site, m AMSL) or --altitude-frame "
                                    "amsl"
                                  : ": altitudes above the take-off point need its altitude, "
                                    "unknown without a DEM value there: give --home-alt-m"));
      }
      if (o.altitude_frame == AltitudeFrame::Amsl && !w.altitude_amsl_m) {
        throw InputError(mission_file, "UAV " + std::to_string(u.id) +
                                           ": --altitude-frame amsl needs the ground altitude, "
                                           "unknown without a DEM: give --home-alt-m");
      }
    }
    const bool lands = std::any_of(u.sorties.begin(), u.sorties.end(),
                                   [](const ExportSortie& f) { return f.landed; });
    if (o.altitude_frame == AltitudeFrame::Amsl && lands && !u.home_amsl_m) {
      throw InputError(mission_file, "UAV " + std::to_string(u.id) +
                                         ": landing at home with --altitude-frame amsl needs the "
                                         "altitude of home, unknown without a DEM: give "
                                         "--home-alt-m");
    }
  }
}

std::vector<AutopilotItem> autopilotItems(const ExportMission& m, const ExportUav& u,
                                          const ExportSortie& f, const ExportOptions& o) {
  const bool fixed_wing = u.vehicle == planner::VehicleType::FixedWing;
  const ExportWaypoint& home = u.waypoints[f.begin];
  const ExportWaypoint& last = u.waypoints[f.end - 1];
  std::vector<AutopilotItem> items;
  // A UAV re-planned in the air flies on from where it is; later sorties take off again.
  if (!(f.begin == 0 && u.airborne_start)) {
    items.push_back({kCmdNavTakeoff,
                     {fixed_wing ? kFixedWingTakeoffPitchDeg : 0.0, 0.0, 0.0, kNaN},
                     home.lon_lat.y(),
                     home.lon_lat.x(),
                     autopilotAltitude(home, o)});
  }
  for (std::size_t k = f.begin; k < f.end; ++k) {
    const ExportWaypoint& w = u.waypoints[k];
    items.push_back({kCmdNavWaypoint,
                     {0.0, acceptanceRadiusM(m), 0.0, kNaN},
                     w.lon_lat.y(),
                     w.lon_lat.x(),
                     autopilotAltitude(w, o)});
  }
  if (!f.landed) {
    items.push_back({kCmdNavReturnToLaunch, {0.0, 0.0, 0.0, 0.0}, 0.0, 0.0, 0.0, false});
    return items;
  }
  if (fixed_wing) {  // PX4 and ArduPilot find the landing of a mission (and of RTL) by this mark
    items.push_back({kCmdDoLandStart,
                     {0.0, 0.0, 0.0, 0.0},
                     last.lon_lat.y(),
                     last.lon_lat.x(),
                     autopilotAltitude(last, o)});
  }
  // On the ground at home: 0 above it, or its own altitude (requireAutopilotAltitudes).
  const double ground =
      o.altitude_frame == AltitudeFrame::Amsl ? u.home_amsl_m.value_or(kNaN) : 0.0;
  items.push_back({kCmdNavLand, {0.0, 0.0, 0.0, kNaN}, last.lon_lat.y(), last.lon_lat.x(), ground});
  return items;
}

bool allAmslKnown(const ExportMission& m) {
  return std::all_of(m.uavs.begin(), m.uavs.end(), [](const ExportUav& u) {
    return std::all_of(u.waypoints.begin(), u.waypoints.end(),
                       [](const ExportWaypoint& w) { return w.altitude_amsl_m.has_value(); });
  });
}

std::string plannedAltitudeText(const ExportMission& m) {
  std::string planned = metres(m.altitude_m) + " m";
  if (!m.groups.empty()) {
    planned.clear();
    for (const planner::GroupSummary& g : m.groups) {
      planned += (planned.empty() ? "" : ", ") + metres(g.altitude_m) + " m (" + g.name + ")";
    }
  }
  return planned + (m.altitude_is_amsl ? " above mean sea level" : " above ground level");
}

std::string plannedAltitudeText(const ExportMission& m, const ExportUav& u) {
  return metres(u.altitude_m) +
         (m.altitude_is_amsl ? " m above mean sea level" : " m above ground level");
}

nlohmann::json optionalJson(const std::optional<double>& v) {
  return v ? nlohmann::json(rounded(*v, 3)) : nlohmann::json(nullptr);
}

}  // namespace deroa::exporter::detail
