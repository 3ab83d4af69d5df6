// SPDX-License-Identifier: MIT
#include "deroa/planner/portfolio.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>

namespace deroa::planner {

std::vector<std::string> portfolioKinds(const MissionConfig& config) {
  if (config.fault_mode != FaultMode::None) return {"deroa"};
  // Every group flying its own planner leaves nothing for the fleet's to choose.
  const bool all_named = !config.groups.empty() &&
                         std::all_of(config.groups.begin(), config.groups.end(),
                                     [](const VehicleGroup& g) { return g.planner.has_value(); });
  if (all_named) return {"deroa"};
  // The two DEROA first (the longest, one per thread), then the rest.
  return {"deroa",         "deroa-spiral", "greedy",    "sector",
          "creeping-line", "rings",        "lawnmower", "expanding-square"};
}

MissionConfig candidateConfig(const MissionConfig& config, const std::string& kind) {
  MissionConfig c = config;
  c.planner.kind = kind;
  // A portfolio of one (faults) is that planner as the mission configures it.
  if (portfolioKinds(config).size() > 1 && (kind == "deroa" || kind == "deroa-spiral")) {
    if (c.planner.objective == Objective::Auto) c.planner.objective = Objective::Pos;
    if (c.planner.de.generations == DeParams{}.generations) {
      c.planner.de.generations = kPortfolioGenerations;
    }
  }
  return c;
}

double portfolioScore(const Metrics& metrics) {
  return 0.5 * (metrics.cumulative_detection_probability + metrics.discounted_detection);
}

MissionResult planPortfolio(const MissionSetup& setup, const PlanOne& plan_one,
                            const ProgressCallback& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<std::string> kinds = portfolioKinds(setup.config);
  std::vector<PortfolioCandidate> candidates(kinds.size());
  // Only the best plan so far is kept (a large mission's result holds rasters and tracks);
  // the highest score wins, ties the earlier candidate, whatever order they finish in.
  std::mutex best_mutex;
  std::optional<MissionResult> best;
  std::size_t best_index = 0;
  auto plan = [&](std::size_t i, const ProgressCallback& report) {
    MissionSetup s = setup;
    s.config = candidateConfig(setup.config, kinds[i]);
    MissionResult r = plan_one(s, report);
    const Metrics& m = r.metrics;
    const PortfolioCandidate c{kinds[i], m.cumulative_detection_probability, m.discounted_detection,
                               portfolioScore(m), m.timing.mission_ms};
    const std::lock_guard<std::mutex> lock(best_mutex);
    candidates[i] = c;
    const double best_score = best ? candidates[best_index].score : 0.0;
    if (!best || c.score > best_score || (c.score == best_score && i < best_index)) {
      best = std::move(r);
      best_index = i;
    }
  };
  // Two workers: this thread plans the first candidate (reporting progress), the other the
  // second, then each takes the next one left.
  std::atomic<std::size_t> next{2};
  auto work = [&](std::size_t first, const ProgressCallback& report) {
    if (first >= kinds.size()) return;
    plan(first, report);
    for (std::size_t i = next++; i < kinds.size(); i = next++) plan(i, {});
  };
  std::exception_ptr failure;
  std::thread other([&] {
    try {
      work(1, {});
    } catch (...) {
      failure = std::current_exception();
      next = kinds.size();
    }
  });
  try {
    work(0, progress);
  } catch (...) {
    next = kinds.size();
    other.join();
    throw;
  }
  other.join();
  if (failure) std::rethrow_exception(failure);

  MissionResult out = std::move(*best);
  out.config = setup.config;
  out.portfolio = std::move(candidates);
  out.portfolio_choice = static_cast<int>(best_index);
  out.metrics.timing.mission_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace deroa::planner
