// SPDX-License-Identifier: MIT
#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "deroa/geometry/raster.hpp"
#include "deroa/geometry/terrain.hpp"
#include "deroa/mapbuild/config.hpp"

namespace deroa::mapbuild {

/// The bundle's terrain products: the voxel model (terrain.bt) and the map-grid elevation band.
struct BuiltTerrain {
  std::shared_ptr<const geometry::TerrainModel> model;  ///< null when terrain is off
  geometry::Raster<float> elevation;  ///< highest ground elevation per map cell [m AMSL], no NaN
  nlohmann::json manifest;            ///< the manifest's "terrain" section (null when off)
  nlohmann::json parameters;          ///< the manifest's parameters.elevation: DEM checks, fills
  std::vector<std::string> notes;     ///< things the user should know (spikes, voids filled)
};

/// Checks the DEM's values inside the region (values outside Earth's range of elevations are
/// an InputError, single-cell spikes a note) and builds the elevation band from `cfg.dem` on
/// the map grid (the highest DEM value per cell; voids and cells outside the DEM take the
/// region's highest, so clearances are never overstated) and, unless `cfg.terrain.enabled` is
/// false, the terrain voxel model on a grid of `terrain.resolution_m` cells (default: the DEM's own
/// cell size) aligned with the map grid, with `terrain.buildings` extruded on top.
/// Bad input throws InputError naming the file and key: a DEM without CRS or with only
/// nodata, buildings without a positive height, or a model whose estimated memory exceeds
/// `terrain.max_memory_mb` (checked before the tree is built, with the estimate in the message).
BuiltTerrain buildTerrain(const RegionConfig& cfg, const geometry::GridSpec& map_spec);

/// The georeference of a bundle's terrain.bt from its manifest "terrain" section.
/// Throws InputError naming `manifest_source` when the section is incomplete.
geometry::TerrainGeoref terrainGeoref(const nlohmann::json& terrain_section,
                                      const std::string& crs_wkt,
                                      const std::string& manifest_source);

/// Loads `<bundle>/terrain.bt` with the georeference of the bundle's manifest, for a bundle
/// that readBundle accepted (it checks the file's SHA-256 and georeference against the
/// manifest and the grid). Throws InputError when the manifest lacks the "terrain" section or
/// the file does not load.
geometry::TerrainModel readBundleTerrain(const std::filesystem::path& bundle_dir,
                                         const nlohmann::json& manifest,
                                         const std::string& crs_wkt);

}  // namespace deroa::mapbuild
