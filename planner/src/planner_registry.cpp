// SPDX-License-Identifier: MIT
#include "deroa/planner/planner_registry.hpp"

#include <stdexcept>

#include "deroa/planner/deroa_planner.hpp"
#include "deroa/planner/greedy_planner.hpp"
#include "deroa/planner/lawnmower_planner.hpp"
#include "deroa/planner/pattern_planner.hpp"
#include "deroa/planner/pso_planner.hpp"

namespace deroa::planner {

namespace {

enum class Allocation { Off, On };

template <class Planner>
PlannerEntry entry(std::string name, std::string title, std::uint32_t colour,
                   Allocation allocation = Allocation::Off) {
  return {std::move(name),
          std::move(title),
          colour,
          allocation == Allocation::On,
          [](const PlannerSetup& setup) { return std::make_unique<Planner>(setup); },
          &Planner::budget,
          &Planner::settings};
}

/// `auto`: the portfolio (portfolio.hpp). Its settings are the patterns' keys (a candidate may
/// be a pattern), its budget its candidates' (metrics.json lists them).
PlannerEntry portfolioEntry() {
  PlannerEntry e{"auto",
                 "Auto",
                 0x202020,
                 false,
                 [](const PlannerSetup&) -> std::unique_ptr<TurnPlanner> {
                   throw std::logic_error("planner 'auto' is planned by planPortfolio");
                 },
                 [](const MissionConfig&) {
                   return nlohmann::json{
                       {"note",
                        "auto: the mission planned with each candidate planner, the plan of the "
                        "highest (P + D) / 2 flown (candidates)"}};
                 },
                 &PatternPlanner::settings};
  e.portfolio = true;
  return e;
}

}  // namespace

const std::vector<PlannerEntry>& plannerRegistry() {
  static const std::vector<PlannerEntry> planners = {
      portfolioEntry(),
      entry<DeroaPlanner>("deroa", "DEROA", 0xDC2828, Allocation::On),
      entry<SpiralDeroaPlanner>("deroa-spiral", "DEROA + spiral", 0xE0503C, Allocation::On),
      entry<DeroaPaperPlanner>("deroa-paper", "DEROA-paper", 0x8C1E8C),
      entry<PsoPlanner>("pso", "PSO", 0x1478C8, Allocation::On),
      entry<GreedyPlanner>("greedy", "GS", 0x28A028, Allocation::On),
      entry<LawnmowerPlanner>("lawnmower", "Lawnmower", 0x787878),
      entry<ExpandingSquarePlanner>("expanding-square", "Expanding square", 0xE08C14),
      entry<SectorPlanner>("sector", "Sector", 0x14A0A0),
      entry<CreepingLinePlanner>("creeping-line", "Creeping line", 0x505AB4),
      entry<RingsPlanner>("rings", "Rings", 0xB45078),
  };
  return planners;
}

const std::string& defaultPlannerName() {
  return plannerRegistry().front().name;
}

const PlannerEntry* findPlanner(const std::string& name) {
  for (const PlannerEntry& e : plannerRegistry()) {
    if (e.name == name) return &e;
  }
  return nullptr;
}

const PlannerEntry& plannerEntry(const std::string& name) {
  if (const PlannerEntry* e = findPlanner(name)) return *e;
  throw std::out_of_range("no planner named '" + name + "'");
}

std::vector<std::string> plannerNames() {
  std::vector<std::string> names;
  for (const PlannerEntry& e : plannerRegistry()) names.push_back(e.name);
  return names;
}

std::string plannerNameList() {
  std::string list;
  for (const PlannerEntry& e : plannerRegistry()) list += (list.empty() ? "" : ", ") + e.name;
  return list;
}

}  // namespace deroa::planner
