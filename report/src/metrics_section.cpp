// SPDX-License-Identifier: MIT
#include <cmath>
#include <set>
#include <vector>

#include "deroa/geometry/format.hpp"

#include "html.hpp"
#include "sections.hpp"

namespace deroa::report::detail {

using nlohmann::json;

const json* member(const json& j, std::string_view path) {
  const json* at = &j;
  while (!path.empty()) {
    const std::size_t slash = path.find('/');
    const std::string key(path.substr(0, slash));
    if (!at->is_object()) return nullptr;
    const auto it = at->find(key);
    if (it == at->end()) return nullptr;
    at = &*it;
    path = slash == std::string_view::npos ? std::string_view() : path.substr(slash + 1);
  }
  return at;
}

std::optional<double> numberAt(const json& j, std::string_view path) {
  const json* v = member(j, path);
  if (v == nullptr || !v->is_number()) return std::nullopt;
  return v->get<double>();
}

namespace {

using Format = std::string (*)(double);

std::string milliseconds(double ms) {
  return geometry::formatFixed(ms, 1) + " ms";
}

/// A bound beside a metric: "swath bound 5.84 %".
struct Bound {
  const char* label;
  const char* key;
};

/// The metrics tables: each row a value of metrics.json, its bounds and what it is. Remembers
/// which keys it showed, so that the values no row names are listed after (every metric of the
/// file appears, also those of a newer deroa).
class MetricsTables {
 public:
  explicit MetricsTables(const json& metrics) : m_(metrics) {}

  void table(const std::string& title) {
    flush();
    title_ = title;
  }

  void row(const char* label, const char* key, Format format, const std::string& explanation,
           const std::vector<Bound>& bounds = {}) {
    const std::optional<double> v = take(key);
    std::string bound_text;
    for (const Bound& b : bounds) {
      const std::optional<double> bv = take(b.key);
      if (!bv) continue;
      bound_text += (bound_text.empty() ? "" : "; ") + std::string(b.label) + " " + format(*bv);
    }
    rows_.push_back({html::text(label),
                     html::number(v ? format(*v) : html::notAvailable("not in metrics.json")),
                     html::text(bound_text.empty() ? "—" : bound_text), html::text(explanation)});
  }

  /// A text or yes/no value; `explanation_key` names a note of metrics.json to explain it.
  void textRow(const char* label, const char* key, const std::string& explanation,
               const char* explanation_key = nullptr) {
    const json* v = member(m_, key);
    used_.insert(key);
    std::string why = explanation;
    if (explanation_key != nullptr) {
      used_.insert(explanation_key);
      const json* note = member(m_, explanation_key);
      if (note != nullptr && note->is_string()) why += note->get<std::string>();
    }
    rows_.push_back({html::text(label),
                     html::text(v ? html::jsonText(*v) : html::notAvailable("not in metrics.json")),
                     html::text("—"), html::text(why)});
  }

  /// The probability of success at about a quarter, half, three quarters and the end of the
  /// mission, beside its best-cells bound then.
  void posRows() {
    used_.insert("pos_over_time");
    const json* minute = member(m_, "pos_over_time/minute");
    const json* pos = member(m_, "pos_over_time/pos");
    const json* bound = member(m_, "pos_over_time/bound_best_cells_mass");
    const bool ok = minute && pos && bound && minute->is_array() && pos->is_array() &&
                    bound->is_array() && !minute->empty() && minute->size() == pos->size() &&
                    minute->size() == bound->size();
    if (!ok) {
      rows_.push_back({html::text("Probability of success over time"),
                       html::text(html::notAvailable("pos_over_time is missing or incomplete")),
                       html::text("—"), html::text("")});
      return;
    }
    const std::size_t n = minute->size();
    std::set<std::size_t> picked;
    for (const double share : {0.25, 0.5, 0.75, 1.0}) {
      picked.insert(
          static_cast<std::size_t>(std::max(1.0, std::ceil(share * static_cast<double>(n))) - 1.0));
    }
    for (const std::size_t i : picked) {
      const json& t = (*minute)[i];
      const json& p = (*pos)[i];
      const json& b = (*bound)[i];
      if (!t.is_number() || !p.is_number() || !b.is_number()) continue;
      rows_.push_back(
          {html::text("Probability of success (POS) by minute " +
                      geometry::formatNumber(t.get<double>())),
           html::number(html::probability(p.get<double>())),
           html::text("best-cells mass bound " + html::probability(b.get<double>())),
           html::text("Eq. 9 over the fleet's looks made up to that minute (pos_over_time); "
                      "the bound is the prior mass of the best cells the swaths flown by then "
                      "could hold.")});
    }
  }

  /// planner auto: the planner it flew and one row per candidate it compared (score, P(T), D,
  /// planning time), the flown one marked.
  bool has(std::string_view key) const { return member(m_, key) != nullptr; }

  void portfolioRows() {
    used_.insert("planner/flown_budget");
    used_.insert("planner/candidates");
    const json* flew = member(m_, "planner/flew");
    const json* candidates = member(m_, "planner/candidates");
    if (flew == nullptr || candidates == nullptr || !candidates->is_array()) return;
    textRow("Planner flown", "planner/flew",
            "auto planned the mission with each candidate below and flew the plan of the highest "
            "score (P(T) + D) / 2, both expectations from the prior and the sensor model.");
    for (const json& c : *candidates) {
      const std::optional<double> score = numberAt(c, "score");
      const std::optional<double> p = numberAt(c, "probability_of_detection");
      const std::optional<double> d = numberAt(c, "discounted_probability");
      const std::optional<double> ms = numberAt(c, "planning_ms");
      const json* kind = member(c, "kind");
      if (!score || !p || !d || !ms || kind == nullptr || !kind->is_string()) continue;
      const bool flown = *kind == *flew;
      rows_.push_back(
          {html::text("Candidate " + kind->get<std::string>() + (flown ? " (flown)" : "")),
           html::number(geometry::formatFixed(*score, 4)),
           html::text("P(T) " + html::probability(*p) + "; D " + html::probability(*d)),
           html::text("Score (P(T) + D) / 2 of its plan, planned in " + milliseconds(*ms) + ".")});
    }
  }

  /// Every number, text and yes/no of metrics.json that no row showed (the scenario has its
  /// own section), then all tables as HTML.
  std::string html() {
    table("Other values recorded in metrics.json");
    for (const auto& [key, value] : leaves(m_, "")) {
      rows_.push_back(
          {html::text(key), html::number(html::jsonText(value)), html::text("—"), html::text("")});
    }
    flush();
    return out_;
  }

 private:
  std::optional<double> take(const char* key) {
    used_.insert(key);
    return numberAt(m_, key);
  }

  /// The leaves below `j` not shown yet (notes and the format tag left out).
  std::vector<std::pair<std::string, json>> leaves(const json& j, const std::string& prefix) {
    std::vector<std::pair<std::string, json>> out;
    if (used_.count(prefix) != 0) return out;
    if (!j.is_object()) {
      if (!prefix.empty()) out.emplace_back(prefix, j);
      return out;
    }
    for (const auto& [key, value] : j.items()) {
      if (key == "note" || (prefix.empty() && (key == "format" || key == "scenario"))) continue;
      auto more = leaves(value, prefix.empty() ? key : prefix + "/" + key);
      out.insert(out.end(), more.begin(), more.end());
    }
    return out;
  }

  void flush() {
    if (!rows_.empty()) {
      out_ += "<h3>" + html::escape(title_) + "</h3>\n" +
              html::table({"metric", "value", "bound", "what it is"}, rows_, "metrics");
    }
    rows_.clear();
  }

  const json& m_;
  std::set<std::string> used_;
  std::string title_;
  std::vector<std::vector<html::Cell>> rows_;
  std::string out_;
};

void coverageRows(MetricsTables& t) {
  t.table("Coverage");
  t.row("Grid coverage rate C = N_c / N_t (Eq. 8), fleet", "coverage_eq8/fleet", html::percent,
        "Share of the enterable cells that at least one sensor footprint looked at. The swath "
        "bound is the most the fleet's frames could cover cell by cell, the reach bound the "
        "share of cells within the path flown plus the footprint of some UAV's start.",
        {{"swath bound", "coverage_eq8/bound_fleet"},
         {"reach bound", "coverage_eq8/bound_reach_from_the_starts"}});
  t.row("Grid coverage rate, non-faulty UAVs only", "coverage_eq8/working_uavs", html::percent,
        "The same, counting only the looks of the UAVs still Working at the end (the paper's "
        "non-faulty UAV task coverage).",
        {{"swath bound", "coverage_eq8/bound_working_uavs"}});
  t.row("Continuous swath area ratio", "coverage_eq8/continuous_swath_area_ratio", html::percent,
        "Sum over the UAVs of (pi a b + 2 b v T) over the map area: the continuous form of the "
        "swath bound; cells can exceed it by a few percent, so it is shown, not used as a bound.");
  t.row("High-probability coverage, fleet", "high_probability_coverage/fleet", html::percent,
        "Share of the cells with prior p above the threshold (scenario) that were looked at.");
  t.row("High-probability coverage, non-faulty UAVs only", "high_probability_coverage/working_uavs",
        html::percent, "The same, counting only the UAVs still Working at the end.");
}

void detectionRows(MetricsTables& t) {
  t.table("Detection");
  t.row("Maximum target discovery probability (Eq. 9), fleet", "discovery_probability_eq9/fleet",
        html::probability,
        "1 - prod(1 - m_i) over the frames = sum of q(c) (1 - (1 - P_d)^looks(c)): the "
        "probability that the looks find one target placed by the normalized prior q. The bound "
        "is the prior mass of the best cells the swept area could hold.",
        {{"best-cells mass bound", "discovery_probability_eq9/bound_best_cells_mass"}});
  t.row("Maximum target discovery probability (Eq. 9), non-faulty UAVs only",
        "discovery_probability_eq9/working_uavs", html::probability,
        "The same over the looks of the UAVs still Working at the end.");
  t.posRows();
  t.row("Cumulative detection probability P(T)", "detection/cumulative_probability",
        html::probability,
        "1 - prod_k (1 - P(frame k detects | none before)), every frame in time order: Eq. 9 "
        "for static targets, the measure of moving-target search when targets move.");
  t.row("Expected time to detection E[min(T_d, T)]", "detection/expected_time_to_detection_s",
        html::minutes,
        "The integral of 1 - P(t) over the mission: how long the search takes on average, "
        "counting the whole mission time T when it finds nothing; so at most T.",
        {{"at most T =", "detection/expected_time_bound_mission_s"}});
  t.row("Escaped probability mass", "detection/escaped_mass", html::probability,
        "Prior mass that moving targets carried off the map during the mission (0 for static "
        "targets).");
  t.textRow("Targets move", "detection/targets_move",
            "Whether the targets move between looks (mission.yaml targets.motion).");
  t.textRow("Observation model", "observations/model", "", "observations/note");
  t.row("Simulated targets found", "targets/found", html::count,
        "Targets drawn from the prior (--simulate) that a UAV detected; none in an operational "
        "plan, whose looks are all taken as non-detections.",
        {{"of", "targets/total"}});
  t.row("True detections", "targets/true_detections", html::count,
        "Simulated reports where a target is (P_d).");
  t.row("False alarms", "targets/false_alarms", html::count,
        "Simulated reports where no target is (P_fa).");
}

void flightRows(MetricsTables& t) {
  t.table("Paths and cells");
  t.row("Total path length", "path_length_m", html::kilometres,
        "Along every UAV's cell track, cell centre to centre.");
  t.row("Turns before path simplification", "turns/before_simplification", html::count,
        "Heading changes along the cell tracks.");
  t.row("Turns after path simplification", "turns/after_simplification", html::count,
        "Direction changes of the simplified waypoint paths the autopilots fly.");
  t.row("UAVs", "fleet/uavs", html::count, "UAVs of the fleet.");
  t.row("Faulty UAVs", "fleet/faulty", html::count,
        "UAVs that failed during the mission (faults: scheduled or at a random rate).");
  t.row("Enterable cells N_t", "cells/enterable", html::count,
        "Cells outside the obstacles and no-fly zones: the denominator of Eq. 8.");
  t.row("Covered cells N_c, fleet", "cells/covered_fleet", html::count,
        "Enterable cells with at least one look.");
  t.row("Covered cells, non-faulty UAVs only", "cells/covered_working", html::count,
        "Enterable cells looked at by the UAVs still Working at the end.");
  t.row("High-probability cells", "cells/high_probability", html::count,
        "Enterable cells with prior p above the threshold.");
  t.textRow("Terrain occlusion modelled", "terrain_occlusion/modelled", "",
            "terrain_occlusion/note");
  t.textRow("Altitude reference", "terrain_occlusion/altitude_reference",
            "agl: above the ground below; amsl: above mean sea level.");
  t.row("Footprint cells hidden by the terrain",
        "terrain_occlusion/hidden_footprint_cells_over_all_frames", html::count,
        "Cells of the sensor frames out of line of sight from the UAV, summed over all frames; "
        "they count neither for coverage nor for Eq. 9.",
        {{"of", "terrain_occlusion/footprint_cells_over_all_frames"}});
  t.row("Line-of-sight ray casts", "terrain_occlusion/ray_casts", html::count,
        "Rays cast through the terrain model to decide what the sensor sees.");
}

void planningRows(MetricsTables& t) {
  t.table("Planning");
  t.textRow("Planner", "planner/kind", "The planning method (planner/README.md, Planners). ",
            "planner/note");
  t.portfolioRows();
  const bool portfolio = t.has("planner/flown_budget");
  t.row("Fitness calls per UAV per cycle",
        portfolio ? "planner/flown_budget/fitness_calls_per_cycle"
                  : "planner/fitness_calls_per_cycle",
        html::count,
        portfolio ? "Reward evaluations each planning cycle of one UAV of the flown planner asks "
                    "for."
                  : "Reward evaluations each planning cycle of one UAV asks for.");
  t.row("Whole mission", "timing_ms/mission_total", milliseconds,
        portfolio ? "Wall-clock time of planning the whole mission with every candidate above, "
                    "on two threads (this machine; not reproducible); the rows below are the "
                    "flown plan's."
                  : "Wall-clock time of planning the whole mission (this machine; not "
                    "reproducible).");
  t.row("Planning", "timing_ms/planning_total", milliseconds,
        "Time inside the planner's cycles, all UAVs.");
  t.row("Planning cycle per UAV, median", "timing_ms/cycle_per_uav_median", milliseconds,
        "One UAV's planning in one control cycle.", {{"max", "timing_ms/cycle_per_uav_max"}});
  t.row("Planning calls", "timing_ms/planning_calls", html::count,
        "Planning cycles run, one per UAV per control cycle.");
  t.row("Optimizer bookkeeping", "timing_ms/de", milliseconds,
        "Planning time outside the reward evaluations.");
  t.row("Reward evaluations", "timing_ms/reward", milliseconds,
        "Time inside the reward (sampled).");
  t.row("Map updates", "timing_ms/map_update", milliseconds,
        "Sensing simulation and Bayes updates (Eq. 3).");
  t.row("Reward evaluations made", "timing_ms/reward_evaluations", html::count, "Plans scored.",
        {{"of which resumed from the cache", "timing_ms/reward_cache_hits"}});
}

}  // namespace

std::string metricsSection(const MissionReport& r) {
  MetricsTables t(r.metrics);
  coverageRows(t);
  detectionRows(t);
  flightRows(t);
  planningRows(t);
  return html::heading("metrics", "Metrics and their bounds (metrics.json)") + t.html();
}

}  // namespace deroa::report::detail
