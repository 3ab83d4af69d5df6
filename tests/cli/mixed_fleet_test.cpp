// SPDX-License-Identifier: MIT
// A mixed fleet that comes home, through the search loop on the Andorra sample: plan, fly,
// update. Each UAV looks with its own group's footprint in deroa fly and deroa update (not the
// fleet's default sensor), and the re-plan still lands every UAV at its base.
#include <filesystem>
#include <regex>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "test_cli.hpp"

namespace deroa::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
const fs::path kSamples = DEROA_SAMPLES;

TEST(MixedFleetCli, FlyAndUpdateLookWithEachGroupsFootprintAndEveryUavLands) {
  TempDir dir;
  const fs::path map = dir.path() / "a.map";
  RunResult r = deroa(
      dir, {"map", "build", (kSamples / "andorra/region.yaml").string(), "--out", map.string()});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  const fs::path mission = dir.path() / "m";
  r = deroa(dir,
            {"plan", "--map", map.string(), "--mission",
             (kSamples / "mixed-fleets/andorra-mixed.yaml").string(), "--out", mission.string()});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  EXPECT_TRUE(fs::is_regular_file(mission / "uav-1-sortie-1.plan"));
  r = deroa(dir,
            {"fly", mission.string(), "--out", (dir.path() / "flown").string(), "--until", "20"});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  const fs::path updated = dir.path() / "u";
  r = deroa(dir, {"update", mission.string(), "--flown",
                  (dir.path() / "flown/flown.geojson").string(), "--reports",
                  (dir.path() / "flown/reports.geojson").string(), "--out", updated.string()});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  // The largest group footprint is a 300 m circle on 100 m cells: at most 29 cells a frame
  // (the fleet-level default sensor would see a 5 km circle, thousands of cells).
  std::smatch m;
  ASSERT_TRUE(std::regex_search(r.out, m, std::regex(R"((\d+) sensor frames \((\d+) cell looks)")))
      << r.out;
  const double frames = std::stod(m[1]), looks = std::stod(m[2]);
  EXPECT_GT(frames, 50);
  EXPECT_LE(looks / frames, 29.0) << r.out;
  const json doc = json::parse(readFile(updated / "mission.json"));
  for (const json& u : doc.at("uavs")) {
    ASSERT_TRUE(u.contains("sorties")) << u.at("id");
    EXPECT_TRUE(u.at("sorties").back().at("landed").get<bool>()) << "UAV " << u.at("id");
  }
}

}  // namespace
}  // namespace deroa::test
