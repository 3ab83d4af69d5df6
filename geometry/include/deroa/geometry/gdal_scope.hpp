// SPDX-License-Identifier: MIT
#pragma once

#include <string>

namespace deroa::geometry {

/// Registers GDAL's drivers once and, while alive, keeps GDAL from printing: its messages are
/// collected so that a thrown InputError can quote the last one.
class GdalScope {
 public:
  GdalScope();
  ~GdalScope();
  GdalScope(const GdalScope&) = delete;
  GdalScope& operator=(const GdalScope&) = delete;

  /// The last error GDAL reported inside this scope ("" if none), prefixed with "; GDAL: ".
  std::string lastError() const;
};

}  // namespace deroa::geometry
