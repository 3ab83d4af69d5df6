// SPDX-License-Identifier: MIT
#include "deroa/planner/planner.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "deroa/geometry/format.hpp"
#include "deroa/planner/planner_registry.hpp"
#include "deroa/planner/portfolio.hpp"

namespace deroa::planner {

namespace {

const char* faultModeName(FaultMode m) {
  switch (m) {
    case FaultMode::None:
      return "none";
    case FaultMode::Scheduled:
      return "scheduled";
    case FaultMode::Random:
      return "random";
  }
  return "none";
}

/// targets.motion in one line, e.g. "drift 0.5/0 m/s (east/north), diffusion D = 2.25 m^2/s".
std::string motionText(const MotionConfig& m) {
  std::string out;
  auto add = [&](const std::string& part) { out += (out.empty() ? "" : ", ") + part; };
  if (m.drift.size() == 1) {
    add("drift " + geometry::formatNumber(m.drift[0].east_mps) + "/" +
        geometry::formatNumber(m.drift[0].north_mps) + " m/s (east/north)");
  } else if (!m.drift.empty()) {
    add("drift table of " + std::to_string(m.drift.size()) + " rows");
  }
  if (m.diffusion_speed_mps) {
    add("random walk at " + geometry::formatNumber(*m.diffusion_speed_mps) + " m/s");
  } else if (m.diffusion_m2_per_s > 0.0) {
    add("diffusion D = " + geometry::formatNumber(m.diffusion_m2_per_s) + " m^2/s");
  }
  if (m.roads) {
    add("roads at " + geometry::formatNumber(m.roads->speed_mps) + " m/s, leaving " +
        geometry::formatNumber(m.roads->leave_per_km) + " per km");
  }
  if (m.step_s) add("time step " + geometry::formatNumber(*m.step_s) + " s");
  return out;
}

double round3(double v) {
  return std::round(v * 1000.0) / 1000.0;
}

/// The summary's lines on the observation model: POS over time, and the simulated targets.
std::string outcomeLines(const MissionResult& r) {
  const Metrics& m = r.metrics;
  std::string at;
  std::string pos;
  std::string bounds;
  const std::size_t n = m.pos_over_time.size();
  for (std::size_t q = 1; q <= 4 && n > 0; ++q) {
    const PosSample& p = m.pos_over_time[std::max<std::size_t>(1, (n * q + 3) / 4) - 1];
    const char* sep = q > 1 ? " / " : "";
    at += sep + geometry::formatNumber(p.minute, 4);
    pos += sep + geometry::formatFixed(p.pos, 4);
    bounds += sep + geometry::formatFixed(p.bound, 4);
  }
  std::string s =
      (m.targets_move ? "  P(t), cumulative detection probability of the moving target, at "
                      : "  POS, probability of success so far (Eq. 9), at ") +
      at + " min: " + pos + (m.targets_move ? "  (bounds " : "  (best-cells bounds ") + bounds +
      ")\n";
  char expected[256];
  std::snprintf(expected, sizeof(expected),
                "  expected time to detection E[min(T_d, T)]:            %.1f min  (<= T = %.1f "
                "min; escaped off the map: %.4f of the mass)\n",
                m.expected_time_to_detection_s / 60.0, r.duration_s / 60.0, m.escaped_mass);
  s += expected;
  char discounted[256];
  std::snprintf(discounted, sizeof(discounted),
                "  time-discounted detection (gamma = %.3g per fleet km):  %.4f    (<= P(T); "
                "bound %.4f)\n",
                r.config.discount_per_km, m.discounted_detection, m.discounted_detection_bound);
  s += discounted;
  if (!r.config.simulate) {
    return s +
           "  observations: expected (every look a non-detection; --simulate for a "
           "Monte-Carlo ground truth)\n";
  }
  char line[256];
  std::snprintf(line, sizeof(line),
                "  simulated targets found:                              %d of %d  (%d true "
                "detections, %d false alarms)\n",
                m.targets_found, m.targets_total, m.true_detections, m.false_alarms);
  return s + line;
}

/// metrics.json "planner" of `auto`: the planner flown, its budget, and every candidate's scores.
nlohmann::json portfolioJson(const MissionResult& r) {
  const PortfolioCandidate& flown = r.portfolio[static_cast<std::size_t>(r.portfolio_choice)];
  nlohmann::json candidates = nlohmann::json::array();
  for (const PortfolioCandidate& c : r.portfolio) {
    candidates.push_back({{"kind", c.kind},
                          {"probability_of_detection", c.probability},
                          {"discounted_probability", c.discounted},
                          {"score", c.score},
                          {"planning_ms", c.mission_ms}});
  }
  return {{"flew", flown.kind},
          {"flown_budget", plannerJson(candidateConfig(r.config, flown.kind))},
          {"candidates", std::move(candidates)}};
}

/// The summary's line on what `auto` chose, e.g. "auto flew Expanding square: (P + D) / 2 =
/// 0.6020 (best of DEROA 0.5913, ...)".
std::string portfolioLine(const MissionResult& r) {
  if (r.portfolio.empty()) return "";
  const PortfolioCandidate& flown = r.portfolio[static_cast<std::size_t>(r.portfolio_choice)];
  const std::string head = "  planner auto flew " + plannerEntry(flown.kind).title;
  const std::string score = "score (P(T) + D) / 2 = " + geometry::formatFixed(flown.score, 4);
  if (r.portfolio.size() == 1) {
    return head +
           ", its only candidate for this mission (UAVs can fail, or every group names "
           "its planner): " +
           score + "\n";
  }
  std::string others;
  for (const PortfolioCandidate& c : r.portfolio) {
    others += (others.empty() ? "" : ", ") + plannerEntry(c.kind).title + " " +
              geometry::formatFixed(c.score, 4);
  }
  return head + ": " + score + ", the best of " + others + "; the timings below are the flown " +
         "plan's, but 'whole mission' is the wall time of all " +
         std::to_string(r.portfolio.size()) + " candidates (two threads)\n";
}

/// planMission for a planner of the DMPC loop.
MissionResult planOnePlanner(const MissionSetup& setup, const ProgressCallback& progress) {
  if (setup.config.simulate) {
    SimulatedSearch truth(*setup.map, setup.config, std::nullopt, setup.motion);
    return DmpcCoordinator(setup, truth).run(progress);
  }
  ExpectedSearch expected;
  return DmpcCoordinator(setup, expected).run(progress);
}

}  // namespace

nlohmann::json scenarioJson(const MissionResult& r, bool always_name_planner) {
  const MissionConfig& c = r.config;
  nlohmann::json s;
  if (always_name_planner || c.planner.kind != defaultPlannerName()) {
    s["planner"] = c.planner.kind;
  }
  s.update(plannerEntry(c.planner.kind).settings(c));
  s["uav_count"] = c.uav_count;
  s["duration_s"] = round3(r.duration_s);
  s["speed_mps"] = c.speed_mps;
  // Only when not the default: files of default missions stay as they were.
  if (c.turns.maxTurn() != 1) s["max_turn_deg"] = c.turns.maxTurnDeg();
  if (c.step_time == StepTime::Uniform) s["step_time"] = "uniform";
  if (!c.motion.isStatic()) s["targets_motion"] = motionText(c.motion);
  if (c.last_known) s["targets_last_known_before_start_s"] = c.last_known->before_start_s;
  if (c.planner.objective != Objective::Auto) {
    s["objective"] = c.planner.objective == Objective::Pos ? "pos" : "reward";
  }
  s["altitude_m"] = c.altitude_m;
  s["altitude_reference"] = c.altitude_reference == AltitudeReference::Amsl ? "amsl" : "agl";
  s["terrain_following_m"] = terrainFollowingM(c);
  s["max_climb_deg"] = c.max_climb_deg;
  s["endurance_s"] = c.endurance_s;
  s["footprint_semi_major_m"] = r.footprint.semi_major_m;
  s["footprint_semi_minor_m"] = r.footprint.semi_minor_m;
  if (r.footprint.height_is_mean_above_ground) {
    s["footprint_mean_height_above_ground_m"] = round3(r.footprint.height_m);
  }
  if (c.vehicle) s["vehicle"] = vehicleTypeName(*c.vehicle);
  if (c.return_to_base) {
    s["return_to_base"] = true;
    s["reserve_s"] = c.reserve_s;
    s["turnaround_s"] = c.turnaround_s;
  }
  if (!c.groups.empty()) {
    nlohmann::json groups = nlohmann::json::array();
    for (int g = 0; g < groupCount(c); ++g) {
      const MissionConfig v = groupConfig(c, g);
      const FootprintShape& f = r.footprints.at(static_cast<std::size_t>(g));
      groups.push_back({{"name", c.groups[static_cast<std::size_t>(g)].name},
                        {"count", c.groups[static_cast<std::size_t>(g)].count},
                        {"vehicle", vehicleTypeName(c.groups[static_cast<std::size_t>(g)].vehicle)},
                        {"speed_mps", v.speed_mps},
                        {"altitude_m", v.altitude_m},
                        {"max_turn_deg", v.turns.maxTurnDeg()},
                        {"endurance_s", v.endurance_s},
                        {"reserve_s", v.reserve_s},
                        {"turnaround_s", v.turnaround_s},
                        {"footprint_semi_major_m", f.semi_major_m},
                        {"footprint_semi_minor_m", f.semi_minor_m}});
      // Only when given: files of missions without group planners stay as they were.
      if (const auto& kind = c.groups[static_cast<std::size_t>(g)].planner) {
        groups.back()["planner"] = *kind;
      }
    }
    s["groups"] = std::move(groups);
  }
  s["p_d"] = c.detection.p_d;
  s["p_fa"] = c.detection.p_fa;
  s["separation_m"] = c.separation_m;
  s["comm_range_m"] = c.comm_range_m;
  s["high_probability_threshold"] = c.high_probability_threshold;
  s["horizon"] = c.planner.horizon;
  s["population"] = c.planner.de.population;
  s["generations"] = c.planner.de.generations;
  s["mutation_factor"] = c.planner.de.mutation_factor;
  s["crossover_rate"] = c.planner.de.crossover_rate;
  s["reset_rate"] = c.planner.de.reset_rate;
  s["steps_per_cycle"] = c.planner.steps_per_cycle;
  s["weights_inside"] = {c.planner.weights_inside.beta2, c.planner.weights_inside.beta3,
                         c.planner.weights_inside.beta4};
  s["weights_outside"] = {c.planner.weights_outside.beta2, c.planner.weights_outside.beta3,
                          c.planner.weights_outside.beta4};
  s["faults"] = faultModeName(c.fault_mode);
  s["fault_rate_per_hour"] = c.fault_rate_per_hour;
  s["observations"] = c.simulate ? "simulated" : "expected";
  s["targets"] = c.simulate ? c.target_count : 0;
  s["seed"] = c.seed;
  if (c.start_time) s["start_time"] = *c.start_time;
  return s;
}

nlohmann::json plannerJson(const MissionConfig& c) {
  nlohmann::json j = plannerEntry(c.planner.kind).budget(c);
  j["kind"] = c.planner.kind;
  return j;
}

MissionResult planMission(const MissionSetup& setup, const ProgressCallback& progress) {
  if (plannerEntry(setup.config.planner.kind).portfolio) {
    return planPortfolio(setup, &planOnePlanner, progress);
  }
  return planOnePlanner(setup, progress);
}

MissionResult planMission(const PlanningMap& map, const MissionConfig& config,
                          const ProgressCallback& progress) {
  return planMission(
      setUpMission(config, map, config.source.empty() ? std::string("mission") : config.source),
      progress);
}

nlohmann::json metricsToJson(const MissionResult& r) {
  const Metrics& m = r.metrics;
  nlohmann::json j;
  j["format"] = "deroa-metrics/1";
  j["scenario"] = scenarioJson(r, true);
  j["planner"] = plannerJson(r.config);
  if (!r.portfolio.empty()) j["planner"].update(portfolioJson(r));
  j["fleet"] = {{"uavs", m.uav_count}, {"faulty", m.faulty_count}};
  j["cells"] = {{"enterable", m.enterable_cells},
                {"high_probability", m.high_prob_cells},
                {"covered_fleet", m.covered_cells},
                {"covered_working", m.covered_cells_working}};
  j["coverage_eq8"] = {{"fleet", m.coverage},
                       {"working_uavs", m.coverage_working},
                       {"bound_fleet", m.coverage_bound},
                       {"bound_working_uavs", m.coverage_bound_working},
                       {"continuous_swath_area_ratio", m.swath_area_ratio},
                       {"bound_reach_from_the_starts", m.reach_bound}};
  j["high_probability_coverage"] = {{"fleet", m.high_prob_coverage},
                                    {"working_uavs", m.high_prob_coverage_working}};
  j["discovery_probability_eq9"] = {{"fleet", m.discovery_probability},
                                    {"working_uavs", m.discovery_probability_working},
                                    {"bound_best_cells_mass", m.discovery_bound}};
  j["observations"] = {
      {"model", r.config.simulate ? "simulated" : "expected"},
      {"note", r.config.simulate
                   ? "Monte-Carlo ground truth: targets drawn from the prior, every look reported "
                     "with P_d where a target is and P_fa elsewhere (one random outcome)"
                   : "operational plan: every look taken as a non-detection (Eq. 3 with 'not "
                     "detected'); no targets, no random reports"}};
  nlohmann::json minutes = nlohmann::json::array();
  nlohmann::json pos = nlohmann::json::array();
  nlohmann::json pos_bound = nlohmann::json::array();
  for (const PosSample& s : m.pos_over_time) {
    minutes.push_back(s.minute);
    pos.push_back(s.pos);
    pos_bound.push_back(s.bound);
  }
  j["pos_over_time"] = {
      {"note",
       m.targets_move
           ? "cumulative detection probability P(t) of one target moving by targets.motion, up "
             "to each minute, with its bound: the sum over frames of P_d times the unsearched "
             "predicted mass of the frame's best max|footprint| cells"
           : "probability of success so far: Eq. 9 over the fleet's looks up to each minute, "
             "with the best-cells prior-mass bound of the swaths flown by then"},
      {"minute", minutes},
      {"pos", pos},
      {"bound_best_cells_mass", pos_bound}};
  nlohmann::json cov_minutes = nlohmann::json::array(), cov = nlohmann::json::array(),
                 cov_bound = nlohmann::json::array(), high = nlohmann::json::array(),
                 high_bound = nlohmann::json::array();
  for (const CoverageSample& s : m.coverage_over_time) {
    cov_minutes.push_back(s.minute);
    cov.push_back(s.coverage);
    cov_bound.push_back(s.coverage_bound);
    high.push_back(s.high_prob_coverage);
    high_bound.push_back(s.high_prob_bound);
  }
  j["coverage_over_time"] = {
      {"note",
       "Eq. 8 and the high-probability coverage over the fleet's looks up to each minute, with "
       "their swath bounds: the swath cells flown by then over the enterable cells and over the "
       "high-probability cells"},
      {"minute", cov_minutes},
      {"coverage", cov},
      {"bound_swath", cov_bound},
      {"high_prob_coverage", high},
      {"high_prob_bound_swath", high_bound}};
  j["detection"] = {
      {"targets_move", m.targets_move},
      {"cumulative_probability", m.cumulative_detection_probability},
      {"expected_time_to_detection_s", m.expected_time_to_detection_s},
      {"expected_time_bound_mission_s", r.duration_s},
      {"escaped_mass", m.escaped_mass},
      {"discount_per_km", r.config.discount_per_km},
      {"discounted_probability", m.discounted_detection},
      {"discounted_bound", m.discounted_detection_bound},
      {"note",
       "P(T) = 1 - prod_k (1 - P(frame k detects | none before)), one target located by the "
       "normalized prior, every frame in time order (Eq. 9 for static targets); expected time "
       "= E[min(T_d, T)] = integral of 1 - P(t) over the mission, so at most T; discounted "
       "probability = sum over frames of the newly detected mass times gamma^D, D the fleet's "
       "distance flown by then [km], with the same sum over the best-cells bound's increments"}};
  j["targets"] = {{"total", m.targets_total},
                  {"found", m.targets_found},
                  {"true_detections", m.true_detections},
                  {"false_alarms", m.false_alarms}};
  j["turns"] = {{"before_simplification", m.turns_before}, {"after_simplification", m.turns_after}};
  j["path_length_m"] = m.path_length_m;
  j["terrain_occlusion"] = {
      {"modelled", m.occlusion_modelled},
      {"altitude_reference",
       r.config.altitude_reference == AltitudeReference::Amsl ? "amsl" : "agl"},
      {"footprint_cells_over_all_frames", m.frame_cells},
      {"hidden_footprint_cells_over_all_frames", m.hidden_frame_cells},
      {"ray_casts", m.visibility_rays},
      {"note", m.occlusion_modelled
                   ? "coverage and Eq. 9 count only cells in line of sight from the UAV"
                   : "no terrain model (or sensor.occlusion: false): every footprint cell counts"}};
  const Timing& t = m.timing;
  j["timing_ms"] = {{"planning_calls", t.planning_calls},
                    {"cycle_per_uav_median", t.cycle_median_ms},
                    {"cycle_per_uav_max", t.cycle_max_ms},
                    {"planning_total", t.planning_total_ms},
                    {"de", t.de_ms},
                    {"reward", t.reward_ms},
                    {"map_update", t.map_update_ms},
                    {"mission_total", t.mission_ms},
                    {"reward_evaluations", t.reward_evaluations},
                    {"reward_cache_hits", t.cache_hits}};
  return j;
}

std::string summaryText(const MissionResult& r) {
  const Metrics& m = r.metrics;
  const Timing& t = m.timing;
  const TurnSet& turns = r.config.turns;
  const std::string turns_label =
      "turns (" +
      (turns.maxTurn() == 1 ? std::string("+-45") : "up to " + std::to_string(turns.maxTurnDeg())) +
      " deg) before / after path simplification:";
  // A mixed fleet's footprints are on its group lines, below.
  const std::string footprint_text =
      r.config.groups.empty()
          ? "semi-major " + geometry::formatFixed(r.footprint.semi_major_m, 0) + " m, semi-minor " +
                geometry::formatFixed(r.footprint.semi_minor_m, 0) + " m"
          : std::string("per group (below)");
  char buf[4096];
  std::snprintf(
      buf, sizeof(buf),
      "%s mission: %d UAVs (%d faulty), T = %.1f min, grid %d x %d cells of %.0f m, seed %llu\n"
      "  footprint: %s; P_d %.3g, P_fa %.3g; d_1 %.0f m, "
      "d_2 %.0f m\n"
      "  grid coverage rate C = N_c/N_t (Eq. 8), fleet:        %6.2f %%  (%d of %d enterable "
      "cells; swath bound %6.2f %%, reach bound %6.2f %%)\n"
      "  grid coverage rate, non-faulty UAVs only:             %6.2f %%  (swath bound %6.2f "
      "%%)\n"
      "  high-probability coverage (prior p > %.2f), fleet:    %6.2f %%  (of %d such cells; "
      "non-faulty %6.2f %%)\n"
      "  max target discovery probability (Eq. 9), fleet:      %6.4f    (best-cells mass "
      "bound %6.4f; non-faulty %6.4f)\n"
      "%s"
      "  %-53s %d / %d\n"
      "  total path length:                                    %.1f km\n"
      "  planning time per UAV per cycle: median %.3f ms, max %.3f ms over %d cycles\n"
      "  time split: DE %.1f ms, reward %.1f ms, map update %.1f ms; whole mission %.1f ms\n",
      plannerEntry(r.config.planner.kind).title.c_str(), m.uav_count, m.faulty_count,
      r.duration_s / 60.0, r.spec.rows, r.spec.cols, r.spec.cell_size,
      static_cast<unsigned long long>(r.config.seed), footprint_text.c_str(),
      r.config.detection.p_d, r.config.detection.p_fa, r.config.separation_m, r.config.comm_range_m,
      100.0 * m.coverage, m.covered_cells, m.enterable_cells, 100.0 * m.coverage_bound,
      100.0 * m.reach_bound, 100.0 * m.coverage_working, 100.0 * m.coverage_bound_working,
      r.config.high_probability_threshold, 100.0 * m.high_prob_coverage, m.high_prob_cells,
      100.0 * m.high_prob_coverage_working, m.discovery_probability, m.discovery_bound,
      m.discovery_probability_working, outcomeLines(r).c_str(), turns_label.c_str(), m.turns_before,
      m.turns_after, m.path_length_m / 1000.0, t.cycle_median_ms, t.cycle_max_ms, t.planning_calls,
      t.de_ms, t.reward_ms, t.map_update_ms, t.mission_ms);
  std::string out = buf;
  out.insert(out.find('\n') + 1, portfolioLine(r));
  if (r.config.altitude_reference == AltitudeReference::Amsl && !r.config.sensor_radius_m) {
    char line[256];
    if (r.footprint.height_is_mean_above_ground) {
      std::snprintf(line, sizeof(line),
                    "  footprint from %.0f m mean height above the ground (AMSL mission: %.0f m "
                    "minus the mean ground of the enterable cells)\n",
                    r.footprint.height_m, r.config.altitude_m);
    } else {
      std::snprintf(line, sizeof(line),
                    "  footprint from %.0f m altitude (AMSL mission without elevation band: "
                    "ground taken at sea level)\n",
                    r.config.altitude_m);
    }
    // Right after the "footprint:" line.
    const std::size_t second_line_end = out.find('\n', out.find('\n') + 1);
    out.insert(second_line_end + 1, line);
  }
  if (!r.config.groups.empty()) {
    std::string lines;
    for (int g = 0; g < groupCount(r.config); ++g) {
      const MissionConfig v = groupConfig(r.config, g);
      const FootprintShape& f = r.footprints.at(static_cast<std::size_t>(g));
      char line[512];
      std::snprintf(line, sizeof(line),
                    "  group %d '%s': %d %s, %.0f km/h, %.0f m, footprint %.0f x %.0f m, turns "
                    "up to %d deg, endurance %.0f min (reserve %.0f min, turnaround %.0f min)\n",
                    g + 1, r.config.groups[static_cast<std::size_t>(g)].name.c_str(),
                    r.config.groups[static_cast<std::size_t>(g)].count,
                    vehicleTypeName(r.config.groups[static_cast<std::size_t>(g)].vehicle),
                    v.speed_mps * 3.6, v.altitude_m, f.semi_major_m, f.semi_minor_m,
                    v.turns.maxTurnDeg(), v.endurance_s / 60.0, v.reserve_s / 60.0,
                    v.turnaround_s / 60.0);
      lines += line;
    }
    const std::size_t second_line_end = out.find('\n', out.find('\n') + 1);
    out.insert(second_line_end + 1, lines);
  }
  if (r.config.return_to_base) {
    int sorties = 0, landed = 0, flying = 0;
    for (const auto& u : r.uavs) {
      sorties += static_cast<int>(u.sorties.size());
      if (u.track.empty()) continue;
      (!u.sorties.empty() && u.sorties.back().landed ? landed : flying) += 1;
    }
    char line[320];
    std::snprintf(line, sizeof(line),
                  "  return to base: every step keeps the flight home (around obstacles) within "
                  "the endurance less the reserve; %d sorties, %d UAVs landed at their bases, %d "
                  "not (lost)\n",
                  sorties, landed, flying);
    out += line;
  }
  if (m.occlusion_modelled) {
    char line[256];
    std::snprintf(line, sizeof(line),
                  "  terrain occlusion: modelled (altitude %s); %.1f %% of footprint cells hidden "
                  "over all frames\n",
                  r.config.altitude_reference == AltitudeReference::Amsl ? "AMSL" : "AGL",
                  m.frame_cells > 0 ? 100.0 * static_cast<double>(m.hidden_frame_cells) /
                                          static_cast<double>(m.frame_cells)
                                    : 0.0);
    out += line;
  } else {
    out += "  terrain occlusion: not modelled (every footprint cell counts as observed)\n";
  }
  int added = 0;
  for (const auto& u : r.uavs) {
    for (const auto& w : u.waypoints) added += w.terrain_following ? 1 : 0;
  }
  if (added > 0) {
    char line[256];
    if (r.config.groups.empty()) {
      std::snprintf(line, sizeof(line),
                    "  terrain following: %d waypoints added along legs to keep them within %.0f "
                    "m of %.0f m above the ground (fleet.terrain_following_m; cliffs between "
                    "neighbouring cells can exceed it: deroa export prints the heights flown)\n",
                    added, terrainFollowingM(r.config), r.config.altitude_m);
    } else {
      std::snprintf(line, sizeof(line),
                    "  terrain following: %d waypoints added along legs to keep them within "
                    "fleet.terrain_following_m (default: a fifth of the group's altitude) of "
                    "their altitude above the ground\n",
                    added);
    }
    out += line;
  }
  for (const auto& u : r.uavs) {
    char line[256];
    std::string label = std::to_string(u.id);
    if (!r.config.groups.empty()) {
      label += " (" + r.config.groups[static_cast<std::size_t>(u.group)].name + ")";
    }
    if (!u.sorties.empty()) {
      label += ", " + std::to_string(u.sorties.size()) +
               (u.sorties.size() == 1 ? " sortie" : " sorties") +
               (u.sorties.back().landed ? ", landed at base" : "");
    }
    if (u.status == UavStatus::Faulty) {
      std::snprintf(line, sizeof(line),
                    "  UAV %s: Faulty at %.1f min, %zu track cells, %.1f km, turns %d -> %d\n",
                    label.c_str(), u.failure_time_s.value_or(0.0) / 60.0, u.track.size(),
                    u.path_length_m / 1000.0, u.turns_before, u.turns_after);
    } else {
      std::snprintf(line, sizeof(line),
                    "  UAV %s: Working%s, %zu track cells, %.1f km, turns %d -> %d\n",
                    label.c_str(), u.stopped_early ? " (stopped early: boxed in)" : "",
                    u.track.size(), u.path_length_m / 1000.0, u.turns_before, u.turns_after);
    }
    out += line;
  }
  return out;
}

}  // namespace deroa::planner
