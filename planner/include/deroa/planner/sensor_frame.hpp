// SPDX-License-Identifier: MIT
#pragma once

#include <optional>

#include "deroa/planner/kinematics.hpp"
#include "deroa/planner/sensor.hpp"
#include "deroa/planner/visibility.hpp"
#include "deroa/planner/world_model.hpp"

namespace deroa::planner {

/// What one sensor frame covered: enterable footprint cells, and those of them hidden by terrain.
struct FrameCount {
  int enterable = 0;
  int hidden = 0;
};

/// The cells one sensor frame at `pose` observes — the enterable footprint cells in line of
/// sight (all of them without `visibility`) — each passed to `look(cell, index)`, index =
/// row·cols + col. The one definition of "a look" for planning, simulating and replaying
/// flown tracks.
template <class Look>
FrameCount forEachObservedCell(const WorldModel& world, const FootprintTables& tables,
                               const VisibilityCache* visibility, const Pose& pose, Look&& look) {
  FrameCount count;
  std::optional<VisibilityCache::From> sight;
  if (visibility) sight = visibility->from(pose.cell);
  for (const Offset o : tables.footprint(pose.heading)) {
    const geometry::Cell c{pose.cell.row + o.drow, pose.cell.col + o.dcol};
    if (!world.contains(c)) continue;
    const int i = world.index(c);
    if (!world.enterableIndex(i)) continue;
    ++count.enterable;
    if (sight && !sight->visible(c)) {
      ++count.hidden;  // in the footprint but hidden by terrain: not observed
      continue;
    }
    look(c, i);
  }
  return count;
}

}  // namespace deroa::planner
