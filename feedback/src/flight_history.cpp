// SPDX-License-Identifier: MIT
#include "deroa/feedback/flight_history.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <tuple>

#include "deroa/geometry/error.hpp"
#include "deroa/geometry/format.hpp"
#include "deroa/planner/sensor_frame.hpp"

namespace deroa::feedback {

namespace {

constexpr double kPi = 3.14159265358979323846;
/// Times match within 1 ms: mission folders keep times to the millisecond.
constexpr double kTimeTolS = 1e-3;

/// The grid heading (0 = north, clockwise in 45° steps) nearest to the course a → b.
int courseHeading(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const double deg = std::atan2(b.x() - a.x(), b.y() - a.y()) * 180.0 / kPi;  // from north
  return static_cast<int>(std::lround(deg / 45.0) + planner::kHeadingCount) %
         planner::kHeadingCount;
}

std::string minutesText(double t_s) {
  return geometry::formatFixed(t_s / 60.0, 2) + " min";
}

std::string xyText(const Eigen::Vector2d& p) {
  return "(" + geometry::formatFixed(p.x(), 1) + ", " + geometry::formatFixed(p.y(), 1) + ")";
}

/// Reports are the same event when kind, time (within 1 ms), reporter, radius and place (the
/// point, or every area vertex, within 5 cm) agree.
bool sameEvent(const Report& a, const Report& b) {
  constexpr double kTol = 0.05;  // [m]
  auto near = [&](const Eigen::Vector2d& x, const Eigen::Vector2d& y) {
    return (x - y).norm() <= kTol;
  };
  auto sameRing = [&](const geometry::Ring& x, const geometry::Ring& y) {
    if (x.size() != y.size()) return false;
    for (std::size_t i = 0; i < x.size(); ++i) {
      if (!near(x[i], y[i])) return false;
    }
    return true;
  };
  if (a.kind != b.kind || std::abs(a.time_s - b.time_s) > kTimeTolS || a.uav != b.uav ||
      a.team != b.team || a.radius_m != b.radius_m || a.point.has_value() != b.point.has_value() ||
      (a.point && !near(*a.point, *b.point)) || a.area.size() != b.area.size()) {
    return false;
  }
  for (std::size_t k = 0; k < a.area.size(); ++k) {
    if (!sameRing(a.area[k].outer, b.area[k].outer) ||
        a.area[k].holes.size() != b.area[k].holes.size()) {
      return false;
    }
    for (std::size_t h = 0; h < a.area[k].holes.size(); ++h) {
      if (!sameRing(a.area[k].holes[h], b.area[k].holes[h])) return false;
    }
  }
  return true;
}

/// The cells a report names: the point's cell, the cells whose centre is within radius_m of
/// it, or whose centre lies in one of its areas.
std::vector<geometry::Cell> reportCells(const Report& r, const geometry::GridSpec& spec) {
  std::vector<geometry::Cell> out;
  auto scan = [&](double x0, double y0, double x1, double y1, auto&& keep) {
    const geometry::Cell a = geometry::cellAtNoBounds(spec, {x0, y1});  // north-west corner
    const geometry::Cell b = geometry::cellAtNoBounds(spec, {x1, y0});
    for (int row = std::max(0, a.row); row <= std::min(spec.rows - 1, b.row); ++row) {
      for (int col = std::max(0, a.col); col <= std::min(spec.cols - 1, b.col); ++col) {
        if (keep(geometry::cellCenter(spec, {row, col}))) out.push_back({row, col});
      }
    }
  };
  if (!r.area.empty()) {
    for (const geometry::Polygon& p : r.area) {
      double x0 = p.outer.front().x(), x1 = x0, y0 = p.outer.front().y(), y1 = y0;
      for (const auto& v : p.outer) {
        x0 = std::min(x0, v.x());
        x1 = std::max(x1, v.x());
        y0 = std::min(y0, v.y());
        y1 = std::max(y1, v.y());
      }
      scan(x0, y0, x1, y1, [&](const Eigen::Vector2d& c) { return geometry::covers(p, c); });
    }
    if (out.empty()) {  // an area smaller than a cell holds no centre: its centroid's cell
      Eigen::Vector2d sum_xy = Eigen::Vector2d::Zero();
      for (const auto& v : r.area.front().outer) sum_xy += v;
      const Eigen::Vector2d centroid = sum_xy / static_cast<double>(r.area.front().outer.size());
      if (const auto c = geometry::cellAt(spec, centroid)) out.push_back(*c);
    }
    std::sort(out.begin(), out.end(), [](geometry::Cell a, geometry::Cell b) {
      return std::tie(a.row, a.col) < std::tie(b.row, b.col);
    });
    out.erase(std::unique(out.begin(), out.end(),
                          [](geometry::Cell a, geometry::Cell b) {
                            return a.row == b.row && a.col == b.col;
                          }),
              out.end());
    return out;
  }
  if (!r.point) return out;
  const Eigen::Vector2d p = *r.point;
  if (r.radius_m > 0.0) {
    scan(p.x() - r.radius_m, p.y() - r.radius_m, p.x() + r.radius_m, p.y() + r.radius_m,
         [&](const Eigen::Vector2d& c) { return (c - p).norm() <= r.radius_m; });
  }
  if (out.empty()) {
    if (const auto c = geometry::cellAt(spec, p)) out.push_back(*c);
  }
  return out;
}

/// Merges the tracks of each UAV into one, in time order (identical vertices once).
std::vector<FlownTrack> mergedByUav(std::vector<FlownTrack> tracks) {
  std::map<int, FlownTrack> by_uav;
  for (FlownTrack& t : tracks) {
    FlownTrack& m = by_uav[t.uav];
    if (m.points.empty()) {
      m.uav = t.uav;
      m.source = t.source;
    }
    m.points.insert(m.points.end(), t.points.begin(), t.points.end());
  }
  std::vector<FlownTrack> out;
  for (auto& [id, t] : by_uav) {
    std::stable_sort(t.points.begin(), t.points.end(),
                     [](const FlownPoint& a, const FlownPoint& b) { return a.time_s < b.time_s; });
    t.points.erase(std::unique(t.points.begin(), t.points.end(),
                               [](const FlownPoint& a, const FlownPoint& b) {
                                 return a.time_s == b.time_s && a.xy == b.xy;
                               }),
                   t.points.end());
    out.push_back(std::move(t));
  }
  return out;
}

}  // namespace

std::vector<FlownFrame> flownFrames(const FlownTrack& track, const geometry::GridSpec& spec,
                                    int first_heading, std::optional<geometry::Cell> already_in) {
  std::vector<FlownFrame> frames;
  const auto& pts = track.points;
  if (pts.empty()) return frames;
  int heading = first_heading;
  for (std::size_t k = 1; k < pts.size(); ++k) {
    if (pts[k].xy != pts[0].xy) {
      heading = courseHeading(pts[0].xy, pts[k].xy);
      break;
    }
  }
  std::optional<geometry::Cell> current = already_in;  // the cell of the latest frame
  auto frameAt = [&](const Eigen::Vector2d& xy, double t, int h) {
    const auto cell = geometry::cellAt(spec, xy);
    if (!cell) return;
    if (current && current->row == cell->row && current->col == cell->col) return;
    current = cell;
    frames.push_back({planner::Pose{*cell, h, t}, xy});
  };
  frameAt(pts[0].xy, pts[0].time_s, heading);
  const double spacing = spec.cell_size / 3.0;
  for (std::size_t k = 1; k < pts.size(); ++k) {
    const FlownPoint& a = pts[k - 1];
    const FlownPoint& b = pts[k];
    const double len = (b.xy - a.xy).norm();
    if (len == 0.0) continue;
    heading = courseHeading(a.xy, b.xy);
    int n = std::max(1, static_cast<int>(std::ceil(len / spacing)));
    if (n % 2 == 0) ++n;
    for (int j = 1; j <= n; ++j) {
      const double f = static_cast<double>(j) / n;
      frameAt(a.xy + f * (b.xy - a.xy), a.time_s + f * (b.time_s - a.time_s), heading);
    }
  }
  return frames;
}

SearchState initialState(const geometry::Raster<float>& prior,
                         const std::vector<planner::UavResult>& planned) {
  SearchState s;
  s.belief = geometry::Raster<float>(prior.spec(), prior.mat().clone());  // not shared
  s.looks = geometry::Raster<std::int32_t>(prior.spec(), 0);
  for (const planner::UavResult& u : planned) {
    planner::UavStart start;
    if (!u.track.empty()) {
      start.pose = {u.track.front().cell, u.track.front().heading, u.track.front().time_s};
    }
    start.status = u.track.empty() ? u.status : planner::UavStatus::Working;
    if (u.track.empty()) start.status_time_s = u.failure_time_s;
    if (static_cast<int>(s.uavs.size()) < u.id) s.uavs.resize(static_cast<std::size_t>(u.id));
    s.uavs[static_cast<std::size_t>(u.id - 1)] = start;
  }
  s.looked_until_s.resize(s.uavs.size());
  return s;
}

UpdateSummary applyUpdate(SearchState& state, const UpdateContext& ctx,
                          std::vector<FlownTrack> tracks, std::vector<Report> reports,
                          std::optional<double> now_s, int uav_count) {
  const planner::WorldModel& world = *ctx.map;
  const geometry::GridSpec& spec = world.spec();
  constexpr double kInf = std::numeric_limits<double>::infinity();
  UpdateSummary sum;
  auto mass = [&] {
    double m = 0.0;
    for (int i = 0; i < spec.rows * spec.cols; ++i) {
      if (world.enterableIndex(i)) m += state.belief.mat()(i / spec.cols, i % spec.cols);
    }
    return m;
  };
  sum.mass_before = mass();
  auto afterTheEnd = [&](const std::string& source, const std::string& what, double t) {
    throw InputError(source, what + " " + minutesText(t) + " is after the mission end (" +
                                 minutesText(ctx.duration_s) + ")");
  };

  // --- what was read, checked against the mission (each track before merging, so that a
  // message names its own file) ----------------------------------------------------------------
  double latest = state.now_s;
  for (const FlownTrack& t : tracks) {
    if (t.uav < 1 || t.uav > uav_count) {
      throw InputError(t.source, "UAV " + std::to_string(t.uav) +
                                     " is not in the mission, which has UAVs 1 to " +
                                     std::to_string(uav_count));
    }
    for (const FlownPoint& p : t.points) {
      if (!geometry::cellAt(spec, p.xy)) {
        throw InputError(t.source, "UAV " + std::to_string(t.uav) + " at " + minutesText(p.time_s) +
                                       ": position " + xyText(p.xy) + " is off the map");
      }
      if (p.time_s > ctx.duration_s + kTimeTolS) {
        afterTheEnd(t.source, "UAV " + std::to_string(t.uav) + ": time", p.time_s);
      }
      latest = std::max(latest, p.time_s);
    }
  }
  tracks = mergedByUav(std::move(tracks));
  std::stable_sort(reports.begin(), reports.end(),
                   [](const Report& a, const Report& b) { return a.time_s < b.time_s; });
  std::vector<Report> fresh;
  for (Report& r : reports) {
    if (r.uav && (*r.uav < 1 || *r.uav > uav_count)) {
      throw InputError(r.source, "UAV " + std::to_string(*r.uav) +
                                     " is not in the mission, which has UAVs 1 to " +
                                     std::to_string(uav_count));
    }
    if (r.time_s > ctx.duration_s + kTimeTolS) {
      afterTheEnd(r.source, std::string(reportKindName(r.kind)) + " report at", r.time_s);
    }
    const bool positioned = r.kind != ReportKind::Lost && r.kind != ReportKind::Landed;
    if (positioned && reportCells(r, spec).empty()) {
      throw InputError(r.source, std::string(reportKindName(r.kind)) +
                                     " report names no cell of the map (outside it)");
    }
    latest = std::max(latest, r.time_s);
    const auto same = [&](const Report& o) { return sameEvent(o, r); };
    if (std::any_of(fresh.begin(), fresh.end(), same)) {
      sum.warnings.push_back(r.source + ": the same " + reportKindName(r.kind) + " report (" +
                             minutesText(r.time_s) + ") is given twice; applied once");
      continue;
    }
    if (std::any_of(state.reports.begin(), state.reports.end(), same)) {
      sum.warnings.push_back(r.source + ": this " + std::string(reportKindName(r.kind)) +
                             " report (" + minutesText(r.time_s) +
                             ") was applied by an earlier update; not applied again");
      continue;
    }
    fresh.push_back(std::move(r));
  }
  const double now = now_s.value_or(latest);
  if (now > ctx.duration_s + kTimeTolS) afterTheEnd("--now", "update time", now);
  if (now < state.now_s) {
    throw InputError("--now", "update time " + minutesText(now) +
                                  " is before the previous update's (" + minutesText(state.now_s) +
                                  ")");
  }
  for (const FlownTrack& t : tracks) {
    if (t.points.back().time_s > now + kTimeTolS) {
      throw InputError(t.source, "UAV " + std::to_string(t.uav) + ": track point at " +
                                     minutesText(t.points.back().time_s) +
                                     " is in the future of the update time " + minutesText(now));
    }
  }
  for (const Report& r : fresh) {
    if (r.time_s > now + kTimeTolS) {
      throw InputError(r.source, std::string(reportKindName(r.kind)) + " report at " +
                                     minutesText(r.time_s) +
                                     " is in the future of the update time " + minutesText(now));
    }
  }
  sum.now_s = now;

  // When each UAV's flight ended, if it was reported lost or landed (before or now).
  std::vector<double> flight_end(static_cast<std::size_t>(uav_count), kInf);
  for (int id = 1; id <= uav_count; ++id) {
    const planner::UavStart& s = state.uavs[static_cast<std::size_t>(id - 1)];
    if (s.status != planner::UavStatus::Working) {
      flight_end[static_cast<std::size_t>(id - 1)] = s.status_time_s.value_or(s.pose.time_s);
    }
  }
  for (const Report& r : fresh) {
    if (r.kind == ReportKind::Lost || r.kind == ReportKind::Landed) {
      double& end = flight_end[static_cast<std::size_t>(*r.uav - 1)];
      end = std::min(end, r.time_s);
    }
  }

  // --- the looks flown since each UAV's last one in the map ------------------------------------
  struct Look {
    int uav;
    planner::Pose pose;
  };
  std::vector<Look> flown_looks;  // applied in time order with the reports, below
  state.looked_until_s.resize(static_cast<std::size_t>(uav_count));
  auto until = [&](int uav) -> std::optional<double>& {
    return state.looked_until_s[static_cast<std::size_t>(uav - 1)];
  };
  auto isNew = [&](int uav, double t) { return !until(uav) || t > *until(uav) + kTimeTolS; };
  std::vector<bool> has_track(static_cast<std::size_t>(uav_count), false);
  for (const FlownTrack& t : tracks) {
    planner::UavStart& s = state.uavs[static_cast<std::size_t>(t.uav - 1)];
    const std::string uav = "UAV " + std::to_string(t.uav);
    const double end = flight_end[static_cast<std::size_t>(t.uav - 1)];
    if (t.points.back().time_s > end + kTimeTolS) {
      sum.warnings.push_back(t.source + ": " + uav + " was reported lost or landed at " +
                             minutesText(end) + " but its track goes on to " +
                             minutesText(t.points.back().time_s) + "; the track is still used");
    }
    const auto old = std::count_if(t.points.begin(), t.points.end(), [&](const FlownPoint& p) {
      return until(t.uav) && p.time_s < *until(t.uav) - kTimeTolS;
    });
    if (old > 0) {
      sum.warnings.push_back(t.source + ": " + uav + ": " + std::to_string(old) +
                             " vertices before " + minutesText(*until(t.uav)) +
                             " are in the map already (an earlier log, or its plan when it "
                             "had no log); not applied again");
    }
    const std::optional<geometry::Cell> already_in =
        until(t.uav) ? std::optional<geometry::Cell>(s.pose.cell) : std::nullopt;
    const std::vector<FlownFrame> frames = flownFrames(t, spec, s.pose.heading, already_in);
    std::optional<std::size_t> in_zone;  // the no-fly zone the track is in, if any
    for (const FlownFrame& f : frames) {
      std::optional<std::size_t> zone;
      if (!world.enterable(f.pose.cell) && ctx.no_fly) {
        for (std::size_t z = 0; z < ctx.no_fly->size() && !zone; ++z) {
          if (geometry::covers((*ctx.no_fly)[z], f.xy)) zone = z;
        }
        if (!zone) zone = ctx.no_fly->size();  // an obstacle cell outside every polygon
      }
      if (zone && zone != in_zone && isNew(t.uav, f.pose.time_s)) {
        sum.warnings.push_back(t.source + ": " + uav + " enters " +
                               (*zone < ctx.no_fly->size()
                                    ? "no-fly zone " + std::to_string(*zone + 1)
                                    : std::string("an obstacle cell")) +
                               " at " + minutesText(f.pose.time_s) + ", " + xyText(f.xy) +
                               "; the track is still used");
      }
      in_zone = zone;
      if (isNew(t.uav, f.pose.time_s)) flown_looks.push_back({t.uav, f.pose});
    }
    // Up to the last vertex: a later log that starts where this one ended does not look again
    // at the cell it was in.
    const FlownPoint& last = t.points.back();
    if (isNew(t.uav, last.time_s)) until(t.uav) = last.time_s;
    has_track[static_cast<std::size_t>(t.uav - 1)] = true;
    if (last.time_s >= s.pose.time_s) {
      s.pose = {*geometry::cellAt(spec, last.xy),
                frames.empty() ? s.pose.heading : frames.back().pose.heading, last.time_s};
    }
    sum.tracks.push_back(t);
  }
  // Working UAVs without a flown track are taken to have flown their plan up to now, or to when
  // they were reported lost or landed.
  for (int id = 1; id <= uav_count && ctx.planned != nullptr; ++id) {
    planner::UavStart& s = state.uavs[static_cast<std::size_t>(id - 1)];
    if (has_track[static_cast<std::size_t>(id - 1)] || s.status != planner::UavStatus::Working) {
      continue;
    }
    const auto it = std::find_if(ctx.planned->begin(), ctx.planned->end(),
                                 [&](const planner::UavResult& u) { return u.id == id; });
    if (it == ctx.planned->end() || it->track.empty()) continue;
    const double end = std::min(now, flight_end[static_cast<std::size_t>(id - 1)]);
    bool moved = false;
    for (const planner::TrackPoint& p : it->track) {
      if (!isNew(id, p.time_s) || p.time_s > end + kTimeTolS) continue;
      flown_looks.push_back({id, {p.cell, p.heading, p.time_s}});
      until(id) = p.time_s;
      s.pose = {p.cell, p.heading, p.time_s};
      moved = true;
    }
    if (moved) {
      sum.assumed_on_plan.push_back(id);
      sum.warnings.push_back("UAV " + std::to_string(id) +
                             ": no flown track; taken to have flown its plan up to " +
                             minutesText(s.pose.time_s));
    }
  }
  std::stable_sort(flown_looks.begin(), flown_looks.end(),
                   [](const Look& a, const Look& b) { return a.pose.time_s < b.pose.time_s; });

  // A UAV's detection or clue is the outcome of its look at that time: the cells it names get
  // that report's update, not also a "not detected" from the same frame.
  std::vector<std::vector<int>> reported_cells(flown_looks.size());
  for (const Report& r : fresh) {
    if (!r.uav || (r.kind != ReportKind::Detection && r.kind != ReportKind::Clue)) continue;
    std::optional<std::size_t> frame;  // the UAV's latest look at or before the report
    for (std::size_t k = 0; k < flown_looks.size(); ++k) {
      if (flown_looks[k].pose.time_s > r.time_s + kTimeTolS) break;
      if (flown_looks[k].uav == *r.uav) frame = k;
    }
    if (!frame) continue;
    for (const geometry::Cell c : reportCells(r, spec)) {
      reported_cells[*frame].push_back(world.index(c));
    }
  }

  // --- reports, and the looks in time order with them: a report updates the map as it was when
  // it was made (a report taken as genuine with probability c does not commute with Eq. 3) -----
  float* belief = reinterpret_cast<float*>(state.belief.mat().data);
  std::int32_t* looks = reinterpret_cast<std::int32_t*>(state.looks.mat().data);
  // Moving targets: the map stands at the time step of the previous update and is predicted
  // forward before each look or report (both come in time order).
  int belief_step = ctx.motion != nullptr ? ctx.motion->stepAt(state.now_s) : 0;
  std::vector<float> moving;
  auto advanceTo = [&](double t_s) {
    if (ctx.motion == nullptr || ctx.motion->stepAt(t_s) <= belief_step) return;
    const auto n = static_cast<std::size_t>(spec.rows) * static_cast<std::size_t>(spec.cols);
    moving.assign(belief, belief + n);
    planner::predictProbabilities(*ctx.motion, moving, belief_step, ctx.motion->stepAt(t_s));
    std::copy(moving.begin(), moving.end(), belief);
  };
  auto applyLook = [&](std::size_t k) {
    advanceTo(flown_looks[k].pose.time_s);
    ++sum.frames;
    const std::vector<int>& outcome = reported_cells[k];
    const planner::FrameCount count = planner::forEachObservedCell(
        world, *ctx.footprints.at(static_cast<std::size_t>(flown_looks[k].uav - 1)), ctx.visibility,
        flown_looks[k].pose, [&](geometry::Cell, int i) {
          ++looks[i];
          ++sum.looks;
          if (std::find(outcome.begin(), outcome.end(), i) != outcome.end()) return;
          belief[i] = static_cast<float>(planner::bayesUpdate(belief[i], false, ctx.detection));
        });
    sum.hidden += count.hidden;
  };
  auto applyReport = [&](const Report& r) {
    if (r.kind == ReportKind::Lost || r.kind == ReportKind::Landed) {
      planner::UavStart& s = state.uavs[static_cast<std::size_t>(*r.uav - 1)];
      if (s.status != planner::UavStatus::Working) return;  // the earliest end stands
      s.status =
          r.kind == ReportKind::Lost ? planner::UavStatus::Faulty : planner::UavStatus::Landed;
      s.status_time_s = r.time_s;
      if (r.point) {
        if (const auto c = geometry::cellAt(spec, *r.point)) s.pose.cell = *c;
      }
      return;
    }
    advanceTo(r.time_s);
    const bool detected = r.kind != ReportKind::Searched;
    planner::DetectionModel model = ctx.detection;
    if (r.kind == ReportKind::Searched) model.p_d = *r.p_d;
    for (const geometry::Cell c : reportCells(r, spec)) {
      const int i = world.index(c);
      if (!world.enterableIndex(i)) continue;
      const double p = belief[i];
      belief[i] = static_cast<float>(r.confidence * planner::bayesUpdate(p, detected, model) +
                                     (1.0 - r.confidence) * p);
    }
  };
  std::size_t next_look = 0;
  for (const Report& r : fresh) {
    for (; next_look < flown_looks.size() && flown_looks[next_look].pose.time_s <= r.time_s;
         ++next_look) {
      applyLook(next_look);
    }
    applyReport(r);
  }
  for (; next_look < flown_looks.size(); ++next_look) applyLook(next_look);
  advanceTo(now);
  state.reports.insert(state.reports.end(), fresh.begin(), fresh.end());
  sum.reports = std::move(fresh);
  state.now_s = now;
  sum.mass_after = mass();
  for (int i = 0; i < spec.rows * spec.cols; ++i) {
    if (!world.enterableIndex(i)) continue;
    ++sum.enterable_cells;
    sum.covered_cells += looks[i] > 0 ? 1 : 0;
  }
  return sum;
}

}  // namespace deroa::feedback
