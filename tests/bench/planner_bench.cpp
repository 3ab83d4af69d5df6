// SPDX-License-Identifier: MIT
// The planner's parts and whole missions: DE alone, one reward evaluation, one sensor frame,
// one planning cycle of one UAV, and the paper-sized mission with DEROA, PSO, GS, lawnmower.
//   deroa_planner_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
// Map: samples/synth-zhengzhou built in memory (118 × 121 cells of 1 km, no terrain model, as
// `deroa experiment` plans); mission: samples/synth-zhengzhou/mission.yaml (10 UAVs, 150 min).
#include <array>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "deroa/geometry/geotiff.hpp"
#include "deroa/mapbuild/config.hpp"
#include "deroa/mapbuild/map_builder.hpp"
#include "deroa/planner/de_optimizer.hpp"
#include "deroa/planner/dmpc.hpp"
#include "deroa/planner/lawnmower_planner.hpp"
#include "deroa/planner/planner.hpp"
#include "deroa/planner/planner_registry.hpp"
#include "deroa/planner/reward.hpp"
#include "deroa/planner/sensor.hpp"
#include "deroa/planner/turn_planner.hpp"
#include "deroa/planner/world_model.hpp"

namespace {

using namespace deroa::planner;

const std::string kSample = std::string(DEROA_SAMPLES) + "/synth-zhengzhou";

/// The sample's prior and obstacles, built once (GDAL, ≈ 1 s) and shared by every benchmark.
const PlanningMap& paperMap() {
  static const PlanningMap map = [] {
    const auto built =
        deroa::mapbuild::buildMap(deroa::mapbuild::loadRegionConfig(kSample + "/region.yaml"));
    PlanningMap m;
    m.prior = built.bundle.layers.at("prior");
    m.obstacle = deroa::geometry::Raster<std::uint8_t>(built.bundle.layers.spec());
    built.bundle.layers.at("obstacle").mat().convertTo(m.obstacle.mat(), CV_8U);
    m.obstacles = built.bundle.obstacles;
    return m;
  }();
  return map;
}

const MissionConfig& paperMission() {
  static const MissionConfig config = loadMissionConfig(kSample + "/mission.yaml");
  return config;
}

/// The first planning call of UAV 1 on the fresh map: every other UAV is a neighbour at its
/// start cell (the fleet starts packed around the map centre, so S1 and S2 checks are live),
/// sharing "keep straight" as its plan.
struct CycleScene {
  const MissionConfig& config = paperMission();
  deroa::geometry::GridSpec spec = paperMap().prior.spec();
  FootprintTables tables{footprintShape(config), spec.cell_size};
  WorldModel world{paperMap().prior, paperMap().obstacle, config.detection};
  RewardParams params;
  std::vector<deroa::geometry::Cell> starts = setUpMission(config, paperMap(), "bench").starts;
  std::vector<NeighbourPlan> plans;
  std::vector<const NeighbourPlan*> neighbours;
  Pose start{starts.front(), config.start_heading, 0.0};

  CycleScene() {
    params.separation_m = config.separation_m;
    params.comm_range_m = config.comm_range_m;
    params.threshold = config.high_probability_threshold;
    params.speed_mps = config.speed_mps;
    params.end_time_s = missionDurationS(config, spec);
    params.horizon = config.planner.horizon;
    params.inside = config.planner.weights_inside;
    params.outside = config.planner.weights_outside;
    plans.resize(starts.size() - 1);
    for (std::size_t u = 1; u < starts.size(); ++u) {
      NeighbourPlan& n = plans[u - 1];
      n.uav_id = static_cast<int>(u) + 1;
      Pose p{starts[u], config.start_heading, 0.0};
      const auto xy = deroa::geometry::cellCenter(spec, p.cell);
      n.path.push_back({0.0, xy.x(), xy.y()});
      std::vector<Pose> poses;
      for (int k = 0; k < config.planner.horizon; ++k) {
        p = stepPose(p, 0, stepTiming(config, spec));
        const auto q = deroa::geometry::cellCenter(spec, p.cell);
        n.path.push_back({p.time_s, q.x(), q.y()});
        poses.push_back(p);
      }
      n.planned = std::make_shared<const PlannedFootprints>(
          plannedFootprints(poses, tables, spec, nullptr));
    }
    for (const auto& n : plans) {
      neighbours.push_back(&n);
    }
  }
};

/// Uniform random L-step plans (seeded, fixed).
std::vector<std::vector<Turn>> randomPlans(int count, int horizon) {
  Rng rng(7);
  std::vector<std::vector<Turn>> out(static_cast<std::size_t>(count));
  for (auto& p : out) {
    for (int j = 0; j < horizon; ++j) {
      p.push_back(uniformIndex(rng, 3) - 1);
    }
  }
  return out;
}

// DE alone (L = 8, P = 24, G = 24, the defaults) on a fitness that costs almost nothing: the
// optimizer's own bookkeeping (mutation, crossover, selection, plan cache) per cycle.
void BM_DeOptimizerAlone(benchmark::State& state) {
  const MissionConfig& c = paperMission();
  DeOptimizer de(c.planner.horizon, c.planner.de);
  const std::vector<std::vector<Turn>> seeds(2, std::vector<Turn>(c.planner.horizon, 0));
  const std::vector<Turn> goal = randomPlans(1, c.planner.horizon).front();
  Rng rng(3);
  long calls = 0;
  for (auto _ : state) {
    const DeResult r = de.optimize(seeds, rng, [&](const Turn* x) {
      int match = 0;
      for (int j = 0; j < c.planner.horizon; ++j) {
        match += x[j] == goal[static_cast<std::size_t>(j)] ? 1 : 0;
      }
      return static_cast<double>(match);
    });
    calls += r.evaluations;
    benchmark::DoNotOptimize(r.value);
  }
  state.counters["fitness_calls"] =
      benchmark::Counter(static_cast<double>(calls), benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_DeOptimizerAlone)->Unit(benchmark::kMicrosecond);

// One reward evaluation (S1–S4) of a random 8-step plan from UAV 1's start, 9 neighbours.
void BM_RewardEvaluate(benchmark::State& state) {
  CycleScene scene;
  RewardEvaluator evaluator(scene.world, scene.tables, scene.params);
  evaluator.begin(scene.start, scene.neighbours, true);
  const auto plans = randomPlans(1024, scene.params.horizon);
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(evaluator.evaluate(plans[k].data()).value);
    k = (k + 1) % plans.size();
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_RewardEvaluate)->Unit(benchmark::kNanosecond);

// begin() of the reward for one planning call: stamps the start and neighbour footprints.
void BM_RewardBegin(benchmark::State& state) {
  CycleScene scene;
  RewardEvaluator evaluator(scene.world, scene.tables, scene.params);
  for (auto _ : state) {
    evaluator.begin(scene.start, scene.neighbours, true);
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_RewardBegin)->Unit(benchmark::kMicrosecond);

// One sensor frame: the footprint (81 cells for R = 5 km) gets one Bayes update each (Eq. 3),
// as the coordinator does after every step (a fixed detection pattern instead of the draws).
void BM_FootprintMapUpdate(benchmark::State& state) {
  CycleScene scene;
  const auto& footprint = scene.tables.footprint(scene.start.heading);
  int frame = 0;
  for (auto _ : state) {
    for (std::size_t k = 0; k < footprint.size(); ++k) {
      const deroa::geometry::Cell c{scene.start.cell.row + footprint[k].drow,
                                    scene.start.cell.col + footprint[k].dcol};
      if (scene.world.enterable(c)) {
        scene.world.observe(c, (k + static_cast<std::size_t>(frame)) % 17 == 0);
      }
    }
    ++frame;
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long>(footprint.size()));
}
BENCHMARK(BM_FootprintMapUpdate)->Unit(benchmark::kNanosecond);

// The footprint tables themselves (built once per mission).
void BM_FootprintTables(benchmark::State& state) {
  const FootprintShape shape = footprintShape(paperMission());
  for (auto _ : state) {
    benchmark::DoNotOptimize(FootprintTables(shape, 1000.0).maxLeadingEdge());
  }
}
BENCHMARK(BM_FootprintTables)->Unit(benchmark::kMicrosecond);

// One planning cycle of one UAV: reward begin + the planner's choice (DEROA: P·(G+1) = 600
// fitness calls before the cache; PSO the same; GS 3; lawnmower none).
void BM_PlanningCycle(benchmark::State& state) {
  CycleScene scene;
  MissionConfig config = scene.config;
  config.planner.kind = plannerRegistry()[static_cast<std::size_t>(state.range(0))].name;
  state.SetLabel(config.planner.kind);
  RewardEvaluator evaluator(scene.world, scene.tables, scene.params);
  PlannerSetup setup;
  setup.map = &paperMap();
  setup.world = &scene.world;
  setup.tables = &scene.tables;
  setup.config = &config;
  setup.reward = scene.params;
  setup.starts = scene.starts;
  setup.duration_s = scene.params.end_time_s;
  const auto planner = plannerEntry(config.planner.kind).make(setup);
  const std::vector<Turn> previous(static_cast<std::size_t>(config.planner.horizon), 0);
  Rng rng(11);
  long evaluations = 0;
  for (auto _ : state) {
    evaluator.begin(scene.start, scene.neighbours, true);
    TimedReward reward(evaluator);
    PlanRequest request;
    request.uav_index = 0;
    request.pose = scene.start;
    request.previous = &previous;
    request.neighbours = &scene.neighbours;
    request.others_working = true;
    request.reward = &reward;
    const PlanChoice choice = planner->plan(request, rng);
    evaluations += choice.evaluations;
    benchmark::DoNotOptimize(choice.value);
  }
  state.counters["evaluations"] =
      benchmark::Counter(static_cast<double>(evaluations), benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_PlanningCycle)
    ->DenseRange(0, static_cast<int>(plannerRegistry().size()) - 1)
    ->Unit(benchmark::kMicrosecond);

// The whole paper-sized mission (mission.yaml: 10 UAVs, 150 min, UAV 3 fails at minute 20),
// one planner per argument, same seed. Counters show what each planner found for its time.
void BM_Mission(benchmark::State& state) {
  const PlanningMap& map = paperMap();
  MissionConfig config = paperMission();
  config.planner.kind = plannerRegistry()[static_cast<std::size_t>(state.range(0))].name;
  state.SetLabel(config.planner.kind);
  MissionResult result;
  for (auto _ : state) {
    result = planMission(map, config);
    // Not DoNotOptimize(result.metrics.coverage): with GCC, DoNotOptimize on a double lvalue
    // can write garbage back into it (google/benchmark#903; we saw coverage = 7e-310).
    benchmark::ClobberMemory();
  }
  const Metrics& m = result.metrics;
  state.counters["coverage"] = m.coverage;
  state.counters["hp_coverage"] = m.high_prob_coverage;
  state.counters["discovery_eq9"] = m.discovery_probability;
  state.counters["targets_found"] = m.targets_found;
  state.counters["evaluations"] = static_cast<double>(m.timing.reward_evaluations);
  state.counters["cycles"] = static_cast<double>(m.timing.planning_calls);
}
BENCHMARK(BM_Mission)
    ->DenseRange(0, static_cast<int>(plannerRegistry().size()) - 1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// Moving targets on the paper-sized mission: 0 = static targets (the baseline), 1 = diffusion at
// 1 m/s planned with the paper's reward (what prediction and forecasts cost), 2 = the same with
// the default objective for moving targets (pos), 3 = a drift of 2 m/s east, 1 m/s north (pos).
void BM_MovingTargetMission(benchmark::State& state) {
  const PlanningMap& map = paperMap();
  MissionConfig config = paperMission();
  const auto kind = state.range(0);
  if (kind == 1 || kind == 2) config.motion.diffusion_speed_mps = 1.0;
  if (kind == 3) config.motion.drift = {{0.0, 2.0, 1.0}};
  if (kind <= 1) config.planner.objective = Objective::Reward;
  state.SetLabel(std::array<const char*, 4>{"static", "diffusion, reward", "diffusion, pos",
                                            "drift, pos"}[static_cast<std::size_t>(kind)]);
  MissionResult result;
  for (auto _ : state) {
    result = planMission(map, config);
    benchmark::ClobberMemory();
  }
  state.counters["P_T"] = result.metrics.cumulative_detection_probability;
  state.counters["coverage"] = result.metrics.coverage;
}
BENCHMARK(BM_MovingTargetMission)->DenseRange(0, 3)->Unit(benchmark::kMillisecond)->UseRealTime();

// One whole plan of a 40 × 40, 20-step case of the moving-target benchmark
// (samples/moving-targets/case-01-5uav: 5 UAVs, drift, the default planner).
void BM_MovingTargetBenchmarkCase(benchmark::State& state) {
  const std::string dir = std::string(DEROA_SAMPLES) + "/moving-targets/case-01-" +
                          std::to_string(state.range(0)) + "uav";
  const deroa::geometry::LayeredGrid belief = deroa::geometry::readGeoTiff(dir + "/belief.tif");
  PlanningMap map;
  map.prior = belief.at(belief.names().front());
  map.obstacle = deroa::geometry::Raster<std::uint8_t>(belief.spec(), 0);
  const MissionConfig config = loadMissionConfig(dir + "/mission.yaml");
  const MissionSetup setup = setUpMission(config, map, dir);
  MissionResult result;
  for (auto _ : state) {
    result = planMission(setup);
    benchmark::ClobberMemory();
  }
  state.counters["P_T"] = result.metrics.cumulative_detection_probability;
}
BENCHMARK(BM_MovingTargetBenchmarkCase)->Arg(1)->Arg(5)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
