// SPDX-License-Identifier: MIT
// `deroa report` end to end: a small Andorra mission, planned, flown and updated, reported as
// one HTML page that headless Chromium renders (every image loaded, the key numbers in the DOM)
// and prints to an A4 landscape PDF; and its bad input.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "test_cli.hpp"

namespace deroa::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
const fs::path kSamples = DEROA_SAMPLES;
const fs::path kChromium = "/usr/bin/chromium";
const fs::path kPdftoppm = "/usr/bin/pdftoppm";
const fs::path kPdfinfo = "/usr/bin/pdfinfo";
const fs::path kTimeout = "/usr/bin/timeout";

// The sample's fleet over 12 minutes, UAV 3 failing at minute 8: small and quick, with a fault.
const char* kMission = R"(seed: 7
fleet: {count: 3, base_xy: [380500, 4707000], start_heading_deg: 90, speed_kmh: 54,
        altitude_m: 250, endurance_h: 0.75}
sensor: {half_angle_deg: 22, p_d: 0.9, p_fa: 0.05}
mission: {duration_min: 12, separation_m: 150, comm_range_m: 5000}
faults: {mode: scheduled, scheduled: [{uav: 3, minute: 8}]}
)";

std::string fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

/// The report's number formats (report/src/html.cpp).
std::string percent(double ratio) {
  return fixed(100.0 * ratio, 2) + " %";
}
std::string kilometres(double m) {
  return fixed(m / 1000.0, 2) + " km";
}

json readJson(const fs::path& p) {
  return json::parse(readFile(p));
}

/// Share of pixels that are not (nearly) white.
double inkShare(const cv::Mat& bgr) {
  int ink = 0;
  for (int r = 0; r < bgr.rows; ++r) {
    for (int c = 0; c < bgr.cols; ++c) {
      const cv::Vec3b p = bgr.at<cv::Vec3b>(r, c);
      ink += (p[0] < 235 || p[1] < 235 || p[2] < 235) ? 1 : 0;
    }
  }
  return static_cast<double>(ink) / (static_cast<double>(bgr.rows) * bgr.cols);
}

// One planned mission (m0) and the same updated after 5 flown minutes (m1), made once per
// binary for every test process (about 1 s).
class ReportCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const fs::path shared = sharedOutput("report-missions", [](const fs::path& work) {
      const fs::path bundle = work / "andorra.map";
      const fs::path mission = work / "mission.yaml";
      const fs::path flown = work / "f1";
      writeFile(mission, kMission);
      const std::vector<std::vector<std::string>> steps{
          {"map", "build", (kSamples / "andorra/region.yaml").string(), "--out", bundle.string()},
          {"plan", "--map", bundle.string(), "--mission", mission.string(), "--out",
           (work / "m0").string()},
          {"fly", (work / "m0").string(), "--until", "5", "--out", flown.string()},
          {"update", (work / "m0").string(), "--flown", (flown / "flown.geojson").string(),
           "--reports", (flown / "reports.geojson").string(), "--out", (work / "m1").string()}};
      for (const auto& args : steps) {
        const RunResult r = deroa(work, args);
        if (r.exit_code != 0) {
          ADD_FAILURE() << describe(r);
          return false;
        }
      }
      return true;
    });
    planned_ = shared / "m0";
    updated_ = shared / "m1";
    ASSERT_TRUE(fs::exists(updated_ / "mission.json"));
  }

  /// Writes the report of `mission` into `dir` and returns its path.
  static fs::path report(const TempDir& dir, const fs::path& mission) {
    const fs::path out = dir.path() / "report.html";
    const RunResult r = deroa(dir, {"report", mission.string(), "--out", out.string()});
    EXPECT_EQ(r.exit_code, 0) << describe(r);
    EXPECT_EQ(r.err, "");
    return out;
  }

  /// Headless Chromium on `html` with `args` (its own profile in `dir`, at most 60 s).
  static RunResult chromium(const TempDir& dir, const fs::path& html,
                            const std::vector<std::string>& args) {
    std::vector<std::string> argv{kTimeout.string(),
                                  "60",
                                  kChromium.string(),
                                  "--headless",
                                  "--no-sandbox",
                                  "--disable-gpu",
                                  "--user-data-dir=" + (dir.path() / "chromium-profile").string()};
    argv.insert(argv.end(), args.begin(), args.end());
    argv.push_back("file://" + fs::absolute(html).string());
    return runCommand(argv, dir.path());
  }

  static fs::path planned_;
  static fs::path updated_;
};
fs::path ReportCli::planned_;
fs::path ReportCli::updated_;

/// Why a rendering test cannot run: the first of `tools` (path, Debian package) that is absent.
std::string missingTool(const std::vector<std::pair<fs::path, const char*>>& tools) {
  for (const auto& [path, package] : tools) {
    if (!fs::exists(path)) {
      return path.string() + " not found: install the Debian package " + package +
             " (tools/install-deps.sh)";
    }
  }
  return "";
}

TEST_F(ReportCli, IsOneSelfContainedPageWithoutScript) {
  TempDir dir;
  const std::string html = readFile(report(dir, updated_));
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_EQ(html.find("<script"), std::string::npos);
  for (const char* external : {"http://", "https://", "src=\"file:", "url("}) {
    EXPECT_EQ(html.find(external), std::string::npos) << external;
  }
  EXPECT_NE(html.find("<img src=\"data:image/png;base64,"), std::string::npos);
  EXPECT_NE(html.find("@page { size: A4 landscape;"), std::string::npos);
  EXPECT_NE(html.find("break-inside: avoid"), std::string::npos);
  // Only the report was written.
  EXPECT_EQ(fs::directory_iterator(dir.path())->path().filename(), "report.html");
}

TEST_F(ReportCli, ListsEveryCandidateTheDefaultPlannerComparedAndTheOneItFlew) {
  TempDir dir;
  const std::string html = readFile(report(dir, updated_));
  const json planner = readJson(updated_ / "metrics.json")["planner"];
  ASSERT_EQ(planner["kind"], "auto");
  ASSERT_GE(planner["candidates"].size(), 2u);
  EXPECT_NE(html.find("<td>Planner flown</td><td>" + planner["flew"].get<std::string>()),
            std::string::npos);
  for (const json& c : planner["candidates"]) {
    const std::string kind = c["kind"].get<std::string>();
    const std::string row = "<td>Candidate " + kind + (kind == planner["flew"] ? " (flown)" : "") +
                            "</td><td class=\"num\">" + fixed(c["score"].get<double>(), 4) +
                            "</td>";
    EXPECT_NE(html.find(row), std::string::npos) << row;
  }
  EXPECT_EQ(html.find("planner/candidates"), std::string::npos) << "listed as a raw value";
}

TEST_F(ReportCli, ChromiumLoadsEveryImageAndShowsTheKeyNumbers) {
  const std::string missing = missingTool({{kChromium, "chromium"}});
  if (!missing.empty()) GTEST_SKIP() << missing;
  TempDir dir;
  const fs::path page = report(dir, updated_);
  // A copy with a test-only script that counts the images loaded (the report has none).
  std::string html = readFile(page);
  const std::string probe =
      "<script>window.addEventListener('load', function () { var imgs = document.images, ok = "
      "0; for (var i = 0; i < imgs.length; ++i) if (imgs[i].complete && imgs[i].naturalWidth > "
      "0) ++ok; document.body.setAttribute('data-images-loaded', ok + ' of ' + imgs.length); "
      "});</script>";
  html.insert(html.rfind("</body>"), probe);
  const fs::path probed = dir.path() / "probed.html";
  writeFile(probed, html);
  const RunResult r = chromium(dir, probed, {"--virtual-time-budget=5000", "--dump-dom"});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  const std::string& dom = r.out;

  const std::string marker = "data-images-loaded=\"";
  const std::size_t at = dom.find(marker);
  ASSERT_NE(at, std::string::npos) << "the probe did not run";
  int loaded = -1, total = -1;
  ASSERT_EQ(std::sscanf(dom.c_str() + at + marker.size(), "%d of %d", &loaded, &total), 2);
  EXPECT_GE(total, 1);
  EXPECT_EQ(loaded, total) << "images that did not load";

  const json metrics = readJson(updated_ / "metrics.json");
  const json mission = readJson(updated_ / "mission.json");
  const std::vector<std::string> expected{
      fixed(metrics["discovery_probability_eq9"]["fleet"].get<double>(), 4),
      "best-cells mass bound " +
          fixed(metrics["discovery_probability_eq9"]["bound_best_cells_mass"].get<double>(), 4),
      percent(metrics["coverage_eq8"]["fleet"].get<double>()),
      "swath bound " + percent(metrics["coverage_eq8"]["bound_fleet"].get<double>()),
      kilometres(metrics["path_length_m"].get<double>()),
      "History of updates"};
  for (const auto& s : expected) EXPECT_NE(dom.find(s), std::string::npos) << s;
  for (const auto& u : mission["uavs"]) {
    const std::string length = "<td class=\"num\">" + kilometres(u["path_length_m"].get<double>());
    EXPECT_NE(dom.find(length), std::string::npos) << "UAV " << u["id"] << ": " << length;
  }
  const json history = readJson(updated_ / "history" / "history.json");
  const double flown = history["updates"][0]["flown_coverage_eq8"]["coverage"].get<double>();
  EXPECT_NE(dom.find(percent(flown)), std::string::npos) << percent(flown);
}

TEST_F(ReportCli, PrintsToAnA4LandscapePdfAndRendersToAPicture) {
  const std::string missing = missingTool(
      {{kChromium, "chromium"}, {kPdftoppm, "poppler-utils"}, {kPdfinfo, "poppler-utils"}});
  if (!missing.empty()) GTEST_SKIP() << missing;
  TempDir dir;
  const fs::path page = report(dir, updated_);
  const fs::path pdf = dir.path() / "report.pdf";
  RunResult r = chromium(dir, page, {"--no-pdf-header-footer", "--print-to-pdf=" + pdf.string()});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  ASSERT_TRUE(fs::exists(pdf)) << describe(r);

  r = runCommand({kPdfinfo.string(), pdf.string()}, dir.path());
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  int pages = 0;
  const std::size_t at = r.out.find("Pages:");
  ASSERT_NE(at, std::string::npos) << r.out;
  ASSERT_EQ(std::sscanf(r.out.c_str() + at, "Pages: %d", &pages), 1);
  EXPECT_GE(pages, 1);

  const fs::path first = dir.path() / "page-1";
  r = runCommand({kPdftoppm.string(), "-png", "-r", "40", "-f", "1", "-l", "1", "-singlefile",
                  pdf.string(), first.string()},
                 dir.path());
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  const cv::Mat sheet = cv::imread(first.string() + ".png", cv::IMREAD_COLOR);
  ASSERT_FALSE(sheet.empty());
  EXPECT_GT(sheet.cols, sheet.rows);
  EXPECT_NEAR(static_cast<double>(sheet.cols) / sheet.rows, std::sqrt(2.0), 0.05);
  EXPECT_GT(inkShare(sheet), 0.02) << "the first page is (nearly) blank";

  const fs::path shot = dir.path() / "screen.png";
  r = chromium(dir, page, {"--window-size=1400,1000", "--screenshot=" + shot.string()});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  const cv::Mat screen = cv::imread(shot.string(), cv::IMREAD_COLOR);
  ASSERT_FALSE(screen.empty()) << describe(r);
  EXPECT_EQ(screen.cols, 1400);
  EXPECT_GT(inkShare(screen), 0.02) << "the screenshot is (nearly) blank";
}

TEST_F(ReportCli, APlannedMissionHasNoHistoryAndShowsThePlotsPresentInOrder) {
  TempDir dir;
  const fs::path mission = dir.path() / "mission";
  fs::copy(planned_, mission, fs::copy_options::recursive);
  // A folder of an older deroa, without the coverage plot: the report says it is missing.
  fs::remove(mission / "plot-coverage.png");
  const RunResult r = deroa(dir, {"report", mission.string()});  // default --out
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  const std::string html = readFile(mission / "report.html");
  EXPECT_NE(html.find("never updated"), std::string::npos);
  std::size_t last = 0;
  for (const char* f : {"alt=\"paths.png\"", "alt=\"posterior.png\"",
                        "alt=\"plot-high-prob-coverage.png\"", "alt=\"plot-detection.png\""}) {
    const std::size_t at = html.find(f);
    ASSERT_NE(at, std::string::npos) << f;
    EXPECT_GT(at, last) << f << " out of order";
    last = at;
  }
  EXPECT_NE(html.find("plot-coverage.png (not in the folder)"), std::string::npos);
  // A UAV that failed says when; the terrain (the sample's DEM) gives heights above the ground.
  EXPECT_NE(html.find("Faulty (failed at 8.0 min)"), std::string::npos);
  EXPECT_EQ(html.find("no terrain model"), std::string::npos);
}

TEST_F(ReportCli, ListsAMetricItDoesNotKnowAndSaysWhenThereIsNoTerrainModel) {
  TempDir dir;
  const fs::path mission = dir.path() / "mission";
  fs::copy(planned_, mission, fs::copy_options::recursive);
  json metrics = readJson(mission / "metrics.json");
  metrics["a_newer_metric"] = {{"value", 0.125}};
  writeFile(mission / "metrics.json", metrics.dump(2));
  // The mission as planned on a map without an elevation band.
  json plan = readJson(mission / "mission.json");
  for (auto& u : plan["uavs"]) {
    for (auto& w : u["waypoints"]) {
      for (const char* k : {"ground_m", "leg_max_ground_m", "leg_min_ground_m"}) w.erase(k);
    }
  }
  writeFile(mission / "mission.json", plan.dump(1));
  const fs::path out = dir.path() / "report.html";
  const RunResult r = deroa(dir, {"report", mission.string(), "--out", out.string()});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  const std::string html = readFile(out);
  EXPECT_NE(html.find("<td>a_newer_metric/value</td><td class=\"num\">0.125</td>"),
            std::string::npos);
  EXPECT_NE(html.find("n/a (no terrain model: the map has no elevation band)"), std::string::npos);
}

TEST_F(ReportCli, BadInputNamesTheFileAndKeepsThePreviousReport) {
  TempDir dir;
  const fs::path out = dir.path() / "report.html";
  writeFile(out, "previous report");
  const fs::path broken = dir.path() / "broken";
  fs::copy(planned_, broken, fs::copy_options::recursive);
  writeFile(broken / "metrics.json", "{\"format\": \"deroa-metrics/1\", \"cells\": ");
  struct Case {
    fs::path mission;
    std::string words;
  };
  const std::string metrics = readFile(planned_ / "metrics.json");
  for (const Case& c : {Case{dir.path() / "missing", "missing"}, Case{dir.path(), "mission.json"},
                        Case{broken, "metrics.json"}, Case{planned_, "an input of this run"}}) {
    // The last case asks for the mission's own metrics.json as the output.
    const fs::path target = c.mission == planned_ ? planned_ / "metrics.json" : out;
    const RunResult r = deroa(dir, {"report", c.mission.string(), "--out", target.string()});
    EXPECT_EQ(r.exit_code, 1) << describe(r);
    const auto lines = splitLines(r.err);
    ASSERT_EQ(lines.size(), 1u) << describe(r);
    EXPECT_EQ(lines[0].rfind("deroa: error: ", 0), 0u) << lines[0];
    EXPECT_NE(lines[0].find(c.words), std::string::npos) << lines[0];
    EXPECT_EQ(readFile(out), "previous report");
    EXPECT_TRUE(tmpSiblings(target).empty());
  }
  EXPECT_EQ(readFile(planned_ / "metrics.json"), metrics);
}

}  // namespace
}  // namespace deroa::test
