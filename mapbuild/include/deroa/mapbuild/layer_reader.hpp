// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "deroa/geometry/polygon.hpp"
#include "deroa/geometry/raster.hpp"
#include "deroa/geometry/terrain.hpp"
#include "deroa/mapbuild/config.hpp"
#include "deroa/mapbuild/road_buffer.hpp"

namespace deroa::mapbuild {

/// A CRS given as "EPSG:n", WKT or a PROJ string, as WKT. Throws InputError naming `source` if
/// it is unknown, not projected, or not in metres.
std::string projectedMetricCrsWkt(const std::string& crs, const std::string& source);

/// Short human name of a CRS ("WGS 84 / UTM zone 31N (EPSG:32631)").
std::string crsName(const std::string& wkt);

/// Extent of a layer file (vector or raster) as [xmin, ymin, xmax, ymax] in `target_wkt`
/// (or in its own CRS when target_wkt is empty), plus its CRS as WKT.
struct LayerExtent {
  std::array<double, 4> box;
  std::string crs_wkt;
};
LayerExtent layerExtent(const std::filesystem::path& path, const std::string& target_wkt);

/// Lines of a vector layer, reprojected to the grid CRS, keeping features that meet `window`
/// ([xmin, ymin, xmax, ymax] in the grid CRS). Polygon features contribute their rings.
struct LinesRead {
  std::vector<Polyline> lines;
  long features_in_layer = 0;
  long features_used = 0;
};
LinesRead readLines(const VectorSource& src, const std::string& grid_wkt,
                    const std::array<double, 4>& window);

/// Polygons of a vector layer, reprojected to the grid CRS and validated (InputError names the
/// file and feature id). With a window, features outside it are skipped.
std::vector<geometry::Polygon> readPolygons(const VectorSource& src, const std::string& grid_wkt,
                                            const std::optional<std::array<double, 4>>& window);

/// Building footprints with their heights (attribute `src.height_field` [m], > 0), reprojected
/// to the grid CRS; features outside `window` are skipped. A feature without a positive height
/// throws InputError naming the file and the feature id.
std::vector<geometry::Building> readBuildings(const BuildingSource& src,
                                              const std::string& grid_wkt,
                                              const std::array<double, 4>& window);

/// One feature of a history layer (a sighting, or one part of a track), in the grid CRS.
struct HistoryFeature {
  std::vector<Eigen::Vector2d> vertices;  ///< one for a sighting, ≥ 2 for a track part
  std::vector<double> vertex_times_s;     ///< Unix time [s] per vertex when read, else empty
  std::optional<double> time_s;           ///< the feature's own time, when read
  double weight = 1.0;                    ///< its weight_field value (1 without one)
  std::string where;                      ///< "<file>: feature 12" for messages
};
struct HistoryRead {
  std::vector<HistoryFeature> features;  ///< those meeting the window
  long features_in_layer = 0;
};
/// The features of a history layer meeting `window` (grid CRS), reprojected. A GPX file gives
/// its track points grouped by track segment (tracks; each point's <time>) or its waypoints
/// (sightings) unless `layer.vector.layer` names another. Times are read when `read_times`:
/// the feature's `time_field`, and for tracks `vertex_times_field` (a list, one time per vertex),
/// either in ISO 8601 with a zone (a date alone counts as 00:00 UTC).
/// @throws InputError naming the file, feature and key: no CRS, a geometry of the wrong kind, a
///         time or weight that does not parse, a weight < 0, no feature within `window`.
HistoryRead readHistory(const HistoryLayer& layer, const std::string& grid_wkt,
                        const std::array<double, 4>& window, bool read_times);

enum class Resampling { Nearest, Bilinear, Average, Mode, Max };

/// One band of a raster file, warped onto `spec` (reprojected as needed). Nodata and cells
/// outside the source are NaN. Throws InputError when the file is missing or unreadable, has no
/// CRS, or has no valid value inside the grid.
geometry::Raster<float> readRasterOnGrid(const std::filesystem::path& path, int band,
                                         const geometry::GridSpec& spec, Resampling resampling);

/// The size [m] of the raster's cells measured in the grid CRS (geometric mean of both axes).
double nativeCellSizeIn(const std::filesystem::path& path, const std::string& grid_wkt);

/// Rows of a raster's own cells, as forEachNativeStrip hands them out.
struct NativeStrip {
  cv::Mat_<float> values;  ///< the cells read, nodata as NaN
  int first_row = 0;       ///< raster row of values row 0
  int first_col = 0;       ///< raster column of values column 0
  int own_begin = 0;       ///< values rows [own_begin, own_end) are this strip's; the row
  int own_end = 0;         ///< above and below them (when the raster has one) are neighbours
  double cell_m = 0.0;     ///< cell size measured in the grid CRS [m], as nativeCellSizeIn
  /// The centre of raster cell (row, col) in the grid CRS; nullopt when it cannot be projected.
  std::function<std::optional<Eigen::Vector2d>(int row, int col)> centre;
};

/// Visits one band of a raster at its own resolution, without resampling: the cells whose
/// window covers `spec`'s extent, plus one cell on every side, in strips of rows (memory stays
/// bounded on any DEM). Each cell of the window is in exactly one strip's own rows, with its
/// 8 neighbours in the same strip. Throws InputError as readRasterOnGrid does.
void forEachNativeStrip(const std::filesystem::path& path, int band, const geometry::GridSpec& spec,
                        const std::function<void(const NativeStrip&)>& visit);

/// Polygons as a GeoJSON file in `crs_wkt` (written atomically), and read back.
void writePolygonsGeoJson(const std::filesystem::path& path,
                          const std::vector<geometry::Polygon>& polygons,
                          const std::string& crs_wkt);
std::vector<geometry::Polygon> readPolygonsGeoJson(const std::filesystem::path& path);

/// Hex SHA-256 of a file's bytes.
std::string sha256File(const std::filesystem::path& path);

}  // namespace deroa::mapbuild
