// SPDX-License-Identifier: MIT
#include <algorithm>
#include <cmath>
#include <map>

#include "deroa/geometry/base64.hpp"
#include "deroa/geometry/format.hpp"
#include "deroa/planner/planner_registry.hpp"
#include "deroa/report/mission_report.hpp"

#include "html.hpp"
#include "sections.hpp"

namespace deroa::report {

using detail::member;
using detail::numberAt;
using nlohmann::json;

namespace {

constexpr const char* kStyle = R"(
@page { size: A4 landscape; margin: 12mm; }
body { font-family: "DejaVu Sans", "Liberation Sans", Arial, Helvetica, sans-serif;
       font-size: 10pt; line-height: 1.35; color: #1d1d1f; margin: 0 auto; max-width: 1300px;
       padding: 1em 2em; }
h1 { font-size: 18pt; margin: 0 0 0.2em; }
h2 { font-size: 14pt; margin: 1.4em 0 0.4em; border-bottom: 2px solid #35506b;
     break-after: avoid; page-break-after: avoid; }
h3 { font-size: 11pt; margin: 1em 0 0.3em; break-after: avoid; page-break-after: avoid; }
p.lead { color: #444; margin-top: 0; }
table { border-collapse: collapse; width: 100%; margin: 0.3em 0 1em; }
thead { display: table-header-group; }
tr, td, th { break-inside: avoid; page-break-inside: avoid; }
th, td { border: 1px solid #b8c0c8; padding: 3px 6px; text-align: left; vertical-align: top; }
th { background: #e8edf2; }
td.num { text-align: right; white-space: nowrap; font-variant-numeric: tabular-nums; }
table.metrics td:last-child { color: #444; font-size: 9pt; }
table.facts td:first-child { width: 34%; font-weight: bold; }
table.metrics { table-layout: fixed; }
table.metrics th:nth-child(1) { width: 22%; }
table.metrics th:nth-child(2) { width: 10%; }
table.metrics th:nth-child(3) { width: 18%; }
div.grid { display: grid; grid-template-columns: 1fr 1fr; column-gap: 1.5em; }
div.grid > div { break-inside: avoid; page-break-inside: avoid; }
table.pairs td:nth-child(odd) { font-weight: bold; }
figure { margin: 1em 0; break-inside: avoid; page-break-inside: avoid; text-align: center; }
figure img { max-width: 100%; height: auto; border: 1px solid #ccc; }
figcaption { font-size: 9pt; color: #444; margin-top: 0.3em; }
p.note { font-size: 9pt; color: #555; }
@media print {
  body { max-width: none; padding: 0; }
  figure img { max-height: 165mm; }
}
)";

std::string metresOrNa(const std::optional<double>& v, const std::string& why) {
  return v ? html::metres(*v) : html::notAvailable(why);
}

std::string text(const json& j, std::string_view path, const std::string& otherwise = "n/a") {
  const json* v = member(j, path);
  return v != nullptr ? html::jsonText(*v) : otherwise;
}

/// The scenario as metrics.json states it (the whole of it), else mission.json's.
const json& scenarioOf(const MissionReport& r) {
  const json* s = member(r.metrics, "scenario");
  return s != nullptr && s->is_object() ? *s : r.plan.scenario;
}

std::string speedText(double mps) {
  return geometry::formatFixed(mps, 1) + " m/s (" + geometry::formatFixed(mps * 3.6, 0) + " km/h)";
}

std::string footprintText(const json& j) {
  const auto a = numberAt(j, "footprint_semi_major_m");
  const auto b = numberAt(j, "footprint_semi_minor_m");
  if (!a || !b) return html::notAvailable("not in the scenario");
  return "ellipse, semi-axes " + html::metres(*a) + " x " + html::metres(*b);
}

std::string altitudeText(const json& s, std::optional<double> altitude_m) {
  if (!altitude_m) return html::notAvailable("not in the scenario");
  const bool amsl = text(s, "altitude_reference") == "amsl";
  return html::metres(*altitude_m) +
         (amsl ? " above mean sea level (AMSL)" : " above the ground (AGL)");
}

using Facts = std::vector<std::vector<html::Cell>>;

void fact(Facts& f, const std::string& what, const std::string& value) {
  f.push_back({html::text(what), html::text(value)});
}

void fleetFacts(const MissionReport& r, const json& s, Facts& f) {
  fact(f, "UAVs",
       text(s, "uav_count") + " (" + text(r.metrics, "fleet/faulty", "?") +
           " faulty during the mission)");
  const json* groups = member(s, "groups");
  if (groups != nullptr && groups->is_array() && !groups->empty()) {
    for (const json& g : *groups) {
      std::string line = text(g, "count") + " x " + text(g, "vehicle");
      if (const auto v = numberAt(g, "speed_mps")) line += ", " + speedText(*v);
      line += ", altitude " + altitudeText(s, numberAt(g, "altitude_m"));
      line += ", sensor " + footprintText(g);
      if (const auto e = numberAt(g, "endurance_s")) line += ", endurance " + html::minutes(*e);
      fact(f, "group " + text(g, "name"), line);
    }
  } else {
    fact(f, "vehicle", text(s, "vehicle", "not stated (the exports take fixed-wing)"));
    const auto v = numberAt(s, "speed_mps");
    fact(f, "speed", v ? speedText(*v) : html::notAvailable("not in the scenario"));
    fact(f, "altitude", altitudeText(s, numberAt(s, "altitude_m")));
    if (const auto e = numberAt(s, "endurance_s")) fact(f, "endurance", html::minutes(*e));
  }
  fact(f, "return to base", text(s, "return_to_base", "no"));
}

void sensorFacts(const json& s, Facts& f) {
  const json* groups = member(s, "groups");
  const bool mixed = groups != nullptr && groups->is_array() && !groups->empty();
  fact(f, "sensor footprint", mixed ? "per group (above)" : footprintText(s));
  fact(f, "P_d (detection probability of a look where a target is)", text(s, "p_d"));
  fact(f, "P_fa (false-alarm probability of a look where none is)", text(s, "p_fa"));
}

std::string bundleIdentity(const MissionReport& r) {
  const json& m = r.bundle_manifest;
  if (m.is_null()) return html::notAvailable(r.bundle_note);
  std::string s = "built from " + text(m, "config");
  const std::string config_sha = text(m, "config_sha256", "");
  if (!config_sha.empty()) s += " (SHA-256 " + config_sha.substr(0, 16) + "...)";
  const std::string layers_sha = text(m, "layers/sha256", "");
  if (!layers_sha.empty()) s += "; layers.tif SHA-256 " + layers_sha.substr(0, 16) + "...";
  s += "; bands " + text(m, "bands");
  return s;
}

void mapFacts(const MissionReport& r, Facts& f) {
  const geometry::GridSpec& g = r.plan.spec;
  fact(f, "map bundle", r.plan.bundle.empty() ? "not named in map.json" : r.plan.bundle);
  fact(f, "bundle identity", bundleIdentity(r));
  if (!r.bundle_manifest.is_null()) {
    const json* t = member(r.bundle_manifest, "terrain");
    fact(f, "terrain model",
         t != nullptr && t->is_object()
             ? text(*t, "file") + " (" + text(*t, "format", "") + "; " +
                   geometry::formatNumber(numberAt(*t, "resolution_m").value_or(0.0)) + " m voxels)"
             : "none");
  }
  fact(f, "grid",
       std::to_string(g.rows) + " x " + std::to_string(g.cols) + " cells of " +
           html::metres(g.cell_size) + " (" + html::kilometres(g.cols * g.cell_size) + " x " +
           html::kilometres(g.rows * g.cell_size) + ")");
  fact(f, "CRS", r.crs_name);
  fact(f, "obstacle polygons (no-fly zones)", std::to_string(r.plan.obstacles.size()));
}

void missionFacts(const MissionReport& r, const json& s, Facts& f) {
  const std::string kind = text(s, "planner", text(r.metrics, "planner/kind"));
  const planner::PlannerEntry* entry = planner::findPlanner(kind);
  fact(f, "planner", entry != nullptr ? entry->title + " (" + kind + ")" : kind);
  fact(f, "seed", std::to_string(r.plan.summary.seed));
  fact(f, "mission time T", html::minutes(r.plan.summary.duration_s));
  if (r.plan.summary.start_time) fact(f, "start time", *r.plan.summary.start_time);
  fact(f, "observation model", text(r.metrics, "observations/model"));
  fact(f, "faults", text(s, "faults", "none"));
  fact(f, "simulated targets", text(s, "targets", "0"));
}

std::string scenarioSection(const MissionReport& r) {
  const json& s = scenarioOf(r);
  std::string out = html::heading("scenario", "Scenario");
  Facts fleet, sensor, map, mission;
  fleetFacts(r, s, fleet);
  sensorFacts(s, sensor);
  mapFacts(r, map);
  missionFacts(r, s, mission);
  out += "<div class=\"grid\">\n";
  for (const auto& [title, facts] : {std::pair<const char*, const Facts*>{"Fleet", &fleet},
                                     {"Sensor", &sensor},
                                     {"Map", &map},
                                     {"Mission", &mission}}) {
    out += "<div><h3>" + std::string(title) + "</h3>\n" + html::table({}, *facts, "facts") +
           "</div>\n";
  }
  return out + "</div>\n";
}

std::string picturesSection(const MissionReport& r) {
  std::string out = html::heading("pictures", "Map, paths and plots");
  for (const ReportImage& img : r.images) {
    out += "<figure><img src=\"data:image/png;base64," + geometry::base64Encode(img.png) +
           "\" alt=\"" + html::escape(img.file) + "\"><figcaption>" + html::escape(img.caption) +
           " (" + html::escape(img.file) + ")</figcaption></figure>\n";
  }
  if (!r.missing_images.empty()) {
    std::string list;
    for (const auto& m : r.missing_images) list += (list.empty() ? "" : ", ") + m;
    out += "<p class=\"note\">Not shown: " + html::escape(list) + ".</p>\n";
  }
  return out;
}

/// The export's view of UAV `id`: obstacle clearance and heights above the ground.
const exporter::ExportUav* exportedUav(const MissionReport& r, int id) {
  if (!r.exported) return nullptr;
  for (const auto& u : r.exported->uavs) {
    if (u.id == id) return &u;
  }
  return nullptr;
}

std::string clearanceText(const MissionReport& r, const exporter::ExportUav* e) {
  if (!r.exported) return html::notAvailable("the export refuses the mission, see below");
  if (e == nullptr) return html::notAvailable("no waypoints");
  if (std::isinf(e->min_clearance_m)) return html::notAvailable("no obstacles on the map");
  return html::metres(e->min_clearance_m);
}

std::string heightText(const MissionReport& r, const planner::UavResult& u,
                       const exporter::ExportUav* e) {
  if (!r.exported) return html::notAvailable("the export refuses the mission, see below");
  if (e == nullptr) return html::notAvailable("no waypoints");
  const bool ground =
      std::any_of(u.waypoints.begin(), u.waypoints.end(),
                  [](const planner::Waypoint& w) { return w.ground_m.has_value(); });
  if (!ground) return html::notAvailable("no terrain model: the map has no elevation band");
  const bool legs =
      std::any_of(e->sorties.begin(), e->sorties.end(),
                  [](const exporter::ExportSortie& f) { return f.end - f.begin > 1; });
  if (!legs) return html::notAvailable("no legs: one waypoint per flight");
  return metresOrNa(e->max_height_above_ground_m, "mission.json gives no lowest ground per leg");
}

std::string sortiesText(const planner::UavResult& u) {
  const auto landed = std::count_if(u.sorties.begin(), u.sorties.end(),
                                    [](const planner::Sortie& s) { return s.landed; });
  return std::to_string(u.sorties.size()) + " (" + std::to_string(landed) + " landed at home)";
}

std::string uavSection(const MissionReport& r) {
  const planner::MissionDocument& d = r.plan;
  const bool groups = !d.summary.groups.empty();
  const bool sorties = std::any_of(d.uavs.begin(), d.uavs.end(),
                                   [](const planner::UavResult& u) { return !u.sorties.empty(); });
  std::vector<std::string> head{"UAV"};
  if (groups) head.push_back("group / vehicle");
  for (const char* h : {"status", "take-off", "end", "path length", "waypoints", "turns"}) {
    head.push_back(h);
  }
  if (sorties) head.push_back("sorties");
  head.push_back("lowest clearance to obstacles");
  head.push_back("highest height above ground");
  std::vector<std::vector<html::Cell>> rows;
  for (const planner::UavResult& u : d.uavs) {
    const exporter::ExportUav* e = exportedUav(r, u.id);
    std::vector<html::Cell> row{html::number(std::to_string(u.id))};
    if (groups) {
      const planner::GroupSummary g = planner::vehicleOf(d.summary, u);
      row.push_back(html::text(g.name + " / " +
                               (g.vehicle ? planner::vehicleTypeName(*g.vehicle) : "not stated")));
    }
    std::string status = planner::uavStatusName(u.status);
    if (u.failure_time_s) status += " (failed at " + html::minutes(*u.failure_time_s) + ")";
    if (u.stopped_early) status += " (stopped early: boxed in)";
    row.push_back(html::text(status));
    if (u.track.empty()) {
      row.push_back(html::text(html::notAvailable("does not fly")));
      row.push_back(html::text("—"));
    } else {
      const bool airborne = !u.waypoints.empty() && u.waypoints.front().time_s > 0.0;
      row.push_back(
          html::number(html::minutes(u.track.front().time_s) + (airborne ? " (in the air)" : "")));
      row.push_back(html::number(html::minutes(u.track.back().time_s)));
    }
    row.push_back(html::number(html::kilometres(u.path_length_m)));
    row.push_back(html::number(std::to_string(u.waypoints.size())));
    row.push_back(html::number(std::to_string(u.turns_after)));
    if (sorties) row.push_back(html::text(sortiesText(u)));
    row.push_back(html::number(clearanceText(r, e)));
    row.push_back(html::number(heightText(r, u, e)));
    rows.push_back(std::move(row));
  }
  std::string out = html::heading("uavs", "UAVs") + html::table(head, rows, "uavs");
  out +=
      "<p class=\"note\">Take-off and end: mission times of the first and last point of the "
      "UAV's cell track (a UAV re-planned in the air starts at its last reported state). "
      "Clearance: the smallest distance of the straight waypoint legs to a no-fly polygon, "
      "as deroa export checks them. Height above ground: the most a leg can be above the "
      "lowest ground it crosses, at the altitudes deroa export flies (elevation band).</p>\n";
  if (!r.exported) {
    out += "<p class=\"note\">The export refuses this mission: " + html::escape(r.export_problem) +
           "</p>\n";
  }
  return out;
}

std::string joined(const std::vector<std::string>& items) {
  std::string s;
  for (const auto& i : items) s += (s.empty() ? "" : ", ") + i;
  return s.empty() ? "none" : s;
}

std::string historySection(const MissionReport& r) {
  std::string out = html::heading("history", "History of updates");
  if (!r.history) {
    return out +
           "<p>Planned once, never updated from flown tracks (no history/history.json).</p>\n";
  }
  std::vector<std::vector<html::Cell>> rows;
  for (const feedback::UpdateRecord& u : r.history->updates) {
    const feedback::UpdateSummary& s = u.summary;
    std::map<std::string, int> kinds;
    for (const feedback::Report& rep : s.reports) ++kinds[feedback::reportKindName(rep.kind)];
    std::string applied;
    for (const auto& [k, n] : kinds)
      applied += (applied.empty() ? "" : ", ") + std::to_string(n) + " " + k;
    std::vector<std::string> on_plan;
    for (const int id : s.assumed_on_plan) on_plan.push_back("UAV " + std::to_string(id));
    const std::string coverage =
        s.enterable_cells > 0
            ? html::percent(static_cast<double>(s.covered_cells) / s.enterable_cells) + " (" +
                  std::to_string(s.covered_cells) + " of " + std::to_string(s.enterable_cells) +
                  " cells)"
            : html::notAvailable("no enterable cells recorded");
    rows.push_back({html::number(std::to_string(u.index)), html::number(html::minutes(s.now_s)),
                    html::text(u.from), html::text(joined(u.flown)), html::text(joined(u.reports)),
                    html::number(std::to_string(s.frames)), html::number(std::to_string(s.looks)),
                    html::number(std::to_string(s.hidden)),
                    html::text(applied.empty() ? "none" : applied), html::text(joined(on_plan)),
                    html::number(coverage),
                    html::number(geometry::formatFixed(s.mass_before, 1) + " -> " +
                                 geometry::formatFixed(s.mass_after, 1)),
                    html::text(joined(s.warnings))});
  }
  out += html::table({"update", "up to", "updated mission", "flown tracks", "reports", "frames",
                      "looks", "hidden by terrain", "reports applied", "flown on their plan",
                      "flown coverage (Eq. 8)", "belief mass before -> after", "warnings"},
                     rows, "history");
  out +=
      "<p class=\"note\">Each update replays the flown frames as looks (Eq. 3 with no "
      "detection, cells hidden by the terrain left out) and applies the reports; flown "
      "coverage counts the cells looked at by all flights so far; belief mass is the sum of "
      "p over the enterable cells.</p>\n";
  std::vector<std::vector<html::Cell>> state;
  for (std::size_t i = 0; i < r.history->state.uavs.size(); ++i) {
    const planner::UavStart& s = r.history->state.uavs[i];
    std::string status = planner::uavStatusName(s.status);
    if (s.status_time_s) status += " since " + html::minutes(*s.status_time_s);
    state.push_back(
        {html::number(std::to_string(i + 1)), html::text(status),
         html::number(std::to_string(s.pose.cell.row) + ", " + std::to_string(s.pose.cell.col)),
         html::number(html::minutes(s.pose.time_s))});
  }
  out += "<h3>Each UAV after the last update (where this plan starts from)</h3>\n" +
         html::table({"UAV", "status", "cell (row, col)", "at"}, state);
  return out;
}

std::string scenarioAppendix(const MissionReport& r) {
  constexpr std::size_t kPairsPerRow = 3;
  std::vector<std::vector<html::Cell>> rows;
  for (const auto& [key, value] : scenarioOf(r).items()) {
    if (key == "groups") continue;  // in the fleet table
    if (rows.empty() || rows.back().size() == 2 * kPairsPerRow) rows.emplace_back();
    rows.back().push_back(html::text(key));
    rows.back().push_back(html::text(html::jsonText(value)));
  }
  if (!rows.empty()) rows.back().resize(2 * kPairsPerRow);
  return html::heading("parameters", "Every scenario parameter (metrics.json scenario)") +
         html::table({}, rows, "pairs");
}

}  // namespace

std::string reportHtml(const MissionReport& r) {
  const std::string name = r.source.filename().empty() ? r.source.parent_path().filename().string()
                                                       : r.source.filename().string();
  std::string out =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      "<meta name=\"generator\" content=\"deroa report\">\n<title>" +
      html::escape("deroa mission report: " + name) + "</title>\n<style>" + kStyle +
      "</style>\n</head>\n<body>\n";
  out += "<h1>" + html::escape("Search mission " + name) + "</h1>\n";
  out += "<p class=\"lead\">" +
         html::escape("deroa mission report of " + r.source.string() + ": " +
                      std::to_string(r.plan.uavs.size()) +
                      " UAVs, T = " + html::minutes(r.plan.summary.duration_s) + ", seed " +
                      std::to_string(r.plan.summary.seed) + ".") +
         "</p>\n";
  out += scenarioSection(r);
  out += picturesSection(r);
  out += uavSection(r);
  out += detail::metricsSection(r);
  out += historySection(r);
  out += scenarioAppendix(r);
  return out + "</body>\n</html>\n";
}

}  // namespace deroa::report
