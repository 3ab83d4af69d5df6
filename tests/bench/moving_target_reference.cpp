// SPDX-License-Identifier: MIT
// The reference of the moving-target benchmark (samples/moving-targets): a centralized beam
// search over the whole mission for the joint moves of the fleet, scored by the cumulative
// detection probability P(T) exactly as deroa's metrics define it (one target located by the
// normalized prior, moving by targets.motion, every frame in time order).
//
//   deroa_moving_target_reference --map BUNDLE --mission mission.yaml [--beam 2000]
//
// Prints one JSON line: {"pos": P(T), "beam": B, "steps": N, "uavs": U, "ms": wall}. The moves
// are the grid-world ones the benchmark uses: every UAV moves to one of its 8 neighbours per
// step (fleet.max_turn_deg 180, fleet.step_time uniform), on the map, out of obstacles; the
// sensor is the mission's footprint. Each step expands the UAVs one after the other (a beam
// over partial joint moves) and keeps the B best partial plans; states with equal positions and
// value are kept once.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>
#include <unordered_set>
#include <vector>

#include "deroa/mapbuild/bundle.hpp"
#include "deroa/planner/kinematics.hpp"
#include "deroa/planner/mission_setup.hpp"
#include "deroa/planner/sensor.hpp"

namespace {

using namespace deroa;

struct State {
  std::vector<geometry::Cell> at;  // per UAV
  std::vector<float> q;            // target posterior, unnormalized, after the misses so far
  double found = 0.0;              // P so far
};

struct Child {
  std::size_t parent = 0;
  geometry::Cell cell;
  double found = 0.0;
};

/// The footprint cells (grid indices) a UAV at `cell` sees.
std::vector<int> frame(const planner::FootprintTables& tables, const planner::PlanningMap& map,
                       geometry::Cell cell) {
  std::vector<int> out;
  const geometry::GridSpec& spec = map.prior.spec();
  for (const planner::Offset o : tables.footprint(0)) {
    const geometry::Cell c{cell.row + o.drow, cell.col + o.dcol};
    if (spec.contains(c) && map.obstacle(c) == 0) out.push_back(c.row * spec.cols + c.col);
  }
  return out;
}

double gainOf(const std::vector<float>& q, const std::vector<int>& cells, double p_d) {
  double g = 0.0;
  for (const int i : cells) g += p_d * q[static_cast<std::size_t>(i)];
  return g;
}

void look(std::vector<float>& q, const std::vector<int>& cells, double p_d) {
  for (const int i : cells) q[static_cast<std::size_t>(i)] *= static_cast<float>(1.0 - p_d);
}

}  // namespace

int main(int argc, char** argv) {
  std::string bundle_dir;
  std::string mission_path;
  std::size_t beam = 2000;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string key = argv[i];
    if (key == "--map")
      bundle_dir = argv[i + 1];
    else if (key == "--mission")
      mission_path = argv[i + 1];
    else if (key == "--beam")
      beam = static_cast<std::size_t>(std::atol(argv[i + 1]));
  }
  if (bundle_dir.empty() || mission_path.empty() || beam == 0) {
    std::cerr << "usage: deroa_moving_target_reference --map BUNDLE --mission mission.yaml "
                 "[--beam B]\n";
    return 2;
  }
  try {
    const auto t0 = std::chrono::steady_clock::now();
    const mapbuild::MapBundle bundle = mapbuild::readBundle(bundle_dir);
    planner::PlanningMap map;
    map.prior = bundle.layers.at("prior");
    map.obstacle = geometry::Raster<std::uint8_t>(bundle.layers.spec());
    bundle.layers.at("obstacle").mat().convertTo(map.obstacle.mat(), CV_8U);
    if (bundle.layers.contains("road_buffer")) map.road_buffer = bundle.layers.at("road_buffer");
    const planner::MissionConfig config = planner::loadMissionConfig(mission_path);
    const planner::MissionSetup setup = planner::setUpMission(config, map, mission_path);
    const geometry::GridSpec& spec = map.prior.spec();
    const planner::FootprintTables tables(setup.footprint, spec.cell_size);
    const double p_d = config.detection.p_d;
    const double step_s = planner::straightStepS(config, spec);
    const int steps = static_cast<int>(std::floor(setup.duration_s / step_s + 1e-9));
    const planner::TargetMotion& motion = *setup.motion;

    double total = 0.0;
    State start;
    start.q.assign(static_cast<std::size_t>(spec.cellCount()), 0.0f);
    for (int r = 0; r < spec.rows; ++r) {
      for (int c = 0; c < spec.cols; ++c) {
        if (map.obstacle(r, c) == 0) total += map.prior(r, c);
      }
    }
    for (int r = 0; r < spec.rows; ++r) {
      for (int c = 0; c < spec.cols; ++c) {
        if (map.obstacle(r, c) == 0) {
          start.q[static_cast<std::size_t>(r * spec.cols + c)] =
              static_cast<float>(map.prior(r, c) / total);
        }
      }
    }
    start.at = setup.starts;
    for (const geometry::Cell c : start.at) {
      const std::vector<int> f = frame(tables, map, c);
      start.found += gainOf(start.q, f, p_d);
      look(start.q, f, p_d);
    }
    std::vector<State> states{start};
    const int uavs = config.uav_count;
    for (int k = 1; k <= steps; ++k) {
      if (!motion.isStatic()) {
        for (State& s : states) motion.predict(s.q, motion.stepAt(k * step_s));
      }
      for (int u = 0; u < uavs; ++u) {
        std::vector<Child> children;
        for (std::size_t p = 0; p < states.size(); ++p) {
          for (int h = 0; h < planner::kHeadingCount; ++h) {
            const geometry::Cell c{states[p].at[static_cast<std::size_t>(u)].row +
                                       planner::kHeadingDRow[static_cast<std::size_t>(h)],
                                   states[p].at[static_cast<std::size_t>(u)].col +
                                       planner::kHeadingDCol[static_cast<std::size_t>(h)]};
            if (!spec.contains(c) || map.obstacle(c) != 0) continue;
            children.push_back(
                {p, c, states[p].found + gainOf(states[p].q, frame(tables, map, c), p_d)});
          }
        }
        std::stable_sort(children.begin(), children.end(),
                         [](const Child& a, const Child& b) { return a.found > b.found; });
        std::vector<State> next;
        std::unordered_set<std::string> kept;
        for (const Child& ch : children) {
          if (next.size() >= beam) break;
          State s = states[ch.parent];
          s.at[static_cast<std::size_t>(u)] = ch.cell;
          std::string key(reinterpret_cast<const char*>(s.at.data()),
                          s.at.size() * sizeof(geometry::Cell));
          key += std::to_string(ch.found);
          if (!kept.insert(key).second) continue;
          look(s.q, frame(tables, map, ch.cell), p_d);
          s.found = ch.found;
          next.push_back(std::move(s));
        }
        if (next.empty()) break;  // boxed in
        states.swap(next);
      }
    }
    double best = 0.0;
    for (const State& s : states) best = std::max(best, s.found);
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    std::printf("{\"pos\": %.9f, \"beam\": %zu, \"steps\": %d, \"uavs\": %d, \"ms\": %.1f}\n", best,
                beam, steps, uavs, ms);
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "deroa_moving_target_reference: error: " << e.what() << "\n";
    return 1;
  }
}
