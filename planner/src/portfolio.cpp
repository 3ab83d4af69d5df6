// SPDX-License-Identifier: MIT
#include "deroa/planner/portfolio.hpp"

#include <atomic>
#include <chrono>
#include <exception>
#include <optional>
#include <thread>

namespace deroa::planner {

std::vector<std::string> portfolioKinds(const MissionConfig& config) {
  if (config.fault_mode != FaultMode::None) return {"deroa"};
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
  std::vector<std::optional<MissionResult>> results(kinds.size());
  auto plan = [&](std::size_t i, const ProgressCallback& report) {
    MissionSetup s = setup;
    s.config = candidateConfig(setup.config, kinds[i]);
    results[i] = plan_one(s, report);
  };
  // Two workers: this thread plans the first candidate (reporting progress), the other the
  // second, then each takes the next one left. Candidates are independent, so the order in
  // which they finish changes nothing.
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

  std::vector<PortfolioCandidate> candidates;
  std::size_t best = 0;
  for (std::size_t i = 0; i < kinds.size(); ++i) {
    const Metrics& m = results[i]->metrics;
    candidates.push_back({kinds[i], m.cumulative_detection_probability, m.discounted_detection,
                          portfolioScore(m), m.timing.mission_ms});
    if (candidates[i].score > candidates[best].score) best = i;
  }
  MissionResult out = std::move(*results[best]);
  out.config = setup.config;
  out.portfolio = std::move(candidates);
  out.portfolio_choice = static_cast<int>(best);
  out.metrics.timing.mission_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace deroa::planner
