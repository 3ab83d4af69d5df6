// SPDX-License-Identifier: MIT
// The reference of the moving-target benchmark (samples/moving-targets): a centralized beam
// search over the whole mission for the joint moves of the fleet, scored by the cumulative
// detection probability P(T) exactly as deroa's metrics define it (one target located by the
// normalized prior, moving by targets.motion, every frame in time order).
//
//   deroa_moving_target_reference --map BUNDLE --mission mission.yaml [--beam 2000]
//   deroa_moving_target_reference --map BUNDLE --mission mission.yaml --score mission.json
// (the second scores the tracks of a deroa mission folder the same way: an independent check of
// the P(T) its metrics.json reports)
//
// Prints one JSON line: {"pos": P(T), "beam": B, "steps": N, "uavs": U, "ms": wall}. The moves
// are the grid-world ones the benchmark uses: every UAV moves to one of its 8 neighbours per
// step (fleet.max_turn_deg 180, fleet.step_time uniform), on the map, out of obstacles; the
// sensor is the mission's footprint. Partial plans are ranked by what they found plus, per UAV,
// an upper bound of what it could still find alone (the best footprint of the unsearched
// predicted mass it can reach at each later step). Each step expands the UAVs one after the other
// (a beam over partial joint moves) and keeps the B best partial plans; states with equal positions
// and value are kept once. A second start is prioritized planning (UAV u's best path by a beam over
// its own moves given UAVs 0..u−1); from the better one, rounds of best response: each UAV's
// whole path searched again with the other UAVs' looks fixed, kept when P improves.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>
#include <unordered_set>
#include <vector>

#include <nlohmann/json.hpp>

#include "deroa/mapbuild/bundle.hpp"
#include "deroa/planner/kinematics.hpp"
#include "deroa/planner/mission_setup.hpp"
#include "deroa/planner/sensor.hpp"

namespace {

using namespace deroa;

struct State {
  std::vector<geometry::Cell> at;     // per UAV
  std::vector<geometry::Cell> paths;  // every move so far, UAV after UAV within each step
  std::vector<float> q;               // target posterior, unnormalized, after the misses so far
  double found = 0.0;                 // P so far
};

struct Child {
  std::size_t parent = 0;
  geometry::Cell cell;
  double found = 0.0;
  double rank = 0.0;  // found + the most the moved UAVs could still find (the beam's order)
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
  std::string score;  // a mission.json whose tracks are scored instead of searching
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string key = argv[i];
    if (key == "--score") score = argv[i + 1];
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
    const State start0 = start;  // the target's prior, before any look
    start.at = setup.starts;
    for (const geometry::Cell c : start.at) {
      const std::vector<int> f = frame(tables, map, c);
      start.found += gainOf(start.q, f, p_d);
      look(start.q, f, p_d);
    }
    const int uavs = config.uav_count;
    auto replay = [&](const std::vector<std::vector<geometry::Cell>>& ps) {
      State s = start0;
      for (std::size_t k = 0; k < ps.front().size(); ++k) {
        if (k > 0 && !motion.isStatic()) {
          motion.predict(s.q, motion.stepAt(static_cast<double>(k) * step_s));
        }
        for (const auto& p : ps) {
          if (k >= p.size()) continue;
          const std::vector<int> f = frame(tables, map, p[k]);
          s.found += gainOf(s.q, f, p_d);
          look(s.q, f, p_d);
        }
      }
      return s.found;
    };
    if (!score.empty()) {
      std::ifstream in(score);
      const nlohmann::json doc = nlohmann::json::parse(in);
      std::vector<std::vector<geometry::Cell>> tracks;
      for (const auto& u : doc.at("uavs")) {
        tracks.emplace_back();
        for (const auto& t : u.at("track")) {
          tracks.back().push_back({t.at("row").get<int>(), t.at("col").get<int>()});
        }
      }
      std::printf("{\"pos\": %.9f, \"scored\": \"%s\"}\n", replay(tracks), score.c_str());
      return 0;
    }
    // The beam's look-ahead: H[k][cell] = P_d·Σ_{j>k} (the most unsearched predicted mass one
    // footprint can hold at step j within j − k moves of the cell), an upper bound of what a UAV
    // there at step k can still find alone.
    const auto cells = static_cast<std::size_t>(spec.cellCount());
    std::vector<std::vector<double>> ahead(static_cast<std::size_t>(steps) + 1,
                                           std::vector<double>(cells, 0.0));
    {
      std::vector<float> u = start0.q;
      for (int j = 1; j <= steps; ++j) {
        if (!motion.isStatic()) motion.predict(u, motion.stepAt(j * step_s));
        std::vector<double> d(cells, 0.0);
        for (int r = 0; r < spec.rows; ++r) {
          for (int c = 0; c < spec.cols; ++c) {
            d[static_cast<std::size_t>(r * spec.cols + c)] =
                gainOf(u, frame(tables, map, {r, c}), p_d);
          }
        }
        for (int k = j - 1; k >= 0; --k) {
          std::vector<double> wider(cells, 0.0);  // one more move of reach
          for (int r = 0; r < spec.rows; ++r) {
            for (int c = 0; c < spec.cols; ++c) {
              double m = 0.0;
              for (int dr = -1; dr <= 1; ++dr) {
                for (int dc = -1; dc <= 1; ++dc) {
                  if (spec.contains({r + dr, c + dc}) && (dr != 0 || dc != 0)) {
                    m = std::max(m, d[static_cast<std::size_t>((r + dr) * spec.cols + c + dc)]);
                  }
                }
              }
              wider[static_cast<std::size_t>(r * spec.cols + c)] = m;
            }
          }
          d.swap(wider);
          for (std::size_t i = 0; i < cells; ++i) ahead[static_cast<std::size_t>(k)][i] += d[i];
        }
      }
    }
    auto aheadOf = [&](int k, geometry::Cell c) {
      return ahead[static_cast<std::size_t>(k)]
                  [static_cast<std::size_t>(c.row * spec.cols + c.col)];
    };
    // Joint beam: the UAVs expanded one after the other within each step, ranked with or without
    // the look-ahead (it can mislead several UAVs to the same far mass); the better one is kept.
    auto jointBeam = [&](bool lookahead) {
      std::vector<State> states{start};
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
              const double found =
                  states[p].found + gainOf(states[p].q, frame(tables, map, c), p_d);
              double rank = found;
              for (int v = 0; v < uavs && lookahead; ++v) {
                rank += aheadOf(v < u    ? k
                                : v == u ? k
                                         : k - 1,
                                v == u ? c : states[p].at[static_cast<std::size_t>(v)]);
              }
              children.push_back({p, c, found, rank});
            }
          }
          std::stable_sort(children.begin(), children.end(),
                           [](const Child& a, const Child& b) { return a.rank > b.rank; });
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
            s.paths.push_back(ch.cell);
            next.push_back(std::move(s));
          }
          if (next.empty()) break;  // boxed in
          states.swap(next);
        }
      }
      const State* top = &states.front();
      for (const State& s : states) {
        if (s.found > top->found) top = &s;
      }
      // The joint plan as paths, paths[u][k] = UAV u's cell at step k.
      std::vector<std::vector<geometry::Cell>> paths(static_cast<std::size_t>(uavs));
      for (int u = 0; u < uavs; ++u) paths[static_cast<std::size_t>(u)].push_back(start.at[u]);
      for (std::size_t i = 0; i < top->paths.size(); ++i) {
        paths[i % static_cast<std::size_t>(uavs)].push_back(top->paths[i]);
      }
      return std::make_pair(top->found, paths);
    };
    auto [best, paths] = jointBeam(true);
    if (const auto [found, alternative] = jointBeam(false); found > best) {
      best = found;
      paths = alternative;
    }
    // Iterated best response: each UAV's whole path re-planned by a beam search of its own moves
    // with the others' looks fixed, kept when the fleet's P improves.
    // UAV u's best path by a beam over its own moves, the looks of the `active` others fixed.
    auto respond = [&](int u, const std::vector<std::vector<geometry::Cell>>& fixed,
                       const std::vector<bool>& active) {
      struct Walk {
        std::vector<geometry::Cell> path;
        std::vector<float> q;
        double found = 0.0;
      };
      auto othersLook = [&](Walk& w, std::size_t k, bool before) {
        for (int v = 0; v < uavs; ++v) {
          if (v == u || !active[static_cast<std::size_t>(v)] || (v < u) != before) continue;
          const std::vector<int> f = frame(tables, map, fixed[static_cast<std::size_t>(v)][k]);
          w.found += gainOf(w.q, f, p_d);
          look(w.q, f, p_d);
        }
      };
      Walk w0{{start.at[static_cast<std::size_t>(u)]}, start0.q, 0.0};
      othersLook(w0, 0, true);
      const std::vector<int> f0 = frame(tables, map, w0.path[0]);
      w0.found += gainOf(w0.q, f0, p_d);
      look(w0.q, f0, p_d);
      othersLook(w0, 0, false);
      std::vector<Walk> walks{w0};
      for (int k = 1; k <= steps; ++k) {
        const auto kk = static_cast<std::size_t>(k);
        for (Walk& w : walks) {
          if (!motion.isStatic()) motion.predict(w.q, motion.stepAt(k * step_s));
          othersLook(w, kk, true);
        }
        std::vector<Child> children;
        for (std::size_t p = 0; p < walks.size(); ++p) {
          for (int h = 0; h < planner::kHeadingCount; ++h) {
            const geometry::Cell c{walks[p].path.back().row + planner::kHeadingDRow[h],
                                   walks[p].path.back().col + planner::kHeadingDCol[h]};
            if (!spec.contains(c) || map.obstacle(c) != 0) continue;
            const double found = walks[p].found + gainOf(walks[p].q, frame(tables, map, c), p_d);
            children.push_back({p, c, found, found + aheadOf(k, c)});
          }
        }
        std::stable_sort(children.begin(), children.end(),
                         [](const Child& a, const Child& b) { return a.rank > b.rank; });
        std::vector<Walk> next;
        std::unordered_set<std::string> kept;
        for (const Child& ch : children) {
          if (next.size() >= beam) break;
          const std::string key = std::to_string(ch.cell.row * spec.cols + ch.cell.col) + "/" +
                                  std::to_string(ch.found);
          if (!kept.insert(key).second) continue;
          Walk w = walks[ch.parent];
          w.path.push_back(ch.cell);
          look(w.q, frame(tables, map, ch.cell), p_d);
          w.found = ch.found;
          othersLook(w, kk, false);
          next.push_back(std::move(w));
        }
        walks.swap(next);
      }
      const Walk* bw = &walks.front();
      for (const Walk& w : walks) {
        if (w.found > bw->found) bw = &w;
      }
      return bw->path;
    };
    if (uavs > 1) {
      // Prioritized planning as a second start: UAV u's best path given UAVs 0..u−1.
      std::vector<std::vector<geometry::Cell>> prioritized(static_cast<std::size_t>(uavs));
      std::vector<bool> active(static_cast<std::size_t>(uavs), false);
      for (int u = 0; u < uavs; ++u) {
        prioritized[static_cast<std::size_t>(u)] = respond(u, prioritized, active);
        active[static_cast<std::size_t>(u)] = true;
      }
      const double value = replay(prioritized);
      if (value > best) {
        best = value;
        paths = prioritized;
      }
    }
    const std::vector<bool> all(static_cast<std::size_t>(uavs), true);
    for (int round = 0; round < 4 && uavs > 1; ++round) {
      bool improved = false;
      for (int u = 0; u < uavs; ++u) {
        std::vector<std::vector<geometry::Cell>> trial = paths;
        trial[static_cast<std::size_t>(u)] = respond(u, paths, all);
        const double value = replay(trial);
        if (value > best + 1e-12) {
          best = value;
          paths = trial;
          improved = true;
        }
      }
      if (!improved) break;
    }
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
