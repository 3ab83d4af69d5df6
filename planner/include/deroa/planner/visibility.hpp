// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <memory>
#include <unordered_map>
#include <vector>

#include "deroa/geometry/grid_spec.hpp"

namespace deroa::planner {

/// Line of sight from a UAV flying over a cell to the ground point of another cell, at the
/// mission's altitude (the implementation fixes altitude and its reference, AGL or AMSL).
/// The planner does not know how it is answered: the CLI fills it from the bundle's terrain
/// model (geometry::TerrainModel, OctoMap), so the planner links neither OctoMap nor mapbuild.
class LineOfSight {
 public:
  virtual ~LineOfSight() = default;
  /// True when the ground point of `target` can be seen from the UAV above `uav`.
  virtual bool visible(geometry::Cell uav, geometry::Cell target) const = 0;
};

/// Memoized line of sight: each (UAV cell, target offset) pair is asked of `source` once.
///
/// Per UAV cell a block of (2·reach + 1)² two-bit states (unknown / visible / hidden) is
/// allocated on the first query from that cell, so memory grows with the cells the fleet and
/// its candidate plans actually reach, never with the whole map squared. Targets farther than
/// `reach_cells` (Chebyshev) from the UAV go to `source` uncached. Shared by every UAV of a
/// mission (altitude is fixed per mission). Not thread-safe (the planner is single-threaded).
class VisibilityCache final : public LineOfSight {
 public:
  VisibilityCache(std::shared_ptr<const LineOfSight> source,
                  const geometry::GridSpec& spec,
                  int reach_cells);

  bool visible(geometry::Cell uav, geometry::Cell target) const override;

  std::int64_t queries() const { return queries_; }      ///< calls to visible()
  std::int64_t rayCasts() const { return ray_casts_; }   ///< calls passed on to the source
  std::int64_t cachedCells() const { return cached_cells_; }  ///< UAV cells with a block

 private:
  std::shared_ptr<const LineOfSight> source_;
  int rows_ = 0;
  int cols_ = 0;
  int reach_ = 0;
  int side_ = 1;
  std::uint8_t* blockOf(geometry::Cell uav) const;

  // Per UAV cell, 2 bits per pair: dense for grids up to 2^24 cells, hashed beyond.
  mutable std::vector<std::unique_ptr<std::uint8_t[]>> dense_;
  mutable std::unordered_map<std::int64_t, std::unique_ptr<std::uint8_t[]>> sparse_;
  bool use_dense_ = true;
  mutable std::int64_t queries_ = 0;
  mutable std::int64_t ray_casts_ = 0;
  mutable std::int64_t cached_cells_ = 0;
};

}  // namespace deroa::planner
