// SPDX-License-Identifier: MIT
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

#include "deroa/geometry/layered_grid.hpp"
#include "deroa/geometry/polygon.hpp"
#include "deroa/geometry/terrain.hpp"

namespace deroa::mapbuild {

/// Band names of a built bundle, in band order.
inline const std::vector<std::string> kBundleBands = {"prior",   "road_buffer", "flatness",
                                                      "shelter", "vegetation",  "obstacle"};
/// Optional bands after those, in this order: the history factor, the last-known-position
/// factor and the prior-layer factor (layers.prior converted to p) [0, 1] when region.yaml
/// gives them, and the highest ground elevation per cell [m AMSL] when it gives a DEM.
inline const std::string kHistoryBand = "history";
inline const std::string kLastKnownBand = "last_known";
inline const std::string kPriorLayerBand = "prior_layer";
inline const std::string kElevationBand = "elevation";
/// With a search area (layers.search_area, map import --search-area): 1 inside, 0 outside; its
/// polygons are search_area.geojson.
inline const std::string kSearchAreaBand = "search_area";

/// A map bundle: the directory `deroa map build` writes and `deroa plan` reads.
///
///   X.map/layers.tif        Float32 GeoTIFF, one named band per layer (prior, ..., obstacle)
///   X.map/obstacles.geojson obstacle polygons (no-fly zones after buffering), in the map CRS
///   X.map/manifest.json     inputs with checksums, parameters, statistics; the grid, and
///                           the size and SHA-256 of layers.tif and terrain.bt
///   X.map/preview.png       the prior, colour-mapped, with roads and obstacles drawn
///   X.map/terrain.bt        optional terrain voxel model (OctoMap), georeferenced by the
///                           manifest's "terrain" section (see terrain_build.hpp)
///
/// Every band has the grid's spec; "prior" ∈ [0,1]; "obstacle" ∈ {0,1} and prior = 0 there.
struct MapBundle {
  geometry::LayeredGrid layers;
  std::vector<geometry::Polygon> obstacles;  ///< in the grid CRS [m]
  nlohmann::json manifest;
  /// Written as terrain.bt when set (its size and SHA-256 go into manifest "terrain").
  std::shared_ptr<const geometry::TerrainModel> terrain = nullptr;
  /// Set by readBundle when the bundle has a terrain model; load it with readBundleTerrain.
  std::optional<std::filesystem::path> terrain_bt = std::nullopt;
  /// The search area's polygons [m, grid CRS]; empty = the whole map (no band search_area).
  std::vector<geometry::Polygon> search_area{};
};

/// The manifest's "grid" section: CRS name, origin, cell size, rows, cols, extent.
nlohmann::json gridRecord(const geometry::GridSpec& spec);

/// Writes the bundle directory atomically (temporary sibling, then rename over `dir`). The
/// manifest written is `bundle.manifest` with "grid" (gridRecord) and "layers" (size and
/// SHA-256 of layers.tif) set, and the size and SHA-256 of terrain.bt in "terrain".
/// `preview_png` is the encoded preview image; empty writes none.
void writeBundle(const std::filesystem::path& dir, const MapBundle& bundle,
                 const std::vector<unsigned char>& preview_png);

/// Reads and validates a bundle: the "prior" and "obstacle" bands must exist, contain no NaN,
/// and hold values in [0,1] and {0,1}; the manifest's grid must be layers.tif's (size,
/// geotransform, CRS); layers.tif and terrain.bt must have the size and SHA-256 the manifest
/// records (bundles from before it recorded them for layers.tif pass on the other checks); the
/// terrain model's georeference must cover the grid. Throws InputError naming the file and the
/// problem.
MapBundle readBundle(const std::filesystem::path& dir);

}  // namespace deroa::mapbuild
