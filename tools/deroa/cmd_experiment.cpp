// SPDX-License-Identifier: MIT
// deroa experiment feasibility|robustness|quality|runtime|scaling --map X.map
//   --config experiment.yaml --out DIR [--jobs N] [--shard i/n] [--runs N] [--times 30,40]
//   [--fleet-sizes 2,10] [--bases 1,4 (scaling)]
// deroa experiment merge --out DIR SHARD_DIR...
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <thread>

#include "deroa/geometry/atomic_file.hpp"
#include "deroa/geometry/error.hpp"
#include "deroa/geometry/format.hpp"
#include "deroa/geometry/input_file.hpp"
#include "deroa/mapbuild/bundle.hpp"
#include "deroa/mapbuild/layer_reader.hpp"
#include "deroa/mapbuild/preview.hpp"
#include "deroa/planner/experiment.hpp"
#include "deroa/planner/experiment_report.hpp"
#include "deroa/planner/planner.hpp"
#include "deroa/planner/planner_registry.hpp"
#include "deroa/planner/statistics.hpp"

#include "cli.hpp"
#include "line_plot.hpp"
#include "output_folder.hpp"
#include "planning_map.hpp"
#include "render_paths.hpp"
#include "terrain_visibility.hpp"

namespace deroa::cli {

namespace fs = std::filesystem;

namespace {

struct ExperimentOptions {
  std::string kind;
  std::string map;
  std::string config;
  std::string out;
  int jobs = 1;
  std::string shard;  // "i/n"
  std::optional<int> runs;
  std::vector<double> times;
  std::vector<int> fleet_sizes;
  std::vector<int> bases;
};

struct MergeOptions {
  std::vector<std::string> dirs;
  std::string out;
};

std::string readText(const fs::path& p) {
  return geometry::readInputFile(p, "a file");
}

cv::Scalar plannerColor(const std::string& planner) {
  const std::uint32_t rgb = planner::plannerEntry(planner).colour;
  return {static_cast<double>(rgb & 0xFF), static_cast<double>((rgb >> 8) & 0xFF),
          static_cast<double>((rgb >> 16) & 0xFF)};
}

/// The x axis of a line plot: its values, its label, and which runs it shows where.
struct PlotAxis {
  std::vector<double> xs;  ///< in increasing order
  std::string label;       ///< "mission time [min]"
  bool log = false;        ///< log10 scale
  /// The x of a run of this plot; nullopt for runs of other plots.
  std::function<std::optional<double>(const planner::RunRecord&)> x;
};

/// Metric vs `axis`, one line per planner (in registry order), error bars ±1 standard deviation.
std::vector<unsigned char> linePlot(const planner::ExperimentConfig& c,
                                    const std::vector<planner::RunRecord>& records,
                                    const PlotAxis& axis, const std::string& title,
                                    double (*metric)(const planner::RunRecord&)) {
  std::vector<PlotSeries> series;
  for (const planner::PlannerEntry& e : planner::plannerRegistry()) {
    if (std::find(c.planners.begin(), c.planners.end(), e.name) == c.planners.end()) continue;
    PlotSeries line{e.name, {}, {}, {}, plannerColor(e.name), false, true};
    for (const double xv : axis.xs) {
      std::vector<double> v;
      for (const auto& rec : records) {
        const std::optional<double> at = rec.spec.planner == e.name ? axis.x(rec) : std::nullopt;
        if (at && std::abs(*at - xv) < 1e-9) v.push_back(metric(rec));
      }
      if (v.empty()) continue;
      line.x.push_back(xv);
      line.y.push_back(planner::mean(v));
      line.spread.push_back(std::sqrt(planner::sampleVariance(v)));
    }
    if (!line.x.empty()) series.push_back(std::move(line));
  }
  PlotAxes axes;
  axes.title = title;
  axes.x_label = axis.label;
  axes.log_x = axis.log;
  axes.x_ticks = axis.xs;
  return linePlotPng(axes, series);
}

/// table.md, runs.csv and the plots into `tmp`.
void writeReport(const fs::path& tmp, const planner::ExperimentConfig& c,
                 const std::vector<planner::RunRecord>& records) {
  geometry::writeTextFile(tmp / "runs.csv", planner::recordsToCsv(records));
  geometry::writeTextFile(tmp / "table.md", planner::experimentMarkdown(c, records));
  struct Plot {
    const char* file;
    const char* label;
    double (*metric)(const planner::RunRecord&);
  };
  const std::vector<Plot> plots{
      {"coverage", "grid coverage rate (Eq. 8)",
       [](const planner::RunRecord& r) { return r.coverage; }},
      {"high_prob_coverage", "high-probability coverage (p > 0.6)",
       [](const planner::RunRecord& r) { return r.high_prob_coverage; }},
      {"discovery_probability", "max target discovery probability (Eq. 9)",
       [](const planner::RunRecord& r) { return r.discovery_probability; }},
      {"wall_time", "wall time per mission [s]",
       [](const planner::RunRecord& r) { return r.wall_s; }},
      {"turns", "turns before simplification",
       [](const planner::RunRecord& r) { return static_cast<double>(r.turns_before); }}};
  auto write = [&](const std::string& name, const std::vector<unsigned char>& png) {
    geometry::writeTextFile(tmp / name, std::string(png.begin(), png.end()));
  };
  if (c.kind == planner::ExperimentKind::Scaling) {
    // Against fleet size (log scale), one plot per (time, bases).
    std::vector<double> sizes(c.fleet_sizes.begin(), c.fleet_sizes.end());
    std::sort(sizes.begin(), sizes.end());
    for (const double t : c.times_min) {
      for (const int b : c.bases) {
        PlotAxis axis{sizes, "UAVs (log scale)", true,
                      [t, b](const planner::RunRecord& r) -> std::optional<double> {
                        if (r.spec.bases != b || std::abs(r.spec.time_min - t) >= 1e-9)
                          return std::nullopt;
                        return r.spec.uav_count;
                      }};
        const std::string what = geometry::formatNumber(t) + " min, " + std::to_string(b) +
                                 (b == 1 ? " base" : " bases");
        const std::string suffix = "-" + geometry::formatNumber(t) + "min-" + std::to_string(b) +
                                   (b == 1 ? "base" : "bases") + ".png";
        for (const Plot& p : plots) {
          if (std::string(p.file) == "turns") continue;  // a fleet total: it grows with the fleet
          write(p.file + suffix,
                linePlot(c, records, axis, std::string(p.label) + " (" + what + ", mean +- sd)",
                         p.metric));
        }
      }
    }
    return;
  }
  for (const int n : c.fleet_sizes) {
    const PlotAxis axis{c.times_min, "mission time [min]", false,
                        [n](const planner::RunRecord& r) -> std::optional<double> {
                          if (r.spec.uav_count != n) return std::nullopt;
                          return r.spec.time_min;
                        }};
    for (const Plot& p : plots) {
      write(std::string(p.file) + "-" + std::to_string(n) + "uav.png",
            linePlot(c, records, axis,
                     std::string(p.label) + " (" + std::to_string(n) + " UAVs, mean +- sd)",
                     p.metric));
    }
  }
}

/// Which map bundle the runs were made on, for map.txt: what `merge` compares. The manifest
/// holds the SHA-256 of every input and every parameter, so its hash names the bundle; the
/// terrain model's presence is part of it too. No path: shards of a cluster see other paths.
std::string mapIdentity(const std::string& bundle) {
  const fs::path dir(bundle);
  std::error_code ec;
  return "manifest.json sha256: " + mapbuild::sha256File(dir / "manifest.json") +
         "\nterrain.bt: " + (fs::exists(dir / "terrain.bt", ec) ? "yes" : "no") + "\n";
}

/// "i/n" with 0 <= i < n, digits only; nullopt otherwise.
std::optional<std::pair<int, int>> parseShard(const std::string& s) {
  const auto slash = s.find('/');
  if (slash == std::string::npos) return std::nullopt;
  const auto i = parseCount(s.substr(0, slash));
  const auto n = parseCount(s.substr(slash + 1));
  if (!i || !n || *n < 1 || *i >= *n) return std::nullopt;
  return std::pair<int, int>{*i, *n};
}

int experiment(const Dispatch& d, const ExperimentOptions& o) {
  const auto kind = *planner::parseExperimentKind(o.kind);
  planner::ExperimentConfig cfg = planner::loadExperimentConfig(o.config, kind);
  std::string overrides;  // the options given, for messages: "--runs/--times"
  auto given = [&](const char* name) {
    overrides += (overrides.empty() ? "" : "/") + std::string(name);
  };
  if (o.runs) {
    cfg.runs = *o.runs;
    given("--runs");
  }
  if (!o.times.empty()) {
    cfg.times_min = o.times;
    given("--times");
  }
  if (!o.fleet_sizes.empty()) {
    cfg.fleet_sizes = o.fleet_sizes;
    cfg.positions.clear();  // they were the file's entries
    given("--fleet-sizes");
  }
  if (!o.bases.empty()) {
    cfg.bases = o.bases;
    given("--bases");
  }
  if (!overrides.empty()) planner::validateExperimentConfig(cfg, overrides);
  const auto output_lock = claimOutputFolder(o.out, "runs.csv", "deroa experiment folder",
                                             {o.map, o.config, cfg.mission_path});
  const mapbuild::MapBundle bundle = mapbuild::readBundle(o.map);
  planner::PlanningMap map = planningMap(bundle);
  planner::applyLastKnown(map, cfg.mission, cfg.mission_path.string());
  // Terrain occlusion as in deroa plan: every run shares the base mission's altitude.
  attachTerrain(map, bundle, o.map, cfg.mission);
  std::vector<planner::RunSpec> runs = planner::experimentRuns(cfg);
  const std::size_t total_runs = runs.size();
  std::optional<std::pair<int, int>> shard;
  if (!o.shard.empty()) {
    shard = *parseShard(o.shard);  // checked by the option's validator
    runs = planner::shardRuns(runs, shard->first, shard->second);
  }
  const int jobs =
      o.jobs > 0 ? o.jobs : static_cast<int>(std::max(1U, std::thread::hardware_concurrency()));
  // A bad scenario fails before hours of runs, with the memory of as many missions at once as
  // will run.
  const int at_once = static_cast<int>(
      std::min<std::size_t>(static_cast<std::size_t>(jobs), std::max<std::size_t>(1, runs.size())));
  planner::checkExperimentMissions(cfg, map, at_once);
  const auto records = planner::runExperiment(map, cfg, runs, jobs, [&](int k, int n) {
    progress(d, "experiment " + o.kind, k, n,
             std::to_string(k) + "/" + std::to_string(n) + " runs");
  });

  const fs::path out(o.out);
  geometry::writeFolderAtomically(out, [&](const fs::path& tmp) {
    geometry::writeTextFile(tmp / "experiment.yaml", planner::resolvedExperimentYaml(cfg));
    geometry::writeTextFile(tmp / "experiment.orig.yaml", readText(o.config));
    geometry::writeTextFile(tmp / "mission.yaml", readText(cfg.mission_path));
    geometry::writeTextFile(tmp / "map.txt", mapIdentity(o.map));
    if (shard) {
      geometry::writeTextFile(tmp / "runs.csv", planner::recordsToCsv(records));
      geometry::writeTextFile(tmp / "shard.txt", std::to_string(shard->first) + "/" +
                                                     std::to_string(shard->second) + " of " +
                                                     std::to_string(total_runs) + " runs\n");
      return;
    }
    writeReport(tmp, cfg, records);
    if (kind == planner::ExperimentKind::Feasibility) {
      for (const int n : cfg.fleet_sizes) {  // Figures 3–5: DEROA, run 0
        planner::RunSpec s;
        s.planner = planner::kReferencePlanner;
        s.uav_count = n;
        s.time_min = cfg.times_min.front();
        s.seed = cfg.base_seed;
        const auto result = planner::planMission(map, planner::runMission(cfg, s));
        const auto png = renderPathsPng(
            map, result, std::to_string(n) + " UAVs, DEROA, seed " + std::to_string(s.seed));
        geometry::writeTextFile(tmp / ("paths-" + std::to_string(n) + "uav.png"),
                                std::string(png.begin(), png.end()));
      }
    }
  });
  const std::size_t threads = std::min<std::size_t>(static_cast<std::size_t>(jobs), records.size());
  std::cout << "experiment " << o.kind << ": " << records.size() << " runs on " << threads
            << (threads == 1 ? " thread" : " threads") << ", terrain occlusion "
            << (map.line_of_sight ? "modelled (terrain.bt)" : "not modelled");
  if (shard) {
    std::cout << " (shard " << shard->first << "/" << shard->second << " of " << total_runs
              << "); wrote " << (out / "runs.csv").string() << "\n";
  } else {
    std::cout << "; wrote " << (out / "table.md").string() << ", runs.csv, plots\n";
  }
  return kOk;
}

int merge(const Dispatch&, const MergeOptions& o) {
  const auto output_lock = claimOutputFolder(o.out, "runs.csv", "deroa experiment folder",
                                             std::vector<fs::path>(o.dirs.begin(), o.dirs.end()));
  std::vector<std::vector<planner::RunRecord>> parts;
  for (const auto& dir : o.dirs) {
    const fs::path csv = fs::path(dir) / "runs.csv";
    parts.push_back(planner::recordsFromCsv(readText(csv), csv.string()));
  }
  const fs::path first(o.dirs.front());
  const std::string yaml = readText(first / "experiment.yaml");
  const planner::ExperimentConfig cfg =
      planner::loadExperimentConfig(first / "experiment.yaml", std::nullopt);
  const std::string mission = readText(first / "mission.yaml");
  const std::string map = readText(first / "map.txt");
  for (const auto& dir : o.dirs) {
    if (readText(fs::path(dir) / "map.txt") != map) {
      throw InputError(
          dir, "was run on another map bundle than " + first.string() + " (map.txt differs)");
    }
    if (readText(fs::path(dir) / "experiment.yaml") != yaml) {
      throw InputError(dir,
                       "was made with a different experiment configuration than " + first.string());
    }
    if (readText(fs::path(dir) / "mission.yaml") != mission) {
      throw InputError(dir, "was made with a different mission.yaml than " + first.string());
    }
  }
  const auto records = planner::mergeRecords(std::move(parts), o.dirs.front());
  const std::size_t expected = planner::experimentRuns(cfg).size();
  const fs::path out(o.out);
  geometry::writeFolderAtomically(out, [&](const fs::path& tmp) {
    geometry::writeTextFile(tmp / "experiment.yaml", yaml);
    geometry::writeTextFile(tmp / "mission.yaml", mission);
    geometry::writeTextFile(tmp / "map.txt", map);
    writeReport(tmp, cfg, records);
  });
  std::cout << "merged " << records.size() << " of " << expected << " runs from " << o.dirs.size()
            << " shards into " << (out / "table.md").string() << "\n";
  if (records.size() != expected) {
    std::cerr << "deroa: warning: " << expected - records.size() << " runs are missing\n";
  }
  return kOk;
}

}  // namespace

void addExperimentCommand(CLI::App& app, Dispatch& d) {
  CLI::App* cmd = app.add_subcommand(
      "experiment",
      "Seeded runs of every planner: the paper's section 4 (feasibility, robustness, "
      "quality, runtime) and a scaling sweep (fleet size x time x bases)");
  cmd->require_subcommand(1);
  for (const char* k : {"feasibility", "robustness", "quality", "runtime", "scaling"}) {
    auto o = std::make_shared<ExperimentOptions>();
    o->kind = k;
    const bool scaling = std::string(k) == "scaling";
    CLI::App* sub = cmd->add_subcommand(
        k, scaling ? std::string("Run the scaling experiment on one map bundle (run it again with "
                                 "--map for another map)")
                   : std::string("Run the ") + k + " experiment");
    sub->add_option("--map", o->map, "Map bundle folder")->required();
    sub->add_option("--config", o->config, "experiment.yaml (base mission, planners, times, runs)")
        ->required();
    sub->add_option("-o,--out", o->out,
                    "Output folder: table.md, runs.csv, *.png, the configuration used")
        ->required()
        ->check(nonEmptyPath());
    sub->add_option("-j,--jobs", o->jobs,
                    "Parallel runs (0 = all cores); results do not depend on it")
        ->transform(decimalIn(0, static_cast<std::uint64_t>(std::numeric_limits<int>::max())));
    sub->add_option("--shard", o->shard,
                    "Run only slice i of n (0-based, runs with index % n == i); join with 'merge'")
        ->check(CLI::Validator(
            [](std::string& v) {
              return parseShard(v) ? std::string()
                                   : "expected i/n with 0 <= i < n, e.g. 0/4, found '" + v + "'";
            },
            "i/n"));
    sub->add_option("--runs", o->runs, "Override the runs per cell")
        ->transform(decimalIn(1, 1000000));
    sub->add_option("--times", o->times, "Override the mission times [min], e.g. --times 30,40")
        ->delimiter(',');
    sub->add_option("--fleet-sizes", o->fleet_sizes,
                    "Override the fleet sizes, e.g. --fleet-sizes 2,10")
        ->delimiter(',')
        ->transform(decimalIn(1, 1000000));
    if (scaling) {
      sub->add_option(
             "--bases", o->bases,
             "Override the bases (1 = the mission's, k = k spread over the map), e.g. --bases 1,4")
          ->delimiter(',')
          ->transform(decimalIn(1, 10000));
    }
    sub->callback([&d, o] { d.run = [&d, o] { return experiment(d, *o); }; });
  }
  auto m = std::make_shared<MergeOptions>();
  CLI::App* sub =
      cmd->add_subcommand("merge", "Join shard folders and re-make the tables and plots");
  sub->add_option("dirs", m->dirs, "Shard output folders")
      ->required()
      ->check(CLI::ExistingDirectory);
  sub->add_option("-o,--out", m->out, "Output folder")->required()->check(nonEmptyPath());
  sub->callback([&d, m] { d.run = [&d, m] { return merge(d, *m); }; });
}

}  // namespace deroa::cli
