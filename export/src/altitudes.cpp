// SPDX-License-Identifier: MIT
#include "altitudes.hpp"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <optional>
#include <vector>

#include "deroa/geometry/error.hpp"
#include "deroa/geometry/format.hpp"

namespace deroa::exporter::detail {

namespace {

/// The highest of the ground values that exist, or empty when none does.
std::optional<double> highest(std::initializer_list<std::optional<double>> values) {
  std::optional<double> top;
  for (const auto& v : values) {
    if (v && (!top || *v > *top)) top = v;
  }
  return top;
}

/// Raises the altitudes of waypoints [begin, end) (never lowers them) so that no leg climbs or
/// descends more steeply than `gradient` (rise over run): the least such envelope, max over j of
/// z_j − gradient·|s_j − s_k| along the path, found by one pass each way. Returns how many
/// waypoints were raised.
int limitClimb(std::vector<ExportWaypoint>& w, std::size_t begin, std::size_t end,
               double gradient) {
  if (end - begin < 2) return 0;
  std::vector<double> before(end - begin);
  for (std::size_t k = begin; k < end; ++k) before[k - begin] = w[k].altitude_amsl_m.value_or(0.0);
  auto relax = [&](std::size_t k, std::size_t from) {
    if (!w[k].altitude_amsl_m || !w[from].altitude_amsl_m) return;
    const double run = (w[k].xy - w[from].xy).norm();
    w[k].altitude_amsl_m =
        std::max(*w[k].altitude_amsl_m, *w[from].altitude_amsl_m - gradient * run);
  };
  for (std::size_t k = begin + 1; k < end; ++k) relax(k, k - 1);
  for (std::size_t k = end - 1; k-- > begin;) relax(k, k + 1);
  int raised = 0;
  for (std::size_t k = begin; k < end; ++k) {
    raised += w[k].altitude_amsl_m && *w[k].altitude_amsl_m > before[k - begin] + 1e-9 ? 1 : 0;
  }
  return raised;
}

/// The flown altitudes of sortie `f` before the climb limit, and whether each has ground data.
void baseAltitudes(const ExportMission& m, ExportUav& u, const ExportSortie& f,
                   std::vector<bool>& has_ground) {
  for (std::size_t k = f.begin; k < f.end; ++k) {
    ExportWaypoint& w = u.waypoints[k];
    // h above the highest ground of both legs meeting here: straight legs between such
    // waypoints never come closer than h to the ground they cross.
    const std::optional<double> ground =
        highest({w.ground_m, w.leg_max_ground_m,
                 k > f.begin ? u.waypoints[k - 1].leg_max_ground_m : std::nullopt});
    if (m.altitude_is_amsl) {
      w.altitude_amsl_m = u.altitude_m;
    } else if (ground) {
      w.altitude_amsl_m = *ground + u.altitude_m;
      has_ground[k] = true;
    } else if (u.home_amsl_m) {
      w.altitude_amsl_m = *u.home_amsl_m + u.altitude_m;  // no DEM here: flat at h above home
    }
  }
}

/// The steepest leg, the ground clearance and the height above the ground of sortie `s`.
/// @throws InputError naming `mission_file` when a leg passes below the ground it crosses.
void checkLegAltitudes(const ExportMission& m, ExportUav& u, std::size_t s,
                       const std::string& mission_file) {
  const ExportSortie& f = u.sorties[s];
  for (std::size_t k = f.begin; k + 1 < f.end; ++k) {
    const ExportWaypoint& a = u.waypoints[k];
    const ExportWaypoint& b = u.waypoints[k + 1];
    const int leg = static_cast<int>(k - f.begin) + 1;
    if (a.altitude_amsl_m && b.altitude_amsl_m) {
      const double run = (b.xy - a.xy).norm();
      const double deg = std::atan2(*b.altitude_amsl_m - *a.altitude_amsl_m, run) * 180.0 / M_PI;
      if (!u.steepest_leg_deg || std::abs(deg) > std::abs(*u.steepest_leg_deg)) {
        u.steepest_leg_deg = deg;
        u.steepest_leg = leg;
        u.steepest_leg_sortie = static_cast<int>(s) + 1;
      }
    }
    if (!a.leg_max_ground_m || !a.altitude_amsl_m || !b.altitude_amsl_m) continue;
    const double clearance = std::min(*a.altitude_amsl_m, *b.altitude_amsl_m) - *a.leg_max_ground_m;
    if (clearance < 0.0) {
      throw InputError(mission_file,
                       flightName(m, u, s) + ": leg " + std::to_string(leg) + " flies " +
                           geometry::formatFixed(-clearance, 1) +
                           " m below the highest ground it crosses (" +
                           geometry::formatFixed(*a.leg_max_ground_m, 1) +
                           " m AMSL in the map's elevation "
                           "band) at " +
                           geometry::formatFixed(u.altitude_m, 1) +
                           (m.altitude_is_amsl ? " m AMSL" : " m above the take-off point") +
                           "; nothing exported");
    }
    if (!u.min_ground_clearance_m || clearance < *u.min_ground_clearance_m) {
      u.min_ground_clearance_m = clearance;
    }
    if (a.leg_min_ground_m) {
      const double height = std::max(*a.altitude_amsl_m, *b.altitude_amsl_m) - *a.leg_min_ground_m;
      u.max_height_above_ground_m = std::max(u.max_height_above_ground_m.value_or(height), height);
    }
  }
}

}  // namespace

std::string flightName(const ExportMission& m, const ExportUav& u, std::size_t sortie) {
  const std::string uav = "UAV " + std::to_string(u.id);
  return m.return_to_base ? uav + ", sortie " + std::to_string(sortie + 1) : uav;
}

void resolveAltitudes(const ExportMission& m, ExportUav& u, const ExportOptions& options,
                      const std::string& mission_file) {
  // A UAV re-planned in the air took off elsewhere: the ground under its first waypoint is not
  // its home, so only --home-alt-m gives altitudes above home.
  u.home_amsl_m = options.home_altitude_amsl_m ? options.home_altitude_amsl_m
                  : u.airborne_start           ? std::nullopt
                                               : u.waypoints.front().ground_m;
  const std::size_t n = u.waypoints.size();
  std::vector<bool> has_ground(n, false);
  for (const ExportSortie& f : u.sorties) {
    baseAltitudes(m, u, f, has_ground);
    if (m.max_climb_deg < 90.0) {
      u.raised_for_climb +=
          limitClimb(u.waypoints, f.begin, f.end, std::tan(m.max_climb_deg * M_PI / 180.0));
    }
  }
  for (std::size_t k = 0; k < n; ++k) {
    ExportWaypoint& w = u.waypoints[k];
    if (w.altitude_amsl_m && u.home_amsl_m) {
      w.altitude_above_home_m = *w.altitude_amsl_m - *u.home_amsl_m;
    } else if (!m.altitude_is_amsl && !has_ground[k]) {
      w.altitude_above_home_m = u.altitude_m;
    }
  }
  for (std::size_t s = 0; s < u.sorties.size(); ++s) checkLegAltitudes(m, u, s, mission_file);
}

/// How the exported altitudes were chosen, for stdout.
std::string altitudeSummary(const ExportMission& m) {
  const bool dem = std::any_of(m.uavs.begin(), m.uavs.end(), [](const ExportUav& u) {
    return u.waypoints.front().ground_m.has_value();
  });
  std::string planned = geometry::formatFixed(m.altitude_m, 1) + " m";
  if (!m.groups.empty()) {
    planned.clear();
    for (const planner::GroupSummary& g : m.groups) {
      planned += (planned.empty() ? "" : ", ") + geometry::formatFixed(g.altitude_m, 1) + " m (" +
                 g.name + ")";
    }
  }
  std::string s = "altitude: planned " + planned +
                  (m.altitude_is_amsl ? " above mean sea level" : " above ground level");
  if (!m.altitude_is_amsl) {
    s += dem ? "; each waypoint at that height above the highest ground of its legs (map "
               "elevation band)"
             : "; no DEM in the map, so flown at that height above the take-off point "
               "(terrain assumed flat)";
  }
  s += m.altitude_frame == AltitudeFrame::Amsl ? "; autopilot files use AMSL (MAV_FRAME_GLOBAL)"
                                               : "; autopilot files use heights above the "
                                                 "take-off point (MAV_FRAME_GLOBAL_RELATIVE_ALT)";
  const ExportUav& first = m.uavs.front();
  if (first.home_amsl_m) {
    s += m.home_from_option
             ? "; take-off altitude " + geometry::formatFixed(*first.home_amsl_m, 1) +
                   " m AMSL (--home-alt-m)"
             : "; take-off altitude from the DEM at each UAV's start";
  }
  return s + "\n";
}

}  // namespace deroa::exporter::detail
