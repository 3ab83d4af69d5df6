// SPDX-License-Identifier: MIT
// map build with a prior layer, end to end on the Andorra sample: a probability-of-area map in
// WGS 84 (as a lost-person tool would write it) fused with the sample's layers, shown by map
// info, and the looks-like-mass note when the same map is given as existence.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "test_cli.hpp"
#include "test_gdal.hpp"

namespace deroa::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
const fs::path kSamples = DEROA_SAMPLES;

// The sample's region.yaml with absolute paths, `prior` added to its layers and `weights`
// instead of its own.
std::string sampleWithPrior(const std::string& prior, const std::string& weights) {
  std::string yaml = readFile(kSamples / "andorra/region.yaml");
  const std::string dir = (kSamples / "andorra").string() + "/";
  for (std::size_t at = yaml.find("path: "); at != std::string::npos;
       at = yaml.find("path: ", at + 6 + dir.size())) {
    yaml.insert(at + 6, dir);
  }
  yaml.replace(yaml.find("layers:\n"), 8, "layers:\n  prior: " + prior + "\n");
  const std::size_t w = yaml.find("\nweights:");
  return yaml.substr(0, w + 1) + "weights: " + weights + "\n";
}

// A Gaussian blob of mass (summing to 1) in WGS 84 over Andorra, centred at `lon`, `lat`.
void writeMassMap(const fs::path& path, double lon, double lat) {
  const double lon0 = 1.40, lat1 = 42.62, step = 0.002;
  const int cols = 150, rows = 110;
  std::vector<float> m(static_cast<std::size_t>(rows * cols));
  double sum = 0.0;
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      const double dx = (lon0 + (c + 0.5) * step - lon) / 0.01;
      const double dy = (lat1 - (r + 0.5) * step - lat) / 0.01;
      sum += m[static_cast<std::size_t>(r * cols + c)] =
          static_cast<float>(std::exp(-0.5 * (dx * dx + dy * dy)));
    }
  }
  for (float& v : m) v = static_cast<float>(v / sum);
  writeFloatTiff(path, rows, cols, {lon0, step, 0, lat1, 0, -step}, epsgWkt(4326), {m});
}

TEST(PriorLayerCli, AMassMapInWgs84IsFusedWithTheSampleLayers) {
  TempDir dir;
  writeMassMap(dir / "poa.tif", 1.551, 42.511);  // a layer cell's centre
  test::writeFile(dir / "region.yaml",
                  sampleWithPrior("{path: " + (dir / "poa.tif").string() + ", kind: mass}",
                                  "{road: 0.5, flatness: 0.1, shelter: 0.1, vegetation: 0.1, "
                                  "prior: 0.2}"));
  const fs::path map = dir.path() / "poa.map";
  RunResult r = deroa(dir, {"map", "build", (dir / "region.yaml").string(), "--out", map.string()});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  EXPECT_EQ(r.out.find("looks like a probability-of-area map"), std::string::npos) << r.out;
  const json manifest = json::parse(readFile(map / "manifest.json"));
  const auto bands = manifest.at("bands").get<std::vector<std::string>>();
  const auto band = std::find(bands.begin(), bands.end(), "prior_layer");
  ASSERT_NE(band, bands.end()) << manifest.at("bands").dump();
  bool recorded = false;
  for (const json& input : manifest.at("inputs")) {
    if (input.at("role") != "prior") continue;
    recorded = true;
    EXPECT_EQ(input.at("kind"), "mass");
    EXPECT_EQ(input.at("sha256").get<std::string>().size(), 64u);
  }
  EXPECT_TRUE(recorded) << manifest.at("inputs").dump();
  EXPECT_EQ(manifest.at("parameters").at("prior_layer").at("prior_kind"), "mass");
  EXPECT_EQ(manifest.at("parameters").at("weights_used").at("prior"), 0.2);

  // The blob's peak lands in the map cell of its centre (100 m cells from 371000, 4716000).
  const auto tiff = readTiff(map / "layers.tif");
  ASSERT_TRUE(tiff);
  const auto& p = tiff->data[static_cast<std::size_t>(band - bands.begin())];
  // The map cells are finer than the layer's (about 160 × 220 m), so several share the peak:
  // their centroid is the blob's centre.
  EXPECT_NEAR(*std::max_element(p.begin(), p.end()), 1.0f, 1e-6);
  double rows = 0.0, cols = 0.0, n = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p[i] < 0.999f) continue;
    rows += static_cast<double>(i / static_cast<std::size_t>(tiff->cols)) + 0.5;
    cols += static_cast<double>(i % static_cast<std::size_t>(tiff->cols)) + 0.5;
    n += 1.0;
  }
  ASSERT_GT(n, 0.0);
  const Eigen::Vector2d centre = test::osrUtm31n({1.551, 42.511});
  EXPECT_NEAR(rows / n, (4716000 - centre[1]) / 100.0, 1.0);
  EXPECT_NEAR(cols / n, (centre[0] - 371000) / 100.0, 1.0);

  r = deroa(dir, {"map", "info", map.string()});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  EXPECT_NE(r.out.find("prior layer           mass, read as p = m / max m, band 1, weight 0.2: "
                       "poa.tif"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("prior_layer"), std::string::npos) << r.out;

  // With combine: product the prior layer is a factor; map info says what was multiplied.
  test::writeFile(dir / "region.yaml",
                  sampleWithPrior("{path: " + (dir / "poa.tif").string() + ", kind: mass}",
                                  "{road: 0.7, flatness: 0.1, shelter: 0.1, vegetation: 0.1, "
                                  "prior: 1}\ncombine: product"));
  const fs::path product = dir.path() / "product.map";
  r = deroa(dir, {"map", "build", (dir / "region.yaml").string(), "--out", product.string()});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  EXPECT_NE(r.out.find("fusion                product (prior layer x where)"), std::string::npos)
      << r.out;

  // The same map given as existence: built as it is, with map import's note.
  test::writeFile(dir / "region.yaml",
                  sampleWithPrior("{path: " + (dir / "poa.tif").string() + "}",
                                  "{road: 0.5, flatness: 0.1, shelter: 0.1, vegetation: 0.1, "
                                  "prior: 0.2}"));
  r = deroa(dir, {"map", "build", (dir / "region.yaml").string(), "--out", map.string()});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  EXPECT_NE(r.out.find("note: " + (dir / "poa.tif").string() + ": the values sum to "),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("looks like a probability-of-area map"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("set layers.prior.kind: mass"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace deroa::test
