// SPDX-License-Identifier: MIT
// mission.yaml loader and its map-independent checks.
#include <string>

#include "deroa/geometry/error.hpp"
#include "deroa/planner/mission_config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const auto config = deroa::planner::parseMissionConfig(
        std::string(reinterpret_cast<const char*>(data), size), "mission.yaml");
    deroa::planner::validateConfig(config, "mission.yaml");
  } catch (const deroa::Error&) {
  }
  return 0;
}
