// SPDX-License-Identifier: MIT
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

namespace deroa::geometry {

/// Converts points from a map CRS to WGS 84 with PROJ (through GDAL's OGR), never by hand.
/// Axis order is the traditional GIS one on both sides: input (x, y) = (easting, northing) [m]
/// for a projected CRS; output (x, y) = (longitude, latitude) [deg].
/// @param crs_wkt the map CRS as WKT (GridSpec::crs_wkt).
/// @param source names the file the CRS came from in messages.
/// @throws InputError naming `source` when `crs_wkt` is empty (a map without a CRS cannot be
///         georeferenced), when PROJ cannot use it, or when a point cannot be converted.
std::vector<Eigen::Vector2d> toLonLat(const std::vector<Eigen::Vector2d>& xy,
                                      const std::string& crs_wkt, const std::string& source = "");

/// The inverse of toLonLat: (longitude, latitude) [deg] in WGS 84 to map-CRS (x, y).
/// @throws InputError as toLonLat.
std::vector<Eigen::Vector2d> fromLonLat(const std::vector<Eigen::Vector2d>& lon_lat,
                                        const std::string& crs_wkt, const std::string& source = "");

}  // namespace deroa::geometry
