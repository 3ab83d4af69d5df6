// SPDX-License-Identifier: MIT
#include "deroa/planner/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <functional>

namespace deroa::planner {

namespace {

constexpr double kPi = 3.14159265358979323846;

double enterableMass(const geometry::Raster<float>& prior,
                     const geometry::Raster<std::uint8_t>& obstacle) {
  double total = 0.0;
  for (int r = 0; r < prior.rows(); ++r) {
    for (int c = 0; c < prior.cols(); ++c) {
      if (obstacle(r, c) == 0) {
        total += prior(r, c);
      }
    }
  }
  return total;
}

/// Enterable cells within (path flown + `reach`) of some UAV's start.
double reachBound(const MissionResult& result, const geometry::Raster<std::uint8_t>& obstacle,
                  double reach_m) {
  struct Disc {
    Eigen::Vector2d centre;
    double radius2;
  };
  std::vector<Disc> discs;
  for (const auto& u : result.uavs) {
    if (u.track.empty()) continue;
    const double r = u.path_length_m + reach_m + 0.5 * std::sqrt(2.0) * obstacle.spec().cell_size;
    discs.push_back({u.track.front().xy, r * r});
  }
  double cells = 0.0;
  for (int r = 0; r < obstacle.rows(); ++r) {
    for (int c = 0; c < obstacle.cols(); ++c) {
      if (obstacle(r, c) != 0) continue;
      const Eigen::Vector2d x = geometry::cellCenter(obstacle.spec(), {r, c});
      for (const Disc& d : discs) {
        if ((x - d.centre).squaredNorm() <= d.radius2) {
          cells += 1.0;
          break;
        }
      }
    }
  }
  return cells;
}

/// The swath bound of one UAV's track point k, and of its whole track: the first frame of each
/// sortie sees at most maxFootprint cells and every further sensing step adds at most
/// maxLeadingEdge new ones (frames on the way home after the mission end see nothing).
std::int64_t swathCellsAt(const FootprintTables& tables, const std::vector<TrackPoint>& track,
                          std::size_t k) {
  if (!track[k].sensing) return 0;
  const bool takeoff = k == 0 || track[k].sortie != track[k - 1].sortie;
  return takeoff ? tables.maxFootprint() : tables.maxLeadingEdge();
}

std::int64_t swathCells(const FootprintTables& tables, const std::vector<TrackPoint>& track) {
  std::int64_t cells = 0;
  for (std::size_t k = 0; k < track.size(); ++k) cells += swathCellsAt(tables, track, k);
  return cells;
}

/// The best-cells bound for `cells` swath cells, from bestCellsMass's sums.
double bestOf(const std::vector<double>& best, std::int64_t cells) {
  const auto k = static_cast<std::size_t>(
      std::clamp<std::int64_t>(cells, 0, static_cast<std::int64_t>(best.size()) - 1));
  return std::min(1.0, best[k]);
}

/// Entry k: the swath cells (first footprint + one leading edge per step) of the track points
/// the fleet has flown by the end of minute k, for `minutes` minutes.
std::vector<std::int64_t> swathCellsByMinute(const MissionResult& result,
                                             const FleetFootprints& tables, std::size_t minutes) {
  std::vector<std::size_t> flown(result.uavs.size(), 0);  // track points up to the minute
  std::vector<std::int64_t> out;
  std::int64_t cells = 0;
  for (std::size_t k = 0; k < minutes; ++k) {
    const double t = 60.0 * static_cast<double>(k + 1);
    for (std::size_t u = 0; u < result.uavs.size(); ++u) {
      const auto& track = result.uavs[u].track;
      for (; flown[u] < track.size() && track[flown[u]].time_s <= t; ++flown[u]) {
        cells += swathCellsAt(tables.of(result.uavs[u]), track, flown[u]);
      }
    }
    out.push_back(cells);
  }
  return out;
}

double sampleMinute(const MissionResult& result, std::size_t k) {
  return std::min(60.0 * static_cast<double>(k + 1), result.duration_s) / 60.0;
}

/// POS over time (Metrics::pos_over_time) from the per-minute gains of the coordinator; the
/// bound at minute t is the best-cells mass of the swath cells flown by then.
std::vector<PosSample> posOverTime(const MissionResult& result, const std::vector<double>& best,
                                   const std::vector<std::int64_t>& swath, double prior_mass) {
  std::vector<PosSample> out;
  double gained = 0.0;
  for (std::size_t k = 0; k < result.pos_gain_per_minute.size(); ++k) {
    gained += result.pos_gain_per_minute[k];
    PosSample s;
    s.minute = sampleMinute(result, k);
    s.pos = prior_mass > 0.0 ? std::min(1.0, gained / prior_mass) : 0.0;
    s.bound = bestOf(best, swath[k]);
    out.push_back(s);
  }
  return out;
}

/// Coverage over time (Metrics::coverage_over_time): each looked-at cell counts from the minute
/// of the first frame that saw it (a cell looked at only before this plan, as a re-plan's first
/// frames, from minute 0), so the last sample is Metrics::coverage exactly.
std::vector<CoverageSample> coverageOverTime(const MissionResult& result, const PlanningMap& map,
                                             const FleetFootprints& tables,
                                             const LineOfSight* visibility,
                                             const std::vector<std::int64_t>& swath, double tau) {
  const std::size_t minutes = swath.size();
  if (minutes == 0) return {};
  const auto& obstacle = map.obstacle;
  const int cols = obstacle.cols();
  std::vector<std::size_t> first_seen(static_cast<std::size_t>(obstacle.spec().cellCount()),
                                      minutes);
  for (const auto& u : result.uavs) {
    for (const auto& p : u.track) {
      if (!p.sensing) continue;
      const std::size_t k = minuteOf(p.time_s, minutes);
      for (const int i : frameCells(tables.of(u), obstacle, p.cell, p.heading, visibility)) {
        auto& seen = first_seen[static_cast<std::size_t>(i)];
        seen = std::min(seen, k);
      }
    }
  }
  std::vector<std::int64_t> new_cells(minutes, 0), new_high(minutes, 0);
  std::int64_t enterable = 0, high = 0;
  for (int i = 0; i < static_cast<int>(first_seen.size()); ++i) {
    const int r = i / cols, c = i % cols;
    if (obstacle(r, c) != 0) continue;
    ++enterable;
    const bool is_high = map.prior(r, c) > tau;
    high += is_high ? 1 : 0;
    if (result.looks(r, c) == 0) continue;
    const std::size_t seen = first_seen[static_cast<std::size_t>(i)];
    const std::size_t k = seen == minutes ? 0 : seen;
    ++new_cells[k];
    new_high[k] += is_high ? 1 : 0;
  }
  std::vector<CoverageSample> out;
  std::int64_t cells = 0, high_cells = 0;
  const double nt = static_cast<double>(std::max<std::int64_t>(1, enterable));
  for (std::size_t k = 0; k < minutes; ++k) {
    cells += new_cells[k];
    high_cells += new_high[k];
    CoverageSample s;
    s.minute = sampleMinute(result, k);
    s.coverage = static_cast<double>(cells) / nt;
    s.coverage_bound = std::min(1.0, static_cast<double>(swath[k]) / nt);
    if (high > 0) {
      s.high_prob_coverage = static_cast<double>(high_cells) / static_cast<double>(high);
      s.high_prob_bound = std::min(1.0, static_cast<double>(swath[k]) / static_cast<double>(high));
    }
    out.push_back(s);
  }
  return out;
}

}  // namespace

int FleetFootprints::maxFootprint() const {
  int most = 0;
  for (const FootprintTables* t : groups_) most = std::max(most, t->maxFootprint());
  return most;
}

double FleetFootprints::maxReach() const {
  double most = 0.0;
  for (const FootprintTables* t : groups_) most = std::max(most, t->maxReach());
  return most;
}

double discoveryProbability(const geometry::Raster<float>& prior,
                            const geometry::Raster<std::uint8_t>& obstacle,
                            const geometry::Raster<std::int32_t>& looks, double p_d) {
  const double total = enterableMass(prior, obstacle);
  if (!(total > 0.0)) {
    return 0.0;
  }
  double p = 0.0;
  for (int r = 0; r < prior.rows(); ++r) {
    for (int c = 0; c < prior.cols(); ++c) {
      if (obstacle(r, c) == 0 && looks(r, c) > 0) {
        p += prior(r, c) / total * (1.0 - std::pow(1.0 - p_d, looks(r, c)));
      }
    }
  }
  return std::clamp(p, 0.0, 1.0);
}

double discoveryProbabilityStepwise(const geometry::Raster<float>& prior,
                                    const geometry::Raster<std::uint8_t>& obstacle,
                                    const std::vector<std::vector<int>>& frames, double p_d) {
  const double total = enterableMass(prior, obstacle);
  if (!(total > 0.0)) {
    return 0.0;
  }
  const int cols = prior.cols();
  std::vector<double> q(static_cast<std::size_t>(prior.spec().cellCount()), 0.0);
  for (int r = 0; r < prior.rows(); ++r) {
    for (int c = 0; c < cols; ++c) {
      q[static_cast<std::size_t>(r * cols + c)] = obstacle(r, c) == 0 ? prior(r, c) / total : 0.0;
    }
  }
  double miss_all = 1.0;  // Π (1 − m_i)
  for (const auto& frame : frames) {
    double in_frame = 0.0;
    for (const int i : frame) {
      in_frame += q[static_cast<std::size_t>(i)];
    }
    const double m = p_d * in_frame;  // P(detect now | no detection before)
    miss_all *= (1.0 - m);
    if (1.0 - m <= 0.0) {
      break;  // certain detection: every later m_i is irrelevant
    }
    // Posterior of the target's cell after a miss: cells seen scale by (1 − P_d), renormalize.
    for (const int i : frame) {
      q[static_cast<std::size_t>(i)] *= (1.0 - p_d);
    }
    const double norm = 1.0 / (1.0 - m);
    for (double& v : q) {
      v *= norm;
    }
  }
  return std::clamp(1.0 - miss_all, 0.0, 1.0);
}

std::vector<int> frameCells(const FootprintTables& tables,
                            const geometry::Raster<std::uint8_t>& obstacle, geometry::Cell cell,
                            int heading, const LineOfSight* visibility) {
  std::vector<int> out;
  const int rows = obstacle.rows();
  const int cols = obstacle.cols();
  for (const Offset o : tables.footprint(heading)) {
    const int r = cell.row + o.drow;
    const int c = cell.col + o.dcol;
    if (r >= 0 && r < rows && c >= 0 && c < cols && obstacle(r, c) == 0 &&
        (visibility == nullptr || visibility->visible(cell, {r, c}))) {
      out.push_back(r * cols + c);
    }
  }
  return out;
}

std::vector<double> bestCellsMass(const geometry::Raster<float>& prior,
                                  const geometry::Raster<std::uint8_t>& obstacle) {
  const double total = enterableMass(prior, obstacle);
  std::vector<double> v;
  for (int r = 0; r < prior.rows(); ++r) {
    for (int c = 0; c < prior.cols(); ++c) {
      if (obstacle(r, c) == 0) v.push_back(total > 0.0 ? prior(r, c) / total : 0.0);
    }
  }
  std::sort(v.begin(), v.end(), std::greater<>());
  std::vector<double> sums(v.size() + 1, 0.0);
  for (std::size_t k = 0; k < v.size(); ++k) sums[k + 1] = sums[k] + v[k];
  return sums;
}

DetectionOverTime detectionOverTime(const MissionResult& result, const PlanningMap& map,
                                    const FleetFootprints& tables, const LineOfSight* visibility,
                                    const TargetMotion* motion, bool first_frames_observed,
                                    int first_step, const std::vector<double>* best_cells) {
  DetectionOverTime out;
  const auto& prior = map.prior;
  const auto& obstacle = map.obstacle;
  const int cols = prior.cols();
  const double p_d = result.config.detection.p_d;
  const double total = enterableMass(prior, obstacle);
  const std::size_t minutes =
      static_cast<std::size_t>(std::max(1.0, std::ceil(result.duration_s / 60.0)));
  out.per_minute.resize(minutes);
  if (!(total > 0.0)) return out;
  // q: the target's unnormalized location posterior after the misses so far; u: the same
  // without looks (the bound's mass).
  std::vector<float> q(static_cast<std::size_t>(prior.spec().cellCount()), 0.0f);
  for (int r = 0; r < prior.rows(); ++r) {
    for (int c = 0; c < cols; ++c) {
      if (obstacle(r, c) == 0) q[static_cast<std::size_t>(r * cols + c)] = prior(r, c) / total;
    }
  }
  std::vector<float> u = q;
  struct Frame {
    double t = 0.0;
    std::size_t uav = 0;
    std::size_t point = 0;
  };
  std::vector<Frame> frames;
  for (std::size_t k = 0; k < result.uavs.size(); ++k) {
    const auto& track = result.uavs[k].track;
    for (std::size_t i = first_frames_observed ? 0 : 1; i < track.size(); ++i) {
      if (track[i].sensing) frames.push_back({track[i].time_s, k, i});
    }
  }
  std::stable_sort(frames.begin(), frames.end(),
                   [](const Frame& a, const Frame& b) { return a.t < b.t; });
  // The fleet's distance flown by each frame [km]: every UAV's track up to that time, legs
  // counted when their end is reached (a UAV's own frame, the leg into its point).
  const double gamma = result.config.discount_per_km;
  std::vector<std::size_t> reached(result.uavs.size(), 0);
  double fleet_km = 0.0;
  auto flownBy = [&](double t) {
    for (std::size_t k = 0; k < result.uavs.size(); ++k) {
      const auto& track = result.uavs[k].track;
      for (std::size_t& i = reached[k]; i + 1 < track.size() && track[i + 1].time_s <= t; ++i) {
        fleet_km += (track[i + 1].xy - track[i].xy).norm() / 1000.0;
      }
    }
    return fleet_km;
  };
  // Static targets: the best-cells bound after each frame (swath cells so far).
  std::vector<double> computed;
  if (motion == nullptr && best_cells == nullptr) computed = bestCellsMass(prior, obstacle);
  const std::vector<double>& best = best_cells != nullptr ? *best_cells : computed;
  std::int64_t swath = 0;
  double static_bound = 0.0;
  // The best-cells mass of u at the current step, summed over the largest max|footprint|.
  std::vector<float> scratch;
  auto bestMass = [&] {
    scratch.clear();
    for (std::size_t i = 0; i < u.size(); ++i) {
      if (obstacle(static_cast<int>(i) / cols, static_cast<int>(i) % cols) == 0)
        scratch.push_back(u[i]);
    }
    const auto k = std::min(scratch.size(), static_cast<std::size_t>(tables.maxFootprint()));
    std::nth_element(scratch.begin(), scratch.begin() + static_cast<std::ptrdiff_t>(k),
                     scratch.end(), std::greater<>());
    double sum = 0.0;
    for (std::size_t i = 0; i < k; ++i) sum += scratch[i];
    return sum;
  };
  int step = first_step;
  double best_now = motion != nullptr ? bestMass() : 0.0;
  double found = 0.0;
  double bound = 0.0;
  double t_prev = 0.0;
  double area = 0.0;  // ∫ (1 − P(t)) dt so far
  std::vector<double> found_by(minutes, 0.0);
  std::vector<double> bound_by(minutes, 0.0);
  for (const Frame& f : frames) {
    if (motion != nullptr) {
      for (const int target = motion->stepAt(f.t); step < target;) {
        ++step;
        motion->predict(q, step);
        out.escaped_mass += motion->predict(u, step);
        best_now = bestMass();
      }
    }
    area += (1.0 - found) * (f.t - t_prev);
    t_prev = f.t;
    const TrackPoint& p = result.uavs[f.uav].track[f.point];
    const double weight = std::pow(gamma, flownBy(f.t));
    const double found_before = found;
    for (const int i :
         frameCells(tables.of(result.uavs[f.uav]), obstacle, p.cell, p.heading, visibility)) {
      float& v = q[static_cast<std::size_t>(i)];
      found += p_d * v;
      v *= static_cast<float>(1.0 - p_d);
    }
    out.discounted_probability += weight * (found - found_before);
    bound += p_d * best_now;
    if (motion != nullptr) {
      out.discounted_bound += weight * p_d * best_now;
    } else {
      swath += swathCellsAt(tables.of(result.uavs[f.uav]), result.uavs[f.uav].track, f.point);
      const double b = bestOf(best, swath);
      out.discounted_bound += weight * (b - static_bound);
      static_bound = b;
    }
    const std::size_t minute = minuteOf(f.t, minutes);
    found_by[minute] = found;
    bound_by[minute] = bound;
  }
  area += (1.0 - found) * std::max(0.0, result.duration_s - t_prev);
  if (motion != nullptr) {
    for (const int end = motion->stepAt(result.duration_s); step < end;) {
      out.escaped_mass += motion->predict(u, ++step);
    }
  }
  out.final_probability = std::clamp(found, 0.0, 1.0);
  out.expected_time_s = area;
  double last_found = 0.0;
  double last_bound = 0.0;
  for (std::size_t k = 0; k < minutes; ++k) {
    last_found = std::max(last_found, found_by[k]);
    last_bound = std::max(last_bound, bound_by[k]);
    PosSample& s = out.per_minute[k];
    s.minute = std::min(60.0 * static_cast<double>(k + 1), result.duration_s) / 60.0;
    s.pos = std::min(1.0, last_found);
    s.bound = std::min(1.0, last_bound);
  }
  return out;
}

void computeMetrics(MissionResult& result, const PlanningMap& map, const FleetFootprints& tables,
                    const LineOfSight* visibility, const TargetMotion* motion,
                    bool first_frames_observed, int first_step) {
  Metrics& m = result.metrics;
  const auto& prior = map.prior;
  const auto& obstacle = map.obstacle;
  const double tau = result.config.high_probability_threshold;
  const int rows = prior.rows();
  const int cols = prior.cols();

  m.uav_count = static_cast<int>(result.uavs.size());
  m.faulty_count = 0;
  m.turns_before = 0;
  m.turns_after = 0;
  m.path_length_m = 0.0;
  for (const auto& u : result.uavs) {
    m.faulty_count += u.status == UavStatus::Faulty ? 1 : 0;
    m.turns_before += u.turns_before;
    m.turns_after += u.turns_after;
    m.path_length_m += u.path_length_m;
  }

  // Looks by the UAVs still working at the end.
  geometry::Raster<std::int32_t> looks_working(prior.spec(), 0);
  for (const auto& u : result.uavs) {
    if (u.status != UavStatus::Working) {
      continue;
    }
    for (const auto& p : u.track) {
      if (!p.sensing) continue;
      for (const int i : frameCells(tables.of(u), obstacle, p.cell, p.heading, visibility)) {
        ++looks_working(i / cols, i % cols);
      }
    }
  }

  m.enterable_cells = 0;
  m.high_prob_cells = 0;
  m.covered_cells = 0;
  m.covered_cells_working = 0;
  int high_covered = 0;
  int high_covered_working = 0;
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      if (obstacle(r, c) != 0) {
        continue;
      }
      ++m.enterable_cells;
      const bool high = prior(r, c) > tau;
      m.high_prob_cells += high ? 1 : 0;
      if (result.looks(r, c) > 0) {
        ++m.covered_cells;
        high_covered += high ? 1 : 0;
      }
      if (looks_working(r, c) > 0) {
        ++m.covered_cells_working;
        high_covered_working += high ? 1 : 0;
      }
    }
  }
  const double nt = std::max(1, m.enterable_cells);
  m.coverage = m.covered_cells / nt;
  m.coverage_working = m.covered_cells_working / nt;
  m.high_prob_coverage =
      m.high_prob_cells > 0 ? static_cast<double>(high_covered) / m.high_prob_cells : 0.0;
  m.high_prob_coverage_working =
      m.high_prob_cells > 0 ? static_cast<double>(high_covered_working) / m.high_prob_cells : 0.0;
  const double p_d = result.config.detection.p_d;
  m.discovery_probability = discoveryProbability(prior, obstacle, result.looks, p_d);
  m.discovery_probability_working = discoveryProbability(prior, obstacle, looks_working, p_d);

  // Swath bound, discrete form (swathCells).
  std::int64_t cells_bound = 0;
  std::int64_t cells_bound_working = 0;
  double swept_area = 0.0;
  for (const auto& u : result.uavs) {
    if (u.track.empty()) {
      continue;
    }
    const FootprintShape& shape = result.footprints.empty()
                                      ? result.footprint
                                      : result.footprints[static_cast<std::size_t>(u.group)];
    const double a = shape.semi_major_m;
    const double b = shape.semi_minor_m;
    const std::int64_t cells = swathCells(tables.of(u), u.track);
    cells_bound += cells;
    if (u.status == UavStatus::Working) {
      cells_bound_working += cells;
    }
    swept_area += kPi * a * b + 2.0 * b * u.path_length_m;
  }
  m.coverage_bound = std::min(1.0, static_cast<double>(cells_bound) / nt);
  m.coverage_bound_working = std::min(1.0, static_cast<double>(cells_bound_working) / nt);
  const std::vector<double> best = bestCellsMass(prior, obstacle);
  m.discovery_bound = bestOf(best, cells_bound);
  const double cell_area = prior.spec().cell_size * prior.spec().cell_size;
  m.swath_area_ratio = swept_area / (nt * cell_area);
  m.reach_bound = reachBound(result, obstacle, tables.maxReach()) / nt;
  const std::vector<std::int64_t> swath =
      swathCellsByMinute(result, tables, result.pos_gain_per_minute.size());
  m.pos_over_time = posOverTime(result, best, swath, enterableMass(prior, obstacle));
  m.coverage_over_time = coverageOverTime(result, map, tables, visibility, swath, tau);
  const DetectionOverTime detection = detectionOverTime(result, map, tables, visibility, motion,
                                                        first_frames_observed, first_step, &best);
  m.targets_move = motion != nullptr;
  m.cumulative_detection_probability = detection.final_probability;
  m.expected_time_to_detection_s = detection.expected_time_s;
  m.escaped_mass = detection.escaped_mass;
  m.discounted_detection = detection.discounted_probability;
  m.discounted_detection_bound = std::min(1.0, detection.discounted_bound);
  if (motion != nullptr) m.pos_over_time = detection.per_minute;

  m.targets_total = static_cast<int>(result.targets.size());
  m.targets_found = 0;
  for (const auto& t : result.targets) {
    m.targets_found += t.found ? 1 : 0;
  }
}

}  // namespace deroa::planner
