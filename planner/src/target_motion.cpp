// SPDX-License-Identifier: MIT
#include "deroa/planner/target_motion.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace deroa::planner {

namespace {

/// Whole cells of a displacement, halves rounded up (with room for rounding of x / cell).
int wholeCells(double metres, double cell_m) {
  return static_cast<int>(std::floor(metres / cell_m + 0.5 + 1e-9));
}

/// The 1-D kernel of a random walk with per-axis variance `var` [cells²] (see TargetMotion).
std::vector<double> diffusionKernel(double var) {
  if (!(var > 0.0)) return {};
  if (var <= 2.0 / 3.0) return {var / 2.0, 1.0 - var, var / 2.0};
  const double sigma = std::sqrt(var);
  const int radius = static_cast<int>(std::ceil(3.0 * sigma));
  std::vector<double> k(static_cast<std::size_t>(2 * radius + 1));
  double sum = 0.0;
  for (int i = -radius; i <= radius; ++i) {
    const double w = std::exp(-0.5 * i * i / var);
    k[static_cast<std::size_t>(i + radius)] = w;
    sum += w;
  }
  for (double& w : k) w /= sum;
  return k;
}

/// An index drawn from non-negative weights summing to 1.
int drawIndex(const std::vector<double>& weights, Rng& rng) {
  double u = uniform01(rng);
  for (std::size_t i = 0; i + 1 < weights.size(); ++i) {
    if (u < weights[i]) return static_cast<int>(i);
    u -= weights[i];
  }
  return static_cast<int>(weights.size()) - 1;
}

}  // namespace

TargetMotion::TargetMotion(const MotionConfig& config, const geometry::GridSpec& spec,
                           const geometry::Raster<float>& road_buffer, double default_step_s)
    : static_(config.isStatic()),
      spec_(spec),
      config_(config),
      step_s_(config.step_s.value_or(default_step_s)) {
  if (!(step_s_ > 0.0)) throw std::invalid_argument("target motion: time step must be > 0");
  const double cell = spec_.cell_size;
  if (!config_.drift.empty()) {
    std::sort(config_.drift.begin(), config_.drift.end(),
              [](const DriftSegment& a, const DriftSegment& b) { return a.from_s < b.from_s; });
  }
  if (config_.roads) {
    const RoadMotion& r = *config_.roads;
    const int n = spec_.cellCount();
    road_.assign(static_cast<std::size_t>(n), 0);
    if (!road_buffer.empty() && road_buffer.spec().rows == spec_.rows &&
        road_buffer.spec().cols == spec_.cols) {
      for (int row = 0; row < spec_.rows; ++row) {
        for (int col = 0; col < spec_.cols; ++col) {
          if (road_buffer(row, col) >= r.min_buffer) {
            road_[static_cast<std::size_t>(row * spec_.cols + col)] = 1;
          }
        }
      }
    }
    road_next_.resize(static_cast<std::size_t>(n));
    off_road_next_.resize(static_cast<std::size_t>(n));
    for (int row = 0; row < spec_.rows; ++row) {
      for (int col = 0; col < spec_.cols; ++col) {
        const int i = row * spec_.cols + col;
        if (road_[static_cast<std::size_t>(i)] == 0) continue;
        for (int dr = -1; dr <= 1; ++dr) {
          for (int dc = -1; dc <= 1; ++dc) {
            if ((dr == 0 && dc == 0) || !spec_.contains({row + dr, col + dc})) continue;
            const int j = (row + dr) * spec_.cols + col + dc;
            (road_[static_cast<std::size_t>(j)] != 0 ? road_next_
                                                     : off_road_next_)[static_cast<std::size_t>(i)]
                .push_back(j);
          }
        }
      }
    }
    const double cells_per_step = r.speed_mps * step_s_ / cell;
    road_substeps_ = cells_per_step > 0.0 ? static_cast<int>(std::ceil(cells_per_step)) : 0;
    road_move_ = road_substeps_ > 0 ? cells_per_step / road_substeps_ : 0.0;
    road_leave_ = 1.0 - std::pow(1.0 - r.leave_per_km, r.speed_mps * step_s_ / 1000.0);
  }
  const double d = config_.diffusion_speed_mps
                       ? *config_.diffusion_speed_mps * *config_.diffusion_speed_mps * step_s_ / 4.0
                       : config_.diffusion_m2_per_s;
  kernel_ = diffusionKernel(2.0 * d * step_s_ / (cell * cell));
  int drift_cells = 0;
  for (const DriftSegment& seg : config_.drift) {
    drift_cells = std::max(
        drift_cells,
        static_cast<int>(
            std::ceil(std::max(std::abs(seg.east_mps), std::abs(seg.north_mps)) * step_s_ / cell)) +
            1);
  }
  reach_per_step_ =
      static_cast<int>(kernel_.size()) / 2 + drift_cells + (config_.roads ? road_substeps_ + 1 : 0);
}

int TargetMotion::stepAt(double t_s) const {
  return std::max(0, static_cast<int>(std::floor(t_s / step_s_ + 1e-9)));
}

void TargetMotion::driftAt(double t_s, double& east_m, double& north_m) const {
  east_m = 0.0;
  north_m = 0.0;
  for (std::size_t i = 0; i < config_.drift.size(); ++i) {
    const double from = config_.drift[i].from_s;
    const double to = i + 1 < config_.drift.size() ? config_.drift[i + 1].from_s : t_s;
    const double dt = std::min(t_s, to) - from;
    if (dt <= 0.0) break;
    east_m += config_.drift[i].east_mps * dt;
    north_m += config_.drift[i].north_mps * dt;
  }
}

CellShift TargetMotion::driftShift(int from, int to) const {
  if (config_.drift.empty() || to <= from) return {};
  double e0 = 0.0, n0 = 0.0, e1 = 0.0, n1 = 0.0;
  driftAt(from * step_s_, e0, n0);
  driftAt(to * step_s_, e1, n1);
  const double cell = spec_.cell_size;
  // North is row − 1.
  return {-(wholeCells(n1, cell) - wholeCells(n0, cell)),
          wholeCells(e1, cell) - wholeCells(e0, cell)};
}

CellShift TargetMotion::driftShift(int k) const {
  return driftShift(k - 1, k);
}

void TargetMotion::step(std::vector<double>& local, int k, const CellRect& w) const {
  const int width = w.width();
  const int height = w.height();
  const int cols = spec_.cols;
  auto localOf = [&](int grid) {  // −1 outside the window
    const int r = grid / cols - w.row0;
    const int c = grid % cols - w.col0;
    return r >= 0 && r < height && c >= 0 && c < width ? r * width + c : -1;
  };
  auto isRoad = [&](int r, int c) {
    return !road_.empty() && road_[static_cast<std::size_t>((r + w.row0) * cols + c + w.col0)] != 0;
  };
  std::vector<double> next(local.size(), 0.0);
  // 1. Roads: leave, then the sub-steps along the road.
  auto spread = [&](int r, int c, double moved, const std::vector<int>& to) {
    local[static_cast<std::size_t>(r * width + c)] -= moved;
    const double each = moved / static_cast<double>(to.size());
    for (const int j : to) {
      const int l = localOf(j);
      if (l >= 0) next[static_cast<std::size_t>(l)] += each;
    }
  };
  if (!road_.empty()) {
    for (int sub = 0; sub <= road_substeps_; ++sub) {
      const bool leaving = sub == 0;
      if (leaving && !(road_leave_ > 0.0)) continue;
      std::fill(next.begin(), next.end(), 0.0);
      for (int r = 0; r < height; ++r) {
        for (int c = 0; c < width; ++c) {
          const double m = local[static_cast<std::size_t>(r * width + c)];
          if (m == 0.0 || !isRoad(r, c)) continue;
          const auto g = static_cast<std::size_t>((r + w.row0) * cols + c + w.col0);
          const std::vector<int>& to = leaving ? off_road_next_[g] : road_next_[g];
          if (!to.empty()) spread(r, c, m * (leaving ? road_leave_ : road_move_), to);
        }
      }
      for (std::size_t i = 0; i < local.size(); ++i) local[i] += next[i];
    }
  }
  // 2. Diffusion off the roads: separable, along the rows into `next`, then along the columns;
  // mass on a road cell stays where the road step put it.
  if (!kernel_.empty()) {
    const int taps = static_cast<int>(kernel_.size());
    const int half = taps / 2;
    std::fill(next.begin(), next.end(), 0.0);
    for (int r = 0; r < height; ++r) {
      for (int c = 0; c < width; ++c) {
        const std::size_t i = static_cast<std::size_t>(r * width + c);
        const double m = local[i];
        if (m == 0.0 || isRoad(r, c)) continue;
        local[i] = 0.0;
        const int lo = std::max(0, half - c);
        const int hi = std::min(taps, width - c + half);
        for (int t = lo; t < hi; ++t) {
          next[i + static_cast<std::size_t>(t) - static_cast<std::size_t>(half)] +=
              m * kernel_[static_cast<std::size_t>(t)];
        }
      }
    }
    // `local` keeps the road cells' own mass; the rest spreads along the columns onto it.
    for (int r = 0; r < height; ++r) {
      for (int c = 0; c < width; ++c) {
        const double m = next[static_cast<std::size_t>(r * width + c)];
        if (m == 0.0) continue;
        const int lo = std::max(0, half - r);
        const int hi = std::min(taps, height - r + half);
        for (int t = lo; t < hi; ++t) {
          local[static_cast<std::size_t>((r + t - half) * width + c)] +=
              m * kernel_[static_cast<std::size_t>(t)];
        }
      }
    }
  }
  // 3. Drift by whole cells.
  const CellShift d = driftShift(k);
  if (d.drow != 0 || d.dcol != 0) {
    std::fill(next.begin(), next.end(), 0.0);
    for (int r = std::max(0, -d.drow); r < std::min(height, height - d.drow); ++r) {
      for (int c = std::max(0, -d.dcol); c < std::min(width, width - d.dcol); ++c) {
        next[static_cast<std::size_t>((r + d.drow) * width + c + d.dcol)] =
            local[static_cast<std::size_t>(r * width + c)];
      }
    }
    local.swap(next);
  }
}

void TargetMotion::predict(std::vector<float>& mass, int k, const CellRect& w) const {
  if (static_) return;
  const int cols = spec_.cols;
  std::vector<double> local(static_cast<std::size_t>(w.width()) * w.height());
  for (int r = 0; r < w.height(); ++r) {
    for (int c = 0; c < w.width(); ++c) {
      local[static_cast<std::size_t>(r * w.width() + c)] =
          mass[static_cast<std::size_t>((r + w.row0) * cols + c + w.col0)];
    }
  }
  step(local, k, w);
  for (int r = 0; r < w.height(); ++r) {
    for (int c = 0; c < w.width(); ++c) {
      mass[static_cast<std::size_t>((r + w.row0) * cols + c + w.col0)] =
          static_cast<float>(std::max(0.0, local[static_cast<std::size_t>(r * w.width() + c)]));
    }
  }
}

double TargetMotion::predict(std::vector<float>& mass, int k) const {
  if (static_) return 0.0;
  double before = 0.0;
  for (const float m : mass) before += m;
  predict(mass, k, CellRect{0, 0, spec_.rows, spec_.cols});
  double after = 0.0;
  for (const float m : mass) after += m;
  return std::max(0.0, before - after);
}

std::optional<geometry::Cell> TargetMotion::move(geometry::Cell cell, int k, Rng& rng) const {
  if (static_) return cell;
  auto index = [&](geometry::Cell c) {
    return static_cast<std::size_t>(c.row * spec_.cols + c.col);
  };
  auto cellOf = [&](int i) { return geometry::Cell{i / spec_.cols, i % spec_.cols}; };
  bool on_road = !road_.empty() && road_[index(cell)] != 0;
  if (on_road) {
    const std::vector<int>& off = off_road_next_[index(cell)];
    if (!off.empty() && uniform01(rng) < road_leave_) {
      cell = cellOf(off[static_cast<std::size_t>(uniformIndex(rng, static_cast<int>(off.size())))]);
      on_road = false;
    }
    for (int s = 0; s < road_substeps_ && on_road; ++s) {
      const std::vector<int>& next = road_next_[index(cell)];
      if (!next.empty() && uniform01(rng) < road_move_) {
        cell = cellOf(
            next[static_cast<std::size_t>(uniformIndex(rng, static_cast<int>(next.size())))]);
      }
    }
  }
  if (!kernel_.empty() && !on_road) {
    const int half = static_cast<int>(kernel_.size()) / 2;
    const int dcol = drawIndex(kernel_, rng) - half;
    const int drow = drawIndex(kernel_, rng) - half;
    cell = {cell.row + drow, cell.col + dcol};
    if (!spec_.contains(cell)) return std::nullopt;
  }
  const CellShift s = driftShift(k);
  cell = {cell.row + s.drow, cell.col + s.dcol};
  if (!spec_.contains(cell)) return std::nullopt;
  return cell;
}

}  // namespace deroa::planner
