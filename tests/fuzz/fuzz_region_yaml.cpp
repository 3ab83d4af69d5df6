// SPDX-License-Identifier: MIT
// region.yaml loader: any bytes either load or throw deroa::Error; nothing else may escape.
#include "deroa/geometry/error.hpp"
#include "deroa/mapbuild/config.hpp"

#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = deroa::fuzz::writeInput("region.yaml", data, size);
  try {
    deroa::mapbuild::loadRegionConfig(path);
  } catch (const deroa::Error&) {
  }
  return 0;
}
