// SPDX-License-Identifier: MIT
#include "deroa/feedback/live_events.hpp"

#include <cmath>

#include <nlohmann/json.hpp>

#include "deroa/geometry/crs_transform.hpp"
#include "deroa/geometry/error.hpp"

#include "log_input.hpp"

namespace deroa::feedback {

using nlohmann::json;

namespace {

/// Reads the keys of one event object, wording errors as "<where>: key '<key>' …".
class EventReader {
 public:
  EventReader(const json& j, std::string where) : j_(j), where_(std::move(where)) {}

  [[noreturn]] void fail(const std::string& key, const std::string& problem) const {
    throw InputError(where_, "key '" + key + "' " + problem);
  }
  bool has(const std::string& key) const { return j_.contains(key) && !j_[key].is_null(); }
  std::optional<double> number(const std::string& key) const {
    if (!has(key)) return std::nullopt;
    if (!j_[key].is_number() || !std::isfinite(j_[key].get<double>())) {
      fail(key, "must be a finite number, found " + detail::quoted(j_[key].dump()));
    }
    return j_[key].get<double>();
  }
  std::optional<std::string> text(const std::string& key) const {
    if (!has(key)) return std::nullopt;
    if (!j_[key].is_string())
      fail(key, "must be a string, found " + detail::quoted(j_[key].dump()));
    return j_[key].get<std::string>();
  }
  std::optional<int> uav() const {
    if (!has("uav")) return std::nullopt;
    const json& v = j_["uav"];
    if (!v.is_number_integer() || v.get<long long>() < 1 || v.get<long long>() > 1000000) {
      fail("uav", "must be a UAV id (an integer >= 1), found " + detail::quoted(v.dump()));
    }
    return static_cast<int>(v.get<long long>());
  }
  double time(const MissionClock& clock) const {
    if (const auto t = number("time_s"))
      return detail::missionSeconds(*t, where_, "event", "time_s");
    if (const auto iso = text("time"))
      return detail::missionIsoTime(*iso, clock, where_, "event", "time");
    fail("time_s", "is missing (or give 'time' in ISO 8601)");
  }
  std::optional<Eigen::Vector2d> lonLat(bool required) const {
    const auto lat = number("lat");
    const auto lon = number("lon");
    if (!lat || !lon) {
      if (required || lat || lon) fail(lat ? "lon" : "lat", "is missing");
      return std::nullopt;
    }
    detail::checkLonLat(*lon, *lat, where_, "event", "lat");
    return Eigen::Vector2d(*lon, *lat);
  }

 private:
  const json& j_;
  std::string where_;
};

std::optional<ReportKind> kindOf(const std::string& type) {
  if (type == "detection") return ReportKind::Detection;
  if (type == "clue") return ReportKind::Clue;
  if (type == "searched") return ReportKind::Searched;
  if (type == "lost" || type == "failure") return ReportKind::Lost;
  if (type == "landed") return ReportKind::Landed;
  return std::nullopt;
}

}  // namespace

LiveEvent parseLiveEvent(const std::string& line, const std::string& where,
                         const std::string& crs_wkt, const MissionClock& clock) {
  json j;
  try {
    j = json::parse(line);
  } catch (const json::exception&) {  // not JSON, or a number beyond double's range
    throw InputError(where, "is not a JSON object: " + detail::quoted(line));
  }
  if (!j.is_object()) throw InputError(where, "is not a JSON object: " + detail::quoted(line));
  const EventReader in(j, where);
  const auto type = in.text("type");
  if (!type) in.fail("type", "is missing (position, detection, clue, searched, lost, landed)");
  LiveEvent ev;
  auto toMap = [&](const Eigen::Vector2d& lon_lat) {
    return geometry::fromLonLat({lon_lat}, crs_wkt, where).front();
  };
  if (*type == "position") {
    const auto uav = in.uav();
    if (!uav) in.fail("uav", "is missing");
    const Eigen::Vector2d ll = *in.lonLat(true);
    ev.is_position = true;
    ev.position.uav = *uav;
    ev.position.source = where;
    ev.position.points.push_back({in.time(clock), toMap(ll), ll});
    return ev;
  }
  const auto kind = kindOf(*type);
  if (!kind) {
    in.fail("type", "must be position, detection, clue, searched, lost, failure or landed, found " +
                        detail::quoted(*type));
  }
  Report& r = ev.report;
  r.kind = *kind;
  r.source = where;
  r.time_s = in.time(clock);
  r.uav = in.uav();
  r.team = in.text("team").value_or("");
  if (!r.uav && r.team.empty()) in.fail("uav", "or 'team' must say who reports");
  if ((r.kind == ReportKind::Lost || r.kind == ReportKind::Landed) && !r.uav) {
    in.fail("uav",
            "is missing: a " + std::string(reportKindName(r.kind)) + " report names its UAV");
  }
  const bool located = r.kind == ReportKind::Detection || r.kind == ReportKind::Clue ||
                       r.kind == ReportKind::Searched;
  if (const auto ll = in.lonLat(located)) {
    r.point_lon_lat = *ll;
    r.point = toMap(*ll);
  }
  r.confidence = in.number("confidence").value_or(1.0);
  if (!(r.confidence > 0.0 && r.confidence <= 1.0)) in.fail("confidence", "must lie in (0, 1]");
  r.radius_m = in.number("radius_m").value_or(0.0);
  if (r.radius_m < 0.0) in.fail("radius_m", "must be >= 0");
  r.p_d = in.number("p_d");
  if (r.kind == ReportKind::Searched) {
    if (!r.p_d || !(*r.p_d > 0.0 && *r.p_d <= 1.0)) {
      in.fail("p_d", "must be given in (0, 1] for a searched area");
    }
    if (!(r.radius_m > 0.0)) in.fail("radius_m", "must be > 0 for a searched area");
  }
  return ev;
}

}  // namespace deroa::feedback
