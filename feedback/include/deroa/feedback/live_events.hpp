// SPDX-License-Identifier: MIT
#pragma once

#include <string>

#include "deroa/feedback/flight_log.hpp"

namespace deroa::feedback {

/// One line of `deroa update --follow`: a UAV's position, or a report.
struct LiveEvent {
  bool is_position = false;
  FlownTrack position;  ///< is_position: the UAV and its one new vertex
  Report report;        ///< otherwise
};

/// Parses one JSON object (README "Live mode"):
///   {"type": "position", "uav": 1, "time_s": 612.5, "lat": 42.51, "lon": 1.54}
///   {"type": "detection" | "clue" | "searched" | "lost" | "failure" | "landed", "time_s": …,
///    "uav": 2 or "team": "…", "lat": …, "lon": …, "radius_m": …, "confidence": …, "p_d": …}
/// with "time" (ISO 8601, needs the mission start) instead of "time_s" where wanted; "failure"
/// is a lost UAV. Positions are converted to the map CRS (`crs_wkt`).
/// @throws InputError naming `where` (e.g. "stdin line 7") and the key: not JSON, not an object,
///         an unknown type, a missing or mistyped key, values out of range (as readReports).
LiveEvent parseLiveEvent(const std::string& line, const std::string& where,
                         const std::string& crs_wkt, const MissionClock& clock);

}  // namespace deroa::feedback
