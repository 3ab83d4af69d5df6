// SPDX-License-Identifier: MIT
// The planner's line-of-sight interface answered by the bundle's terrain model (OctoMap via
// geometry::TerrainModel): the only place the planner and the terrain meet.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "deroa/geometry/terrain.hpp"
#include "deroa/mapbuild/bundle.hpp"
#include "deroa/planner/mission_result.hpp"

namespace deroa::cli {

/// Line of sight from the UAV above a cell (altitude AGL over the cell centre's terrain, or
/// AMSL) to a cell's ground point (terrain surface at the cell centre). Cells without terrain
/// (voids, outside the model) count as visible.
class TerrainLineOfSight final : public planner::LineOfSight {
 public:
  TerrainLineOfSight(std::shared_ptr<const geometry::TerrainModel> terrain,
                     const geometry::GridSpec& spec,
                     const geometry::Raster<float>& elevation,  // may be empty
                     double altitude_m, planner::AltitudeReference reference);

  bool visible(geometry::Cell uav, geometry::Cell target) const override;
  double groundZ(geometry::Cell c) const { return ground_[index(c)]; }  ///< NaN: no terrain
  double eyeZ(geometry::Cell c) const;                                  ///< [m AMSL]

 private:
  std::size_t index(geometry::Cell c) const {
    return static_cast<std::size_t>(c.row) * static_cast<std::size_t>(spec_.cols) +
           static_cast<std::size_t>(c.col);
  }
  std::shared_ptr<const geometry::TerrainModel> terrain_;
  geometry::GridSpec spec_;
  std::vector<double> ground_;
  double altitude_m_;
  planner::AltitudeReference reference_;
};

/// Reads the bundle's terrain model when it has one, else null.
std::shared_ptr<const geometry::TerrainModel> loadBundleTerrain(const mapbuild::MapBundle& bundle,
                                                                const std::filesystem::path& dir);

/// Fills map.elevation (band "elevation") and, when the bundle has a terrain model and
/// config.occlusion is set, map.line_of_sight. Returns the terrain model (null without one).
std::shared_ptr<const geometry::TerrainModel> attachTerrain(planner::PlanningMap& map,
                                                            const mapbuild::MapBundle& bundle,
                                                            const std::filesystem::path& dir,
                                                            const planner::MissionConfig& config);

/// The lowest clearance of the flown tracks over the terrain (highest of 3 × 3 points in each
/// track cell of the terrain model, or the elevation band without one) [m]; nullopt without a DEM.
std::optional<double> minTerrainClearance(const planner::MissionResult& result,
                                          const planner::PlanningMap& map,
                                          const geometry::TerrainModel* terrain);

/// "deroa: warning: ..." line (for stderr) when the clearance is below config.terrain_margin_m,
/// else "".
std::string terrainClearanceWarning(const planner::MissionResult& result,
                                    const planner::PlanningMap& map,
                                    const geometry::TerrainModel* terrain);

}  // namespace deroa::cli
