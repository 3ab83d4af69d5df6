// SPDX-License-Identifier: MIT
// deroa plan --map X.map --mission mission.yaml --out DIR
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <limits>
#include <memory>
#include <sstream>

#include "deroa/geometry/error.hpp"
#include "deroa/geometry/input_file.hpp"
#include "deroa/mapbuild/bundle.hpp"
#include "deroa/planner/planner.hpp"
#include "deroa/planner/planner_registry.hpp"

#include "cli.hpp"
#include "mission_folder.hpp"
#include "output_folder.hpp"
#include "planning_map.hpp"
#include "terrain_visibility.hpp"

namespace deroa::cli {

namespace fs = std::filesystem;

namespace {

struct PlanOptions {
  std::string map;
  std::string mission;
  std::string out;
  std::optional<std::uint64_t> seed;
  std::string planner;          // --planner: overrides planner.kind of mission.yaml
  std::string show_visibility;  // --show-visibility UAV[:STEP]
  bool simulate = false;        // --simulate: mission.simulate = true
};

/// --show-visibility "UAV" or "UAV:STEP" (UAV ≥ 1); nullopt otherwise.
std::optional<VisibilityView> parseVisibilityView(const std::string& text) {
  const auto colon = text.find(':');
  const auto uav = parseCount(text.substr(0, colon));
  if (!uav || *uav < 1) return std::nullopt;
  VisibilityView v;
  v.uav_id = *uav;
  if (colon != std::string::npos) {
    const auto step = parseCount(text.substr(colon + 1));
    if (!step) return std::nullopt;
    v.step = static_cast<std::size_t>(*step);
  }
  return v;
}

int plan(const Dispatch& d, const PlanOptions& o) {
  const auto output_lock =
      claimOutputFolder(o.out, "mission.json", "deroa mission folder", {o.map, o.mission});
  const mapbuild::MapBundle bundle = mapbuild::readBundle(o.map);
  planner::PlanningMap map = planningMap(bundle);
  planner::MissionConfig config = planner::loadMissionConfig(o.mission);
  if (o.seed) config.seed = *o.seed;
  if (!o.planner.empty()) config.planner.kind = o.planner;
  if (o.simulate) config.simulate = true;
  planner::applyLastKnown(map, config, o.mission);
  const auto terrain = attachTerrain(map, bundle, o.map, config);  // terrain occlusion
  const planner::MissionSetup setup = planner::setUpMission(config, map, o.mission);
  if (!setup.start_note.empty()) {
    std::cerr << "deroa: note: " << o.mission << ": " << setup.start_note << "\n";
  }
  // Checked by the option's validator; the default is UAV 1 where terrain hides most.
  const VisibilityView view =
      o.show_visibility.empty() ? VisibilityView{} : *parseVisibilityView(o.show_visibility);
  if (view.uav_id > config.uav_count) {
    throw InputError("--show-visibility", "UAV " + std::to_string(view.uav_id) +
                                              " does not exist: the mission has UAVs 1 to " +
                                              std::to_string(config.uav_count));
  }
  if (!o.show_visibility.empty() && !map.line_of_sight) {
    throw InputError("--show-visibility",
                     "needs terrain occlusion: the bundle has no terrain "
                     "model (terrain.bt) or the mission sets "
                     "sensor.occlusion: false");
  }

  const planner::MissionResult result =
      planner::planMission(setup, [&](const planner::Progress& p) {
        std::ostringstream s;
        s << "minute " << std::fixed << std::setprecision(0) << p.time_s / 60 << " of "
          << p.duration_s / 60 << ", " << p.working_uavs << " UAVs working";
        progress(d, "plan", p.time_s, p.duration_s, s.str());
      });

  std::ostringstream title;
  title << config.uav_count << " UAVs, " << std::fixed << std::setprecision(0)
        << result.duration_s / 60 << " min, seed " << config.seed << ": paths on the prior p";
  MissionFolder folder;
  folder.out = o.out;
  folder.bundle = o.map;
  folder.mission_yaml = geometry::readInputFile(o.mission, "a mission.yaml");
  folder.title = title.str();
  folder.view = view;
  writeMissionFolder(folder, result, map, terrain.get());
  return kOk;
}

}  // namespace

void addPlanCommand(CLI::App& app, Dispatch& d) {
  auto o = std::make_shared<PlanOptions>();
  CLI::App* cmd =
      app.add_subcommand("plan", "Plan a cooperative multi-UAV search on a map bundle with DEROA");
  cmd->add_option("--map", o->map, "Map bundle folder (deroa map build / import)")->required();
  cmd->add_option("--mission", o->mission,
                  "mission.yaml (fleet, sensor, duration, planner, faults, seed)")
      ->required();
  cmd->add_option("-o,--out", o->out,
                  "Output folder: mission.json, metrics.json, map.json, paths.png, posterior.tif, "
                  "mission.geojson, uav-<id>.plan (uav-<id>-sortie-<k>.plan with "
                  "fleet.return_to_base)")
      ->required()
      ->check(nonEmptyPath());
  cmd->add_option("--seed", o->seed, "Override the seed of mission.yaml")
      ->transform(decimalIn(0, std::numeric_limits<std::uint64_t>::max()));
  cmd->add_option("--planner", o->planner,
                  "Override planner.kind: " + planner::plannerNameList() + " (default " +
                      planner::defaultPlannerName() + ")")
      ->check(CLI::IsMember(planner::plannerNames()));
  cmd->add_flag("--simulate", o->simulate,
                "Plan against a simulated ground truth (mission.targets drawn from the prior, "
                "reports with P_d / P_fa) instead of the expected observation model (every look a "
                "non-detection); the same as mission.simulate: true");
  cmd->add_option("--show-visibility", o->show_visibility,
                  "paths.png shows the footprint cells seen and hidden by terrain for UAV N at "
                  "track step S (N:S, steps count from 0 at the start), or where terrain hides "
                  "most of UAV N's footprint (N); default: UAV 1 where terrain hides most")
      ->check(CLI::Validator(
          [](std::string& v) {
            return parseVisibilityView(v) ? std::string()
                                          : "expected UAV or UAV:STEP, e.g. 2 or 2:140 (UAV >= 1)";
          },
          "UAV[:STEP]"));
  cmd->callback([&d, o] { d.run = [&d, o] { return plan(d, *o); }; });
}

}  // namespace deroa::cli
