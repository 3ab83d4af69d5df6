// SPDX-License-Identifier: MIT
#include "deroa/planner/visibility.hpp"

#include <algorithm>
#include <cstdlib>

namespace deroa::planner {

namespace {
constexpr std::uint8_t kUnknown = 0;
constexpr std::uint8_t kVisible = 1;
constexpr std::uint8_t kHidden = 2;
}  // namespace

VisibilityCache::VisibilityCache(std::shared_ptr<const LineOfSight> source,
                                 const geometry::GridSpec& spec,
                                 int reach_cells)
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

bool VisibilityCache::visible(geometry::Cell uav, geometry::Cell target) const {
  ++queries_;
  const int dr = target.row - uav.row;
  const int dc = target.col - uav.col;
  if (!source_) {
    return true;
  }
  if (std::abs(dr) > reach_ || std::abs(dc) > reach_ || uav.row < 0 || uav.row >= rows_ ||
      uav.col < 0 || uav.col >= cols_) {
    ++ray_casts_;
    return source_->visible(uav, target);
  }
  std::uint8_t* block = blockOf(uav);
  const std::size_t k = static_cast<std::size_t>(dr + reach_) * static_cast<std::size_t>(side_) +
                        static_cast<std::size_t>(dc + reach_);
  std::uint8_t& byte = block[k / 4];
  const int shift = static_cast<int>(k % 4) * 2;
  const auto state = static_cast<std::uint8_t>((byte >> shift) & 3U);
  if (state != kUnknown) {
    return state == kVisible;
  }
  ++ray_casts_;
  const bool v = source_->visible(uav, target);
  byte = static_cast<std::uint8_t>(byte | ((v ? kVisible : kHidden) << shift));
  return v;
}

}  // namespace deroa::planner
