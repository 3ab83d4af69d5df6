// SPDX-License-Identifier: MIT
#include "deroa/feedback/mission_history.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>

#include "deroa/geometry/error.hpp"
#include "deroa/geometry/geotiff.hpp"
#include "deroa/geometry/input_file.hpp"

namespace deroa::feedback {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr const char* kFormat = "deroa-history/1";

double ms(double t_s) {
  return std::round(t_s * 1000.0) / 1000.0;
}

std::string updateFolder(int index) {
  return "history/update-" + std::to_string(index) + "/";
}

json summaryJson(const UpdateSummary& s) {
  std::map<std::string, int> kinds;
  for (const Report& r : s.reports) ++kinds[reportKindName(r.kind)];
  json j;
  j["now_s"] = ms(s.now_s);
  j["frames"] = s.frames;
  j["looks"] = s.looks;
  j["hidden_by_terrain"] = s.hidden;
  j["reports_applied"] = kinds;
  j["assumed_on_plan"] = s.assumed_on_plan;
  j["warnings"] = s.warnings;
  j["mass_before"] = s.mass_before;
  j["mass_after"] = s.mass_after;
  j["flown_coverage_eq8"] = {
      {"covered_cells", s.covered_cells},
      {"enterable_cells", s.enterable_cells},
      {"coverage",
       s.enterable_cells > 0 ? static_cast<double>(s.covered_cells) / s.enterable_cells : 0.0}};
  return j;
}

/// A member of history.json, of the JSON type `is` checks, or InputError naming the key.
template <class Check>
const json& member(const json& j, const std::string& key, Check is, const std::string& file,
                   const char* expected) {
  if (!j.is_object() || !j.contains(key) || !is(j[key])) {
    throw InputError(file, "key '" + key + "' must be " + expected);
  }
  return j[key];
}

}  // namespace

json historyJson(const MissionHistory& h) {
  json j;
  j["format"] = kFormat;
  j["now_s"] = ms(h.state.now_s);
  json updates = json::array();
  for (const UpdateRecord& u : h.updates) {
    json ju = summaryJson(u.summary);
    ju["index"] = u.index;
    ju["from"] = u.from;
    ju["flown"] = u.flown;
    ju["reports"] = u.reports;
    ju["files"] = updateFolder(u.index);
    updates.push_back(std::move(ju));
  }
  j["updates"] = std::move(updates);
  json uavs = json::array();
  for (std::size_t i = 0; i < h.state.uavs.size(); ++i) {
    const planner::UavStart& s = h.state.uavs[i];
    uavs.push_back(
        {{"id", i + 1},
         {"status", planner::uavStatusName(s.status)},
         {"status_time_s", s.status_time_s ? json(ms(*s.status_time_s)) : json()},
         {"row", s.pose.cell.row},
         {"col", s.pose.cell.col},
         {"heading", s.pose.heading},
         {"time_s", ms(s.pose.time_s)},
         {"looked_until_s", h.state.looked_until_s.size() > i && h.state.looked_until_s[i]
                                ? json(*h.state.looked_until_s[i])
                                : json()}});
  }
  j["uavs"] = std::move(uavs);
  return j;
}

std::vector<std::pair<std::string, std::string>> historyTextFiles(const MissionHistory& h,
                                                                  const std::string& crs_wkt,
                                                                  const MissionClock& clock) {
  std::vector<std::pair<std::string, std::string>> files = h.earlier_files;
  if (!h.updates.empty()) {
    const UpdateRecord& last = h.updates.back();
    files.emplace_back(updateFolder(last.index) + "flown.geojson",
                       flownTracksGeoJson(last.summary.tracks, clock));
    files.emplace_back(updateFolder(last.index) + "reports.geojson",
                       reportsGeoJson(last.summary.reports, crs_wkt, clock));
  }
  files.emplace_back("history/history.json", historyJson(h).dump(2) + "\n");
  return files;
}

geometry::LayeredGrid historyBelief(const MissionHistory& h) {
  geometry::LayeredGrid g(h.state.belief.spec());
  g.add("belief", h.state.belief);
  geometry::Raster<float> looks(h.state.looks.spec());
  h.state.looks.mat().convertTo(looks.mat(), CV_32F);
  g.add("flown_looks", looks);
  return g;
}

namespace {

MissionHistory readHistory(const fs::path& dir, const fs::path& file,
                           const geometry::GridSpec& spec, int uav_count,
                           const MissionClock& clock);

}  // namespace

std::optional<MissionHistory> loadHistory(const fs::path& dir, const geometry::GridSpec& spec,
                                          int uav_count, const MissionClock& clock) {
  const fs::path file = dir / "history" / "history.json";
  std::error_code ec;
  if (!fs::exists(file, ec)) return std::nullopt;
  try {
    return readHistory(dir, file, spec, uav_count, clock);
  } catch (const nlohmann::json::exception& e) {
    // A key of the wrong type (json::value, get): the file is damaged.
    throw InputError(file.string(), std::string("is damaged: ") + e.what());
  }
}

namespace {

MissionHistory readHistory(const fs::path& dir, const fs::path& file,
                           const geometry::GridSpec& spec, int uav_count,
                           const MissionClock& clock) {
  const std::string name = file.string();
  json j;
  try {
    j = json::parse(geometry::readInputFile(file, "a history.json"));
  } catch (const json::exception& e) {
    throw InputError(name, std::string("is not valid JSON: ") + e.what());
  }
  if (!j.is_object() || j.value("format", "") != kFormat) {
    throw InputError(name, std::string("key 'format' must be \"") + kFormat + "\"");
  }
  MissionHistory h;
  h.state.now_s =
      member(
          j, "now_s", [](const json& v) { return v.is_number(); }, name, "a number of seconds")
          .get<double>();
  const json& uavs = member(
      j, "uavs", [](const json& v) { return v.is_array(); }, name, "an array");
  if (static_cast<int>(uavs.size()) != uav_count) {
    throw InputError(name, "key 'uavs' lists " + std::to_string(uavs.size()) +
                               " UAVs, the mission has " + std::to_string(uav_count));
  }
  const auto isInt = [](const json& v) { return v.is_number_integer(); };
  const auto isNum = [](const json& v) { return v.is_number(); };
  for (std::size_t i = 0; i < uavs.size(); ++i) {
    const json& u = uavs[i];
    planner::UavStart s;
    s.pose.cell = {member(u, "row", isInt, name, "an integer").get<int>(),
                   member(u, "col", isInt, name, "an integer").get<int>()};
    s.pose.heading = member(u, "heading", isInt, name, "an integer").get<int>();
    s.pose.time_s = member(u, "time_s", isNum, name, "a number").get<double>();
    const std::string status =
        member(
            u, "status", [](const json& v) { return v.is_string(); }, name, "a string")
            .get<std::string>();
    const std::optional<planner::UavStatus> known = planner::uavStatusFromName(status);
    if (known) s.status = *known;
    if (!known || !spec.contains(s.pose.cell) || s.pose.heading < 0 || s.pose.heading > 7) {
      throw InputError(name, "uavs[" + std::to_string(i) +
                                 "]: status, cell or heading is not one of a UAV on this map");
    }
    if (u.contains("status_time_s") && u["status_time_s"].is_number()) {
      s.status_time_s = u["status_time_s"].get<double>();
    }
    h.state.uavs.push_back(s);
    h.state.looked_until_s.push_back(u.contains("looked_until_s") && u["looked_until_s"].is_number()
                                         ? std::optional<double>(u["looked_until_s"].get<double>())
                                         : std::nullopt);
  }
  const json& updates = member(
      j, "updates", [](const json& v) { return v.is_array(); }, name, "an array");
  for (const json& ju : updates) {
    UpdateRecord r;
    r.index = member(ju, "index", isInt, name, "an integer").get<int>();
    r.from = ju.value("from", "");
    r.flown = ju.value("flown", std::vector<std::string>{});
    r.reports = ju.value("reports", std::vector<std::string>{});
    r.summary.now_s = ju.value("now_s", 0.0);
    r.summary.frames = ju.value("frames", 0);
    r.summary.looks = ju.value("looks", std::int64_t{0});
    r.summary.hidden = ju.value("hidden_by_terrain", std::int64_t{0});
    r.summary.assumed_on_plan = ju.value("assumed_on_plan", std::vector<int>{});
    r.summary.warnings = ju.value("warnings", std::vector<std::string>{});
    r.summary.mass_before = ju.value("mass_before", 0.0);
    r.summary.mass_after = ju.value("mass_after", 0.0);
    if (ju.contains("flown_coverage_eq8") && ju["flown_coverage_eq8"].is_object()) {
      r.summary.covered_cells = ju["flown_coverage_eq8"].value("covered_cells", 0);
      r.summary.enterable_cells = ju["flown_coverage_eq8"].value("enterable_cells", 0);
    }
    const std::string folder = updateFolder(r.index);
    for (const char* f : {"flown.geojson", "reports.geojson"}) {
      const fs::path p = dir / (folder + f);
      h.earlier_files.emplace_back(folder + f, geometry::readInputFile(p, "a history file"));
    }
    // Earlier reports, so that one given again is not applied twice.
    r.summary.reports = readReports(dir / (folder + "reports.geojson"), spec.crs_wkt, clock);
    h.state.reports.insert(h.state.reports.end(), r.summary.reports.begin(),
                           r.summary.reports.end());
    h.updates.push_back(std::move(r));
  }
  const fs::path tif = dir / "history" / "belief.tif";
  const geometry::LayeredGrid g = geometry::readGeoTiff(tif);
  if (g.spec() != spec || !g.contains("belief") || !g.contains("flown_looks")) {
    throw InputError(tif.string(),
                     "does not match the mission's grid or lacks the bands "
                     "'belief' and 'flown_looks'");
  }
  h.state.belief = g.at("belief");
  h.state.looks = geometry::Raster<std::int32_t>(spec, 0);
  g.at("flown_looks").mat().convertTo(h.state.looks.mat(), CV_32S);
  for (int r = 0; r < spec.rows; ++r) {
    for (int c = 0; c < spec.cols; ++c) {
      const float p = h.state.belief.mat()(r, c);
      if (!(p >= 0.0f && p <= 1.0f)) {
        throw InputError(tif.string(), "band 'belief' holds " + std::to_string(p) + " at row " +
                                           std::to_string(r) + ", col " + std::to_string(c) +
                                           ", outside [0, 1]");
      }
    }
  }
  return h;
}

}  // namespace

}  // namespace deroa::feedback
