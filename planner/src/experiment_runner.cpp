// SPDX-License-Identifier: MIT
#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>

#include "deroa/geometry/error.hpp"
#include "deroa/geometry/format.hpp"
#include "deroa/planner/experiment.hpp"
#include "deroa/planner/mission_setup.hpp"
#include "deroa/planner/planner.hpp"

namespace deroa::planner {

std::vector<RunSpec> experimentRuns(const ExperimentConfig& c) {
  std::vector<RunSpec> out;
  for (const int n : c.fleet_sizes) {
    for (const double t : c.times_min) {
      for (const int b : c.bases) {
        for (int r = 0; r < c.runs; ++r) {
          for (const std::string& k : c.planners) {
            RunSpec s;
            s.index = static_cast<int>(out.size());
            s.planner = k;
            s.uav_count = n;
            s.time_min = t;
            s.run = r;
            s.seed = c.base_seed + static_cast<std::uint64_t>(r);
            s.bases = b;
            out.push_back(s);
          }
        }
      }
    }
  }
  return out;
}

std::vector<RunSpec> shardRuns(const std::vector<RunSpec>& runs, int shard, int shard_count) {
  std::vector<RunSpec> out;
  for (const RunSpec& r : runs) {
    if (r.index % shard_count == shard) {
      out.push_back(r);
    }
  }
  return out;
}

MissionConfig runMission(const ExperimentConfig& c, const RunSpec& run) {
  MissionConfig m = c.mission;
  m.planner.kind = run.planner;
  m.simulate = true;  // the experiments measure targets found against a ground truth
  m.seed = run.seed;
  m.duration_s = run.time_min * 60.0;
  m.duration_steps.reset();
  if (m.uav_count != run.uav_count) {
    m.uav_count = run.uav_count;
    m.starts.clear();  // spread from the base instead
  }
  if (run.bases > 1) {
    m.starts.clear();
    m.bases.clear();
    m.spread_bases = run.bases;
  }
  if (c.fault_rate_per_hour) {
    m.fault_mode = FaultMode::Random;
    m.fault_rate_per_hour = *c.fault_rate_per_hour;
    m.scheduled_faults.clear();
  } else {
    // Scheduled faults naming UAVs beyond the fleet are dropped.
    std::vector<ScheduledFault> kept;
    for (const auto& f : m.scheduled_faults) {
      if (f.uav <= m.uav_count) {
        kept.push_back(f);
      }
    }
    m.scheduled_faults = kept;
  }
  return m;
}

void checkExperimentMissions(const ExperimentConfig& c, const PlanningMap& map, int parallel_runs) {
  if (c.times_min.empty()) return;
  const double longest = *std::max_element(c.times_min.begin(), c.times_min.end());
  const std::string section = experimentKindName(c.kind);
  for (std::size_t i = 0; i < c.fleet_sizes.size(); ++i) {
    for (const int b : c.bases) {
      RunSpec s;
      s.planner = c.planners.empty() ? c.mission.planner.kind : c.planners.front();
      s.uav_count = c.fleet_sizes[i];
      s.time_min = longest;
      s.bases = b;
      try {
        (void)setUpMission(runMission(c, s), map, c.mission_path.string(), parallel_runs);
      } catch (const InputError& e) {
        // The entry of experiment.yaml that asked for this fleet, when it came from the file.
        std::string key = section + ".fleet_sizes[" + std::to_string(i) + "]";
        if (c.positions.count(key) == 0) key = "fleet_size";
        const auto at = c.positions.find(key);
        const std::string where = at == c.positions.end() ? "" : at->second;
        const std::string named = at == c.positions.end() ? "" : "key '" + key + "', ";
        const std::string bases = c.kind != ExperimentKind::Scaling ? ""
                                  : b == 1                          ? "the mission's bases, "
                                           : std::to_string(b) + " spread bases, ";
        throw InputError(where, "fleet size " + std::to_string(s.uav_count) + " (" + named + bases +
                                    geometry::formatNumber(longest) +
                                    " min) cannot fly on this map: " + e.what());
      }
    }
  }
}

std::vector<RunRecord> runExperiment(const PlanningMap& map, const ExperimentConfig& config,
                                     const std::vector<RunSpec>& runs, int jobs,
                                     const std::function<void(int, int)>& done) {
  std::vector<RunRecord> out(runs.size());
  std::atomic<std::size_t> next{0};
  std::mutex lock;
  int finished = 0;
  std::exception_ptr error;
  auto worker = [&] {
    while (true) {
      const std::size_t i = next.fetch_add(1);
      if (i >= runs.size()) {
        return;
      }
      try {
        const MissionResult r = planMission(map, runMission(config, runs[i]));
        out[i] = recordOf(runs[i], r);
      } catch (...) {
        const std::lock_guard<std::mutex> g(lock);
        if (!error) {
          error = std::current_exception();
        }
        next = runs.size();
        return;
      }
      const std::lock_guard<std::mutex> g(lock);
      ++finished;
      if (done) {
        done(finished, static_cast<int>(runs.size()));
      }
    }
  };
  const int n = std::max(1, std::min<int>(jobs, static_cast<int>(runs.size())));
  if (n == 1) {
    worker();
  } else {
    std::vector<std::thread> threads;
    for (int t = 0; t < n; ++t) {
      threads.emplace_back(worker);
    }
    for (auto& t : threads) {
      t.join();
    }
  }
  if (error) {
    std::rethrow_exception(error);
  }
  return out;
}

}  // namespace deroa::planner
