// SPDX-License-Identifier: MIT
// Vector layer reading (roads as lines, no-fly zones as polygons) of small GeoJSON inputs.
#include "deroa/geometry/error.hpp"
#include "deroa/mapbuild/layer_reader.hpp"

#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string grid_wkt = deroa::mapbuild::projectedMetricCrsWkt("EPSG:32631", "fuzz");
  const auto path = deroa::fuzz::writeInput("layer.geojson", data, size);
  const std::array<double, 4> window = {300000, 4600000, 500000, 4800000};
  try {
    deroa::mapbuild::readLines({path, "", ""}, grid_wkt, window);
  } catch (const deroa::Error&) {
  }
  try {
    deroa::mapbuild::readPolygons({path, "", ""}, grid_wkt, window);
  } catch (const deroa::Error&) {
  }
  return 0;
}
