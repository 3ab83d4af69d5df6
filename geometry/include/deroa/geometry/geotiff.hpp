// SPDX-License-Identifier: MIT
#pragma once

#include <filesystem>
#include <string>

#include "deroa/geometry/layered_grid.hpp"
#include "deroa/geometry/memory.hpp"

namespace deroa::geometry {

/// Writes all layers as Float32 bands (band description = layer name), DEFLATE-compressed,
/// georeferenced with the grid's geotransform and CRS. Writes to a temporary name beside `path`
/// and renames on success. Throws deroa::Error on a write failure.
void writeGeoTiff(const std::filesystem::path& path, const LayeredGrid& grid);

/// Reads every band of a north-up GeoTIFF with square cells; layer names come from the band
/// descriptions ("band_N" when empty). Throws InputError naming the file on any problem, also
/// before allocating when the bands would need more than `max_bytes` (a damaged header or a
/// sparse file can declare a raster far larger than the file).
LayeredGrid readGeoTiff(const std::filesystem::path& path,
                        double max_bytes = defaultMemoryBudgetBytes());

}  // namespace deroa::geometry
