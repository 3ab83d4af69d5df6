// SPDX-License-Identifier: MIT
#include "deroa/geometry/format.hpp"

#include <charconv>
#include <cmath>

namespace deroa::geometry {

std::string formatNumber(double v, int significant) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, significant);
  return std::string(buf, r.ptr);
}

std::string formatFixed(double v, int decimals) {
  if (v == 0.0) v = 0.0;  // no "-0.000"
  char buf[400];          // DBL_MAX has 309 digits before the point
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, decimals);
  return std::string(buf, r.ptr);
}

std::string formatScientific(double v, int decimals) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::scientific, decimals);
  return std::string(buf, r.ptr);
}

std::string formatCoordinate(double v) {
  return std::abs(v) < 1e12 ? formatFixed(v, 1) : formatNumber(v);
}

}  // namespace deroa::geometry
