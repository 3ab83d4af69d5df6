// SPDX-License-Identifier: MIT
#include "deroa/planner/experiment_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <sstream>

#include "deroa/geometry/format.hpp"
#include "deroa/planner/planner_registry.hpp"
#include "deroa/planner/statistics.hpp"

namespace deroa::planner {

namespace {

/// The paper's published numbers (Tables 1–3; feasibility from section 4.3.1), GS/PSO/DEROA.
struct PaperRow {
  double time;
  double gs_mean, gs_var, pso_mean, pso_var, deroa_mean, deroa_var;
};
const std::vector<PaperRow> kTable1{{30, 0.34, 4.42e-3, 0.63, 4.83e-3, 0.70, 4.05e-3},
                                    {40, 0.40, 4.68e-3, 0.77, 6.36e-3, 0.82, 2.20e-3},
                                    {50, 0.45, 2.79e-3, 0.85, 2.95e-3, 0.87, 2.69e-3},
                                    {60, 0.50, 2.83e-3, 0.89, 2.13e-3, 0.91, 2.09e-3},
                                    {70, 0.53, 6.09e-3, 0.95, 6.73e-4, 0.94, 2.37e-3},
                                    {80, 0.59, 7.60e-3, 0.95, 7.38e-4, 0.97, 4.48e-4}};
const std::vector<PaperRow> kTable2{{50, 0.30, 3.34e-4, 0.39, 1.43e-4, 0.40, 1.22e-4},
                                    {70, 0.38, 2.51e-4, 0.47, 9.43e-5, 0.48, 1.93e-4},
                                    {90, 0.42, 1.86e-4, 0.53, 1.91e-5, 0.54, 1.11e-4},
                                    {110, 0.46, 2.72e-4, 0.57, 5.87e-5, 0.58, 1.72e-4},
                                    {130, 0.50, 1.63e-4, 0.60, 5.83e-5, 0.61, 4.87e-5},
                                    {150, 0.52, 2.60e-4, 0.61, 3.15e-5, 0.62, 2.67e-5}};
// Table 3: mean runtime [s] (no variances).
const std::vector<PaperRow> kTable3{
    {20, 0.26, 0, 0.39, 0, 0.48, 0},   {50, 0.72, 0, 0.94, 0, 1.12, 0},
    {80, 1.23, 0, 1.52, 0, 2.09, 0},   {110, 1.64, 0, 2.37, 0, 2.56, 0},
    {140, 2.00, 0, 3.64, 0, 4.42, 0},  {170, 3.38, 0, 3.84, 0, 4.21, 0},
    {200, 4.17, 0, 4.56, 0, 5.24, 0},  {230, 5.75, 0, 7.76, 0, 9.12, 0},
    {260, 6.99, 0, 9.78, 0, 10.63, 0}, {290, 7.88, 0, 10.89, 0, 12.81, 0}};

const std::string& title(const std::string& planner) {
  return plannerEntry(planner).title;
}

std::string meanVar(const std::vector<double>& x) {
  if (x.empty()) {
    return "–";
  }
  return geometry::formatFixed(mean(x), 3) + " ± (" +
         geometry::formatScientific(sampleVariance(x), 2) + ")";
}

using Metric = double (*)(const RunRecord&);

const PaperRow* paperRow(const std::vector<PaperRow>* table, double t) {
  if (table == nullptr) {
    return nullptr;
  }
  for (const auto& r : *table) {
    if (std::abs(r.time - t) < 1e-9) {
      return &r;
    }
  }
  return nullptr;
}

/// What one table shows: a metric per run, how to compare it, and what to put beside ours.
struct TableSpec {
  TableSpec(std::string heading_, Metric metric_, bool with_variance_ = true,
            bool higher_is_better_ = true)
      : heading(std::move(heading_)),
        metric(metric_),
        with_variance(with_variance_),
        higher_is_better(higher_is_better_) {}
  TableSpec& withPaper(const std::vector<PaperRow>& rows) {
    paper = &rows;
    return *this;
  }
  TableSpec& withLimit(Metric per_run, std::string title_) {
    bound = per_run;
    bound_title = std::move(title_);
    return *this;
  }

  std::string heading;
  Metric metric;
  bool with_variance;
  bool higher_is_better;
  const std::vector<PaperRow>* paper = nullptr;  ///< the paper's GS/PSO/DEROA columns
  Metric bound = nullptr;  ///< a physical limit per run; the table shows its maximum per row
  std::string bound_title;
};

/// What one turn may be: "±45°", or "up to ±90°" for vehicles that turn more.
std::string turnSizes(const TurnSet& turns) {
  const std::string deg = std::to_string(turns.maxTurnDeg()) + "°";
  return turns.maxTurn() == 1 ? "±" + deg : "up to ±" + deg;
}

/// How many bases the runs of RunSpec::bases `b` take off from: b, or for 1 the mission's own.
int basesFlown(const MissionConfig& m, int b) {
  if (b > 1) return b;
  return std::max({1, m.spread_bases, static_cast<int>(m.bases.size())});
}

/// One table: rows = ([bases,] fleet, time), ours per planner, the limit, p-values vs DEROA,
/// paper columns. The bases column only for scaling: the other experiments fly the mission's.
std::string comparisonTable(const ExperimentConfig& c, const std::vector<RunRecord>& records,
                            const TableSpec& t, std::vector<std::string>& honesty) {
  const bool by_bases = c.kind == ExperimentKind::Scaling;
  std::ostringstream s;
  s << "### " << t.heading << "\n\n|" << (by_bases ? " Bases |" : "") << " UAVs | Time [min] |";
  for (const std::string& k : c.planners) {
    s << ' ' << title(k) << " (ours) |";
  }
  if (t.bound != nullptr) {
    s << ' ' << t.bound_title << " |";
  }
  const bool has_deroa =
      std::find(c.planners.begin(), c.planners.end(), kReferencePlanner) != c.planners.end();
  if (has_deroa) {
    for (const std::string& k : c.planners) {
      if (k != kReferencePlanner) {
        s << " p DEROA vs " << title(k) << " |";
      }
    }
  }
  if (t.paper != nullptr) {
    s << " GS (paper) | PSO (paper) | DEROA (paper) |";
  }
  s << "\n|" << (by_bases ? "---|" : "") << "---|---|";
  const std::size_t cols = c.planners.size() * (has_deroa ? 2 : 1) - (has_deroa ? 1 : 0) +
                           (t.bound != nullptr ? 1 : 0) + (t.paper != nullptr ? 3 : 0);
  for (std::size_t i = 0; i < cols; ++i) {
    s << "---|";
  }
  s << "\n";
  for (const int b : c.bases) {
    for (const int n : c.fleet_sizes) {
      for (const double time : c.times_min) {
        std::map<std::string, std::vector<double>> values;
        std::optional<double> limit;
        for (const RunRecord& r : records) {
          if (r.spec.uav_count == n && std::abs(r.spec.time_min - time) < 1e-9 &&
              r.spec.bases == b) {
            values[r.spec.planner].push_back(t.metric(r));
            if (t.bound != nullptr) limit = std::max(limit.value_or(0.0), t.bound(r));
          }
        }
        const int flown = basesFlown(c.mission, b);
        const std::string where =
            (by_bases ? std::to_string(flown) + (flown == 1 ? " base, " : " bases, ") : "") +
            std::to_string(n) + " UAVs, " + geometry::formatNumber(time) + " min";
        s << '|' << (by_bases ? " " + std::to_string(flown) + " |" : "") << ' ' << n << " | "
          << geometry::formatNumber(time) << " |";
        for (const std::string& k : c.planners) {
          const auto& v = values[k];
          s << ' '
            << (t.with_variance ? meanVar(v)
                                : (v.empty() ? "–" : geometry::formatFixed(mean(v), 3)))
            << " |";
        }
        if (t.bound != nullptr) {
          s << ' ' << (limit ? geometry::formatFixed(*limit, 3) : "–") << " |";
        }
        if (has_deroa) {
          const auto& d = values[kReferencePlanner];
          for (const std::string& k : c.planners) {
            if (k == kReferencePlanner) {
              continue;
            }
            const WelchResult w = welchTTest(d, values[k]);
            if (!w.valid) {
              s << " – |";
              continue;
            }
            // Welch's test is undefined without spread: no p-value and no significance claimed.
            const bool sig = !w.no_variance && w.p_value < 0.05;
            const double diff = mean(d) - mean(values[k]);
            const bool deroa_better = t.higher_is_better ? diff > 0 : diff < 0;
            std::string cell =
                w.no_variance ? "n/a (no variance)" : geometry::formatNumber(w.p_value, 3);
            if (sig) {
              cell = "**" + cell + "** " + (deroa_better ? "(DEROA better)" : "(DEROA worse)");
            }
            s << ' ' << cell << " |";
            // Ties are listed too: "not ahead" includes level (e.g. identical runs).
            if (diff == 0.0) {
              honesty.push_back(t.heading + ", " + where + ": DEROA " +
                                geometry::formatNumber(mean(d), 4) + " = " + title(k) + " " +
                                geometry::formatNumber(mean(values[k]), 4) + " (tie)");
            } else if (!deroa_better) {
              honesty.push_back(
                  t.heading + ", " + where + ": DEROA " + geometry::formatNumber(mean(d), 4) +
                  " vs " + title(k) + " " + geometry::formatNumber(mean(values[k]), 4) +
                  (w.no_variance ? " (every run the same: no variance)"
                   : sig ? " (significant, p = " + geometry::formatNumber(w.p_value, 3) + ")"
                         : " (not significant)"));
            }
          }
        }
        if (t.paper != nullptr) {
          const PaperRow* p = paperRow(t.paper, time);
          auto cell = [&](double m, double v) {
            return t.with_variance ? geometry::formatFixed(m, 2) + " ± (" +
                                         geometry::formatScientific(v, 2) + ")"
                                   : geometry::formatFixed(m, 2);
          };
          if (p != nullptr) {
            s << ' ' << cell(p->gs_mean, p->gs_var) << " | " << cell(p->pso_mean, p->pso_var)
              << " | " << cell(p->deroa_mean, p->deroa_var) << " |";
          } else {
            s << " – | – | – |";
          }
        }
        s << "\n";
      }
    }
  }
  s << "\n";
  return s.str();
}

}  // namespace

std::string experimentMarkdown(const ExperimentConfig& c, const std::vector<RunRecord>& records) {
  std::ostringstream s;
  const MissionConfig& m = c.mission;
  s << "# deroa experiment: " << experimentKindName(c.kind) << "\n\n";
  s << "Scenario: " << c.mission_path.filename().string() << ", fleet ";
  for (std::size_t i = 0; i < c.fleet_sizes.size(); ++i) {
    s << (i ? ", " : "") << c.fleet_sizes[i];
  }
  s << " UAVs, ";
  if (c.kind == ExperimentKind::Scaling) {
    s << "bases ";
    for (std::size_t i = 0; i < c.bases.size(); ++i) {
      s << (i ? ", " : "") << basesFlown(m, c.bases[i]);
    }
    s << " (1: the mission's base, fleet.base_xy or the map centre; k: fleet.bases: k, the "
         "centres of k near-square parts of the map; UAV i takes off from base i mod k), ";
  }
  s << c.runs << " runs per cell (seeds " << c.base_seed << ".."
    << c.base_seed + static_cast<std::uint64_t>(c.runs) - 1
    << ", the same seeds — targets and faults — for every planner), faults: "
    << (c.fault_rate_per_hour
            ? "random, " + geometry::formatNumber(*c.fault_rate_per_hour) + " per UAV-hour"
            : std::string(m.fault_mode == FaultMode::None ? "none" : "from the mission"))
    << ". DE population " << m.planner.de.population << " × (generations "
    << m.planner.de.generations << " + 1) fitness calls per UAV per cycle; PSO swarm "
    << m.planner.de.population << " × (iterations " << m.planner.de.generations
    << " + 1): the same fitness calls (each optimizer's plan cache answers "
    << "repeats, so runs.csv's reward_evaluations differ). GS scores " << m.turns.size()
    << " one-step turns; the lawnmower makes none.\n\n"
    << "Cells: ours as mean ± (sample variance, n − 1); p = two-sided Welch t-test of DEROA vs "
       "that planner, **bold** when p < 0.05 (α = 0.05). Limits: the most any run of the row "
       "could reach with the tracks it flew — swath limit = (first footprint + one leading "
       "edge per step, per UAV) / enterable cells; best-cells limit = prior mass of that many "
       "best cells. Paper columns: the published GS/PSO/DEROA numbers (different map, fleet "
       "size not stated).\n\n";
  std::vector<std::string> honesty;
  auto cov = [](const RunRecord& r) { return r.coverage; };
  auto cov_bound = [](const RunRecord& r) { return r.coverage_swath_bound; };
  auto hp = [](const RunRecord& r) { return r.high_prob_coverage; };
  auto covw = [](const RunRecord& r) { return r.coverage_working; };
  auto disc = [](const RunRecord& r) { return r.discovery_probability; };
  auto disc_bound = [](const RunRecord& r) { return r.discovery_best_cells_bound; };
  auto found = [](const RunRecord& r) { return static_cast<double>(r.targets_found); };
  auto wall = [](const RunRecord& r) { return r.wall_s; };
  auto turns = [](const RunRecord& r) { return static_cast<double>(r.turns_before); };
  auto turns_after = [](const RunRecord& r) { return static_cast<double>(r.turns_after); };
  auto stopped = [](const RunRecord& r) { return static_cast<double>(r.stopped_early); };
  const std::string kSwath = "Swath limit (max over runs)";
  std::vector<TableSpec> tables;
  switch (c.kind) {
    case ExperimentKind::Robustness:
      tables.push_back(TableSpec("Table 1: grid coverage rate (Eq. 8, fleet)", cov)
                           .withPaper(kTable1)
                           .withLimit(cov_bound, kSwath));
      tables.emplace_back("High-probability coverage (prior p > 0.6)", hp);
      break;
    case ExperimentKind::Quality:
      tables.push_back(TableSpec("Table 2: maximum target discovery probability (Eq. 9)", disc)
                           .withPaper(kTable2)
                           .withLimit(disc_bound, "Best-cells limit (max over runs)"));
      tables.emplace_back("Ground-truth targets found (of " + std::to_string(m.target_count) + ")",
                          found);
      break;
    case ExperimentKind::Runtime:
      tables.push_back(TableSpec("Table 3: mean wall time per mission [s]", wall, false, false)
                           .withPaper(kTable3));
      break;
    case ExperimentKind::Scaling:
      tables.push_back(
          TableSpec("Grid coverage rate (Eq. 8, fleet)", cov).withLimit(cov_bound, kSwath));
      tables.push_back(TableSpec("Maximum target discovery probability (Eq. 9)", disc)
                           .withLimit(disc_bound, "Best-cells limit (max over runs)"));
      tables.emplace_back("High-probability coverage (prior p > 0.6)", hp);
      tables.emplace_back("Mean wall time per mission [s]", wall, false, false);
      break;
    case ExperimentKind::Feasibility:
      tables.push_back(
          TableSpec("Grid coverage rate (paper: 0.44 / 0.90 / 0.97 for 2 / 5 / 10 UAVs)", cov)
              .withLimit(cov_bound, kSwath));
      tables.emplace_back("High-probability coverage (prior p > 0.6)", hp);
      tables.emplace_back("Non-faulty UAV task coverage", covw);
      tables.emplace_back("Turns (" + turnSizes(m.turns) + ") before simplification, fleet", turns,
                          false, false);
      tables.emplace_back("Turns after path simplification, fleet", turns_after, false, false);
      break;
  }
  tables.emplace_back("UAVs that stopped early (boxed in)", stopped, false, false);
  for (const TableSpec& t : tables) {
    s << comparisonTable(c, records, t, honesty);
  }
  s << "## Where DEROA does not come out ahead\n\n";
  if (honesty.empty()) {
    s << "Nowhere in these tables.\n";
  }
  for (const auto& h : honesty) {
    s << "- " << h << "\n";
  }
  return s.str();
}

}  // namespace deroa::planner
