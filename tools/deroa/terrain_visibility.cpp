// SPDX-License-Identifier: MIT
#include "terrain_visibility.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

#include "deroa/mapbuild/terrain_build.hpp"

namespace deroa::cli {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool hasElevation(const planner::PlanningMap& map) {
  return !map.elevation.mat().empty() && map.elevation.rows() == map.prior.rows() &&
         map.elevation.cols() == map.prior.cols();
}

// Highest ground in a map cell: terrain surface at 3 × 3 points, or the elevation band.
double highestGround(const planner::PlanningMap& map, const geometry::TerrainModel* terrain,
                     geometry::Cell c) {
  const geometry::GridSpec& spec = map.prior.spec();
  double h = hasElevation(map) ? static_cast<double>(map.elevation(c)) : kNaN;
  if (terrain != nullptr) {
    const Eigen::Vector2d centre = geometry::cellCenter(spec, c);
    for (int i = -1; i <= 1; ++i) {
      for (int j = -1; j <= 1; ++j) {
        const auto z =
            terrain->surfaceHeight(centre + 0.45 * spec.cell_size * Eigen::Vector2d(i, j));
        if (z && !(*z <= h)) h = *z;
      }
    }
  }
  return h;
}
}  // namespace

TerrainLineOfSight::TerrainLineOfSight(std::shared_ptr<const geometry::TerrainModel> terrain,
                                       const geometry::GridSpec& spec,
                                       const geometry::Raster<float>& elevation, double altitude_m,
                                       planner::AltitudeReference reference)
    : terrain_(std::move(terrain)), spec_(spec), altitude_m_(altitude_m), reference_(reference) {
  ground_.assign(static_cast<std::size_t>(spec.cellCount()), kNaN);
  const bool band =
      !elevation.mat().empty() && elevation.rows() == spec.rows && elevation.cols() == spec.cols;
  for (int r = 0; r < spec.rows; ++r) {
    for (int c = 0; c < spec.cols; ++c) {
      const auto z = terrain_ ? terrain_->surfaceHeight(geometry::cellCenter(spec, {r, c}))
                              : std::optional<double>{};
      ground_[index({r, c})] = z ? *z : (band ? static_cast<double>(elevation(r, c)) : kNaN);
    }
  }
}

double TerrainLineOfSight::eyeZ(geometry::Cell c) const {
  if (reference_ == planner::AltitudeReference::Amsl) return altitude_m_;
  const double g = ground_[index(c)];
  return (std::isnan(g) ? 0.0 : g) + altitude_m_;
}

bool TerrainLineOfSight::visible(geometry::Cell uav, geometry::Cell target) const {
  if (!spec_.contains(uav) || !spec_.contains(target)) return true;
  const double g = ground_[index(target)];
  if (std::isnan(g) || !terrain_) return true;
  const Eigen::Vector2d e = geometry::cellCenter(spec_, uav);
  const Eigen::Vector2d t = geometry::cellCenter(spec_, target);
  return terrain_->isVisible({e.x(), e.y(), eyeZ(uav)}, {t.x(), t.y(), g});
}

std::shared_ptr<const geometry::TerrainModel> loadBundleTerrain(const mapbuild::MapBundle& bundle,
                                                                const std::filesystem::path& dir) {
  if (!bundle.terrain_bt) return nullptr;
  return std::make_shared<const geometry::TerrainModel>(
      mapbuild::readBundleTerrain(dir, bundle.manifest, bundle.layers.spec().crs_wkt));
}

std::shared_ptr<const geometry::TerrainModel> attachTerrain(planner::PlanningMap& map,
                                                            const mapbuild::MapBundle& bundle,
                                                            const std::filesystem::path& dir,
                                                            const planner::MissionConfig& config) {
  if (bundle.layers.contains(mapbuild::kElevationBand)) {
    map.elevation = bundle.layers.at(mapbuild::kElevationBand);
  }
  std::shared_ptr<const geometry::TerrainModel> terrain = loadBundleTerrain(bundle, dir);
  if (terrain && config.occlusion) {
    map.line_of_sight = std::make_shared<TerrainLineOfSight>(
        terrain, map.prior.spec(), map.elevation, config.altitude_m, config.altitude_reference);
  }
  return terrain;
}

std::optional<double> minTerrainClearance(const planner::MissionResult& result,
                                          const planner::PlanningMap& map,
                                          const geometry::TerrainModel* terrain) {
  if (terrain == nullptr && !hasElevation(map)) return std::nullopt;
  const bool amsl = result.config.altitude_reference == planner::AltitudeReference::Amsl;
  const TerrainLineOfSight* los = dynamic_cast<const TerrainLineOfSight*>(map.line_of_sight.get());
  std::optional<double> lowest;
  for (const auto& u : result.uavs) {
    for (const auto& p : u.track) {
      const double high = highestGround(map, terrain, p.cell);
      if (std::isnan(high)) continue;
      double eye = result.config.altitude_m;
      if (!amsl) {
        // AGL over the ground under the cell centre (as the line of sight places the UAV).
        double base = los != nullptr ? los->groundZ(p.cell) : kNaN;
        if (std::isnan(base) && terrain != nullptr) {
          base = terrain->surfaceHeight(p.xy).value_or(kNaN);
        }
        if (std::isnan(base) && hasElevation(map)) base = map.elevation(p.cell);
        eye += std::isnan(base) ? high : base;
      }
      const double clearance = eye - high;
      if (!lowest || clearance < *lowest) lowest = clearance;
    }
  }
  return lowest;
}

std::string terrainClearanceWarning(const planner::MissionResult& result,
                                    const planner::PlanningMap& map,
                                    const geometry::TerrainModel* terrain) {
  const auto c = minTerrainClearance(result, map, terrain);
  if (!c || *c >= result.config.terrain_margin_m) return "";
  std::ostringstream s;
  s << std::fixed << std::setprecision(0) << "deroa: warning: the flight altitude ("
    << result.config.altitude_m << " m "
    << (result.config.altitude_reference == planner::AltitudeReference::Amsl ? "AMSL" : "AGL")
    << ") " << (*c < 0 ? "passes " : "comes within ") << std::abs(*c)
    << (*c < 0 ? " m below" : " m of") << " the terrain along the tracks, under the safety "
    << "margin fleet.terrain_margin_m = " << result.config.terrain_margin_m << " m\n";
  return s.str();
}

}  // namespace deroa::cli
