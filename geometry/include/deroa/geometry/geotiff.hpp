// SPDX-License-Identifier: MIT
#pragma once

#include <filesystem>
#include <string>

#include "deroa/geometry/layered_grid.hpp"

namespace deroa::geometry {

/// Writes all layers as Float32 bands (band description = layer name), DEFLATE-compressed,
/// georeferenced with the grid's geotransform and CRS. Writes to a temporary name beside `path`
/// and renames on success. Throws deroa::Error on a write failure.
void writeGeoTiff(const std::filesystem::path& path, const LayeredGrid& grid);

/// Reads every band of a north-up GeoTIFF with square cells; layer names come from the band
/// descriptions ("band_N" when empty). Throws InputError naming the file on any problem.
LayeredGrid readGeoTiff(const std::filesystem::path& path);

}  // namespace deroa::geometry
