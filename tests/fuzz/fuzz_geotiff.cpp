// SPDX-License-Identifier: MIT
// Raster reading of small GeoTIFF inputs: as a bundle band file and warped onto a grid.
#include "deroa/geometry/error.hpp"
#include "deroa/geometry/geotiff.hpp"
#include "deroa/mapbuild/layer_reader.hpp"

#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const deroa::geometry::GridSpec spec = [] {
    deroa::geometry::GridSpec s;
    s.origin = {371000.0, 4716000.0};
    s.cell_size = 1000.0;
    s.rows = 18;
    s.cols = 18;
    s.crs_wkt = deroa::mapbuild::projectedMetricCrsWkt("EPSG:32631", "fuzz");
    return s;
  }();
  const auto path = deroa::fuzz::writeInput("raster.tif", data, size);
  try {
    deroa::geometry::readGeoTiff(
        path, 256e6);  // below -rss_limit_mb: a huge declared raster must be refused, not allocated
  } catch (const deroa::Error&) {
  }
  try {
    deroa::mapbuild::readRasterOnGrid(path, 1, spec, deroa::mapbuild::Resampling::Bilinear);
  } catch (const deroa::Error&) {
  }
  return 0;
}
