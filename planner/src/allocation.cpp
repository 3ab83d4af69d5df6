// SPDX-License-Identifier: MIT
#include "deroa/planner/allocation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace deroa::planner {

namespace {

constexpr int kMaxBlocks = 8192;
constexpr int kKMeansRounds = 25;
constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

SearchAllocation::SearchAllocation(const WorldModel& world, const AllocationSettings& settings,
                                   int horizon, std::uint64_t seed)
    : world_(world),
      settings_(settings),
      horizon_(horizon),
      rng_(mixSeed(seed, kAllocationStream)) {
  const geometry::GridSpec& spec = world_.spec();
  block_ = std::max(
      1,
      static_cast<int>(std::ceil(std::sqrt(static_cast<double>(spec.cellCount()) / kMaxBlocks))));
  brows_ = (spec.rows + block_ - 1) / block_;
  bcols_ = (spec.cols + block_ - 1) / block_;
  double sum = 0.0;
  int n = 0;
  for (int i = 0; i < static_cast<int>(spec.cellCount()); ++i) {
    if (world_.enterableIndex(i)) {
      sum += world_.priorAt(i);
      ++n;
    }
  }
  mean_prior_ = n > 0 && sum > 0.0 ? sum / n : 1.0;
  for (int b = 0; b < brows_ * bcols_; ++b) block_centre_.push_back(centreOfBlock(b));
}

int SearchAllocation::shareOf(int index) const {
  return index >= 0 && static_cast<std::size_t>(index) < share_of_uav_.size() ? share_of_uav_[index]
                                                                              : -1;
}

int SearchAllocation::blockOf(geometry::Cell c) const {
  return (c.row / block_) * bcols_ + c.col / block_;
}

Eigen::Vector2d SearchAllocation::centreOfBlock(int b) const {
  const geometry::GridSpec& spec = world_.spec();
  const int r0 = (b / bcols_) * block_;
  const int c0 = (b % bcols_) * block_;
  const double rows = std::min(block_, spec.rows - r0);
  const double cols = std::min(block_, spec.cols - c0);
  return {spec.origin.x() + (c0 + 0.5 * cols) * spec.cell_size,
          spec.origin.y() - (r0 + 0.5 * rows) * spec.cell_size};
}

void SearchAllocation::blockValues(std::vector<double>& value) const {
  const geometry::GridSpec& spec = world_.spec();
  value.assign(static_cast<std::size_t>(brows_) * bcols_, 0.0);
  const double w = settings_.mass_weight * world_.detectionModel().p_d / mean_prior_;
  for (int r = 0; r < spec.rows; ++r) {
    for (int c = 0; c < spec.cols; ++c) {
      const int i = r * spec.cols + c;
      if (!world_.enterableIndex(i)) continue;
      value[blockOf({r, c})] += w * world_.probabilityAt(i) + (world_.seenAt(i) ? 0.0 : 1.0);
    }
  }
}

std::vector<int> SearchAllocation::reachableBlocks(const std::vector<AllocatedUav>& uavs) const {
  std::vector<int> live;
  for (int b = 0; b < brows_ * bcols_; ++b) {
    if (!(value_[b] > 0.0)) continue;
    for (const AllocatedUav& u : uavs) {
      if ((block_centre_[b] - u.xy).norm() <= u.range_m) {
        live.push_back(b);
        break;
      }
    }
  }
  return live;
}

std::vector<Eigen::Vector2d> SearchAllocation::seedCentres(const std::vector<int>& live, int n) {
  // k-means++: each next centre drawn with probability ∝ value × squared distance to the
  // nearest centre so far.
  std::vector<Eigen::Vector2d> centre;
  std::vector<double> d2(live.size(), 1.0);
  for (int k = 0; k < n && !live.empty(); ++k) {
    double sum = 0.0;
    for (std::size_t j = 0; j < live.size(); ++j) sum += value_[live[j]] * d2[j];
    const double u = uniform01(rng_) * sum;
    double acc = 0.0;
    std::size_t pick = live.size() - 1;
    for (std::size_t j = 0; j < live.size(); ++j) {
      acc += value_[live[j]] * d2[j];
      if (u < acc) {
        pick = j;
        break;
      }
    }
    centre.push_back(block_centre_[live[pick]]);
    for (std::size_t j = 0; j < live.size(); ++j) {
      const double d = (block_centre_[live[j]] - centre.back()).squaredNorm();
      d2[j] = k == 0 ? d : std::min(d2[j], d);
    }
  }
  centre.resize(static_cast<std::size_t>(n),
                centre.empty() ? Eigen::Vector2d::Zero() : centre.front());
  return centre;
}

std::vector<int> SearchAllocation::balancedShares(const std::vector<int>& live,
                                                  const std::vector<AllocatedUav>& uavs,
                                                  std::vector<Eigen::Vector2d>& centre) const {
  const int n = static_cast<int>(uavs.size());
  double total = 0.0;
  for (const int b : live) total += value_[b];
  double capacity = 0.0;
  for (const AllocatedUav& u : uavs) capacity += u.capacity;
  std::vector<double> target(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) target[k] = total * uavs[k].capacity / capacity;
  std::vector<double> scale(static_cast<std::size_t>(n), 1.0);
  std::vector<int> assign(live.size(), -1);
  for (int round = 0; round < kKMeansRounds; ++round) {
    std::vector<double> mass(static_cast<std::size_t>(n), 0.0);
    std::vector<Eigen::Vector2d> sum(static_cast<std::size_t>(n), Eigen::Vector2d::Zero());
    for (std::size_t j = 0; j < live.size(); ++j) {
      const Eigen::Vector2d x = block_centre_[live[j]];
      double best = kInf;
      assign[j] = -1;
      for (int k = 0; k < n; ++k) {
        if ((x - uavs[k].xy).norm() > uavs[k].range_m) continue;  // out of that UAV's reach
        const double d = (x - centre[k]).squaredNorm() / (scale[k] * scale[k]);
        if (d < best) {
          best = d;
          assign[j] = k;
        }
      }
      if (assign[j] < 0) continue;
      mass[assign[j]] += value_[live[j]];
      sum[assign[j]] += value_[live[j]] * x;
    }
    for (int k = 0; k < n; ++k) {
      if (mass[k] > 0.0) {
        centre[k] = sum[k] / mass[k];
        scale[k] *= std::sqrt(target[k] / mass[k]);
      } else {
        scale[k] *= 2.0;  // an empty share reaches further next round
      }
    }
  }
  return assign;
}

void SearchAllocation::allocate(const std::vector<AllocatedUav>& uavs, bool keep_shares) {
  const int n = static_cast<int>(uavs.size());
  blockValues(value_);
  share_of_block_.assign(value_.size(), -1);
  if (n == 0) return;
  const std::vector<int> live = reachableBlocks(uavs);

  // Share k belongs to uavs[k]. Its centre: the UAV's previous share centre when the shares
  // are kept; else k-means++ draws matched to the UAVs by the Hungarian method on distance (a
  // centre out of a UAV's reach costs more than any in reach).
  std::vector<Eigen::Vector2d> centre(static_cast<std::size_t>(n));
  const bool keep = keep_shares && !share_of_uav_.empty();
  if (keep) {
    for (int k = 0; k < n; ++k) {
      const int s = shareOf(uavs[k].index);
      centre[k] = s >= 0 ? centre_[s] : uavs[k].xy;
    }
  } else {
    const std::vector<Eigen::Vector2d> seeds = seedCentres(live, n);
    std::vector<std::vector<double>> cost(static_cast<std::size_t>(n),
                                          std::vector<double>(static_cast<std::size_t>(n)));
    for (int s = 0; s < n; ++s) {
      for (int k = 0; k < n; ++k) {
        const double d = (seeds[s] - uavs[k].xy).norm();
        cost[s][k] = d + (d <= uavs[k].range_m ? 0.0 : 1e12);
      }
    }
    const std::vector<int> match = hungarian(cost);
    for (int s = 0; s < n; ++s) centre[match[s]] = seeds[s];
  }
  const std::vector<int> assign = balancedShares(live, uavs, centre);

  int max_index = 0;
  for (const AllocatedUav& u : uavs) max_index = std::max(max_index, u.index);
  share_of_uav_.assign(std::max(share_of_uav_.size(), static_cast<std::size_t>(max_index) + 1), -1);
  std::fill(share_of_uav_.begin(), share_of_uav_.end(), -1);
  uav_of_share_.resize(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    uav_of_share_[k] = uavs[k].index;
    share_of_uav_[uavs[k].index] = k;
  }
  centre_ = centre;
  blocks_.assign(static_cast<std::size_t>(n), {});
  std::size_t owned = 0;
  for (std::size_t j = 0; j < live.size(); ++j) {
    if (assign[j] < 0) continue;
    share_of_block_[live[j]] = assign[j];
    blocks_[assign[j]].push_back(live[j]);
    ++owned;
  }
  const geometry::GridSpec& spec = world_.spec();
  const double area_per_uav = owned * std::pow(block_ * spec.cell_size, 2) / n;
  lambda_m_ = settings_.attraction_km > 0.0
                  ? settings_.attraction_km * 1000.0
                  : std::max(2.0 * horizon_ * spec.cell_size, 0.5 * std::sqrt(area_per_uav));
  field_.assign(static_cast<std::size_t>(n),
                std::vector<float>(value_.size(), std::numeric_limits<float>::quiet_NaN()));
}

void SearchAllocation::refresh(int index) {
  const int s = shareOf(index);
  if (s < 0) return;
  const geometry::GridSpec& spec = world_.spec();
  const double w = settings_.mass_weight * world_.detectionModel().p_d / mean_prior_;
  for (const int b : blocks_[s]) {
    const int r0 = (b / bcols_) * block_;
    const int c0 = (b % bcols_) * block_;
    double v = 0.0;
    for (int r = r0; r < std::min(r0 + block_, spec.rows); ++r) {
      for (int c = c0; c < std::min(c0 + block_, spec.cols); ++c) {
        const int i = r * spec.cols + c;
        if (world_.enterableIndex(i)) {
          v += w * world_.probabilityAt(i) + (world_.seenAt(i) ? 0.0 : 1.0);
        }
      }
    }
    value_[b] = v;
  }
  std::fill(field_[s].begin(), field_[s].end(), std::numeric_limits<float>::quiet_NaN());
}

double SearchAllocation::attraction(int index, geometry::Cell c) {
  const int s = shareOf(index);
  if (s < 0) return 0.0;
  const int b = blockOf(c);
  float& cached = field_[s][b];
  if (std::isnan(cached)) {
    const Eigen::Vector2d x = block_centre_[b];
    double phi = 0.0;
    for (const int j : blocks_[s]) {
      phi += value_[j] * std::exp(-(block_centre_[j] - x).norm() / lambda_m_);
    }
    cached = static_cast<float>(phi);
  }
  return cached;
}

int SearchAllocation::owner(geometry::Cell c) const {
  if (share_of_block_.empty()) return -1;
  const int s = share_of_block_[blockOf(c)];
  return s < 0 ? -1 : uav_of_share_[s];
}

double SearchAllocation::shareValue(int index) const {
  const int s = shareOf(index);
  if (s < 0) return 0.0;
  double v = 0.0;
  for (const int b : blocks_[s]) v += value_[b];
  return v;
}

std::vector<int> SearchAllocation::hungarian(const std::vector<std::vector<double>>& cost) const {
  // Kuhn–Munkres with potentials, O(n³): rows = shares, columns = UAVs.
  const int n = static_cast<int>(cost.size());
  std::vector<double> u(static_cast<std::size_t>(n) + 1, 0.0),
      v(static_cast<std::size_t>(n) + 1, 0.0);
  std::vector<int> p(static_cast<std::size_t>(n) + 1, 0), way(static_cast<std::size_t>(n) + 1, 0);
  for (int i = 1; i <= n; ++i) {
    p[0] = i;
    int j0 = 0;
    std::vector<double> minv(static_cast<std::size_t>(n) + 1, kInf);
    std::vector<char> used(static_cast<std::size_t>(n) + 1, 0);
    do {
      used[j0] = 1;
      const int i0 = p[j0];
      double delta = kInf;
      int j1 = 0;
      for (int j = 1; j <= n; ++j) {
        if (used[j]) continue;
        const double cur = cost[i0 - 1][j - 1] - u[i0] - v[j];
        if (cur < minv[j]) {
          minv[j] = cur;
          way[j] = j0;
        }
        if (minv[j] < delta) {
          delta = minv[j];
          j1 = j;
        }
      }
      for (int j = 0; j <= n; ++j) {
        if (used[j]) {
          u[p[j]] += delta;
          v[j] -= delta;
        } else {
          minv[j] -= delta;
        }
      }
      j0 = j1;
    } while (p[j0] != 0);
    do {
      const int j1 = way[j0];
      p[j0] = p[j1];
      j0 = j1;
    } while (j0 != 0);
  }
  std::vector<int> match(static_cast<std::size_t>(n), 0);  // share → UAV column
  for (int j = 1; j <= n; ++j) {
    if (p[j] > 0) match[p[j] - 1] = j - 1;
  }
  return match;
}

}  // namespace deroa::planner
