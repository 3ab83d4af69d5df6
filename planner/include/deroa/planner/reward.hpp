// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "deroa/planner/allocation.hpp"
#include "deroa/planner/kinematics.hpp"
#include "deroa/planner/mission_config.hpp"
#include "deroa/planner/sensor.hpp"
#include "deroa/planner/trajectory.hpp"
#include "deroa/planner/visibility.hpp"
#include "deroa/planner/world_model.hpp"

namespace deroa::planner {

/// The cells a shared plan will observe, pose by pose: the cell of each planned pose and the
/// grid indices (row·cols + col) of its footprint cells on the map, in line of sight from it.
struct PlannedFootprints {
  std::vector<geometry::Cell> poses;
  std::vector<double> times;  ///< mission time of each pose [s]
  std::vector<int> ends;      ///< pose k's cells are cells[k == 0 ? 0 : ends[k − 1], ends[k])
  std::vector<int> cells;     ///< all poses' cells, pose after pose
};

/// The footprints of `poses` on a grid of `spec`: every cell of footprint(pose.heading) on the
/// map, and with `visibility` only those in line of sight from the pose's cell (each asked of
/// `visibility` once per pose).
PlannedFootprints plannedFootprints(const std::vector<Pose>& poses, const FootprintTables& tables,
                                    const geometry::GridSpec& spec,
                                    const VisibilityCache* visibility);

/// What a neighbour shared: its motion around now (recent track + the rest of its plan) and
/// what its plan will observe (used so two UAVs do not both claim the same unseen cells).
struct NeighbourPlan {
  int uav_id = 0;
  TimedPath path;
  /// plannedFootprints of the poses of its plan (null: none), shared rather than copied into
  /// every planning call that has this neighbour.
  std::shared_ptr<const PlannedFootprints> planned;
};

/// Fixed inputs of the reward (section 3.4).
struct RewardParams {
  double separation_m = 2000.0;   ///< d_1 [m]
  double comm_range_m = 50000.0;  ///< d_2 [m]
  double threshold = 0.6;         ///< τ, high-probability threshold
  double speed_mps = 80.0 / 3.6;  ///< [m/s]
  double end_time_s = 0.0;        ///< steps ending after this time are not flown [s]
  int horizon = 8;                ///< L
  /// What a step's duration follows, with speed_mps and the map's cell size.
  StepTime step_time = StepTime::Distance;
  RewardWeights inside{0.2, 0.3, 0.5};
  RewardWeights outside{0.2, 0.1, 0.7};
  /// Terrain occlusion: leading-edge cells count only when visible from the new pose (null =
  /// all). Cells hidden before and visible now that are not on the leading edge are not counted
  /// (an approximation that keeps the leading-edge fast path).
  const VisibilityCache* visibility = nullptr;
  /// Resume plans from the memoized state after their first turns (same results, faster);
  /// off only to check that claim.
  bool memoize_prefixes = true;
  /// β5, the weight of S5 (the pull of the UAV's share, cooperative planners only; 0 = none).
  double attraction_weight = 0.0;
  /// The belief predicted ahead (moving targets, or the pos objective; null = the map as it is):
  /// each step is scored on the frame of its time, and a cell counts once per plan where the
  /// mass it holds then came from (the drift shift undone).
  const BeliefForecast* forecast = nullptr;
  /// planner.objective pos: a step gains the probability of the cells it newly observes (HC is
  /// Σ p, ΔC unused) and a feasible plan's value is HC / (L·max|leading edge|·peak p) (+ β5·S5).
  bool detection_objective = false;
};

/// The share of one UAV in the cooperative allocation: the reward's S5 is read from it.
struct AllocationView {
  SearchAllocation* allocation = nullptr;
  int uav_index = 0;
};

/// The reward parameters of a mission: d_1, d_2, τ, speed, step time, L, β weights of the config,
/// steps ending after `end_time_s` not flown, terrain occlusion from `visibility` (may be null).
RewardParams rewardParams(const MissionConfig& config, double end_time_s,
                          const VisibilityCache* visibility);

/// The parts of one plan's reward.
struct RewardBreakdown {
  bool feasible = false;   ///< S1: no obstacle, no map edge, no neighbour closer than d_1
  int feasible_steps = 0;  ///< steps before the first infeasible one (= steps when feasible)
  int steps = 0;           ///< steps that end before the mission end (≤ L)
  int turns = 0;           ///< Σ|turn| of those steps [45°]: the turns taken when m = 1
  double s2 = 0.0;         ///< communication ∈ [0, 1]
  double s3 = 0.0;         ///< energy, Eq. 4: 1 − turns / (m·L), m = the largest turn [45°]
  double s4 = 0.0;         ///< high-probability coverage, Eq. 5, ∈ [0, 1]
  /// Progress up the share's attraction Φ: 0.5 + 0.5·clamp((ln Φ(end) − ln Φ(start)) / Δ, −1,
  /// 1), Δ = L·cell/λ, the most L steps straight toward a lone block of value can gain (the
  /// relative climb pulls as hard from afar as near); 0.5 without an allocation.
  double s5 = 0.5;
  double hc = 0.0;      ///< HC(t): soft count of high-probability cells newly observed
  double dc = 0.0;      ///< ΔC(t): never-observed cells newly observed
  bool inside = false;  ///< UAV's cell has prior p > τ (Eq. 6 weights) or not (Eq. 7)
  /// Feasible: β2·S2 + β3·S3 + β4·S4 (+ β5·S5 with an allocation) ≥ 0. Infeasible: −2 +
  /// feasible_steps / L ∈ [−2, −1), below every feasible plan, and higher for plans that stay
  /// feasible longer.
  double value = 0.0;
};

/// Evaluates L-step turn plans of one UAV against the shared map and the neighbours' plans.
/// Plans are made of the turns the footprint tables hold leading edges for (tables.turns()).
///
/// S4 (Eq. 5), made concrete: N = cells newly observed by the plan = cells of the footprints at
/// the plan's poses 1..L, minus the footprint at the start pose (seen already), minus the
/// footprints along the neighbours' shared plans, each counted once (epoch stamps), obstacle and
/// off-map cells excluded. Then
///   HC(t) = Σ_{c∈N} min(1, p(c)/τ)   (high-probability cells, soft below τ; p = current map)
///   ΔC(t) = |{c ∈ N : looks(c) = 0}|  (cells nobody has observed yet)
///   S4    = (HC(t) + ΔC(t)) / (HC + C),  HC = C = L · (largest leading edge)
/// i.e. the paper's normalizers are taken as the most an L-step plan can gain, so S4 ∈ [0, 1].
///
/// S2: the fraction of the plan's steps at which the UAV is within d_2 of at least one
/// neighbour; 1 when no other working UAV exists; 0 when others exist but none is in range.
/// S1 checks, per step, the exact minimum distance of the piecewise-linear motions against each
/// neighbour's path (equal times), plus obstacles and map edges.
class RewardEvaluator {
 public:
  RewardEvaluator(const WorldModel& world, const FootprintTables& tables, RewardParams params);

  /// Starts a planning call for a UAV at `start`. `neighbours` are the UAVs in range (their
  /// data must outlive the calls to evaluate()); `others_working` says whether any other
  /// working UAV exists at all (for S2).
  void begin(const Pose& start, const std::vector<const NeighbourPlan*>& neighbours,
             bool others_working, AllocationView share = {});

  /// Reward of `plan` (params.horizon turns of tables.turns()).
  RewardBreakdown evaluate(const Turn* plan);
  double value(const Turn* plan) { return evaluate(plan).value; }

  /// True when a single step with `turn` from `pose` is feasible (map, obstacles, d_1).
  bool stepFeasible(const Pose& pose, Turn turn);

  const RewardParams& params() const { return params_; }

 private:
  void stampFootprints();
  void classifyNeighbours();
  bool tooClose(std::size_t n, const TimedPoint& a0, const TimedPoint& a1, double closing,
                double gap, double end_sq, int& cursor) const;
  bool withinCommRange(double end_sq) const;
  /// A leading edge prepared for this map and memo (see countLeadingEdge).
  struct EdgeCell {
    Offset offset;
    int linear = 0;  ///< the offset as a grid index difference (drow·cols + dcol)
    int memo = -1;   ///< VisibilityCache::memoIndex of the offset (−1 without a cache)
  };
  struct Edge {
    std::vector<EdgeCell> cells;  ///< FootprintTables::leadingEdge, in its order
    int reach = 0;                ///< largest |drow|, |dcol|
  };
  const Edge& edge(int heading_before, int heading_after) const {
    return edges_[static_cast<std::size_t>(heading_before * kHeadingCount + heading_after)];
  }
  /// Step `cell` is scored on: the frame's probabilities and the drift shift since frame 0.
  struct StepBelief {
    const float* probability = nullptr;
    CellShift shift;
  };
  StepBelief beliefAt(double t_s) const;
  /// Where the cell with grid index i at a frame with drift shift s is stamped (the cell its
  /// mass came from), −1 when that lies off the map.
  int stampIndex(int i, CellShift s) const;
  void countLeadingEdge(const Edge& edge, geometry::Cell cell, const StepBelief& belief,
                        std::uint32_t epoch, bool record, double& hc, double& dc);
  bool stepClear(int step, const TimedPoint& a0, const TimedPoint& a1, double step_m,
                 double travelled, bool& connected);

  const WorldModel& world_;
  const FootprintTables& tables_;
  RewardParams params_;
  StepTiming timing_;
  /// Chebyshev distance [cells] from the start beyond which a neighbour's planned pose cannot
  /// share a footprint cell with any plan of this call (L steps + two footprint reaches).
  int stamp_reach_ = 0;
  std::array<Edge, kHeadingCount * kHeadingCount> edges_;  ///< by heading before and after
  Pose start_;
  std::vector<const NeighbourPlan*> neighbours_;
  std::vector<int> base_cursor_;
  std::vector<int> cursor_;
  /// Per neighbour, decided once per call from the distance of its path to the start (a plan
  /// stays within L·√2·cell of it): 1 = a single step may come within d_1 (stepFeasible).
  std::vector<std::uint8_t> sep_needed_;
  std::vector<double> max_speed_;  ///< per neighbour: fastest motion along its path [m/s]
  /// The neighbours evaluate() checks per step (classifyNeighbours): S1 from `first_step` on,
  /// sorted by it; the rest for S2 only.
  struct Watch {
    std::size_t neighbour = 0;
    int first_step = 1;
  };
  std::vector<Watch> separation_watch_;
  std::vector<Watch> connection_watch_;
  std::vector<double> start_gap_;  ///< per neighbour: its distance to the start at the start [m]
  /// Per neighbour, during one evaluation: its squared distance at the end of the step with
  /// serial number `serial` (step_serial_ counts the steps of all evaluations; an evaluation
  /// skips one number, so its first step has no previous one).
  struct Gap {
    std::uint64_t serial = 0;
    double end_sq = 0.0;
  };
  std::vector<Gap> gaps_;
  std::uint64_t step_serial_ = 0;
  bool always_connected_ = false;  ///< some neighbour stays within d_2 whatever the plan
  bool others_working_ = false;
  AllocationView share_;
  double phi_start_ = 0.0;           ///< ln Φ at the start pose
  double phi_scale_ = 0.0;           ///< Δ of S5; 0 = no S5 this call
  std::vector<std::uint32_t> seen_;  ///< epoch stamps: cell counted in this evaluation
  std::uint32_t call_epoch_ = 0;     ///< stamp of the start/neighbour footprints this call
  std::uint32_t eval_epoch_ = 0;
  double s4_norm_ = 1.0;
  double detection_scale_ = 0.0;  ///< L·max|leading edge|·peak p (detection objective)
  /// d_2² with a relative 10⁻⁹ of room each way: squared end distances outside decide S2
  /// without a square root (rounding is ~10⁻¹⁶).
  double comm_sq_below_ = 0.0;
  double comm_sq_above_ = 0.0;

  /// Prefix memo, valid for one planning call (stamped with call_epoch_): the state after the
  /// first k turns of a plan (k = 1 .. memo depth), so a plan that shares its first turns with
  /// one evaluated before in this call resumes there. The optimizers' populations share
  /// prefixes heavily. Results equal a full evaluation exactly: the resumed state holds the
  /// same sums (same terms, same order), and the prefix's counted cells are re-stamped so the
  /// rest of the plan skips the same cells. Only prefixes whose k steps were all flown are kept.
  struct PrefixState {
    std::uint32_t stamp = 0;
    Pose pose;
    double hc = 0.0;
    double dc = 0.0;
    int connected_steps = 0;
    double travelled = 0.0;  ///< length of the k steps [m]
    int turns = 0;
    int cells_begin = 0;  ///< this step's counted cells: memo_cells_[cells_begin, cells_end)
    int cells_end = 0;
  };
  int memo_depth_ = 0;
  std::vector<int> memo_offset_;  ///< node of depth k, prefix code c: memo_[memo_offset_[k] + c]
  std::vector<PrefixState> memo_;
  std::vector<int> memo_cells_;
};

}  // namespace deroa::planner
