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

/// Raises altitudes (never lowers them) so that no leg climbs or descends more steeply than
/// `gradient` (rise over run): the least such envelope, max over j of z_j − gradient·|s_j − s_k|
/// along the path, found by one pass each way. Returns how many waypoints were raised.
int limitClimb(std::vector<ExportWaypoint>& w, double gradient) {
  const std::size_t n = w.size();
  std::vector<double> before(n);
  for (std::size_t k = 0; k < n; ++k) before[k] = w[k].altitude_amsl_m.value_or(0.0);
  auto relax = [&](std::size_t k, std::size_t from) {
    if (!w[k].altitude_amsl_m || !w[from].altitude_amsl_m) return;
    const double run = (w[k].xy - w[from].xy).norm();
    w[k].altitude_amsl_m =
        std::max(*w[k].altitude_amsl_m, *w[from].altitude_amsl_m - gradient * run);
  };
  for (std::size_t k = 1; k < n; ++k) relax(k, k - 1);
  for (std::size_t k = n - 1; k-- > 0;) relax(k, k + 1);
  int raised = 0;
  for (std::size_t k = 0; k < n; ++k) {
    raised += w[k].altitude_amsl_m && *w[k].altitude_amsl_m > before[k] + 1e-9 ? 1 : 0;
  }
  return raised;
}

}  // namespace

void resolveAltitudes(const ExportMission& m, ExportUav& u, const ExportOptions& options,
                      const std::string& mission_file) {
  // A UAV re-planned in the air took off elsewhere: the ground under its first waypoint is not
  // its home, so only --home-alt-m gives altitudes above home.
  u.home_amsl_m = options.home_altitude_amsl_m ? options.home_altitude_amsl_m
                  : u.airborne_start           ? std::nullopt
                                               : u.waypoints.front().ground_m;
  const std::size_t n = u.waypoints.size();
  std::vector<bool> has_ground(n, false);
  for (std::size_t k = 0; k < n; ++k) {
    ExportWaypoint& w = u.waypoints[k];
    // h above the highest ground of both legs meeting here: straight legs between such
    // waypoints never come closer than h to the ground they cross.
    const std::optional<double> ground =
        highest({w.ground_m, w.leg_max_ground_m,
                 k > 0 ? u.waypoints[k - 1].leg_max_ground_m : std::nullopt});
    if (m.altitude_is_amsl) {
      w.altitude_amsl_m = m.altitude_m;
    } else if (ground) {
      w.altitude_amsl_m = *ground + m.altitude_m;
      has_ground[k] = true;
    } else if (u.home_amsl_m) {
      w.altitude_amsl_m = *u.home_amsl_m + m.altitude_m;  // no DEM here: flat at h above home
    }
  }
  if (m.max_climb_deg < 90.0) {
    u.raised_for_climb = limitClimb(u.waypoints, std::tan(m.max_climb_deg * M_PI / 180.0));
  }
  for (std::size_t k = 0; k < n; ++k) {
    ExportWaypoint& w = u.waypoints[k];
    if (w.altitude_amsl_m && u.home_amsl_m) {
      w.altitude_above_home_m = *w.altitude_amsl_m - *u.home_amsl_m;
    } else if (!m.altitude_is_amsl && !has_ground[k]) {
      w.altitude_above_home_m = m.altitude_m;
    }
  }
  for (std::size_t k = 0; k + 1 < n; ++k) {
    const ExportWaypoint& a = u.waypoints[k];
    const ExportWaypoint& b = u.waypoints[k + 1];
    if (a.altitude_amsl_m && b.altitude_amsl_m) {
      const double run = (b.xy - a.xy).norm();
      const double deg = std::atan2(*b.altitude_amsl_m - *a.altitude_amsl_m, run) * 180.0 / M_PI;
      if (!u.steepest_leg_deg || std::abs(deg) > std::abs(*u.steepest_leg_deg)) {
        u.steepest_leg_deg = deg;
        u.steepest_leg = static_cast<int>(k) + 1;
      }
    }
    if (!a.leg_max_ground_m || !a.altitude_amsl_m || !b.altitude_amsl_m) continue;
    const double clearance = std::min(*a.altitude_amsl_m, *b.altitude_amsl_m) - *a.leg_max_ground_m;
    if (clearance < 0.0) {
      throw InputError(mission_file,
                       "UAV " + std::to_string(u.id) + ": leg " + std::to_string(k + 1) +
                           " flies " + geometry::formatFixed(-clearance, 1) +
                           " m below the highest ground it crosses (" +
                           geometry::formatFixed(*a.leg_max_ground_m, 1) +
                           " m AMSL in the map's elevation "
                           "band) at " +
                           geometry::formatFixed(m.altitude_m, 1) +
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

/// How the exported altitudes were chosen, for stdout.
std::string altitudeSummary(const ExportMission& m) {
  const bool dem = std::any_of(m.uavs.begin(), m.uavs.end(), [](const ExportUav& u) {
    return u.waypoints.front().ground_m.has_value();
  });
  std::string s = "altitude: planned " + geometry::formatFixed(m.altitude_m, 1) +
                  (m.altitude_is_amsl ? " m above mean sea level" : " m above ground level");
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
