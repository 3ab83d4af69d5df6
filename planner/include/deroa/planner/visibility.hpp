// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <cstdlib>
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
  /// True when the ground point of `target` can be seen from the UAV above `uav`. Called from
  /// two threads at once when `auto` plans two candidates on one map, so it must not change
  /// shared state (the memo, VisibilityCache, is per mission).
  virtual bool visible(geometry::Cell uav, geometry::Cell target) const = 0;
};

/// Memo states of a (UAV cell, target offset) pair, two bits each.
inline constexpr std::uint8_t kUnknownSight = 0;
inline constexpr std::uint8_t kVisibleSight = 1;
inline constexpr std::uint8_t kHiddenSight = 2;

/// Memoized line of sight: each (UAV cell, target offset) pair is asked of `source` once.
///
/// Per UAV cell a block of (2·reach + 1)² two-bit states (unknown / visible / hidden) is
/// allocated on the first query from that cell, so memory grows with the cells the fleet and
/// its candidate plans actually reach, never with the whole map squared. Targets farther than
/// `reach_cells` (Chebyshev) from the UAV go to `source` uncached. Shared by every UAV of a
/// mission (altitude is fixed per mission). Not thread-safe (the planner is single-threaded).
class VisibilityCache final : public LineOfSight {
 public:
  VisibilityCache(std::shared_ptr<const LineOfSight> source, const geometry::GridSpec& spec,
                  int reach_cells);

  bool visible(geometry::Cell uav, geometry::Cell target) const override;

  /// The line of sight from one UAV cell, for loops over the cells around it (a footprint):
  /// the same answers and counts as visible(uav, target), without a virtual call per cell and
  /// with the UAV cell's memo block found once.
  class From {
   public:
    bool visible(geometry::Cell target) {
      return visible(target, cache_->memoIndex(target.row - uav_.row, target.col - uav_.col));
    }
    /// The same, with `memo_index` = memoIndex(target − UAV cell) computed by the caller.
    bool visible(geometry::Cell target, int memo_index);

   private:
    friend class VisibilityCache;
    From(const VisibilityCache& cache, geometry::Cell uav)
        : cache_(&cache),
          uav_(uav),
          memo_(cache.source_ && uav.row >= 0 && uav.row < cache.rows_ && uav.col >= 0 &&
                uav.col < cache.cols_) {}
    bool uncached(geometry::Cell target) const;
    const VisibilityCache* cache_;
    geometry::Cell uav_;
    bool memo_;                      // a source, and the UAV cell on the grid
    std::uint8_t* block_ = nullptr;  // found on the first query that uses the memo
  };
  From from(geometry::Cell uav) const { return From(*this, uav); }

  /// Where the pair (UAV cell, UAV cell + (drow, dcol)) sits in a UAV cell's memo block, or −1
  /// for targets beyond reach (never memoized).
  int memoIndex(int drow, int dcol) const {
    if (std::abs(drow) > reach_ || std::abs(dcol) > reach_) {
      return -1;
    }
    return (drow + reach_) * side_ + (dcol + reach_);
  }

  std::int64_t queries() const { return queries_; }           ///< calls to visible()
  std::int64_t rayCasts() const { return ray_casts_; }        ///< calls passed on to the source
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

inline bool VisibilityCache::From::visible(geometry::Cell target, int memo_index) {
  ++cache_->queries_;
  if (!memo_ || memo_index < 0) {
    return uncached(target);
  }
  if (block_ == nullptr) {
    block_ = cache_->blockOf(uav_);
  }
  const auto k = static_cast<std::size_t>(memo_index);
  std::uint8_t& byte = block_[k / 4];
  const int shift = static_cast<int>(k % 4) * 2;
  const auto state = static_cast<std::uint8_t>((byte >> shift) & 3U);
  if (state != kUnknownSight) {
    return state == kVisibleSight;
  }
  ++cache_->ray_casts_;
  const bool v = cache_->source_->visible(uav_, target);
  byte = static_cast<std::uint8_t>(byte | ((v ? kVisibleSight : kHiddenSight) << shift));
  return v;
}

}  // namespace deroa::planner
