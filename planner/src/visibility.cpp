// SPDX-License-Identifier: MIT
#include "deroa/planner/visibility.hpp"

#include <algorithm>

namespace deroa::planner {

VisibilityCache::VisibilityCache(std::shared_ptr<const LineOfSight> source,
                                 const geometry::GridSpec& spec, int reach_cells)
    : source_(std::move(source)),
      rows_(spec.rows),
      cols_(spec.cols),
      reach_(std::max(0, reach_cells)),
      side_(2 * std::max(0, reach_cells) + 1) {
  const std::int64_t cells = static_cast<std::int64_t>(std::max(0, rows_)) * std::max(0, cols_);
  use_dense_ = cells <= (std::int64_t{1} << 24);
  if (use_dense_) {
    dense_.resize(static_cast<std::size_t>(cells));
  }
}

std::uint8_t* VisibilityCache::blockOf(geometry::Cell uav) const {
  const std::int64_t i = static_cast<std::int64_t>(uav.row) * cols_ + uav.col;
  std::unique_ptr<std::uint8_t[]>& block =
      use_dense_ ? dense_[static_cast<std::size_t>(i)] : sparse_[i];
  if (!block) {
    const std::size_t pairs = static_cast<std::size_t>(side_) * static_cast<std::size_t>(side_);
    block = std::make_unique<std::uint8_t[]>((pairs + 3) / 4);  // value-initialized: unknown
    ++cached_cells_;
  }
  return block.get();
}

/// No source: everything is visible. Otherwise a UAV off the grid or a target beyond reach:
/// asked of the source every time.
bool VisibilityCache::From::uncached(geometry::Cell target) const {
  if (!cache_->source_) {
    return true;
  }
  ++cache_->ray_casts_;
  return cache_->source_->visible(uav_, target);
}

bool VisibilityCache::visible(geometry::Cell uav, geometry::Cell target) const {
  return from(uav).visible(target);
}

}  // namespace deroa::planner
