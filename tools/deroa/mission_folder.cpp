// SPDX-License-Identifier: MIT
#include "mission_folder.hpp"

#include <filesystem>
#include <iostream>

#include "deroa/export/formats.hpp"
#include "deroa/geometry/atomic_file.hpp"
#include "deroa/geometry/error.hpp"
#include "deroa/geometry/format.hpp"
#include "deroa/geometry/geotiff.hpp"
#include "deroa/planner/mission_document.hpp"
#include "deroa/planner/planner.hpp"

#include "mission_plots.hpp"
#include "terrain_visibility.hpp"

namespace deroa::cli {

namespace fs = std::filesystem;

std::string writeMissionFolder(const MissionFolder& folder, const planner::MissionResult& result,
                               const planner::PlanningMap& map,
                               const geometry::TerrainModel* terrain) {
  const auto& spec = map.prior.spec();
  geometry::LayeredGrid posterior(spec);
  posterior.add("posterior", result.posterior);
  geometry::Raster<float> looks(spec);
  result.looks.mat().convertTo(looks.mat(), CV_32F);
  posterior.add("looks", looks);
  const auto png = renderPathsPng(map, result, folder.title, folder.view);
  const auto posterior_png = renderPosteriorPng(
      map, result,
      std::to_string(result.uavs.size()) + " UAVs, " +
          geometry::formatNumber(result.duration_s / 60.0) + " min, seed " +
          std::to_string(result.config.seed) + ": posterior p after every look (Bayes update)");

  // The mission folder's document, and from it the default exports (GeoJSON and one
  // QGroundControl .plan per UAV); a mission that cannot be exported still keeps its results.
  const planner::MissionDocument doc =
      planner::missionDocument(result, map.obstacles, folder.bundle, folder.out, map.search_area);
  const exporter::DefaultExports exports = exporter::defaultPlanExports(doc);

  const fs::path out(folder.out);
  geometry::writeFolderAtomically(out, [&](const fs::path& tmp) {
    geometry::writeTextFile(tmp / "mission.yaml", folder.mission_yaml);
    for (const auto& [name, text] : planner::missionFiles(doc)) {
      geometry::writeTextFile(tmp / name, text);
    }
    geometry::writeTextFile(tmp / "metrics.json", planner::metricsToJson(result).dump(2) + "\n");
    for (const auto& f : exports.files) geometry::writeTextFile(tmp / f.name, f.text);
    geometry::writeTextFile(tmp / "paths.png", std::string(png.begin(), png.end()));
    geometry::writeTextFile(tmp / "posterior.png",
                            std::string(posterior_png.begin(), posterior_png.end()));
    for (const auto& [name, plot] : missionPlots(result)) {
      geometry::writeTextFile(tmp / name, std::string(plot.begin(), plot.end()));
    }
    geometry::writeGeoTiff(tmp / "posterior.tif", posterior);
    for (const auto& [name, text] : folder.extra_files) {
      fs::create_directories((tmp / name).parent_path());
      geometry::writeTextFile(tmp / name, text);
    }
    for (const auto& [name, grid] : folder.extra_rasters) {
      fs::create_directories((tmp / name).parent_path());
      geometry::writeGeoTiff(tmp / name, grid);
    }
  });
  std::string warnings = terrainClearanceWarning(result, map, terrain);
  if (!exports.problem.empty())
    warnings += "deroa: warning: not exported: " + exports.problem + "\n";
  if (folder.quiet) return warnings;
  std::cout << planner::summaryText(result);
  std::cerr << warnings;
  std::cout << "wrote " << (out / "mission.json").string()
            << ", mission.yaml, metrics.json, map.json, paths.png, posterior.png, "
               "plot-*.png, posterior.tif";
  for (const auto& f : exports.files) std::cout << ", " << f.name;
  if (!folder.extra_files.empty()) std::cout << ", history/";
  std::cout << "\n";
  return "";
}

}  // namespace deroa::cli
