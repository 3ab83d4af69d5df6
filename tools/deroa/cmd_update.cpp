// SPDX-License-Identifier: MIT
// deroa update MISSION_DIR --flown F... --reports R... [--now TIME] --out NEW
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>

#include "deroa/feedback/mission_history.hpp"
#include "deroa/geometry/error.hpp"
#include "deroa/geometry/input_file.hpp"
#include "deroa/geometry/iso_time.hpp"
#include "deroa/mapbuild/bundle.hpp"
#include "deroa/planner/mission_document.hpp"
#include "deroa/planner/planner.hpp"

#include "cli.hpp"
#include "mission_folder.hpp"
#include "mission_loop.hpp"
#include "output_folder.hpp"
#include "planning_map.hpp"
#include "terrain_visibility.hpp"

namespace deroa::cli {

namespace fs = std::filesystem;

namespace {

struct UpdateOptions {
  std::string mission_dir;
  std::vector<std::string> flown;
  std::vector<std::string> reports;
  std::string now;  // ISO 8601, or minutes since the mission start
  std::string map;  // overrides the bundle named in mission.json
  std::string out;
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

  // Re-plan every working UAV from its state on the map after the update: operational (the
  // expected observation model), failures are reported now, not simulated.
  planner::MissionConfig config = m.config;
  config.fault_mode = planner::FaultMode::None;
  config.scheduled_faults.clear();
  config.simulate = false;
  planner::PlanningMap map = m.map;
  map.prior = history.state.belief;
  const planner::MissionSetup setup =
      planner::setUpReplan(config, map, m.yaml_source, history.state.uavs);
  if (!setup.start_note.empty()) std::cerr << "deroa: note: " << setup.start_note << "\n";
  const planner::MissionResult result = planner::planMission(setup);

  MissionFolder folder;
  folder.out = o.out;
  folder.bundle = m.bundle_path;
  folder.mission_yaml = m.yaml_text;
  folder.title = std::to_string(uav_count) + " UAVs, re-planned at minute " +
                 minutes(history.state.now_s) + ": paths on the map after update " +
                 std::to_string(record.index);
  folder.extra_files = feedback::historyTextFiles(history, spec.crs_wkt, m.clock);
  folder.extra_rasters.emplace_back("history/belief.tif", feedback::historyBelief(history));
  writeMissionFolder(folder, result, map, m.terrain.get());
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
  cmd->callback([&d, o] { d.run = [o] { return update(*o); }; });
}

}  // namespace deroa::cli
