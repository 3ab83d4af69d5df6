// SPDX-License-Identifier: MIT
// The mission.json reader (planner::readMissionDocument) with a fixed valid map.json, the export's
// preparation and every format writer on what it accepts. InputError is the way to refuse; anything
// else escaping (another exception, a crash, UB) is a bug.
#include <cstddef>
#include <cstdint>

#include <nlohmann/json.hpp>

#include "deroa/export/formats.hpp"
#include "deroa/export/mission_export.hpp"
#include "deroa/geometry/error.hpp"
#include "deroa/mapbuild/layer_reader.hpp"
#include "deroa/planner/mission_document.hpp"

namespace {

// The Andorra sample grid (180 × 180 cells of 100 m, UTM 31N) with one square obstacle.
const nlohmann::json& mapJson() {
  static const nlohmann::json map = [] {
    deroa::geometry::GridSpec spec;
    spec.origin = {371000.0, 4716000.0};
    spec.cell_size = 100.0;
    spec.rows = 180;
    spec.cols = 180;
    spec.crs_wkt = deroa::mapbuild::projectedMetricCrsWkt("EPSG:32631", "fuzz");
    deroa::geometry::Polygon square;
    square.outer = {
        {379000.0, 4706000.0}, {380000.0, 4706000.0}, {380000.0, 4707000.0}, {379000.0, 4707000.0}};
    deroa::planner::MissionDocument doc;
    doc.spec = spec;
    doc.obstacles = {square};
    doc.bundle = "fuzz.map";
    return deroa::planner::mapJson(doc);
  }();
  return map;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const nlohmann::json mission = nlohmann::json::parse(data, data + size, nullptr, false);
  if (mission.is_discarded()) return 0;  // not JSON: the folder reader reports that
  const nlohmann::json metrics = {{"discovery_probability_eq9", {{"fleet", 0.5}}}};
  const deroa::exporter::ExportOptions options;
  try {
    const deroa::exporter::ExportMission m = deroa::exporter::prepareExport(
        deroa::planner::readMissionDocument(mission, mapJson(), &metrics, "fuzz-mission"), options);
    for (std::size_t f = 0; f < deroa::exporter::exportFormatNames().size(); ++f) {
      deroa::exporter::renderFormat(m, static_cast<deroa::exporter::ExportFormat>(f), options);
    }
  } catch (const deroa::InputError&) {
  }
  return 0;
}
