// SPDX-License-Identifier: MIT
#pragma once

#include <filesystem>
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

  /// Why GDALOpenEx(path, `open_flags`) has just failed, for an InputError on `path`: the file is
  /// the other kind of dataset ("is a vector file (GeoJSON), expected a raster"), a format GDAL
  /// knows that holds no layer (a GeoPackage without tables), or unreadable with GDAL's message.
  /// `what` names what was expected, e.g. "raster".
  std::string openFailure(const std::filesystem::path& path, unsigned open_flags,
                          const std::string& what) const;
};

}  // namespace deroa::geometry
