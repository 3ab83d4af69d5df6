// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace deroa::mapbuild {

/// A vector layer: a file (GeoJSON, Shapefile, GeoPackage, ... any OGR format), optionally one
/// named layer of it and an OGR SQL attribute filter.
struct VectorSource {
  std::filesystem::path path;  ///< resolved against the YAML file's folder
  std::string layer;           ///< "" = the file's only (or first) layer
  std::string where;           ///< OGR attribute filter, "" = all features
  std::string yaml_key{};      ///< its key in region.yaml for messages ("layers.roads"), or ""
};

/// A continuous raster factor (vegetation or shelter cover).
struct RasterSource {
  std::filesystem::path path;
  int band = 1;
  /// Values mapped linearly onto [0,1] (clamped): [lo, hi]. Absent = the layer's own min..max
  /// inside the region.
  std::optional<std::array<double, 2>> range;
  double nodata_fill = 0.0;  ///< factor value [0,1] for nodata cells
};

/// Slope in degrees (or percent) as a raster, instead of a DEM.
struct SlopeSource {
  std::filesystem::path path;
  int band = 1;
  bool percent = false;  ///< units: percent (rise/run·100) instead of degrees
};

struct DemSource {
  std::filesystem::path path;
  int band = 1;
};

/// Factor values of one land-cover class.
struct CoverValues {
  double vegetation = 0.0;  ///< [0,1]
  double shelter = 0.0;     ///< [0,1]
};

/// A categorical land-cover raster reclassified into the vegetation and shelter factors.
struct LandcoverSource {
  std::filesystem::path path;
  int band = 1;
  std::map<int, CoverValues> classes;  ///< every class present in the region must be listed
};

struct NoFlySource {
  VectorSource vector;
  double buffer_m = 0.0;  ///< safety margin grown around every polygon [m]
};

/// Building footprints with a height attribute, extruded on top of the terrain model.
struct BuildingSource {
  VectorSource vector;
  std::string height_field = "height";  ///< numeric attribute: height above ground [m], > 0
};

/// The terrain voxel model (terrain.bt, OctoMap) for line of sight. Built when a DEM is given,
/// unless `terrain: false` or `terrain: {enabled: false}`.
struct TerrainConfig {
  bool enabled = true;
  std::optional<double> resolution_m;  ///< voxel edge [m]; unset = the DEM's own cell size
  double max_memory_mb = 2048.0;       ///< refuse trees estimated above this [MiB]
  std::optional<BuildingSource> buildings;
};

/// Fusion weights of Eq. 2 (ω_r, ω_s, ω_c, ω_v); ≥ 0, summing to 1.
struct FusionWeights {
  double road = 0.7;
  double flatness = 0.1;
  double shelter = 0.1;
  double vegetation = 0.1;
};

/// The whole of region.yaml. Every field has a documented default (see mapbuild/README.md).
struct RegionConfig {
  std::filesystem::path file;  ///< the YAML file itself (for messages and the manifest)
  std::string name;            ///< region name, default: the YAML file's folder name

  std::string crs;  ///< "EPSG:32631", WKT, PROJ string; "" = the CRS of `extent_of`
  std::optional<std::array<double, 4>> extent;  ///< [xmin, ymin, xmax, ymax] in `crs` [m]
  std::string extent_of;  ///< layer key (roads, dem, slope, ...) whose extent is the region
  double cell_size_m = 1000.0;

  std::optional<VectorSource> roads;
  std::optional<DemSource> dem;
  std::optional<SlopeSource> slope;
  std::optional<RasterSource> vegetation;
  std::optional<RasterSource> shelter;
  std::optional<LandcoverSource> landcover;
  std::optional<NoFlySource> no_fly;

  double sigma_m = 2500.0;         ///< Gaussian buffer σ [m]; `radius_m: r` sets σ = r / 2
  std::optional<double> radius_m;  ///< as given in the YAML, for the manifest
  double halo_sigmas = 4.0;        ///< roads this many σ outside the region still count
  /// How Eq. 1 is mapped onto [0,1]: "line" multiplies by √(2π)·σ (so a cell on an isolated
  /// straight road gets 1) and clamps at 1; "max" divides by the maximum over the region.
  std::string normalize = "line";
  double max_slope_deg = 30.0;  ///< flatness p_s = 1 − slope / max_slope, clamped to [0,1]
  FusionWeights weights;
  /// Factors without a layer, dropped on purpose. With a 'weights' section, a dropped factor
  /// not listed in it has weight 0 (not its default); the weights are renormalized at build.
  std::vector<std::string> drop_factors;
  TerrainConfig terrain;  ///< `terrain:` section (needs layers.dem)

  std::int64_t max_cells = 2'000'000'000;  ///< refuse larger grids
  /// Refuse builds whose estimated peak memory exceeds this [GB]; 0 = 80 % of physical memory.
  double max_memory_gb = 0.0;
};

/// Loads and checks region.yaml. Unknown keys, wrong types and out-of-range values throw
/// InputError naming the file, line and key.
RegionConfig loadRegionConfig(const std::filesystem::path& yaml);

}  // namespace deroa::mapbuild
