// SPDX-License-Identifier: MIT
#include "deroa/planner/mission_setup.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "deroa/geometry/crs_transform.hpp"
#include "deroa/geometry/error.hpp"
#include "deroa/geometry/format.hpp"
#include "deroa/geometry/polygon.hpp"
#include "deroa/planner/kinematics.hpp"
#include "deroa/planner/memory_budget.hpp"
#include "deroa/planner/search_patterns.hpp"

namespace deroa::planner {

namespace {

std::string cellText(geometry::Cell c) {
  return "[" + std::to_string(c.row) + ", " + std::to_string(c.col) + "]";
}

// Automatic start placement: a start cell needs this many free, on-map cells straight ahead
// along fleet.start_heading_deg. The whole fleet shares that heading and speed, so flying
// straight keeps the starting distances (all >= d_1): no UAV's start can block another's first
// steps, and a UAV cannot start facing the map edge, a wall or a one-cell dead end.
constexpr int kStartRunSteps = 3;

bool freeCell(const PlanningMap& map, geometry::Cell c) {
  return map.prior.spec().contains(c) && map.obstacle(c) == 0;
}

geometry::Cell stepCell(geometry::Cell c, int heading) {
  return {c.row + kHeadingDRow[heading], c.col + kHeadingDCol[heading]};
}

/// Free on-map cells straight ahead of `c` along `heading`, counted up to `max_steps`.
int clearRun(const PlanningMap& map, geometry::Cell c, int heading, int max_steps) {
  int n = 0;
  while (n < max_steps) {
    c = stepCell(c, heading);
    if (!freeCell(map, c)) {
      break;
    }
    ++n;
  }
  return n;
}

/// "" when a first step (a turn of `turns` into a free on-map cell) exists from `c`, else why
/// not: each cell a first step reaches and what is wrong with it.
std::string firstStepProblem(const PlanningMap& map, geometry::Cell c, int heading,
                             const TurnSet& turns) {
  std::string why;
  for (Turn t = turns.lowest(); t <= turns.highest(); ++t) {
    const geometry::Cell n = stepCell(c, turnedHeading(heading, t));
    if (freeCell(map, n)) {
      return "";
    }
    why += (why.empty() ? "" : ", ") + cellText(n) +
           (map.prior.spec().contains(n) ? " is an obstacle" : " is off the map");
  }
  return why;
}

/// "-45, 0 or +45": the heading changes of `turns` [deg], for messages.
std::string turnAnglesText(const TurnSet& turns) {
  std::string text;
  for (Turn t = turns.lowest(); t <= turns.highest(); ++t) {
    if (t > turns.lowest()) text += t == turns.highest() ? " or " : ", ";
    text += (t > 0 ? "+" : "") + std::to_string(45 * t);
  }
  return text;
}

/// The key a base came from, for messages.
std::string baseKey(const MissionConfig& config, std::size_t i) {
  if (config.spread_bases > 0) return "fleet.bases";
  return config.bases.size() == 1 ? "fleet.base_xy" : "fleet.bases[" + std::to_string(i) + "]";
}

/// Where the UAVs take off: the config's bases, the centres of `spread_bases` near-square parts
/// of the map, or the map centre.
std::vector<Eigen::Vector2d> basesOf(const MissionConfig& config, const geometry::GridSpec& spec) {
  if (!config.bases.empty()) return config.bases;
  const int n = std::max(1, config.spread_bases);
  const int rows = std::max(1, static_cast<int>(std::floor(std::sqrt(n))));
  const int cols = (n + rows - 1) / rows;
  std::vector<Eigen::Vector2d> out;
  for (int k = 0; k < n; ++k) {
    const int r = k / cols;
    const int c = k % cols;
    const int in_row = r + 1 < rows ? cols : n - r * cols;  // the last row may hold fewer
    out.push_back({spec.minX() + (c + 0.5) * spec.width() / in_row,
                   spec.maxY() - (r + 0.5) * spec.height() / rows});
  }
  return out;
}

/// The map-dependent checks of setUpMission (see mission_setup.hpp), before the starts.
void checkAgainstMap(const MissionConfig& config, const PlanningMap& map,
                     const std::string& source) {
  const geometry::GridSpec& spec = map.prior.spec();
  if (spec.rows <= 0 || spec.cols <= 0 || !(spec.cell_size > 0.0)) {
    throw InputError(source, "the planning map is empty or has no cell size");
  }
  if (map.obstacle.spec().rows != spec.rows || map.obstacle.spec().cols != spec.cols) {
    throw InputError(source, "the planning map's obstacle band differs in size from its prior");
  }
  int enterable = 0;
  for (int r = 0; r < spec.rows; ++r) {
    for (int c = 0; c < spec.cols; ++c) {
      const float p = map.prior(r, c);
      if (!(p >= 0.0F && p <= 1.0F)) {
        throw InputError(source, "the planning map's prior at cell " + cellText({r, c}) + " is " +
                                     geometry::formatNumber(p) + ", outside [0, 1]");
      }
      enterable += map.obstacle(r, c) == 0 ? 1 : 0;
    }
  }
  if (enterable == 0) {
    throw InputError(source, "the planning map has no enterable (non-obstacle) cell");
  }
  if (config.duration_steps) {
    const double t = missionDurationS(config, spec);
    if (t > config.endurance_s) {
      throw InputError(source, "key 'mission.duration_steps' (" +
                                   std::to_string(*config.duration_steps) +
                                   " steps = " + geometry::formatNumber(t / 60.0) +
                                   " min) exceeds the endurance " + "'fleet.endurance_h' (" +
                                   geometry::formatNumber(config.endurance_s / 3600.0) + " h)");
    }
  }
  const double margin =
      config.separation_m + 2.0 * std::sqrt(2.0) * config.planner.steps_per_cycle * spec.cell_size;
  if (config.uav_count > 1 && config.comm_range_m < margin) {  // one UAV meets nobody
    throw InputError(
        source, "key 'mission.comm_range_m' (d_2 = " + geometry::formatNumber(config.comm_range_m) +
                    " m) must be at least separation_m + 2*sqrt(2)*steps_per_cycle*"
                    "cell_size = " +
                    geometry::formatNumber(margin) +
                    " m, so UAVs out of range cannot close to d_1 within a cycle");
  }
  for (std::size_t i = 0; i < config.starts.size(); ++i) {
    const geometry::Cell c = config.starts[i];
    const std::string key = "fleet.starts[" + std::to_string(i) + "]";
    if (!spec.contains(c)) {
      throw InputError(source, "key '" + key + "' = " + cellText(c) + " is off the map (rows 0.." +
                                   std::to_string(spec.rows - 1) + ", cols 0.." +
                                   std::to_string(spec.cols - 1) + ")");
    }
    if (map.obstacle(c) != 0) {
      throw InputError(source, "key '" + key + "' = " + cellText(c) + " is inside an obstacle");
    }
    const std::string stuck = firstStepProblem(map, c, config.start_heading, config.turns);
    if (!stuck.empty()) {
      throw InputError(source, "key '" + key + "' = " + cellText(c) +
                                   " has no feasible first step with 'fleet.start_heading_deg' = " +
                                   std::to_string(45 * config.start_heading) + " (a step turns " +
                                   turnAnglesText(config.turns) + " deg): " + stuck +
                                   "; choose another cell or heading");
    }
    for (std::size_t j = 0; j < i; ++j) {
      const double d =
          (geometry::cellCenter(spec, c) - geometry::cellCenter(spec, config.starts[j])).norm();
      if (d < config.separation_m) {
        throw InputError(source, "key '" + key + "' = " + cellText(c) + " is " +
                                     geometry::formatNumber(d) + " m from fleet.starts[" +
                                     std::to_string(j) + "], closer than 'mission.separation_m' (" +
                                     geometry::formatNumber(config.separation_m) + " m)");
      }
    }
  }
  if (config.altitude_reference == AltitudeReference::Amsl) {
    // The planner does not steer around terrain: an AMSL mission has to clear the highest
    // ground it may fly over, i.e. of every enterable cell.
    if (const std::optional<EnterableGround> ground = enterableGround(map)) {
      const double need = ground->highest_m + config.terrain_margin_m;
      if (config.altitude_m < need) {
        std::ostringstream s;
        s << std::fixed << std::setprecision(1) << "key 'fleet.altitude_m' (" << config.altitude_m
          << " m AMSL) is below the highest ground of the enterable cells (" << ground->highest_m
          << " m at cell " << cellText(ground->highest_cell) << ") + 'fleet.terrain_margin_m' ("
          << config.terrain_margin_m << " m) = " << need
          << " m; the planner does not steer around terrain, so raise the altitude or use "
             "'fleet.altitude_reference: agl'";
        throw InputError(source, s.str());
      }
    }
  }
  // The search patterns' datum (planner.pattern): on the map and enterable.
  if (const auto datum = patternDatumXy(config.planner.pattern, spec)) {
    const std::string key = patternDatumKey(config.planner.pattern);
    const std::string at = "[" + geometry::formatCoordinate(datum->x()) + ", " +
                           geometry::formatCoordinate(datum->y()) + "] m in the map CRS";
    const auto cell = geometry::cellAt(spec, *datum);
    if (!cell) {
      throw InputError(source, "key '" + key + "' (" + at + ") lies off the map (x " +
                                   geometry::formatNumber(spec.minX()) + ".." +
                                   geometry::formatNumber(spec.maxX()) + ", y " +
                                   geometry::formatNumber(spec.minY()) + ".." +
                                   geometry::formatNumber(spec.maxY()) + ")");
    }
    const bool in_area =
        map.search_area.empty() ||
        std::any_of(map.search_area.begin(), map.search_area.end(),
                    [&](const geometry::Polygon& a) {
                      return geometry::covers(a, geometry::cellCenter(spec, *cell));
                    });
    if (!in_area) {
      throw InputError(source, "key '" + key + "' (" + at + ", cell " + cellText(*cell) +
                                   ") lies outside the search area (the bundle's "
                                   "search_area.geojson)");
    }
    if (map.obstacle(*cell) != 0) {
      throw InputError(source, "key '" + key + "' (" + at + ", cell " + cellText(*cell) +
                                   ") lies in an obstacle / no-fly cell");
    }
  }
  // A UAV that returns lands at its base: that base has to be a place it can land.
  for (std::size_t g = 0; g < config.groups.size(); ++g) {
    for (const Eigen::Vector2d& b : config.groups[g].bases) {
      const std::string key = "fleet.groups[" + std::to_string(g) + "].base_xy";
      const auto cell = geometry::cellAt(spec, b);
      if (!cell) {
        throw InputError(source, "key '" + key + "' = [" + geometry::formatCoordinate(b.x()) +
                                     ", " + geometry::formatCoordinate(b.y()) + "] is off the map");
      }
      if (config.return_to_base && map.obstacle(*cell) != 0) {
        throw InputError(source, "key '" + key + "' = [" + geometry::formatCoordinate(b.x()) +
                                     ", " + geometry::formatCoordinate(b.y()) +
                                     "] lies in an obstacle / no-fly cell, where its UAVs "
                                     "would land (fleet.return_to_base)");
      }
    }
  }
  if (config.return_to_base) {
    for (std::size_t i = 0; i < config.bases.size(); ++i) {
      const auto cell = geometry::cellAt(spec, config.bases[i]);
      if (cell && map.obstacle(*cell) != 0) {
        throw InputError(source, "key '" + baseKey(config, i) +
                                     "' lies in an obstacle / no-fly cell, where the UAVs would "
                                     "land (fleet.return_to_base)");
      }
    }
    // Out one step and back, at least, within what the battery leaves to fly.
    for (int g = 0; g < groupCount(config); ++g) {
      const MissionConfig v = groupConfig(config, g);
      const double need_s = 2.0 * std::sqrt(2.0) * straightStepS(v, spec);
      if (v.endurance_s - v.reserve_s < need_s) {
        const std::string fleet =
            config.groups.empty() ? "fleet." : "fleet.groups[" + std::to_string(g) + "].";
        throw InputError(source, "key '" + fleet + "endurance_h' (" +
                                     geometry::formatNumber(v.endurance_s / 60.0) +
                                     " min, less the reserve of " +
                                     geometry::formatNumber(v.reserve_s / 60.0) +
                                     " min) is too short to fly one step out and back (" +
                                     geometry::formatNumber(need_s / 60.0) + " min)");
      }
    }
  }
  for (std::size_t i = 0; i < config.bases.size(); ++i) {
    const Eigen::Vector2d& b = config.bases[i];
    if (!geometry::cellAt(spec, b)) {
      throw InputError(source, "key '" + baseKey(config, i) + "' = [" +
                                   geometry::formatNumber(b.x()) + ", " +
                                   geometry::formatNumber(b.y()) + "] is off the map (x " +
                                   geometry::formatNumber(spec.minX()) + ".." +
                                   geometry::formatNumber(spec.maxX()) + ", y " +
                                   geometry::formatNumber(spec.minY()) + ".." +
                                   geometry::formatNumber(spec.maxY()) + ")");
    }
  }
}

/// fleet.starts as given (checkAgainstMap checks them), or cells spread from the base (see
/// MissionSetup::starts).
std::vector<geometry::Cell> startCells(const MissionConfig& config, const PlanningMap& map,
                                       const std::string& source) {
  if (!config.starts.empty()) {
    return config.starts;
  }
  const geometry::GridSpec& spec = map.prior.spec();
  struct Candidate {
    double d2;
    geometry::Cell cell;
  };
  std::vector<geometry::Cell> free;
  for (int r = 0; r < spec.rows; ++r) {
    for (int c = 0; c < spec.cols; ++c) {
      if (map.obstacle(r, c) == 0 &&
          clearRun(map, {r, c}, config.start_heading, kStartRunSteps) == kStartRunSteps) {
        free.push_back({r, c});
      }
    }
  }
  // Per base, the free cells by distance from it (ties: row, then col). A fleet's UAV i takes
  // off from base i mod their number; in a mixed fleet, of its group's bases.
  std::vector<Eigen::Vector2d> bases;
  std::vector<std::string> keys;
  std::vector<std::size_t> base_of_uav;
  for (int g = 0; g < groupCount(config); ++g) {
    const MissionConfig v = groupConfig(config, g);
    const std::vector<Eigen::Vector2d> own = basesOf(v, spec);
    const std::size_t offset = bases.size();
    for (std::size_t b = 0; b < own.size(); ++b) {
      bases.push_back(own[b]);
      keys.push_back(config.groups.empty() || config.groups[g].bases.empty()
                         ? baseKey(config, b)
                         : "fleet.groups[" + std::to_string(g) + "].base_xy");
    }
    const int count = config.groups.empty() ? config.uav_count : config.groups[g].count;
    for (int i = 0; i < count; ++i) {
      base_of_uav.push_back(offset + static_cast<std::size_t>(i) % own.size());
    }
  }
  std::vector<std::vector<Candidate>> by_base(bases.size());
  for (std::size_t b = 0; b < bases.size(); ++b) {
    for (const geometry::Cell c : free) {
      by_base[b].push_back({(geometry::cellCenter(spec, c) - bases[b]).squaredNorm(), c});
    }
    std::sort(by_base[b].begin(), by_base[b].end(), [](const Candidate& x, const Candidate& y) {
      if (x.d2 != y.d2) {
        return x.d2 < y.d2;
      }
      return x.cell.row != y.cell.row ? x.cell.row < y.cell.row : x.cell.col < y.cell.col;
    });
  }
  std::vector<geometry::Cell> chosen;
  std::vector<std::size_t> next(bases.size(), 0);
  for (int i = 0; i < config.uav_count; ++i) {
    const std::size_t b = base_of_uav[static_cast<std::size_t>(i)];
    bool placed = false;
    for (; next[b] < by_base[b].size(); ++next[b]) {
      const Eigen::Vector2d p = geometry::cellCenter(spec, by_base[b][next[b]].cell);
      placed = std::all_of(chosen.begin(), chosen.end(), [&](geometry::Cell c) {
        return (geometry::cellCenter(spec, c) - p).norm() >= config.separation_m;
      });
      if (placed) {
        chosen.push_back(by_base[b][next[b]].cell);
        break;  // the cell stays next: with d_1 = 0 the base's next UAV starts there too
      }
    }
    if (!placed) {
      throw InputError(source, "key '" + keys[b] + "': cannot place " +
                                   std::to_string(config.uav_count) +
                                   " UAVs on free cells at least 'mission.separation_m' apart "
                                   "with " +
                                   std::to_string(kStartRunSteps) +
                                   " free cells straight ahead along 'fleet.start_heading_deg'");
    }
  }
  return chosen;
}

/// MissionSetup::start_note: the first base where something is off.
std::string startPlacementNote(const MissionConfig& config, const PlanningMap& map,
                               const std::vector<geometry::Cell>& starts) {
  if (!config.starts.empty() || config.uav_count < 1 || !config.groups.empty()) {
    return "";  // groups: their bases are checked in checkAgainstMap
  }
  const geometry::GridSpec& spec = map.prior.spec();
  const std::vector<Eigen::Vector2d> bases = basesOf(config, spec);
  for (std::size_t b = 0; b < bases.size() && b < starts.size(); ++b) {
    const Eigen::Vector2d& base = bases[b];
    const geometry::Cell first = starts[b];  // UAV b is the first from base b
    const double d = (geometry::cellCenter(spec, first) - base).norm();
    const auto base_cell = geometry::cellAt(spec, base);
    const bool in_obstacle = base_cell && map.obstacle(*base_cell) != 0;
    const double far_m = std::max(config.separation_m, 2.0 * spec.cell_size);
    if (!in_obstacle && d <= far_m) {
      continue;
    }
    std::ostringstream s;
    s << std::fixed << std::setprecision(0);
    if (!config.bases.empty() || config.spread_bases > 0) {
      s << "'" << baseKey(config, b) << "' [" << base.x() << ", " << base.y() << "]";
    } else {
      s << "the map centre (fleet.base_xy unset)";
    }
    s << (in_obstacle ? " lies in an obstacle / no-fly cell"
                      : " has no start cell near it with " + std::to_string(kStartRunSteps) +
                            " free cells straight ahead")
      << "; the first UAV from it starts " << std::setprecision(2) << d / 1000.0
      << " km from it, at cell " << cellText(first);
    return s.str();
  }
  return "";
}

/// MissionSetup::footprints (one per group) and footprint (the first group's).
void setFootprints(MissionSetup& setup) {
  setup.footprints.clear();
  for (int g = 0; g < groupCount(setup.config); ++g) {
    setup.footprints.push_back(footprintShape(groupConfig(setup.config, g), *setup.map));
  }
  setup.footprint = setup.footprints.front();
}

}  // namespace

std::shared_ptr<const TargetMotion> targetMotion(const MissionConfig& config,
                                                 const PlanningMap& map,
                                                 const std::string& source) {
  const MotionConfig& m = config.motion;
  const geometry::GridSpec& spec = map.prior.spec();
  const double step_s = m.step_s.value_or(straightStepS(config, spec));
  for (std::size_t i = 0; i < m.drift.size(); ++i) {
    const std::string key = m.drift.size() == 1 ? std::string("targets.motion.drift")
                                                : "targets.motion.drift[" + std::to_string(i) + "]";
    const double east = std::abs(m.drift[i].east_mps) * step_s;
    const double north = std::abs(m.drift[i].north_mps) * step_s;
    if (east >= spec.cols * spec.cell_size || north >= spec.rows * spec.cell_size) {
      throw InputError(source, "key '" + key + "' moves a target " +
                                   geometry::formatNumber(std::max(east, north)) +
                                   " m in one time step of " + geometry::formatNumber(step_s) +
                                   " s, across the whole map (" +
                                   geometry::formatNumber(spec.cols * spec.cell_size) + " x " +
                                   geometry::formatNumber(spec.rows * spec.cell_size) +
                                   " m): lower it or set a shorter targets.motion.step_min");
    }
  }
  auto motion =
      std::make_shared<const TargetMotion>(m, spec, map.road_buffer, straightStepS(config, spec));
  if (m.roads) {
    const std::vector<std::uint8_t>& road = motion->roadCells();
    if (std::find(road.begin(), road.end(), 1) == road.end()) {
      throw InputError(
          source, std::string("key 'targets.motion.roads' needs road cells, but the map ") +
                      (map.road_buffer.empty()
                           ? "has no road_buffer band (an imported map; build it from a region "
                             "with a roads layer)"
                           : "has no cell with road_buffer >= targets.motion.roads.min_buffer (" +
                                 geometry::formatNumber(m.roads->min_buffer) + ")"));
    }
  }
  return motion;
}

void applyLastKnown(PlanningMap& map, const MissionConfig& config, const std::string& source) {
  if (!config.last_known) return;
  const LastKnownPosition& lk = *config.last_known;
  const geometry::GridSpec& spec = map.prior.spec();
  Eigen::Vector2d xy = lk.xy.value_or(Eigen::Vector2d::Zero());
  const char* key = lk.xy ? "targets.last_known.xy" : "targets.last_known.lat_lon";
  if (lk.lat_lon) {
    xy = geometry::fromLonLat({Eigen::Vector2d((*lk.lat_lon)[1], (*lk.lat_lon)[0])}, spec.crs_wkt)
             .front();
  }
  const geometry::Cell cell = geometry::cellAtNoBounds(spec, xy);
  if (!spec.contains(cell)) {
    throw InputError(source, std::string("key '") + key + "' (" + geometry::formatNumber(xy.x()) +
                                 ", " + geometry::formatNumber(xy.y()) +
                                 " m in the map CRS) lies off the map");
  }
  MotionConfig before = config.motion;
  if (before.drift.size() > 1) before.drift.resize(1);
  const TargetMotion motion(before, spec, map.road_buffer, straightStepS(config, spec));
  std::vector<float> mass(static_cast<std::size_t>(spec.cellCount()), 0.0f);
  mass[static_cast<std::size_t>(cell.row * spec.cols + cell.col)] = 1.0f;
  const int steps = motion.stepAt(lk.before_start_s);
  for (int k = 1; k <= steps; ++k) motion.predict(mass, k);
  geometry::Raster<float> prior(spec, 0.0f);
  for (int r = 0; r < spec.rows; ++r) {
    for (int c = 0; c < spec.cols; ++c) {
      if (map.obstacle(r, c) == 0) prior(r, c) = mass[static_cast<std::size_t>(r * spec.cols + c)];
    }
  }
  map.prior = prior;
}

MissionSetup setUpMission(const MissionConfig& config, const PlanningMap& map,
                          const std::string& source, int parallel_runs) {
  validateConfig(config, source);
  checkAgainstMap(config, map, source);
  MissionSetup setup;
  setup.config = config;
  setup.map = &map;
  setup.source = source;
  setup.starts = startCells(config, map, source);
  setup.start_note = startPlacementNote(config, map, setup.starts);
  setup.duration_s = missionDurationS(config, map.prior.spec());
  setup.homes = setup.starts;
  setFootprints(setup);
  setup.motion = targetMotion(config, map, source);
  checkPlanningMemory(config, map, source, parallel_runs);
  return setup;
}

MissionSetup setUpReplan(const MissionConfig& config, const PlanningMap& map,
                         const std::string& source, std::vector<UavStart> initial,
                         const geometry::Raster<std::int32_t>& earlier_looks,
                         double belief_time_s) {
  MissionConfig checked = config;
  checked.starts.clear();  // the reported states replace them
  validateConfig(checked, source);
  checkAgainstMap(checked, map, source);
  if (static_cast<int>(initial.size()) != config.uav_count) {
    throw InputError(source,
                     "a re-plan needs the state of every UAV: " + std::to_string(initial.size()) +
                         " states for " + std::to_string(config.uav_count) + " UAVs");
  }
  const geometry::GridSpec& spec = map.prior.spec();
  MissionSetup setup;
  setup.config = config;
  setup.map = &map;
  setup.source = source;
  setup.duration_s = missionDurationS(config, spec);
  std::ostringstream note;
  for (std::size_t i = 0; i < initial.size(); ++i) {
    const UavStart& s = initial[i];
    const std::string uav = "UAV " + std::to_string(i + 1);
    if (!spec.contains(s.pose.cell)) {
      throw InputError(source,
                       uav + ": reported cell " + cellText(s.pose.cell) + " is off the map");
    }
    setup.starts.push_back(s.pose.cell);
    if (s.status != UavStatus::Working) continue;
    if (map.obstacle(s.pose.cell) != 0) {
      note << (note.tellp() > 0 ? "; " : "") << uav << " is in an obstacle / no-fly cell "
           << cellText(s.pose.cell);
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (initial[j].status != UavStatus::Working) continue;
      const double d = (geometry::cellCenter(spec, s.pose.cell) -
                        geometry::cellCenter(spec, initial[j].pose.cell))
                           .norm();
      if (d < config.separation_m) {
        note << (note.tellp() > 0 ? "; " : "") << uav << " is " << geometry::formatNumber(d)
             << " m from UAV " << j + 1 << ", closer than mission.separation_m ("
             << geometry::formatNumber(config.separation_m) << " m)";
      }
    }
  }
  setup.start_note = note.str();
  setup.initial = std::move(initial);
  if (!earlier_looks.empty() && earlier_looks.spec() != spec) {
    throw InputError(source, "the earlier looks are not on the map's grid");
  }
  setup.earlier_looks = earlier_looks;
  setup.homes = startCells(config, map, source);
  setFootprints(setup);
  setup.motion = targetMotion(config, map, source);
  setup.belief_step = setup.motion->stepAt(belief_time_s);
  checkPlanningMemory(config, map, source, 1);
  return setup;
}

}  // namespace deroa::planner
