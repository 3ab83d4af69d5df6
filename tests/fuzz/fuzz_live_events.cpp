// SPDX-License-Identifier: MIT
// The JSON lines of deroa update --follow, one line per input, with a mission clock so that
// ISO 8601 times are converted too.
#include <string>

#include "deroa/feedback/live_events.hpp"
#include "deroa/geometry/error.hpp"
#include "deroa/mapbuild/layer_reader.hpp"

#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string map_wkt = deroa::mapbuild::projectedMetricCrsWkt("EPSG:32631", "fuzz");
  const deroa::feedback::MissionClock clock{1714557600.0};
  const std::string line(reinterpret_cast<const char*>(data), size);
  try {
    deroa::feedback::parseLiveEvent(line, "stdin line 1", map_wkt, clock);
  } catch (const deroa::Error&) {
  }
  return 0;
}
