// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "deroa/geometry/grid_spec.hpp"
#include "deroa/planner/rng.hpp"
#include "deroa/planner/world_model.hpp"

namespace deroa::planner {

/// mission.yaml `planner.allocation`: the cooperative allocation of the search area among the
/// working UAVs (planner/README.md, "Cooperative allocation").
struct AllocationSettings {
  double period_min = 10.0;    ///< shares are recomputed this often [min of mission time]
  double attraction_km = 0.0;  ///< λ of the attraction; 0 = automatic (see SearchAllocation)
  double weight = 0.3;         ///< β5, the weight of the attraction term S5 in the reward
  double mass_weight = 1.0;    ///< w_m: a cell's value is w_m·P_d·p/p̄ + [never observed]
};

/// One working UAV as the allocation sees it.
struct AllocatedUav {
  int index = 0;                 ///< 0-based UAV index (id − 1)
  Eigen::Vector2d xy{0.0, 0.0};  ///< position [m, grid CRS]
  double range_m = 0.0;          ///< how far it can still fly [m]
  /// How fast it searches relative to the others (speed × swath width in a mixed fleet, 1 in
  /// a fleet of one vehicle): shares hold value in proportion to it.
  double capacity = 1.0;
};

/// The remaining search value divided among the working UAVs, and the pull of each UAV's share.
///
/// A ground station that sees the whole fleet computes it (the d_2 limit applies to the UAVs'
/// plan sharing, not to this): every `period_min` of mission time, and whenever a UAV fails.
///
/// Value. A cell's remaining value is v(c) = w_m·P_d·p(c)/p̄ + [looks(c) = 0]: the expected
/// detection a look still brings (p the current map, p̄ the mean prior over the enterable cells)
/// plus one for a cell nobody has observed (Eq. 8). The map is summed into blocks of b × b cells
/// (b = ⌈√(cells / 8192)⌉) so the partition costs the same on any map.
///
/// Shares. Blocks out of every UAV's reach (its remaining flight range) are left out; the rest
/// are split into as many compact shares as there are working UAVs, each holding about the same
/// value (in proportion to the UAV's capacity in a mixed fleet): k-means on block centres weighted
/// by value, with multiplicatively weighted distances d/s_k adjusted until the shares balance (s_k
/// ← s_k·(V̄/V_k)^½), a block going only to a share whose UAV can reach it. Shares keep their UAV
/// from one allocation to the next (the previous centres seed the next k-means); after a failure,
/// and at the first allocation, k-means++ centres are matched to UAVs by the Hungarian method on
/// distance, so the fleet fans out from its base.
///
/// Attraction. UAV k's pull at x is Φ_k(x) = Σ_{blocks j of its share} V_j·exp(−|x − x_j|/λ),
/// λ = attraction_km, or by default max(2·L·cell, ½·√(area per UAV)). The reward's S5 rewards a
/// plan for climbing it (see RewardParams::attraction). The share's values are refreshed from
/// the map now and then (refresh), so a UAV that has searched a part of its share is pulled on
/// to the rest.
class SearchAllocation {
 public:
  SearchAllocation(const WorldModel& world, const AllocationSettings& settings, int horizon,
                   std::uint64_t seed);

  /// Recomputes the shares for `uavs` from the current map. `matched` = false matches shares to
  /// UAVs afresh (first allocation, a UAV lost); true keeps each UAV's share growing from its
  /// previous centre.
  void allocate(const std::vector<AllocatedUav>& uavs, bool keep_shares);

  /// Re-reads UAV `index`'s share values from the map (forgets its cached attraction).
  void refresh(int index);

  /// Φ of UAV `index` at cell `c` (its block).
  double attraction(int index, geometry::Cell c);

  /// λ [m].
  double attractionLength() const { return lambda_m_; }
  /// The share a cell's block belongs to: the owning UAV index, or −1 (unreachable, no value
  /// or no allocation yet).
  int owner(geometry::Cell c) const;
  /// Total value of UAV `index`'s share at its last refresh.
  double shareValue(int index) const;
  bool allocated() const { return !share_of_block_.empty(); }

 private:
  int shareOf(int index) const;  ///< −1 when UAV `index` has no share
  int blockOf(geometry::Cell c) const;
  Eigen::Vector2d centreOfBlock(int b) const;
  void blockValues(std::vector<double>& value) const;
  /// Blocks of value within some UAV's reach.
  std::vector<int> reachableBlocks(const std::vector<AllocatedUav>& uavs) const;
  std::vector<Eigen::Vector2d> seedCentres(const std::vector<int>& live, int n);
  /// The share (index into `uavs`) of each block of `live`, −1 none; moves `centre`.
  std::vector<int> balancedShares(const std::vector<int>& live,
                                  const std::vector<AllocatedUav>& uavs,
                                  std::vector<Eigen::Vector2d>& centre) const;
  std::vector<int> hungarian(const std::vector<std::vector<double>>& cost) const;

  const WorldModel& world_;
  AllocationSettings settings_;
  int horizon_ = 8;
  Rng rng_;
  int block_ = 1;  ///< b, cells per block edge
  int brows_ = 0, bcols_ = 0;
  double mean_prior_ = 1.0;  ///< p̄
  double lambda_m_ = 1.0;
  std::vector<Eigen::Vector2d> block_centre_;  ///< per block [m]
  std::vector<double> value_;                  ///< per block, at the last allocation or refresh
  std::vector<int> share_of_block_;            ///< per block: share index, −1 none
  std::vector<int> uav_of_share_;              ///< share → UAV index
  std::vector<int> share_of_uav_;              ///< UAV index → share, −1 none
  std::vector<Eigen::Vector2d> centre_;        ///< per share
  std::vector<std::vector<int>> blocks_;       ///< per share: its blocks
  std::vector<std::vector<float>> field_;      ///< per share: Φ per block, NaN = not computed
};

}  // namespace deroa::planner
