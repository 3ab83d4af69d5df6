// SPDX-License-Identifier: MIT
// Report logs (deroa update): the same bytes as GeoJSON and CSV, with a mission clock so that
// ISO 8601 times are converted too.
#include "deroa/feedback/flight_log.hpp"
#include "deroa/geometry/error.hpp"
#include "deroa/mapbuild/layer_reader.hpp"

#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string map_wkt = deroa::mapbuild::projectedMetricCrsWkt("EPSG:32631", "fuzz");
  const deroa::feedback::MissionClock clock{1714557600.0};
  for (const char* name : {"reports.geojson", "reports.csv"}) {
    const auto path = deroa::fuzz::writeInput(name, data, size);
    try {
      deroa::feedback::readReports(path, map_wkt, clock);
    } catch (const deroa::Error&) {
    }
  }
  return 0;
}
