// SPDX-License-Identifier: MIT
// Shared by the feedback tests: the map CRS and the message of the InputError a call throws.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "deroa/geometry/error.hpp"

#include "test_gdal.hpp"

namespace deroa::test {

/// UTM 31N, the CRS of the tests' maps (around Andorra: lon 0–6° E).
inline const std::string& utm31n() {
  static const std::string wkt = epsgWkt(32631);
  return wkt;
}

/// The message of the InputError that `call` throws, or "" when it throws none.
template <typename Call>
std::string inputErrorOf(Call call) {
  try {
    call();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace deroa::test
