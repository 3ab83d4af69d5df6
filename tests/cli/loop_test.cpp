// SPDX-License-Identifier: MIT
// The search loop end to end on the Andorra sample: plan → fly → update → fly → update, and the
// bad input of `deroa fly` and `deroa update`.
#include <filesystem>
#include <map>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "test_cli.hpp"

namespace deroa::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
const fs::path kSamples = DEROA_SAMPLES;

/// Every file under `dir` with its bytes.
std::map<std::string, std::string> folderBytes(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.is_regular_file()) out[fs::relative(e.path(), dir).string()] = readFile(e.path());
  }
  return out;
}

json readJson(const fs::path& p) {
  return json::parse(readFile(p));
}

// One Andorra bundle and one plan of the sample mission for the whole suite.
class LoopCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scratch_ = new TempDir();
    bundle_ = scratch_->path() / "andorra.map";
    plan_ = scratch_->path() / "m0";
    RunResult r = deroa(*scratch_, {"map", "build", (kSamples / "andorra/region.yaml").string(),
                                    "--out", bundle_.string()});
    ASSERT_EQ(r.exit_code, 0) << describe(r);
    r = deroa(*scratch_, {"plan", "--map", bundle_.string(), "--mission",
                          (kSamples / "andorra/mission.yaml").string(), "--out", plan_.string()});
    ASSERT_EQ(r.exit_code, 0) << describe(r);
  }
  static void TearDownTestSuite() { delete scratch_; }

  static RunResult run(const std::vector<std::string>& args) { return deroa(*scratch_, args); }

  static TempDir* scratch_;
  static fs::path bundle_;
  static fs::path plan_;
};
TempDir* LoopCli::scratch_ = nullptr;
fs::path LoopCli::bundle_;
fs::path LoopCli::plan_;

TEST_F(LoopCli, PlanFlyUpdateFlyUpdateEndToEnd) {
  TempDir dir;
  const fs::path f1 = dir.path() / "f1", m1 = dir.path() / "m1";
  const fs::path f2 = dir.path() / "f2", m2 = dir.path() / "m2";
  const auto before = folderBytes(plan_);

  RunResult r = run({"fly", plan_.string(), "--until", "10", "--out", f1.string()});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  for (const char* f : {"flown.geojson", "reports.geojson", "truth.json"}) {
    EXPECT_TRUE(fs::exists(f1 / f)) << f;
  }
  const json flown = readJson(f1 / "flown.geojson");
  ASSERT_EQ(flown["features"].size(), 3u);
  for (const auto& f : flown["features"]) {
    const auto& times = f["properties"]["times_s"];
    ASSERT_EQ(times.size(), f["geometry"]["coordinates"].size());
    EXPECT_LE(times.back().get<double>(), 600.0 + 1e-6);
  }

  r = run({"update", plan_.string(), "--flown", (f1 / "flown.geojson").string(), "--reports",
           (f1 / "reports.geojson").string(), "--out", m1.string()});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  EXPECT_NE(r.out.find("update 1 at minute 10.0"), std::string::npos) << r.out;
  EXPECT_EQ(folderBytes(plan_), before) << "the previous folder was modified";
  for (const char* f :
       {"mission.json", "mission.yaml", "metrics.json", "map.json", "paths.png", "posterior.tif",
        "mission.geojson", "history/history.json", "history/belief.tif",
        "history/update-1/flown.geojson", "history/update-1/reports.geojson"}) {
    EXPECT_TRUE(fs::exists(m1 / f)) << f;
  }
  // Each UAV is re-planned from its last flown vertex, as history.json records it.
  const json h1 = readJson(m1 / "history/history.json");
  const json mission1 = readJson(m1 / "mission.json");
  ASSERT_EQ(h1["uavs"].size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    const json& state = h1["uavs"][i];
    const json& first = mission1["uavs"][i]["track"][0];
    EXPECT_EQ(state["status"], "Working");
    EXPECT_EQ(first["row"], state["row"]);
    EXPECT_EQ(first["col"], state["col"]);
    EXPECT_NEAR(first["t_s"].get<double>(), state["time_s"].get<double>(), 1e-3);
    EXPECT_GT(state["time_s"].get<double>(), 540.0);
    EXPECT_LE(state["time_s"].get<double>(), 600.0 + 1e-6);
  }
  const json& u1 = h1["updates"][0];
  EXPECT_GT(u1["frames"].get<int>(), 100);
  EXPECT_LT(u1["mass_after"].get<double>(), u1["mass_before"].get<double>());

  // Fly on from the updated mission and update it again.
  r = run({"fly", m1.string(), "--until", "20", "--out", f2.string()});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  EXPECT_NE(r.out.find("flew minute 10.0 to 20.0"), std::string::npos) << r.out;
  const auto m1_before = folderBytes(m1);
  r = run({"update", m1.string(), "--flown", (f2 / "flown.geojson").string(), "--reports",
           (f2 / "reports.geojson").string(), "--out", m2.string()});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  EXPECT_EQ(folderBytes(m1), m1_before);
  const json h2 = readJson(m2 / "history/history.json");
  ASSERT_EQ(h2["updates"].size(), 2u);
  EXPECT_EQ(h2["updates"][0], h1["updates"][0]);
  EXPECT_EQ(readFile(m2 / "history/update-1/reports.geojson"),
            readFile(m1 / "history/update-1/reports.geojson"));
  for (const auto& s : h2["uavs"]) EXPECT_GT(s["time_s"].get<double>(), 1140.0);
  // The first flight's log given again (a full GPS log) adds no look twice.
  const fs::path m2b = dir.path() / "m2b";
  r = run({"update", m1.string(), "--flown", (f1 / "flown.geojson").string(), "--flown",
           (f2 / "flown.geojson").string(), "--reports", (f2 / "reports.geojson").string(), "--out",
           m2b.string()});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  EXPECT_EQ(readJson(m2b / "history/history.json")["updates"][1]["looks"],
            h2["updates"][1]["looks"]);

  // The updated mission exports like a plan.
  r = run({"export", m2.string(), "--format", "kml", "--out", (dir.path() / "x").string()});
  EXPECT_EQ(r.exit_code, 0) << describe(r);
}

TEST_F(LoopCli, FlyIsReproducibleFromItsSeed) {
  TempDir dir;
  auto fly = [&](const std::string& name, const std::string& seed) {
    const fs::path out = dir.path() / name;
    const RunResult r = run({"fly", plan_.string(), "--until", "8", "--seed", seed, "--wind-mps",
                             "0.5,-0.2", "--out", out.string()});
    EXPECT_EQ(r.exit_code, 0) << describe(r);
    return readFile(out / "flown.geojson") + readFile(out / "reports.geojson") +
           readFile(out / "truth.json");
  };
  const std::string a = fly("a", "5"), b = fly("b", "5"), c = fly("c", "6");
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

TEST_F(LoopCli, ALostUavIsNotRePlanned) {
  TempDir dir;
  const fs::path f = dir.path() / "f", m = dir.path() / "m";
  RunResult r = run({"fly", plan_.string(), "--until", "10", "--fail", "2@5", "--out", f.string()});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  bool lost = false;
  const json reports = readJson(f / "reports.geojson");
  for (const auto& feature : reports["features"]) {
    lost = lost || (feature["properties"]["kind"] == "lost" && feature["properties"]["uav"] == 2);
  }
  EXPECT_TRUE(lost);
  r = run({"update", plan_.string(), "--flown", (f / "flown.geojson").string(), "--reports",
           (f / "reports.geojson").string(), "--out", m.string()});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  const json mission = readJson(m / "mission.json");
  EXPECT_EQ(mission["uavs"][1]["status"], "Faulty");
  EXPECT_TRUE(mission["uavs"][1]["track"].empty());
  EXPECT_NEAR(mission["uavs"][1]["failure_time_s"].get<double>(), 300.0, 1e-6);
  // The re-planned UAVs are in the air: their .plan needs the launch site's altitude.
  EXPECT_FALSE(fs::exists(m / "uav-1.plan"));
  EXPECT_NE(r.err.find("its plan starts in the air"), std::string::npos) << r.err;
  const fs::path x = dir.path() / "x";
  r = run({"export", m.string(), "--format", "plan", "--home-alt-m", "1050", "--out", x.string()});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  EXPECT_FALSE(fs::exists(x / "uav-2.plan"));  // lost: nothing to fly
  for (const char* name : {"uav-1.plan", "uav-3.plan"}) {
    const json plan = readJson(x / name);
    const json& items = plan["mission"]["items"];
    ASSERT_GE(items.size(), 2u);
    for (const auto& item : items) EXPECT_NE(item["command"], 22) << name << ": a take-off item";
    EXPECT_EQ(items.front()["command"], 16) << name;
    EXPECT_EQ(items.back()["command"], 20) << name;  // return to launch
  }
}

TEST_F(LoopCli, ATrackIntoANoFlyZoneWarnsAndIsUsed) {
  TempDir dir;
  // The first no-fly polygon of the plan's GeoJSON export, in WGS 84.
  double lon = 0, lat = 0;
  int n = 0;
  const json exported = readJson(plan_ / "mission.geojson");
  for (const auto& f : exported["features"]) {
    if (f["properties"]["kind"] != "no_fly" || n > 0) continue;
    for (const auto& v : f["geometry"]["coordinates"][0]) {
      lon += v[0].get<double>();
      lat += v[1].get<double>();
      ++n;
    }
  }
  ASSERT_GT(n, 0);
  const json start = exported["features"][0]["geometry"]["coordinates"][0];
  const fs::path csv = dir.path() / "flown.csv";
  writeFile(csv, "uav,time_s,lat,lon\n1,0," + start[1].dump() + "," + start[0].dump() + "\n1,300," +
                     std::to_string(lat / n) + "," + std::to_string(lon / n) + "\n");
  const RunResult r = run(
      {"update", plan_.string(), "--flown", csv.string(), "--out", (dir.path() / "m").string()});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  EXPECT_NE(r.err.find("UAV 1 enters no-fly zone"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("still used"), std::string::npos) << r.err;
}

struct BadUpdate {
  const char* name;
  const char* flown_csv;    // "" = none
  const char* reports_csv;  // "" = none; "EMPTY" = a 0-byte file
  std::vector<std::string> extra;
  std::vector<std::string> message;
};

class LoopCliBadUpdate : public LoopCli, public ::testing::WithParamInterface<BadUpdate> {};

TEST_P(LoopCliBadUpdate, FailsCleanlyAndKeepsThePreviousFolder) {
  const BadUpdate& c = GetParam();
  TempDir dir;
  const auto before = folderBytes(plan_);
  std::vector<std::string> args{"update", plan_.string()};
  if (*c.flown_csv != '\0') {
    writeFile(dir.path() / "flown.csv", c.flown_csv);
    args.insert(args.end(), {"--flown", (dir.path() / "flown.csv").string()});
  }
  if (*c.reports_csv != '\0') {
    writeFile(dir.path() / "reports.csv",
              std::string(c.reports_csv) == "EMPTY" ? "" : c.reports_csv);
    args.insert(args.end(), {"--reports", (dir.path() / "reports.csv").string()});
  }
  args.insert(args.end(), c.extra.begin(), c.extra.end());
  const fs::path out = dir.path() / "m1";
  args.insert(args.end(), {"--out", out.string()});
  const RunResult r = run(args);
  expectCleanFailure(r, c.message, out);
  EXPECT_EQ(folderBytes(plan_), before);
}

// Positions near the sample's base (Andorra la Vella), times in mission seconds.
INSTANTIATE_TEST_SUITE_P(
    Cases, LoopCliBadUpdate,
    ::testing::Values(BadUpdate{"UnknownUav",
                                "uav,time_s,lat,lon\n9,0,42.5066,1.5449\n",
                                "",
                                {},
                                {"flown.csv", "UAV 9 is not in the mission"}},
                      BadUpdate{"TimesBackwards",
                                "uav,time_s,lat,lon\n1,60,42.5066,1.5449\n1,30,42.5070,1.5452\n",
                                "",
                                {},
                                {"flown.csv", "row 2", "time_s"}},
                      BadUpdate{"TrackOffTheMap",
                                "uav,time_s,lat,lon\n1,0,48.85,2.35\n",
                                "",
                                {},
                                {"flown.csv", "off the map"}},
                      BadUpdate{"ReportInTheFuture",
                                "",
                                "kind,time_s,uav,lat,lon\ndetection,900,1,42.5066,1.5449\n",
                                {"--now", "5"},
                                {"reports.csv", "in the future of the update time"}},
                      BadUpdate{"EmptyReportFile", "", "EMPTY", {}, {"reports.csv", "empty"}},
                      BadUpdate{"IsoNowWithoutStartTime",
                                "uav,time_s,lat,lon\n1,0,42.5066,1.5449\n",
                                "",
                                {"--now", "2026-12-17T08:10:00Z"},
                                {"--now", "mission.start_time"}},
                      BadUpdate{"NowNotATime",
                                "uav,time_s,lat,lon\n1,0,42.5066,1.5449\n",
                                "",
                                {"--now", "soon"},
                                {"--now", "soon"}}),
    [](const ::testing::TestParamInfo<BadUpdate>& i) { return std::string(i.param.name); });

TEST_F(LoopCli, AFolderWithoutItsMissionYamlIsRefused) {
  TempDir dir;
  const fs::path old = dir.path() / "old";
  fs::copy(plan_, old, fs::copy_options::recursive);
  fs::remove(old / "mission.yaml");
  writeFile(dir.path() / "flown.csv", "uav,time_s,lat,lon\n1,0,42.5066,1.5449\n");
  const fs::path out = dir.path() / "m1";
  const RunResult r = run({"update", old.string(), "--flown", (dir.path() / "flown.csv").string(),
                           "--out", out.string()});
  expectCleanFailure(r, {"mission.yaml", "plan the mission again"}, out);
}

TEST_F(LoopCli, FlyRefusesABadFailureOption) {
  TempDir dir;
  const fs::path out = dir.path() / "f";
  const RunResult r = run({"fly", plan_.string(), "--fail", "7@3", "--out", out.string()});
  expectCleanFailure(r, {"--fail", "UAV@MINUTE"}, out);
}

}  // namespace
}  // namespace deroa::test

namespace deroa::test {
namespace {

/// `deroa update --follow` with `lines` on stdin.
RunResult follow(const TempDir& dir, const fs::path& mission, const fs::path& out,
                 const std::string& lines) {
  writeFile(dir.path() / "events.jsonl", lines);
  return runCommand(
      {"/bin/sh", "-c",
       std::string(DEROA_BINARY) + " update '" + mission.string() + "' --follow --out '" +
           out.string() + "' < '" + (dir.path() / "events.jsonl").string() + "'"},
      dir.path());
}

TEST_F(LoopCli, FollowReplansAfterEachEventThatChangesTheMapAndSkipsBadLines) {
  TempDir dir;
  // UAV 1 flies east from the sample's base; a ground team reports a clue; lines 3 and 6 are bad.
  const std::string lines =
      R"({"type": "position", "uav": 1, "time_s": 0, "lat": 42.5066, "lon": 1.5449})"
      "\n"
      R"({"type": "position", "uav": 1, "time_s": 20, "lat": 42.5066, "lon": 1.5470})"
      "\n"
      "this is not JSON\n"
      R"({"type": "position", "uav": 1, "time_s": 21, "lat": 42.5066, "lon": 1.5471})"
      "\n"
      R"({"type": "clue", "team": "ground 1", "time_s": 25, "lat": 42.5090, "lon": 1.5500, "confidence": 0.6})"
      "\n"
      R"({"type": "position", "uav": 9, "time_s": 30, "lat": 42.5066, "lon": 1.5449})"
      "\n"
      R"({"type": "position", "uav": 1, "time_s": 40, "lat": 42.5066, "lon": 1.5495})"
      "\n";
  const fs::path out = dir.path() / "live";
  const RunResult r = follow(dir, plan_, out, lines);
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  // Re-plans after lines 1, 2, 5, 7: line 4 stays in the cell of line 2, line 6 names UAV 9.
  const auto out_lines = splitLines(r.out);
  ASSERT_EQ(out_lines.size(), 4u) << r.out;
  std::vector<int> replanned;
  for (const auto& l : out_lines) {
    const json j = json::parse(l);
    replanned.push_back(j["line"].get<int>());
    EXPECT_GT(j["latency_ms"].get<double>(), 0.0);
    EXPECT_EQ(j["out"], out.string());
  }
  EXPECT_EQ(replanned, (std::vector<int>{1, 2, 5, 7}));
  EXPECT_NE(r.err.find("stdin line 3: is not a JSON object"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("stdin line 6"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("UAV 9 is not in the mission"), std::string::npos) << r.err;
  const json h = readJson(out / "history/history.json");
  ASSERT_EQ(h["updates"].size(), 1u);
  EXPECT_DOUBLE_EQ(h["updates"][0]["now_s"].get<double>(), 40.0);
  EXPECT_EQ(h["updates"][0]["reports_applied"]["clue"], 1);
  EXPECT_NEAR(h["uavs"][0]["time_s"].get<double>(), 40.0, 1e-9);

  // The same events as files give the same mission.
  writeFile(dir.path() / "flown.csv",
            "uav,time_s,lat,lon\n1,0,42.5066,1.5449\n1,20,42.5066,1.5470\n1,21,42.5066,1.5471\n"
            "1,40,42.5066,1.5495\n");
  writeFile(dir.path() / "reports.csv",
            "kind,time_s,team,lat,lon,confidence\nclue,25,ground 1,42.5090,1.5500,0.6\n");
  const fs::path batch = dir.path() / "batch";
  const RunResult b =
      run({"update", plan_.string(), "--flown", (dir.path() / "flown.csv").string(), "--reports",
           (dir.path() / "reports.csv").string(), "--out", batch.string()});
  ASSERT_EQ(b.exit_code, 0) << describe(b);
  EXPECT_EQ(readFile(out / "mission.json"), readFile(batch / "mission.json"));
  EXPECT_EQ(readFile(out / "history/belief.tif"), readFile(batch / "history/belief.tif"));
}

}  // namespace
}  // namespace deroa::test

namespace deroa::test {
namespace {

TEST_F(LoopCli, TheReplanningExperimentComparesBothStrategiesPerSeed) {
  TempDir dir;
  const fs::path out = dir.path() / "gain";
  const fs::path script = fs::path(DEROA_SAMPLES).parent_path() / "tools/loop-experiment.sh";
  const RunResult r =
      runCommand({"/usr/bin/env", std::string("DEROA=") + DEROA_BINARY, "bash", script.string(),
                  bundle_.string(), (kSamples / "andorra/mission.yaml").string(), out.string(), "1",
                  "15", "--", "--fail", "1@5"},
                 dir.path());
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  EXPECT_NE(r.out.find("re-planned"), std::string::npos) << r.out;
  const auto rows = splitLines(readFile(out / "runs.csv"));
  ASSERT_EQ(rows.size(), 3u);  // header + 1 seed x 2 strategies
  EXPECT_EQ(rows[0], "seed,strategy,targets,found,first_detection_min,flown_coverage");
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const auto f = splitFields(rows[i]);
    ASSERT_EQ(f.size(), 6u) << rows[i];
    EXPECT_EQ(f[1], i % 2 == 1 ? "unchanged" : "re-planned");
    const double coverage = std::stod(f[5]);
    EXPECT_GT(coverage, 0.0);
    EXPECT_LE(coverage, 1.0);
  }
  // The loop flew the mission in two flights (15 min each) and updated after each.
  EXPECT_TRUE(fs::exists(out / "seed-1/loop-2/history/history.json"));
  EXPECT_FALSE(fs::exists(out / "seed-1/loop-3"));
}

}  // namespace
}  // namespace deroa::test
