// SPDX-License-Identifier: MIT
// What is known about the target, end to end on the Andorra sample: a lost hiker's last known
// position with the built-in distance rings and the generated history layers, built with
// combine: product, shown by map info, and searched better by the default planner than by a
// lawnmower.
#include <algorithm>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "test_cli.hpp"

namespace deroa::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
const fs::path kSamples = DEROA_SAMPLES;

double detectionProbability(const fs::path& mission) {
  return json::parse(readFile(mission / "metrics.json"))
      .at("detection")
      .at("cumulative_probability")
      .get<double>();
}

TEST(KnownTargetCli, TheLostHikerMapIsBuiltShownAndSearched) {
  TempDir dir;
  const fs::path map = dir.path() / "lost-hiker.map";
  RunResult r = deroa(dir, {"map", "build", (kSamples / "andorra/region-lost-hiker.yaml").string(),
                            "--out", map.string()});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  EXPECT_NE(r.out.find("distance-ring probability lies inside the region"), std::string::npos)
      << r.out;
  const json manifest = json::parse(readFile(map / "manifest.json"));
  const json& p = manifest.at("parameters");
  EXPECT_EQ(p.at("combine"), "product");
  EXPECT_EQ(p.at("last_known").at("model").at("category"), "hiker");
  EXPECT_EQ(p.at("history").at("layers").size(), 2u);
  const auto bands = manifest.at("bands").get<std::vector<std::string>>();
  EXPECT_NE(std::find(bands.begin(), bands.end(), "history"), bands.end());
  EXPECT_NE(std::find(bands.begin(), bands.end(), "last_known"), bands.end());
  EXPECT_TRUE(fs::is_regular_file(map / "preview.png"));

  r = deroa(dir, {"map", "info", map.string()});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  for (const char* line : {"fusion                product", "history layer         tracks",
                           "history layer         sightings",
                           "last known position   x 383060.5, y 4709465.0, hiker"}) {
    EXPECT_NE(r.out.find(line), std::string::npos) << line << "\n" << r.out;
  }

  const fs::path mission = kSamples / "andorra/lost-hiker.yaml";
  double pos[2] = {0.0, 0.0};
  const char* planners[2] = {"deroa", "lawnmower"};
  for (int i = 0; i < 2; ++i) {
    const fs::path out = dir.path() / planners[i];
    r = deroa(dir, {"plan", "--map", map.string(), "--mission", mission.string(), "--planner",
                    planners[i], "--out", out.string()});
    ASSERT_EQ(r.exit_code, 0) << describe(r);
    pos[i] = detectionProbability(out);
  }
  EXPECT_GT(pos[0], pos[1] + 0.2) << "deroa " << pos[0] << ", lawnmower " << pos[1];
}

}  // namespace
}  // namespace deroa::test
