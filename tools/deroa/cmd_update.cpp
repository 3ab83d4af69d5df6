// SPDX-License-Identifier: MIT
// deroa update MISSION_DIR --flown F... --reports R... [--now TIME] --out NEW
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <set>
#include <sstream>

#include "deroa/feedback/live_events.hpp"
#include "deroa/feedback/mission_history.hpp"
#include "deroa/geometry/error.hpp"
#include "deroa/planner/planner.hpp"

#include "cli.hpp"
#include "mission_folder.hpp"
#include "mission_loop.hpp"
#include "output_folder.hpp"

namespace deroa::cli {

namespace fs = std::filesystem;

namespace {

/// The default look-ahead of --follow re-plans [min]: 10 UAVs on the paper-sized map re-plan in
/// about 140 ms (README "Live mode"), where the whole remaining mission takes about 0.7 s.
constexpr double kFollowHorizonMin = 30.0;

struct UpdateOptions {
  std::string mission_dir;
  std::vector<std::string> flown;
  std::vector<std::string> reports;
  std::string now;  // ISO 8601, or minutes since the mission start
  std::string map;  // overrides the bundle named in mission.json
  std::string out;
  bool follow = false;                // events as JSON lines on stdin
  std::optional<double> horizon_min;  // re-plan this far ahead only (default: to the end)
};

std::string minutes(double t_s) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(1) << t_s / 60.0;
  return s.str();
}

/// One paragraph on what the update applied.
std::string updateText(const feedback::UpdateRecord& r, int uav_count) {
  const feedback::UpdateSummary& s = r.summary;
  std::map<std::string, int> kinds;
  for (const auto& rep : s.reports) ++kinds[feedback::reportKindName(rep.kind)];
  std::ostringstream o;
  o << "update " << r.index << " at minute " << minutes(s.now_s) << ": " << s.tracks.size()
    << " of " << uav_count << " UAVs with flown tracks, " << s.frames << " sensor frames ("
    << s.looks << " cell looks";
  if (s.hidden > 0) o << ", " << s.hidden << " footprint cells hidden by terrain";
  o << "), reports:";
  if (kinds.empty()) o << " none";
  for (const auto& [kind, n] : kinds) o << " " << kind << " " << n;
  o << "\n  sum of p over the enterable cells (expected number of targets): " << std::fixed
    << std::setprecision(2) << s.mass_before << " before, " << s.mass_after << " after\n"
    << "  flown grid coverage (Eq. 8 over the flown looks): " << std::setprecision(3)
    << (s.enterable_cells > 0 ? static_cast<double>(s.covered_cells) / s.enterable_cells : 0.0)
    << " (" << s.covered_cells << " of " << s.enterable_cells << " enterable cells)\n";
  return o.str();
}

/// Re-plans every working UAV from its state on the map after the latest update —
/// operationally (the expected observation model); failures are reported now, not simulated —
/// for the rest of the mission or `horizon_min` ahead, and writes the folder with the history.
planner::MissionResult replanAndWrite(const LoadedMission& m,
                                      const feedback::MissionHistory& history,
                                      const std::string& out, std::optional<double> horizon_min,
                                      std::string* quiet_warnings) {
  planner::MissionConfig config = m.config;
  config.fault_mode = planner::FaultMode::None;
  config.scheduled_faults.clear();
  config.simulate = false;
  if (horizon_min) {
    const double end_s = planner::missionDurationS(m.config, m.map.prior.spec());
    double latest = history.state.now_s;
    for (const auto& u : history.state.uavs) latest = std::max(latest, u.pose.time_s);
    config.duration_steps.reset();
    config.duration_s = std::min(end_s, latest + *horizon_min * 60.0);
  }
  planner::PlanningMap map = m.map;
  map.prior = history.state.belief;
  const planner::MissionSetup setup = planner::setUpReplan(
      config, map, m.yaml_source, history.state.uavs, history.state.looks, history.state.now_s);
  const bool quiet = quiet_warnings != nullptr;
  if (!setup.start_note.empty() && !quiet) std::cerr << "deroa: note: " << setup.start_note << "\n";
  planner::MissionResult result = planner::planMission(setup);

  const int index = history.updates.empty() ? 0 : history.updates.back().index;
  MissionFolder folder;
  folder.out = out;
  folder.bundle = m.bundle_path;
  folder.mission_yaml = m.yaml_text;
  folder.title = std::to_string(config.uav_count) + " UAVs, re-planned at minute " +
                 minutes(history.state.now_s) + ": paths on the map after update " +
                 std::to_string(index);
  folder.extra_files = feedback::historyTextFiles(history, m.map.prior.spec().crs_wkt, m.clock);
  folder.extra_rasters.emplace_back("history/belief.tif", feedback::historyBelief(history));
  folder.quiet = quiet;
  const std::string warnings = writeMissionFolder(folder, result, map, m.terrain.get());
  if (quiet) *quiet_warnings = warnings;
  return result;
}

/// deroa update --follow: one event per stdin line; after each that changes the map, the
/// update of everything received so far and a re-plan into --out, and one JSON line on stdout.
int follow(const UpdateOptions& o, const LoadedMission& m, const feedback::MissionHistory& base) {
  using Clock = std::chrono::steady_clock;
  const geometry::GridSpec& spec = m.map.prior.spec();
  const int uav_count = m.config.uav_count;
  const SensorContext sensor(m);
  feedback::UpdateContext ctx = sensor.context();
  ctx.planned = &m.plan.uavs;
  std::vector<feedback::FlownTrack> tracks;  // one per UAV, every position received
  std::vector<feedback::Report> reports;
  std::set<std::string> warned;
  std::string line;
  int line_no = 0;
  int replans = 0;
  while (std::getline(std::cin, line)) {
    ++line_no;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const auto t0 = Clock::now();
    const std::string where = "stdin line " + std::to_string(line_no);
    bool changed = true;
    bool added_track = false, added_report = false;
    feedback::FlownTrack* added_point = nullptr;
    try {
      feedback::LiveEvent ev = feedback::parseLiveEvent(line, where, spec.crs_wkt, m.clock);
      if (ev.is_position) {
        const feedback::FlownPoint& p = ev.position.points.front();
        auto it = std::find_if(tracks.begin(), tracks.end(),
                               [&](const auto& t) { return t.uav == ev.position.uav; });
        if (it != tracks.end() && p.time_s < it->points.back().time_s) {
          throw InputError(where, "UAV " + std::to_string(ev.position.uav) + " at " +
                                      minutes(p.time_s) + " min is before its previous position (" +
                                      minutes(it->points.back().time_s) + " min)");
        }
        const auto cell = geometry::cellAt(spec, p.xy);
        if (!cell) throw InputError(where, "the position is off the map");
        if (it == tracks.end()) {
          tracks.push_back(ev.position);
          added_track = true;
        } else {
          const auto last = geometry::cellAt(spec, it->points.back().xy);
          changed = !last || last->row != cell->row || last->col != cell->col;
          it->points.push_back(p);
          added_point = &*it;
        }
      } else {
        reports.push_back(ev.report);
        added_report = true;
      }
      if (!changed) continue;
      feedback::MissionHistory h = base;
      h.state.belief = geometry::Raster<float>(spec, base.state.belief.mat().clone());
      h.state.looks = geometry::Raster<std::int32_t>(spec, base.state.looks.mat().clone());
      feedback::UpdateRecord record;
      record.index = base.updates.empty() ? 1 : base.updates.back().index + 1;
      record.from = o.mission_dir;
      record.flown = {"stdin"};
      record.reports = {"stdin"};
      record.summary =
          feedback::applyUpdate(h.state, ctx, tracks, reports, std::nullopt, uav_count);
      // Each re-plan replays everything: say a warning once (by its text up to the first ';',
      // since "flown its plan up to <time>" moves on with every event).
      for (const auto& w : record.summary.warnings) {
        if (warned.insert(w.substr(0, w.find(';'))).second) {
          std::cerr << "deroa: warning: " << w << "\n";
        }
      }
      h.updates.push_back(record);
      std::string folder_warnings;
      const planner::MissionResult result =
          replanAndWrite(m, h, o.out, o.horizon_min, &folder_warnings);
      if (!folder_warnings.empty() && warned.insert(folder_warnings).second) {
        std::cerr << folder_warnings;
      }
      ++replans;
      int working = 0;
      for (const auto& u : result.uavs) working += u.status == planner::UavStatus::Working ? 1 : 0;
      const double ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
      nlohmann::json j = {{"replan", replans},
                          {"line", line_no},
                          {"now_s", record.summary.now_s},
                          {"working_uavs", working},
                          {"planned_until_s", result.duration_s},
                          {"pos_eq9_of_the_plan", result.metrics.discovery_probability},
                          {"latency_ms", std::round(ms * 10.0) / 10.0},
                          {"out", o.out}};
      std::cout << j.dump() << std::endl;
    } catch (const InputError& e) {
      // A bad line is refused and the stream goes on: what it added is taken back.
      if (added_track) tracks.pop_back();
      if (added_point) added_point->points.pop_back();
      if (added_report) reports.pop_back();
      std::cerr << "deroa: warning: " << e.what() << "; line skipped\n";
    }
  }
  return kOk;
}

int update(const UpdateOptions& o) {
  std::vector<fs::path> inputs{o.mission_dir};
  inputs.insert(inputs.end(), o.flown.begin(), o.flown.end());
  inputs.insert(inputs.end(), o.reports.begin(), o.reports.end());
  const auto output_lock = claimOutputFolder(o.out, "mission.json", "deroa mission folder", inputs);
  LoadedMission m = loadMission(o.mission_dir, o.map);
  const int uav_count = m.config.uav_count;
  const geometry::GridSpec& spec = m.map.prior.spec();

  feedback::MissionHistory history =
      feedback::loadHistory(o.mission_dir, spec, uav_count, m.clock)
          .value_or(
              feedback::MissionHistory{{}, feedback::initialState(m.map.prior, m.plan.uavs), {}});
  if (o.follow) {
    UpdateOptions live = o;
    if (!live.horizon_min) live.horizon_min = kFollowHorizonMin;
    return follow(live, m, history);
  }
  std::vector<feedback::FlownTrack> tracks;
  for (const auto& f : o.flown) {
    auto t = feedback::readFlownTracks(f, spec.crs_wkt, m.clock);
    tracks.insert(tracks.end(), t.begin(), t.end());
  }
  std::vector<feedback::Report> reports;
  for (const auto& f : o.reports) {
    auto r = feedback::readReports(f, spec.crs_wkt, m.clock);
    reports.insert(reports.end(), r.begin(), r.end());
  }
  const std::optional<double> now =
      o.now.empty() ? std::nullopt : std::optional<double>(missionTime(o.now, m.clock, "--now"));

  const SensorContext sensor(m);
  feedback::UpdateContext ctx = sensor.context();
  ctx.planned = &m.plan.uavs;
  feedback::UpdateRecord record;
  record.index = history.updates.empty() ? 1 : history.updates.back().index + 1;
  record.from = o.mission_dir;
  record.flown = o.flown;
  record.reports = o.reports;
  record.summary = feedback::applyUpdate(history.state, ctx, std::move(tracks), std::move(reports),
                                         now, uav_count);
  for (const auto& w : record.summary.warnings) std::cerr << "deroa: warning: " << w << "\n";
  std::cout << updateText(record, uav_count);
  history.updates.push_back(record);

  replanAndWrite(m, history, o.out, o.horizon_min, nullptr);
  return kOk;
}

}  // namespace

void addUpdateCommand(CLI::App& app, Dispatch& d) {
  auto o = std::make_shared<UpdateOptions>();
  CLI::App* cmd = app.add_subcommand(
      "update",
      "Apply flown tracks and reports to a mission and re-plan every working UAV from where it is");
  cmd->add_option("mission", o->mission_dir,
                  "Mission folder (deroa plan or deroa update); never modified")
      ->required();
  cmd->add_option("--flown", o->flown,
                  "Flown tracks in WGS 84 with a time per vertex: .gpx, .geojson or .csv "
                  "(README \"Updating a mission\")");
  cmd->add_option("--reports", o->reports,
                  "Reports (detection, clue, searched, lost, landed): .geojson or .csv");
  cmd->add_option("--now", o->now,
                  "Time of the update: minutes since the mission start, or ISO 8601 (needs "
                  "mission.start_time); default the latest time read");
  cmd->add_option("--map", o->map,
                  "Map bundle, when it is no longer where mission.json says it was planned on");
  cmd->add_option("-o,--out", o->out,
                  "New mission folder: the files of deroa plan, plus history/ (flown tracks, "
                  "reports, the map after them)")
      ->required()
      ->check(nonEmptyPath());
  auto* follow_flag = cmd->add_flag(
      "--follow", o->follow,
      "Live mode: events as JSON lines on stdin (README \"Live mode\"); after each that changes "
      "the map, --out is replaced by the re-planned mission and one JSON line is printed");
  follow_flag->excludes("--flown")->excludes("--reports")->excludes("--now");
  cmd->add_option("--horizon-min", o->horizon_min,
                  "Re-plan this many minutes ahead only (default: to the mission end; with "
                  "--follow, 30)")
      ->check(finiteIn(0.1, 1e6));
  cmd->callback([&d, o] { d.run = [o] { return update(*o); }; });
}

}  // namespace deroa::cli
