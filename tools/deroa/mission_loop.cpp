// SPDX-License-Identifier: MIT
#include "mission_loop.hpp"

#include <cmath>
#include <filesystem>

#include "deroa/geometry/error.hpp"
#include "deroa/geometry/input_file.hpp"
#include "deroa/geometry/iso_time.hpp"
#include "deroa/planner/planner_registry.hpp"

#include "planning_map.hpp"
#include "terrain_visibility.hpp"

namespace deroa::cli {

namespace fs = std::filesystem;

LoadedMission loadMission(const std::string& dir, const std::string& map_override) {
  LoadedMission m;
  m.dir = dir;
  m.plan = planner::loadMissionFolder(dir);
  const fs::path yaml = fs::path(dir) / "mission.yaml";
  geometry::requireRegularFile(yaml, "a mission.yaml",
                               "not found: the folder was written by an older deroa without "
                               "its mission.yaml; plan the mission again");
  m.yaml_source = yaml.string();
  m.yaml_text = geometry::readInputFile(yaml, "a mission.yaml");
  m.config = planner::parseMissionConfig(m.yaml_text, m.yaml_source);
  // What deroa plan's options changed is in the scenario of mission.json.
  const nlohmann::json& sc = m.plan.scenario;
  m.config.seed = m.plan.summary.seed;
  m.config.planner.kind = sc.contains("planner") && sc["planner"].is_string()
                              ? sc["planner"].get<std::string>()
                              : planner::defaultPlannerName();
  m.config.simulate = sc.value("observations", "expected") == "simulated";
  if (m.config.start_time) m.clock.start_unix_s = geometry::parseIsoTime(*m.config.start_time);

  m.bundle_path = map_override.empty() ? m.plan.bundle : map_override;
  if (map_override.empty()) {
    std::error_code ec;
    if (!fs::exists(m.bundle_path, ec)) {
      throw InputError(dir + "/mission.json",
                       "the map bundle it was planned on, '" + m.bundle_path +
                           "', is not found (from this folder); give it with --map");
    }
  }
  const mapbuild::MapBundle bundle = mapbuild::readBundle(m.bundle_path);
  m.map = planningMap(bundle);
  planner::applyLastKnown(m.map, m.config, dir + "/mission.yaml");
  if (m.map.prior.spec() != m.plan.spec) {
    throw InputError(m.bundle_path, "its grid is not the grid of the mission in " + dir +
                                        " (another map bundle?)");
  }
  m.terrain = attachTerrain(m.map, bundle, m.bundle_path, m.config);
  return m;
}

double missionTime(const std::string& text, const feedback::MissionClock& clock,
                   const std::string& option) {
  if (const auto iso = geometry::parseIsoTime(text)) {
    if (!clock.start_unix_s) {
      throw InputError(option, "'" + text +
                                   "' is an ISO 8601 time, but the mission has no "
                                   "mission.start_time; give minutes since the start instead");
    }
    return *iso - *clock.start_unix_s;
  }
  std::size_t used = 0;
  double minutes = NAN;
  try {
    minutes = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || !std::isfinite(minutes) || minutes < 0.0) {
    throw InputError(option,
                     "expected minutes since the mission start (a number >= 0) or an "
                     "ISO 8601 time with a zone, found '" +
                         text + "'");
  }
  return minutes * 60.0;
}

SensorContext::SensorContext(const LoadedMission& m)
    : mission_(m),
      world_(m.map.prior, m.map.obstacle, m.config.detection),
      motion_(planner::targetMotion(m.config, m.map, m.yaml_source)),
      duration_s_(planner::missionDurationS(m.config, m.map.prior.spec())) {
  double reach_m = 0.0;
  for (int g = 0; g < planner::groupCount(m.config); ++g) {
    tables_.emplace_back(planner::footprintShape(planner::groupConfig(m.config, g), m.map),
                         m.map.prior.spec().cell_size);
    reach_m = std::max(reach_m, tables_.back().maxReach());
  }
  for (int i = 0; i < m.config.uav_count; ++i) {
    group_of_uav_.push_back(planner::groupOfUav(m.config, i));
  }
  if (m.config.occlusion && m.map.line_of_sight) {
    const int reach = static_cast<int>(std::ceil(reach_m / m.map.prior.spec().cell_size)) + 1;
    visibility_ =
        std::make_unique<planner::VisibilityCache>(m.map.line_of_sight, m.map.prior.spec(), reach);
  }
}

const planner::FootprintTables& SensorContext::tables(int uav_id) const {
  return tables_[static_cast<std::size_t>(group_of_uav_.at(static_cast<std::size_t>(uav_id - 1)))];
}

feedback::UpdateContext SensorContext::context() const {
  feedback::UpdateContext c;
  c.map = &world_;
  c.no_fly = &mission_.map.obstacles;
  for (const int g : group_of_uav_) c.footprints.push_back(&tables_[static_cast<std::size_t>(g)]);
  c.visibility = visibility_.get();
  c.detection = mission_.config.detection;
  c.duration_s = duration_s_;
  c.motion = motion_->isStatic() ? nullptr : motion_.get();
  return c;
}

}  // namespace deroa::cli
