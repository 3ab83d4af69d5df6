// SPDX-License-Identifier: MIT
#include "deroa/mapbuild/terrain_build.hpp"

#include <cmath>
#include <limits>
#include <sstream>

#include "deroa/geometry/error.hpp"
#include "deroa/geometry/format.hpp"
#include "deroa/geometry/input_file.hpp"
#include "deroa/mapbuild/factors.hpp"
#include "deroa/mapbuild/layer_reader.hpp"

#include "dem_checks.hpp"

namespace deroa::mapbuild {

namespace fs = std::filesystem;
using geometry::GridSpec;
using geometry::Raster;
using nlohmann::json;

namespace {

constexpr double kMiB = 1024.0 * 1024.0;

// The elevation band (see buildTerrain), with its cells that had no DEM data.
struct ElevationBand {
  Raster<float> band;
  MissingCells missing;
  double highest = 0.0;
};

ElevationBand elevationBand(const DemSource& dem, const GridSpec& spec) {
  // The highest DEM value in each cell, and the region's highest where the DEM has no data:
  // exporters keep legs above this ground, so it must never be lower than the real one.
  ElevationBand e{readRasterOnGrid(dem.path, dem.band, spec, Resampling::Max), {}, 0.0};
  e.highest = finiteRange(e.band).second;
  if (std::isnan(e.highest)) {
    throw InputError(dem.path.string(), "has no elevation data inside the region");
  }
  e.missing = missingCells(e.band, layerExtent(dem.path, spec.crs_wkt).box);
  fillNaN(e.band, static_cast<float>(e.highest));
  return e;
}

}  // namespace

BuiltTerrain buildTerrain(const RegionConfig& cfg, const GridSpec& map_spec) {
  BuiltTerrain out;
  if (!cfg.dem) {
    return out;
  }
  const std::string source = cfg.file.string();
  const detail::DemCheck check = detail::checkDemValues(*cfg.dem, map_spec);
  if (!check.note.empty()) out.notes.push_back(check.note);
  ElevationBand e = elevationBand(*cfg.dem, map_spec);
  out.elevation = std::move(e.band);
  out.parameters = {{"single_cell_spikes", check.spikes},
                    {"void_cells", e.missing.voids},
                    {"cells_outside_dem", e.missing.outside},
                    {"cells_without_data_set_to_m", e.highest}};
  if (e.missing.total() > 0) {
    const long filled = e.missing.total();
    out.notes.push_back(
        "elevation: " + describeMissing(e.missing, cfg.dem->path.filename().string()) + " (" +
        geometry::formatNumber(100.0 * filled / static_cast<double>(map_spec.cellCount()), 4) +
        " % of " + std::to_string(map_spec.cellCount()) +
        ") have no DEM data: set to the region's highest "
        "elevation, " +
        geometry::formatNumber(e.highest, 4) +
        " m, so that exported legs stay above the real ground; "
        "fill voids (gdal_fillnodata.py) or use a DEM that covers the region");
  }
  const TerrainConfig& tc = cfg.terrain;
  if (!tc.enabled) {
    return out;
  }
  const double native = nativeCellSizeIn(cfg.dem->path, map_spec.crs_wkt);
  const double res = tc.resolution_m.value_or(native);
  GridSpec tspec = map_spec;
  tspec.cell_size = res;
  const double cols = std::ceil(map_spec.width() / res - 1e-9);
  const double rows = std::ceil(map_spec.height() / res - 1e-9);
  const auto budget = static_cast<std::int64_t>(tc.max_memory_mb * kMiB);
  // Every column holds at least one voxel: refuse before reading the DEM at that resolution.
  const double columns = rows * cols;
  const double lower = columns > 1e15 ? 1e300
                                      : static_cast<double>(geometry::TerrainModel::memoryForVoxels(
                                            static_cast<std::int64_t>(columns)));
  if (lower > static_cast<double>(budget) || rows >= 65536 || cols >= 65536) {
    throw InputError(source, "terrain.resolution_m " + geometry::formatNumber(res, 4) +
                                 " m gives " + geometry::formatNumber(rows, 4) + " x " +
                                 geometry::formatNumber(cols, 4) + " voxel columns, at least " +
                                 geometry::formatNumber(lower / kMiB, 4) +
                                 " MiB of terrain model (over terrain.max_memory_mb = " +
                                 geometry::formatNumber(tc.max_memory_mb, 4) +
                                 ", or over OctoMap's 65535 voxels per axis); use a coarser "
                                 "terrain.resolution_m");
  }
  tspec.cols = static_cast<int>(cols);
  tspec.rows = static_cast<int>(rows);
  const Raster<float> heights =
      readRasterOnGrid(cfg.dem->path, cfg.dem->band, tspec,
                       res < native ? Resampling::Bilinear : Resampling::Average);
  std::vector<geometry::Building> buildings;
  if (tc.buildings) {
    buildings = readBuildings(*tc.buildings, map_spec.crs_wkt,
                              {map_spec.minX(), map_spec.minY(), map_spec.maxX(), map_spec.maxY()});
  }
  const geometry::TerrainEstimate est = geometry::TerrainModel::estimate(heights);
  auto model = std::make_shared<geometry::TerrainModel>(
      geometry::TerrainModel::build(heights, buildings, budget, source + ": terrain"));
  const geometry::TerrainGeoref& g = model->georef();
  out.manifest = {
      {"file", "terrain.bt"},
      {"format", "OctoMap OcTree binary (.bt); x, y relative to origin, z = elevation AMSL [m]"},
      {"resolution_m", g.resolution_m},
      {"origin", {g.origin.x(), g.origin.y()}},
      {"extent", {g.extent[0], g.extent[1], g.extent[2], g.extent[3]}},
      {"rows", tspec.rows},
      {"cols", tspec.cols},
      {"z_range", {model->minZ(), model->maxZ()}},
      {"node_count", model->nodeCount()},
      {"memory_bytes", model->memoryBytes()},
      {"estimated_voxels_before_pruning", est.voxels},
      {"dem_resampling", res < native ? "bilinear" : "average"},
      {"buildings", buildings.size()},
      {"surface",
       "cell-constant heights rounded to whole voxels; each column filled down to "
       "the lowest of its 8 neighbours"}};
  if (tc.buildings) {
    out.manifest["buildings_source"] = {{"path", tc.buildings->vector.path.string()},
                                        {"sha256", sha256File(tc.buildings->vector.path)},
                                        {"height_field", tc.buildings->height_field}};
  }
  out.model = std::move(model);
  return out;
}

geometry::TerrainGeoref terrainGeoref(const json& t, const std::string& crs_wkt,
                                      const std::string& manifest_source) {
  geometry::TerrainGeoref g;
  try {
    g.resolution_m = t.at("resolution_m").get<double>();
    const auto& o = t.at("origin");
    g.origin = {o.at(0).get<double>(), o.at(1).get<double>()};
    const auto& e = t.at("extent");
    for (std::size_t i = 0; i < 4; ++i) g.extent[i] = e.at(i).get<double>();
  } catch (const json::exception& e) {
    throw InputError(manifest_source,
                     std::string("'terrain' section is incomplete (") + e.what() + ")");
  }
  if (!(g.resolution_m > 0.0)) {
    throw InputError(manifest_source, "'terrain.resolution_m' must be > 0");
  }
  g.crs_wkt = crs_wkt;
  return g;
}

geometry::TerrainModel readBundleTerrain(const fs::path& dir, const json& manifest,
                                         const std::string& crs_wkt) {
  const fs::path mf = dir / "manifest.json";
  if (!manifest.is_object() || !manifest.contains("terrain") || manifest["terrain"].is_null()) {
    throw InputError(mf.string(), "has no 'terrain' section (the bundle has no terrain model)");
  }
  const json& t = manifest["terrain"];
  const fs::path bt = dir / t.value("file", std::string("terrain.bt"));
  geometry::requireRegularFile(bt, "an OctoMap file",
                               "missing: the manifest lists a terrain model");
  return geometry::TerrainModel::load(bt, terrainGeoref(t, crs_wkt, mf.string()));
}

}  // namespace deroa::mapbuild
