// SPDX-License-Identifier: MIT
// The sample mission for the export tests: the Andorra sample map built and planned once with
// the built `deroa` binary, cached under ::testing::TempDir() per binary build
// (gtest_discover_tests runs every test in its own process), and an independent WGS 84
// conversion through OSR's C API.
#pragma once

#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <ogr_srs_api.h>

#include "test_cli.hpp"
#include "test_gdal.hpp"
#include "test_support.hpp"

namespace deroa::test {

namespace fs = std::filesystem;

/// The sample mission folder written by `deroa plan` (mission.json, map.json, ...). Built once
/// per binary: a fresh build of `deroa` gets a fresh mission. Fails the test when planning fails.
inline fs::path sampleMissionDir() {
  const auto stamp = fs::last_write_time(DEROA_BINARY).time_since_epoch().count();
  const fs::path cache =
      fs::path(::testing::TempDir()) / ("deroa-export-sample-" + std::to_string(stamp));
  if (fs::exists(cache / "mission" / "mission.json")) return cache / "mission";
  // Build beside the cache and rename into place: concurrent tests may race, one rename wins.
  const fs::path work = cache.string() + ".work-" + std::to_string(::getpid());
  std::error_code ec;
  fs::remove_all(work, ec);
  fs::create_directories(work);
  const std::string samples = (fs::path(DEROA_SAMPLES) / "andorra").string();
  RunResult map = runCommand({DEROA_BINARY, "--quiet", "map", "build", samples + "/region.yaml",
                              "--out", (work / "andorra.map").string()},
                             work);
  if (map.exit_code != 0) {
    ADD_FAILURE() << "map build failed: " << describe(map);
    return {};
  }
  RunResult plan =
      runCommand({DEROA_BINARY, "--quiet", "plan", "--map", (work / "andorra.map").string(),
                  "--mission", samples + "/mission.yaml", "--out", (work / "mission").string()},
                 work);
  if (plan.exit_code != 0) {
    ADD_FAILURE() << "plan failed: " << describe(plan);
    return {};
  }
  fs::rename(work, cache, ec);  // fails harmlessly when another process won
  fs::remove_all(work, ec);
  return cache / "mission";
}

/// A mission planned by `deroa plan` on the sample map from the mission.yaml text `yaml`, cached
/// under `name` like sampleMissionDir (one plan per binary build).
inline fs::path plannedMissionDir(const std::string& name, const std::string& yaml) {
  const fs::path sample = sampleMissionDir();
  if (sample.empty()) return {};
  const fs::path cache = sample.parent_path().string() + "-" + name;
  if (fs::exists(cache / "mission" / "mission.json")) return cache / "mission";
  const fs::path work = cache.string() + ".work-" + std::to_string(::getpid());
  std::error_code ec;
  fs::remove_all(work, ec);
  fs::create_directories(work);
  writeFile(work / "mission.yaml", yaml);
  RunResult plan = runCommand(
      {DEROA_BINARY, "--quiet", "plan", "--map", (sample.parent_path() / "andorra.map").string(),
       "--mission", (work / "mission.yaml").string(), "--out", (work / "mission").string()},
      work);
  if (plan.exit_code != 0) {
    ADD_FAILURE() << name << ": plan failed: " << describe(plan);
    return {};
  }
  fs::rename(work, cache, ec);  // fails harmlessly when another process won
  fs::remove_all(work, ec);
  return cache / "mission";
}

/// A mixed fleet that comes home (fleet.groups, fleet.return_to_base) on the sample map: two
/// fixed wings from the fleet's base and three multirotors from their own, each flying
/// several sorties in the hour.
inline fs::path mixedFleetMissionDir() {
  return plannedMissionDir("mixed", R"(seed: 5
fleet:
  base_xy: [380500, 4707000]
  return_to_base: true
  reserve_min: 3
  turnaround_min: 5
  groups:
    - {name: fixed-wing, count: 2, vehicle: fixed-wing, speed_kmh: 80, altitude_m: 400,
       endurance_h: 0.5, sensor: {radius_m: 300}}
    - {name: multirotor, count: 3, vehicle: multirotor, speed_kmh: 40, altitude_m: 150,
       endurance_h: 0.3, max_turn_deg: 90, sensor: {radius_m: 100}, base_xy: [383000, 4709000]}
sensor: {p_d: 0.9, p_fa: 0.05}
mission: {duration_min: 60, separation_m: 150, comm_range_m: 5000}
)");
}

/// `deroa export MISSION --format FORMAT --out OUT EXTRA…` run in `scratch`.
inline RunResult runExport(const TempDir& scratch, const fs::path& mission,
                           const std::string& format, const fs::path& out,
                           const std::vector<std::string>& extra = {}) {
  std::vector<std::string> args{"export", mission.string(), "--format",
                                format,   "--out",          out.string()};
  args.insert(args.end(), extra.begin(), extra.end());
  return deroa(scratch, args);
}

inline nlohmann::json readJsonFile(const fs::path& path) {
  return nlohmann::json::parse(readFile(path));
}

/// Copies a mission folder (files only) to `to`.
inline void copyMission(const fs::path& from, const fs::path& to) {
  fs::create_directories(to);
  for (const auto& e : fs::directory_iterator(from)) {
    if (e.is_regular_file()) fs::copy_file(e.path(), to / e.path().filename());
  }
}

/// Map-CRS points → WGS 84 (lon, lat) with OSR/OCT directly, independently of deroa's wrapper.
inline std::vector<std::array<double, 2>> lonLatByOsr(
    const std::string& wkt, const std::vector<std::array<double, 2>>& xy) {
  registerGdal();
  OGRSpatialReferenceH src = OSRNewSpatialReference(wkt.c_str());
  OGRSpatialReferenceH dst = OSRNewSpatialReference(nullptr);
  OSRImportFromEPSG(dst, 4326);
  OSRSetAxisMappingStrategy(src, OAMS_TRADITIONAL_GIS_ORDER);
  OSRSetAxisMappingStrategy(dst, OAMS_TRADITIONAL_GIS_ORDER);
  OGRCoordinateTransformationH ct = OCTNewCoordinateTransformation(src, dst);
  std::vector<double> x, y;
  for (const auto& p : xy) {
    x.push_back(p[0]);
    y.push_back(p[1]);
  }
  std::vector<int> ok(xy.size(), 0);
  const bool done = ct != nullptr && OCTTransformEx(ct, static_cast<int>(xy.size()), x.data(),
                                                    y.data(), nullptr, ok.data()) != 0;
  if (ct) OCTDestroyCoordinateTransformation(ct);
  OSRDestroySpatialReference(src);
  OSRDestroySpatialReference(dst);
  if (!done) throw std::runtime_error("test: OSR transformation failed");
  std::vector<std::array<double, 2>> out;
  for (std::size_t i = 0; i < xy.size(); ++i) out.push_back({x[i], y[i]});
  return out;
}

/// Waypoints of every UAV of a mission.json: uav id → [(x, y)].
inline std::vector<std::pair<int, std::vector<std::array<double, 2>>>> missionWaypoints(
    const nlohmann::json& mission) {
  std::vector<std::pair<int, std::vector<std::array<double, 2>>>> out;
  for (const auto& u : mission["uavs"]) {
    std::vector<std::array<double, 2>> w;
    for (const auto& p : u["waypoints"]) w.push_back({p["x"].get<double>(), p["y"].get<double>()});
    out.emplace_back(u["id"].get<int>(), std::move(w));
  }
  return out;
}

}  // namespace deroa::test
