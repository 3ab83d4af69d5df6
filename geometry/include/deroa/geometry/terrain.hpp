// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "deroa/geometry/polygon.hpp"
#include "deroa/geometry/raster.hpp"

namespace deroa::geometry {

/// A building footprint extruded on top of the terrain.
struct Building {
  Polygon footprint;      ///< grid CRS [m]
  double height_m = 0.0;  ///< above the ground [m], > 0
};

/// Where the voxel model sits in the world. OctoMap stores float coordinates, so the tree holds
/// `world − origin`: x, y relative to a voxel-aligned point near the grid centre, z absolute
/// (elevations [m] AMSL, |z| < a few km, are exact enough in float).
///
///   voxel (kx, ky, kz) covers world x ∈ [ox + kx·s, ox + (kx+1)·s), y likewise, z ∈ [kz·s, ...)
///   terrain grid cell (r, c) is exactly one voxel column (cell size = voxel size s)
struct TerrainGeoref {
  Eigen::Vector2d origin{0.0, 0.0};  ///< world x, y of octree coordinate (0, 0) [m, grid CRS]
  double resolution_m = 0.0;         ///< voxel edge s [m]
  std::array<double, 4> extent{};    ///< [xmin, ymin, xmax, ymax] of the terrain grid [m]
  std::string crs_wkt;               ///< the grid CRS (not stored in the .bt)
};

/// Size of a terrain tree before it is built.
struct TerrainEstimate {
  std::int64_t voxels = 0;        ///< occupied voxels to insert (surface + fill)
  std::int64_t memory_bytes = 0;  ///< estimated peak tree memory [bytes]
};

/// A voxel model of the terrain surface (OctoMap OcTree) for line-of-sight queries.
///
/// Heights are cell-constant over the terrain grid (cell = voxel column) and rounded to whole
/// voxels: voxel kz of a column is occupied when its centre lies below the ground, so the
/// modelled surface is round(h/s)·s (error ≤ s/2). Each column is filled from its surface down
/// to the lowest surface of its 8 neighbours, which is all a ray needs: a ray can only enter a
/// column sideways above a neighbour's surface. Cells without a height (NaN) have no voxels.
class TerrainModel {
 public:
  TerrainModel();
  ~TerrainModel();
  TerrainModel(TerrainModel&&) noexcept;
  TerrainModel& operator=(TerrainModel&&) noexcept;

  /// Voxel count and memory of the tree `build` would make from these heights [m].
  static TerrainEstimate estimate(const Raster<float>& heights);

  /// Estimated peak tree memory for `voxels` occupied voxels [bytes] (used by `estimate`; a grid
  /// of n columns needs at least n voxels, which bounds a model before its DEM is read).
  static std::int64_t memoryForVoxels(std::int64_t voxels);

  /// Builds the model from ground heights [m AMSL] on `heights.spec()` (voxel edge = cell size)
  /// with buildings extruded on top (a cell a footprint touches rises by the tallest building
  /// there). Throws InputError naming `source` when the estimated memory exceeds
  /// `max_memory_bytes` (the estimate is in the message), when no height is valid, or when the
  /// grid is too large for the 16-level octree (65 536 voxels per axis).
  static TerrainModel build(const Raster<float>& heights, const std::vector<Building>& buildings,
                            std::int64_t max_memory_bytes, const std::string& source);

  /// True when the segment from `eye` to `ground_point` (world x, y [m, grid CRS], z [m AMSL])
  /// meets no occupied voxel. The ground point is lifted by half a voxel (plus 1 mm) so that
  /// it does not hit its own column. An eye inside the terrain sees nothing.
  bool isVisible(const Eigen::Vector3d& eye, const Eigen::Vector3d& ground_point) const;

  /// Top of the highest occupied voxel of the column at `xy` [m AMSL]; nullopt when the column
  /// is empty or outside the model.
  std::optional<double> surfaceHeight(const Eigen::Vector2d& xy) const;

  /// Writes the tree as an OctoMap binary file (.bt), atomically. Throws deroa::Error.
  void save(const std::filesystem::path& bt) const;

  /// Reads a .bt written by `save`, with the georeference kept beside it (the manifest).
  /// Throws InputError naming the file when it is missing, not an OcTree, or its resolution
  /// differs from the georeference.
  static TerrainModel load(const std::filesystem::path& bt, const TerrainGeoref& georef);

  const TerrainGeoref& georef() const;
  std::size_t nodeCount() const;    ///< all tree nodes (inner + leaves)
  std::size_t memoryBytes() const;  ///< OctoMap's own memory account [bytes]
  double minZ() const;              ///< lowest occupied voxel bottom [m]
  double maxZ() const;              ///< highest occupied voxel top [m]
  bool empty() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace deroa::geometry
