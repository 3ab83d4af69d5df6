// SPDX-License-Identifier: MIT
// `deroa plan` end to end on the bundled samples, and its bad-input cases.
#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <fcntl.h>
#include <gdal.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sys/file.h>
#include <unistd.h>

#include "test_cli.hpp"

namespace deroa::test {
namespace {

namespace fs = std::filesystem;
const fs::path kSamples = DEROA_SAMPLES;

// One Andorra bundle for the whole suite (building it takes a fraction of a second, but every
// case needs one).
class PlanCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scratch_ = new TempDir();
    bundle_ = scratch_->path() / "andorra.map";
    const RunResult r = deroa(
        *scratch_,
        {"map", "build", (kSamples / "andorra/region.yaml").string(), "--out", bundle_.string()});
    ASSERT_EQ(r.exit_code, 0) << describe(r);
  }
  static void TearDownTestSuite() { delete scratch_; }

  // A mission.yaml in `dir` holding `text`.
  fs::path missionWith(const TempDir& dir, const std::string& text) {
    const fs::path p = dir.path() / "mission.yaml";
    writeFile(p, text);
    return p;
  }

  static TempDir* scratch_;
  static fs::path bundle_;
};
TempDir* PlanCli::scratch_ = nullptr;
fs::path PlanCli::bundle_;

const char* kSmallMission = R"(seed: 3
fleet: {count: 2, base_xy: [380500, 4707000], speed_kmh: 54, altitude_m: 120, endurance_h: 0.5}
sensor: {half_angle_deg: 40}
mission: {duration_min: 10, separation_m: 150, comm_range_m: 5000}
)";

TEST_F(PlanCli, SampleMissionWritesAllOutputsAndASummary) {
  TempDir dir;
  const fs::path out = dir.path() / "mission";
  const RunResult r =
      deroa(dir, {"plan", "--map", bundle_.string(), "--mission",
                  (kSamples / "andorra/mission.yaml").string(), "--out", out.string()});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  for (const char* f : {"mission.json", "metrics.json", "paths.png", "posterior.tif"}) {
    EXPECT_TRUE(fs::exists(out / f)) << f;
  }
  EXPECT_NE(r.out.find("coverage"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("bound"), std::string::npos) << r.out;

  const auto mission = nlohmann::json::parse(readFile(out / "mission.json"));
  ASSERT_TRUE(mission.contains("uavs"));
  ASSERT_EQ(mission["uavs"].size(), 3u);
  // The sample schedules UAV 3 to fail at minute 20.
  EXPECT_EQ(mission["uavs"][2]["status"], "Faulty");
  for (const auto& uav : mission["uavs"]) {
    const auto& track = uav["track"];
    ASSERT_GT(track.size(), 1u);
    double last_t = -1;
    for (const auto& p : track) {
      EXPECT_GT(p["t_s"].get<double>(), last_t);
      last_t = p["t_s"].get<double>();
      EXPECT_LE(last_t, 30 * 60 + 1e-6);
    }
    if (uav["status"] == "Faulty") {
      EXPECT_LE(last_t, 20 * 60 + 1e-6);
    }
  }

  // posterior.tif: georeferenced like the map, probabilities in [0,1].
  GDALAllRegister();
  GDALDatasetH ds = GDALOpen((out / "posterior.tif").c_str(), GA_ReadOnly);
  ASSERT_NE(ds, nullptr);
  EXPECT_EQ(GDALGetRasterXSize(ds), 180);
  EXPECT_EQ(GDALGetRasterYSize(ds), 180);
  EXPECT_STREQ(GDALGetDescription(GDALGetRasterBand(ds, 1)), "posterior");
  double lo_hi[2];
  GDALComputeRasterMinMax(GDALGetRasterBand(ds, 1), FALSE, lo_hi);
  EXPECT_GE(lo_hi[0], 0.0);
  EXPECT_LE(lo_hi[1], 1.0);
  GDALClose(ds);
}

TEST_F(PlanCli, SameSeedTwiceGivesByteIdenticalMissionJson) {
  TempDir dir;
  const fs::path mission = missionWith(dir, kSmallMission);
  std::string first;
  for (int k = 0; k < 2; ++k) {
    const fs::path out = dir.path() / ("m" + std::to_string(k));
    const RunResult r = deroa(dir, {"plan", "--map", bundle_.string(), "--mission",
                                    mission.string(), "--out", out.string()});
    ASSERT_EQ(r.exit_code, 0) << describe(r);
    const std::string json = readFile(out / "mission.json");
    if (k == 0) {
      first = json;
    } else {
      EXPECT_EQ(json, first);
    }
  }
  // And a different seed gives a different plan (the seed is used at all).
  const fs::path out = dir.path() / "other";
  const RunResult r = deroa(dir, {"plan", "--map", bundle_.string(), "--mission", mission.string(),
                                  "--out", out.string(), "--seed", "4"});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  EXPECT_NE(readFile(out / "mission.json"), first);
}

// By default a plan is operational (every look a non-detection, nothing simulated); --simulate
// or mission.simulate: true plans against the Monte-Carlo ground truth. metrics.json and the
// summary say which, and carry the POS curve.
TEST_F(PlanCli, OperationalByDefaultSimulatedOnRequest) {
  TempDir dir;
  const fs::path mission = missionWith(dir, kSmallMission);
  auto plan = [&](const std::string& name, std::vector<std::string> extra, const fs::path& yaml) {
    std::vector<std::string> args = {"plan",
                                     "--map",
                                     bundle_.string(),
                                     "--mission",
                                     yaml.string(),
                                     "--out",
                                     (dir.path() / name).string()};
    args.insert(args.end(), extra.begin(), extra.end());
    const RunResult r = deroa(dir, args);
    EXPECT_EQ(r.exit_code, 0) << describe(r);
    return std::make_pair(r.out,
                          nlohmann::json::parse(readFile(dir.path() / name / "metrics.json")));
  };
  const auto [out, metrics] = plan("operational", {}, mission);
  EXPECT_EQ(metrics["observations"]["model"], "expected");
  EXPECT_EQ(metrics["targets"]["total"], 0);
  EXPECT_EQ(metrics["targets"]["false_alarms"], 0);
  EXPECT_NE(out.find("observations: expected"), std::string::npos) << out;
  EXPECT_NE(out.find("POS, probability of success so far"), std::string::npos) << out;
  const auto& curve = metrics["pos_over_time"];
  ASSERT_EQ(curve["minute"].size(), 10u);
  // Summed minute by minute, so equal to Eq. 9's closed form up to rounding.
  EXPECT_NEAR(curve["pos"].back().get<double>(),
              metrics["discovery_probability_eq9"]["fleet"].get<double>(), 1e-12);
  const auto [sim_out, simulated] = plan("simulated", {"--simulate"}, mission);
  EXPECT_EQ(simulated["observations"]["model"], "simulated");
  EXPECT_EQ(simulated["targets"]["total"], 10);
  EXPECT_NE(sim_out.find("simulated targets found"), std::string::npos) << sim_out;
  const fs::path keyed = dir.path() / "keyed.yaml";
  writeFile(keyed, std::string(kSmallMission) + "# the same by key\n");
  std::string text = readFile(keyed);
  text.replace(text.find("comm_range_m: 5000}"), 19, "comm_range_m: 5000, simulate: true}");
  writeFile(keyed, text);
  const auto [keyed_out, by_key] = plan("keyed", {}, keyed);
  EXPECT_EQ(by_key["observations"]["model"], "simulated");
  EXPECT_EQ(readFile(dir.path() / "keyed" / "mission.json"),
            readFile(dir.path() / "simulated" / "mission.json"));
}

TEST_F(PlanCli, MissingBundleIsAnErrorNamingIt) {
  TempDir dir;
  const fs::path out = dir.path() / "m";
  const fs::path missing = dir.path() / "nowhere.map";
  const RunResult r = deroa(dir, {"plan", "--map", missing.string(), "--mission",
                                  missionWith(dir, kSmallMission).string(), "--out", out.string()});
  expectCleanFailure(r, {"nowhere.map"}, out);
}

TEST_F(PlanCli, BundleWithoutThePriorBandIsAnErrorNamingTheBand) {
  TempDir dir;
  // An imported bundle from a single-band raster whose band is not called "prior" cannot be
  // made by deroa; write a bundle by hand: layers.tif with one band named "elevation".
  const fs::path bundle = dir.path() / "odd.map";
  fs::create_directories(bundle);
  GDALAllRegister();
  GDALDatasetH ds = GDALCreate(GDALGetDriverByName("GTiff"), (bundle / "layers.tif").c_str(), 4, 4,
                               1, GDT_Float32, nullptr);
  double gt[6] = {380000, 100, 0, 4707000, 0, -100};
  GDALSetGeoTransform(ds, gt);
  GDALSetProjection(ds, "EPSG:32631");
  GDALSetDescription(GDALGetRasterBand(ds, 1), "elevation");
  GDALClose(ds);
  const fs::path out = dir.path() / "m";
  const RunResult r = deroa(dir, {"plan", "--map", bundle.string(), "--mission",
                                  missionWith(dir, kSmallMission).string(), "--out", out.string()});
  expectCleanFailure(r, {"layers.tif", "prior"}, out);
}

struct BadMission {
  const char* name;
  const char* yaml;
  const char* expected_words;
};

class PlanCliBadMission : public PlanCli, public ::testing::WithParamInterface<BadMission> {};

TEST_P(PlanCliBadMission, FailsCleanlyNamingTheKey) {
  TempDir dir;
  const fs::path mission = missionWith(dir, GetParam().yaml);
  const fs::path out = dir.path() / "m";
  const RunResult r = deroa(dir, {"plan", "--map", bundle_.string(), "--mission", mission.string(),
                                  "--out", out.string()});
  expectCleanFailure(r, {"mission.yaml", GetParam().expected_words}, out);
}

INSTANTIATE_TEST_SUITE_P(
    Cases, PlanCliBadMission,
    ::testing::Values(
        BadMission{"UnknownKey", "fleet: {count: 2, colour: red}\n", "colour"},
        BadMission{"ZeroUavs", "fleet: {count: 0}\n", "count"},
        BadMission{"NegativeDuration", "mission: {duration_min: -5}\n", "duration"},
        BadMission{"DurationBeyondEndurance",
                   "fleet: {endurance_h: 0.5}\nmission: {duration_min: 60}\n", "endurance"},
        BadMission{"SeparationNotBelowCommRange",
                   "mission: {separation_m: 6000, comm_range_m: 5000}\n", "comm_range"},
        BadMission{"ProbabilityAboveOne", "sensor: {p_d: 1.5}\n", "p_d"},
        BadMission{"HorizonZero", "planner: {horizon: 0}\n", "horizon"},
        BadMission{"SimulateNotABoolean", "mission: {simulate: maybe}\n", "mission.simulate"},
        BadMission{"PopulationZero", "planner: {population: 0}\n", "population"},
        // Cell (90, 78) lies inside the Andorra la Vella no-fly zone of the sample.
        BadMission{"StartInAnObstacle",
                   "fleet: {count: 1, starts: [[90, 78]], speed_kmh: 54, altitude_m: 120}\n"
                   "mission: {duration_min: 10, separation_m: 150, comm_range_m: 5000}\n",
                   "obstacle"},
        BadMission{"StartOffTheMap",
                   "fleet: {count: 1, starts: [[500, 3]], speed_kmh: 54, altitude_m: 120}\n"
                   "mission: {duration_min: 10, separation_m: 150, comm_range_m: 5000}\n",
                   "map"}),
    [](const ::testing::TestParamInfo<BadMission>& param) {
      return std::string(param.param.name);
    });

TEST_F(PlanCli, UnwritableOutputLeavesNothing) {
  TempDir dir;
  const fs::path blocker = dir.path() / "file.txt";
  writeFile(blocker, "not a folder");
  const fs::path out = blocker / "m";
  const RunResult r = deroa(dir, {"plan", "--map", bundle_.string(), "--mission",
                                  missionWith(dir, kSmallMission).string(), "--out", out.string()});
  EXPECT_EQ(r.exit_code, 1) << describe(r);
  EXPECT_EQ(splitLines(r.err).size(), 1u) << describe(r);
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(PlanCli, AnOutputAnotherRunIsWritingIsRefusedAndKept) {
  // Another run's claim, made here by hand: the flocked "<out>.lock" holding its pid.
  TempDir dir;
  const fs::path out = dir.path() / "m";
  fs::create_directory(out);
  writeFile(out / "mission.json", "{}\n");
  const int fd = ::open((dir.path() / "m.lock").c_str(), O_RDWR | O_CREAT, 0644);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_EX), 0);
  ASSERT_EQ(::write(fd, "4242", 4), 4);
  const std::string mission = missionWith(dir, kSmallMission).string();
  const RunResult r =
      deroa(dir, {"plan", "--map", bundle_.string(), "--mission", mission, "--out", out.string()});
  EXPECT_EQ(r.exit_code, 1) << describe(r);
  EXPECT_EQ(splitLines(r.err).size(), 1u) << describe(r);
  EXPECT_NE(r.err.find(out.string() + ": another deroa run (pid 4242) is writing this output"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(readFile(out / "mission.json"), "{}\n") << "the other run's output was touched";
  const RunResult exported = deroa(dir, {"export", out.string(), "--format", "kml"});
  EXPECT_EQ(exported.exit_code, 1) << "export into a folder being written: " << describe(exported);
  ::close(fd);  // the other run ends (it would remove its lock file; a stale one does no harm)
  const RunResult again =
      deroa(dir, {"plan", "--map", bundle_.string(), "--mission", mission, "--out", out.string()});
  EXPECT_EQ(again.exit_code, 0) << describe(again);
  EXPECT_FALSE(fs::exists(dir.path() / "m.lock")) << "a run removes its lock file";
}

}  // namespace
}  // namespace deroa::test
