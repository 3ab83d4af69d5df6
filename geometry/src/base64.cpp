// SPDX-License-Identifier: MIT
#include "deroa/geometry/base64.hpp"

#include <limits>
#include <memory>

#include <cpl_conv.h>
#include <cpl_string.h>

#include "deroa/geometry/error.hpp"

namespace deroa::geometry {

std::string base64Encode(std::string_view bytes) {
  if (bytes.size() > static_cast<std::size_t>(std::numeric_limits<int>::max())) {
    throw Error("cannot base64-encode " + std::to_string(bytes.size()) +
                " bytes at once (at most 2^31 - 1)");
  }
  const std::unique_ptr<char, decltype(&CPLFree)> text(
      CPLBase64Encode(static_cast<int>(bytes.size()), reinterpret_cast<const GByte*>(bytes.data())),
      &CPLFree);
  return text ? std::string(text.get()) : std::string();
}

}  // namespace deroa::geometry
