// SPDX-License-Identifier: MIT
// deroa fly MISSION_DIR --out DIR [--until TIME] [--seed N] [deviations]
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <limits>
#include <memory>
#include <sstream>

#include "deroa/feedback/mission_history.hpp"
#include "deroa/geometry/atomic_file.hpp"
#include "deroa/geometry/crs_transform.hpp"
#include "deroa/geometry/error.hpp"
#include "deroa/planner/faults.hpp"
#include "deroa/planner/rng.hpp"
#include "deroa/planner/search_simulation.hpp"
#include "deroa/planner/sensor_frame.hpp"

#include "cli.hpp"
#include "mission_loop.hpp"
#include "output_folder.hpp"

namespace deroa::cli {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr double kPi = 3.14159265358979323846;

struct FlyOptions {
  std::string mission_dir;
  std::string out;
  std::string until;  // ISO 8601 or minutes; default the mission end
  std::string map;
  std::optional<std::uint64_t> seed;
  double noise_m = 5.0;
  std::vector<double> wind_mps{0.0, 0.0};
  std::vector<std::string> fail;  // UAV@MIN
  double failure_rate_per_hour = 0.0;
};

/// A standard normal draw (Box–Muller on the portable uniform01).
double normal(planner::Rng& rng) {
  const double u1 = 1.0 - planner::uniform01(rng);  // (0, 1]
  const double u2 = planner::uniform01(rng);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * kPi * u2);
}

/// --fail UAV@MIN, e.g. 2@12.5.
std::pair<int, double> parseFailure(const std::string& text, int uav_count) {
  const auto at = text.find('@');
  const auto uav = parseCount(text.substr(0, at));
  double minute = NAN;
  std::size_t used = 0;
  if (at != std::string::npos) {
    try {
      minute = std::stod(text.substr(at + 1), &used);
    } catch (const std::exception&) {
      used = 0;
    }
  }
  if (!uav || *uav < 1 || *uav > uav_count || at == std::string::npos ||
      used != text.size() - at - 1 || !(minute >= 0.0)) {
    throw InputError("--fail", "expected UAV@MINUTE with a UAV of 1 to " +
                                   std::to_string(uav_count) + " and minutes >= 0, found '" + text +
                                   "'");
  }
  return {*uav, minute * 60.0};
}

int fly(const FlyOptions& o) {
  const auto output_lock =
      claimOutputFolder(o.out, "flown.geojson", "deroa flight folder", {o.mission_dir});
  const LoadedMission m = loadMission(o.mission_dir, o.map);
  const geometry::GridSpec& spec = m.map.prior.spec();
  const int uav_count = m.config.uav_count;
  const double duration_s = planner::missionDurationS(m.config, spec);
  const double until_s =
      o.until.empty() ? duration_s : std::min(duration_s, missionTime(o.until, m.clock, "--until"));
  const std::uint64_t seed = o.seed.value_or(m.config.seed);
  const auto history = feedback::loadHistory(o.mission_dir, spec, uav_count, m.clock);
  const double from_s = history ? history->state.now_s : 0.0;

  // The ground truth: the same targets for every flight of a loop with this seed (drawn from
  // the bundle's prior), its own sensor draws for each flight.
  planner::MissionConfig truth_config = m.config;
  truth_config.seed = seed;
  // Moving targets move from t = 0 by the mission's motion, the same way for every flight.
  planner::SimulatedSearch truth(
      m.map, truth_config,
      planner::mixSeed(planner::mixSeed(seed, planner::kSensorStream),
                       static_cast<std::uint64_t>(std::llround(from_s * 1000.0))),
      planner::targetMotion(m.config, m.map, m.yaml_source));
  const SensorContext sensor(m);

  std::vector<double> fail_at(static_cast<std::size_t>(uav_count),
                              std::numeric_limits<double>::infinity());
  for (const auto& f : o.fail) {
    const auto [uav, t] = parseFailure(f, uav_count);
    fail_at[static_cast<std::size_t>(uav - 1)] = std::min(fail_at[uav - 1], t);
  }
  // The mission's faults (mission.yaml faults:, random ones drawn with this seed) are part of
  // the ground truth: every flight of a loop has them, whatever the re-plans assumed.
  planner::Rng fault_rng(planner::mixSeed(seed, planner::kFaultStream));
  const std::vector<double> mission_faults =
      planner::failureTimes(truth_config, duration_s, fault_rng);
  std::vector<feedback::FlownTrack> tracks;
  std::vector<feedback::Report> reports;
  json uav_notes = json::array();
  for (const planner::UavResult& u : m.plan.uavs) {
    if (u.track.empty()) continue;
    const std::size_t k = static_cast<std::size_t>(u.id - 1);
    // The logged positions draw their own noise in each flight; a random failure time is drawn
    // from the mission start, the same in every flight of a loop.
    planner::Rng rng(planner::mixSeed(
        planner::mixSeed(seed, planner::kFlightStreamBase + static_cast<std::uint64_t>(k)),
        static_cast<std::uint64_t>(std::llround(from_s * 1000.0))));
    planner::Rng fail_rng(
        planner::mixSeed(seed, planner::kFlightFailureStreamBase + static_cast<std::uint64_t>(k)));
    if (o.failure_rate_per_hour > 0.0) {
      fail_at[k] = std::min(fail_at[k], -std::log(1.0 - planner::uniform01(fail_rng)) * 3600.0 /
                                            o.failure_rate_per_hour);
    }
    fail_at[k] = std::min(fail_at[k], mission_faults[k]);
    feedback::FlownTrack track;
    track.uav = u.id;
    const double t0 = u.track.front().time_s;
    bool lost = false;
    int off_map = 0;
    for (const planner::TrackPoint& p : u.track) {
      if (p.time_s > until_s + 1e-9) break;
      if (p.time_s > fail_at[k]) {
        lost = true;
        break;
      }
      const Eigen::Vector2d drift{o.wind_mps[0] * (p.time_s - t0), o.wind_mps[1] * (p.time_s - t0)};
      const Eigen::Vector2d noise{o.noise_m * normal(rng), o.noise_m * normal(rng)};
      const Eigen::Vector2d xy = p.xy + drift + noise;
      if (!geometry::cellAt(spec, xy)) {
        ++off_map;  // drifted off the map: no log there
        continue;
      }
      track.points.push_back({p.time_s, xy, {0.0, 0.0}});
    }
    // The sensor looks at the frames deroa update will find in this log (the same walk), from
    // after the UAV's last look in the map.
    const planner::UavStart* state =
        history && k < history->state.uavs.size() ? &history->state.uavs[k] : nullptr;
    const std::optional<double> looked_until =
        state ? history->state.looked_until_s[k] : std::optional<double>();
    const std::vector<feedback::FlownFrame> frames = feedback::flownFrames(
        track, spec, state ? state->pose.heading : u.track.front().heading,
        looked_until ? std::optional<geometry::Cell>(state->pose.cell) : std::nullopt);
    for (const feedback::FlownFrame& f : frames) {
      if (looked_until && f.pose.time_s <= *looked_until + 1e-3) continue;
      planner::forEachObservedCell(sensor.world(), sensor.tables(u.id), sensor.visibility(), f.pose,
                                   [&](geometry::Cell c, int i) {
                                     if (!truth.report(c, i, u.id, f.pose.time_s)) return;
                                     feedback::Report r;
                                     r.kind = feedback::ReportKind::Detection;
                                     r.time_s = f.pose.time_s;
                                     r.uav = u.id;
                                     r.point = geometry::cellCenter(spec, c);
                                     reports.push_back(r);
                                   });
    }
    if (!lost && fail_at[k] <= until_s && (u.track.back().time_s >= fail_at[k])) lost = true;
    if (lost) {
      feedback::Report r;
      r.kind = feedback::ReportKind::Lost;
      r.time_s = fail_at[k];
      r.uav = u.id;
      if (!track.points.empty()) r.point = track.points.back().xy;
      reports.push_back(r);
    }
    uav_notes.push_back({{"id", u.id},
                         {"vertices", track.points.size()},
                         {"lost_at_s", lost ? json(fail_at[k]) : json()},
                         {"off_map_vertices", off_map}});
    if (!track.points.empty()) tracks.push_back(std::move(track));
  }
  if (tracks.empty()) {
    throw InputError(o.mission_dir, "no UAV flies between minute " + std::to_string(from_s / 60.0) +
                                        " and --until");
  }
  // WGS 84 positions for the logs, with one PROJ transformation.
  std::vector<Eigen::Vector2d> xy;
  for (const auto& t : tracks) {
    for (const auto& p : t.points) xy.push_back(p.xy);
  }
  for (const auto& r : reports) {
    if (r.point) xy.push_back(*r.point);
  }
  const auto ll = geometry::toLonLat(xy, spec.crs_wkt, m.bundle_path);
  std::size_t next = 0;
  for (auto& t : tracks) {
    for (auto& p : t.points) p.lon_lat = ll[next++];
  }
  for (auto& r : reports) {
    if (r.point) r.point_lon_lat = ll[next++];
  }

  const planner::SearchOutcome found = truth.outcome();
  json targets = json::array();
  for (const auto& t : found.targets) {
    targets.push_back(
        {{"row", t.cell.row},
         {"col", t.cell.col},
         {"x", t.xy.x()},
         {"y", t.xy.y()},
         {"found", t.found},
         {"first_detection_s", t.first_detection_s ? json(*t.first_detection_s) : json()},
         {"found_by", t.found_by ? json(*t.found_by) : json()}});
  }
  json truth_json = {{"format", "deroa-flight/1"},
                     {"mission", o.mission_dir},
                     {"seed", seed},
                     {"from_s", from_s},
                     {"until_s", until_s},
                     {"position_noise_m", o.noise_m},
                     {"wind_mps", o.wind_mps},
                     {"targets", targets},
                     {"true_detections", found.true_detections},
                     {"false_alarms", found.false_alarms},
                     {"uavs", uav_notes}};
  const fs::path out(o.out);
  geometry::writeFolderAtomically(out, [&](const fs::path& tmp) {
    geometry::writeTextFile(tmp / "flown.geojson", feedback::flownTracksGeoJson(tracks, m.clock));
    geometry::writeTextFile(tmp / "reports.geojson",
                            feedback::reportsGeoJson(reports, spec.crs_wkt, m.clock));
    geometry::writeTextFile(tmp / "truth.json", truth_json.dump(2) + "\n");
  });
  int found_now = 0;
  for (const auto& t : found.targets) found_now += t.found ? 1 : 0;
  std::cout << std::fixed << std::setprecision(1) << "flew minute " << from_s / 60.0 << " to "
            << until_s / 60.0 << " (seed " << seed << "): " << tracks.size() << " UAVs, "
            << reports.size() << " reports (" << found.true_detections << " true detections, "
            << found.false_alarms
            << " false alarms); simulated targets found in this flight: " << found_now << " of "
            << found.targets.size() << "\n"
            << "wrote " << (out / "flown.geojson").string()
            << ", reports.geojson, truth.json (the ground truth: not for deroa update)\n";
  return kOk;
}

}  // namespace

void addFlyCommand(CLI::App& app, Dispatch& d) {
  auto o = std::make_shared<FlyOptions>();
  CLI::App* cmd = app.add_subcommand(
      "fly",
      "Fly a mission folder against a simulated ground truth and write the flown tracks "
      "and reports that deroa update reads");
  cmd->add_option("mission", o->mission_dir, "Mission folder (deroa plan or deroa update)")
      ->required();
  cmd->add_option("-o,--out", o->out, "Output folder: flown.geojson, reports.geojson, truth.json")
      ->required()
      ->check(nonEmptyPath());
  cmd->add_option("--until", o->until,
                  "Fly up to this time: minutes since the mission start, or ISO 8601 (needs "
                  "mission.start_time); default the mission end");
  cmd->add_option("--seed", o->seed,
                  "Seed of the ground truth (targets, sensor draws, deviations); default the "
                  "mission's")
      ->transform(decimalIn(0, std::numeric_limits<std::uint64_t>::max()));
  cmd->add_option("--position-noise-m", o->noise_m,
                  "Standard deviation of the logged position, per axis [m] (default 5)")
      ->check(finiteIn(0.0, 1e5));
  cmd->add_option("--wind-mps", o->wind_mps,
                  "Steady drift of the track east,north [m/s] (not corrected by the autopilot)")
      ->expected(2)
      ->delimiter(',')
      ->check(finiteIn(-100.0, 100.0));
  cmd->add_option("--fail", o->fail, "UAV@MINUTE: the UAV is lost then (repeatable)");
  cmd->add_option("--failure-rate-per-hour", o->failure_rate_per_hour,
                  "Random failures: exponential, per UAV and hour of flight")
      ->check(finiteIn(0.0, 1000.0));
  cmd->callback([&d, o] { d.run = [o] { return fly(*o); }; });
}

}  // namespace deroa::cli
