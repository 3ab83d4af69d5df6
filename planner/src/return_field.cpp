// SPDX-License-Identifier: MIT
#include "deroa/planner/return_field.hpp"

#include <cmath>
#include <functional>
#include <limits>
#include <queue>

namespace deroa::planner {

namespace {

constexpr double kUnreachable = std::numeric_limits<double>::infinity();

double stepUnits(int heading, StepTime rule) {
  return rule == StepTime::Uniform || !isDiagonal(heading) ? 1.0 : std::sqrt(2.0);
}

}  // namespace

ReturnField::ReturnField(const geometry::Raster<std::uint8_t>& obstacle, geometry::Cell home,
                         StepTime rule)
    : spec_(obstacle.spec()),
      home_(home),
      rule_(rule),
      distance_(static_cast<std::size_t>(spec_.cellCount()), kUnreachable) {
  const auto index = [&](geometry::Cell c) {
    return static_cast<std::size_t>(c.row) * static_cast<std::size_t>(spec_.cols) +
           static_cast<std::size_t>(c.col);
  };
  if (!spec_.contains(home) || obstacle(home) != 0) return;
  using Entry = std::pair<double, std::size_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  distance_[index(home)] = 0.0;
  open.push({0.0, index(home)});
  while (!open.empty()) {
    const auto [d, i] = open.top();
    open.pop();
    if (d > distance_[i]) continue;
    const geometry::Cell c{static_cast<int>(i / static_cast<std::size_t>(spec_.cols)),
                           static_cast<int>(i % static_cast<std::size_t>(spec_.cols))};
    for (int h = 0; h < kHeadingCount; ++h) {
      const geometry::Cell n{c.row + kHeadingDRow[h], c.col + kHeadingDCol[h]};
      if (!spec_.contains(n) || obstacle(n) != 0) continue;
      const double nd = d + stepUnits(h, rule_);
      if (nd < distance_[index(n)]) {
        distance_[index(n)] = nd;
        open.push({nd, index(n)});
      }
    }
  }
}

double ReturnField::distance(geometry::Cell c) const {
  if (!spec_.contains(c)) return kUnreachable;
  return distance_[static_cast<std::size_t>(c.row) * static_cast<std::size_t>(spec_.cols) +
                   static_cast<std::size_t>(c.col)];
}

std::optional<int> ReturnField::headingHome(geometry::Cell c) const {
  const double here = distance(c);
  if (here == 0.0 || here == kUnreachable) return std::nullopt;
  std::optional<int> best;
  double best_d = here;
  for (int h = 0; h < kHeadingCount; ++h) {
    const geometry::Cell n{c.row + kHeadingDRow[h], c.col + kHeadingDCol[h]};
    // The neighbour the shortest way passes through: its distance plus the step equals ours.
    const double d = distance(n);
    if (d == kUnreachable) continue;
    if (std::abs(d + stepUnits(h, rule_) - here) < 1e-9 && (!best || d < best_d)) {
      best = h;
      best_d = d;
    }
  }
  return best;
}

}  // namespace deroa::planner
