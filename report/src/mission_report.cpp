// SPDX-License-Identifier: MIT
#include "deroa/report/mission_report.hpp"

#include <system_error>

#include "deroa/geometry/error.hpp"
#include "deroa/geometry/input_file.hpp"
#include "deroa/geometry/iso_time.hpp"
#include "deroa/mapbuild/layer_reader.hpp"

namespace deroa::report {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

/// The pictures a mission folder may hold, in report order. paths.png comes with every plan;
/// the others are shown when the folder has them.
struct ImageSpec {
  const char* file;
  const char* caption;
};
constexpr ImageSpec kImages[] = {
    {"paths.png",
     "The prior map with each UAV's path in its own colour: start circle, end square, a mark "
     "every few minutes, faulty UAVs crossed and labelled"},
    {"posterior.png", "The map after every look of the mission: the posterior of Eq. 3"},
    {"plot-coverage.png", "Grid coverage rate (Eq. 8) over the mission time, with its bounds"},
    {"plot-high-prob-coverage.png",
     "Coverage of the high-probability cells (prior p above the threshold) over the mission time, "
     "with its swath bound"},
    {"plot-detection.png",
     "Probability of detection (Eq. 9, POS) over the mission time, with its best-cells bound"},
};

bool isPng(const std::string& bytes) {
  return bytes.rfind("\x89PNG\r\n\x1a\n", 0) == 0;
}

void readImages(MissionReport& r) {
  for (const ImageSpec& spec : kImages) {
    const fs::path file = r.source / spec.file;
    std::error_code ec;
    if (!fs::exists(file, ec)) {
      r.missing_images.push_back(std::string(spec.file) + " (not in the folder)");
      continue;
    }
    std::string bytes = geometry::readInputFile(file, "a PNG image");
    if (!isPng(bytes)) {
      r.missing_images.push_back(std::string(spec.file) + " (not a PNG image)");
      continue;
    }
    r.inputs.push_back(file);
    r.images.push_back({spec.file, spec.caption, std::move(bytes)});
  }
}

json readMetrics(const fs::path& dir) {
  const fs::path file = dir / "metrics.json";
  geometry::requireRegularFile(file, "a JSON file",
                               "not found (is this the output folder of deroa plan?)");
  json metrics = planner::readJsonFile(file);
  if (!metrics.is_object() || metrics.value("format", "") != "deroa-metrics/1") {
    throw InputError(file.string(), "key 'format' must be \"deroa-metrics/1\"");
  }
  return metrics;
}

/// The bundle's manifest.json, read only to show the map's identity: a bundle that has moved
/// or is unreadable is a note, not an error.
void readBundleManifest(MissionReport& r) {
  if (r.plan.bundle.empty()) {
    r.bundle_note = "map.json names no bundle";
    return;
  }
  const fs::path manifest = fs::path(r.plan.bundle) / "manifest.json";
  std::error_code ec;
  if (!fs::is_regular_file(manifest, ec)) {
    r.bundle_note = manifest.string() + " not found from the folder the report was made in";
    return;
  }
  try {
    r.bundle_manifest = planner::readJsonFile(manifest);
    if (!r.bundle_manifest.is_object()) {
      r.bundle_manifest = json();
      r.bundle_note = manifest.string() + " is not a JSON object";
    }
  } catch (const InputError& e) {
    r.bundle_note = e.what();
  }
}

}  // namespace

MissionReport loadMissionReport(const fs::path& dir) {
  MissionReport r;
  r.source = dir;
  r.plan = planner::loadMissionFolder(dir);
  r.inputs = {dir / "mission.json", dir / "map.json", dir / "metrics.json"};
  r.metrics = readMetrics(dir);
  try {
    r.exported = exporter::prepareExport(r.plan, exporter::ExportOptions{});
  } catch (const InputError& e) {
    r.export_problem = e.what();
  }
  feedback::MissionClock clock;
  if (r.plan.summary.start_time)
    clock.start_unix_s = geometry::parseIsoTime(*r.plan.summary.start_time);
  r.history = feedback::loadHistory(dir, r.plan.spec, static_cast<int>(r.plan.uavs.size()), clock);
  if (r.history) r.inputs.push_back(dir / "history" / "history.json");
  r.crs_name = mapbuild::crsName(r.plan.spec.crs_wkt);
  readBundleManifest(r);
  readImages(r);
  return r;
}

}  // namespace deroa::report
