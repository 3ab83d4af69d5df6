// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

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

/// What a probability raster's values are (map import's --prior-kind, layers.prior.kind).
enum class PriorKind {
  /// The probability that a target is in the cell, each in [0, 1] (deroa's prior p).
  Existence,
  /// Probability of area: the share of the target's location probability in the cell (summing
  /// to 1), or any non-negative weights. Read as p = m / max m: the same relative map scaled
  /// to a peak of 1, so Eq. 9 (which normalizes p to one target) is unchanged and the
  /// high-probability threshold τ marks the cells of at least τ times the peak density.
  Mass,
};

/// layers.prior: a probability map made by another tool (e.g. a lost-person model), one
/// factor of the fusion.
struct PriorLayerSource {
  std::filesystem::path path;
  int band = 1;
  PriorKind kind = PriorKind::Existence;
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

/// One history layer: where targets went (tracks) or were seen (sightings) before, turned into
/// a kernel density with its own σ and, optionally, a time decay.
struct HistoryLayer {
  enum class Kind { Tracks, Sightings };
  Kind kind = Kind::Sightings;
  VectorSource vector;
  double sigma_m = 250.0;  ///< Gaussian kernel σ [m]
  double weight = 1.0;     ///< its share of the history factor (relative to the other layers)
  /// Weight halves every half-life before history.as_of [s]; unset = no decay (times unread).
  std::optional<double> half_life_s;
  std::string time_field = "time";  ///< a feature's time (ISO 8601 or an OGR date-time)
  /// A track's time per vertex: a list attribute (GeoJSON `coordTimes`); GPX tracks carry
  /// theirs in <trkpt><time>.
  std::string vertex_times_field = "coordTimes";
  std::string weight_field;  ///< a numeric attribute ≥ 0 multiplying the feature; "" = 1
  /// Unix time [s] given to features without a time when the layer decays; unset = an error.
  std::optional<double> default_time_s;
};

struct HistoryConfig {
  std::optional<double> as_of_s;     ///< history.as_of as Unix time [s]: when the decay is 0
  std::vector<HistoryLayer> layers;  ///< empty = no history factor
};

/// The last known position (initial planning point) of a missing subject and how far such
/// subjects are found from it (distance rings from a category of lost-person statistics).
struct LastKnownConfig {
  std::optional<Eigen::Vector2d> xy;                      ///< [m, grid CRS], or
  std::optional<std::array<double, 2>> lat_lon;           ///< [deg, WGS 84]
  std::optional<double> time_s;                           ///< when the subject was there, Unix [s]
  std::string category;                                   ///< row of the table, e.g. "hiker"
  std::string terrain;                                    ///< e.g. "temperate-mountainous"
  std::vector<double> radii_m;                            ///< instead of a category: ring radii [m]
  std::vector<double> quantiles{0.25, 0.50, 0.75, 0.95};  ///< the shares found within radii_m
  std::filesystem::path table;  ///< a table extending the built-in one; "" = built-in only
};

/// How the factors make the prior.
enum class Combine {
  Sum,  ///< Eq. 2: Σ ω_f·p_f, the weights summing to 1
  /// Independent evidence: the distance rings (how far) and the prior layer times Eq. 2 of the
  /// other factors (where), renormalized to 1 at the best enterable cell
  Product,
};

/// Fusion weights (ω_r, ω_s, ω_c, ω_v of Eq. 2, and the history, last-known and prior-layer
/// factors); ≥ 0. With Combine::Sum they sum to 1; with Combine::Product last_known and prior
/// are the exponents of the rings and of the prior layer, and the others are renormalized among
/// themselves.
struct FusionWeights {
  double road = 0.7;
  double flatness = 0.1;
  double shelter = 0.1;
  double vegetation = 0.1;
  double history = 0.0;
  double last_known = 0.0;
  double prior{0.0};  ///< ω_p of layers.prior; 0 without one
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
  /// layers.search_area: polygons outside of which nothing is searched or counted.
  std::optional<VectorSource> search_area;
  /// layers.prior: a probability raster (existence or mass) fused as the factor p_prior.
  std::optional<PriorLayerSource> prior{};
  HistoryConfig history;                      ///< `history:` section
  std::optional<LastKnownConfig> last_known;  ///< `last_known:` section

  double sigma_m = 2500.0;         ///< Gaussian buffer σ [m]; `radius_m: r` sets σ = r / 2
  std::optional<double> radius_m;  ///< as given in the YAML, for the manifest
  double halo_sigmas = 4.0;        ///< roads this many σ outside the region still count
  /// How Eq. 1 is mapped onto [0,1]: "line" multiplies by √(2π)·σ (so a cell on an isolated
  /// straight road gets 1) and clamps at 1; "max" divides by the maximum over the region.
  std::string normalize = "line";
  double max_slope_deg = 30.0;  ///< flatness p_s = 1 − slope / max_slope, clamped to [0,1]
  FusionWeights weights;
  Combine combine = Combine::Sum;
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
