// SPDX-License-Identifier: MIT
// Shared by the feedback tests: the map CRS, an independent PROJ conversion (OSR C API) and
// the message of the InputError a call throws.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <ogr_srs_api.h>

#include "deroa/geometry/error.hpp"

#include "test_gdal.hpp"

namespace deroa::test {

/// UTM 31N, the CRS of the tests' maps (around Andorra: lon 0–6° E).
inline const std::string& utm31n() {
  static const std::string wkt = epsgWkt(32631);
  return wkt;
}

/// WGS 84 (lon, lat) to UTM 31N with the OSR C API, independently of deroa::geometry.
inline Eigen::Vector2d osrUtm31n(const Eigen::Vector2d& lon_lat) {
  registerGdal();
  OGRSpatialReferenceH wgs84 = OSRNewSpatialReference(nullptr);
  OGRSpatialReferenceH utm = OSRNewSpatialReference(nullptr);
  OSRImportFromEPSG(wgs84, 4326);
  OSRImportFromEPSG(utm, 32631);
  OSRSetAxisMappingStrategy(wgs84, OAMS_TRADITIONAL_GIS_ORDER);
  OSRSetAxisMappingStrategy(utm, OAMS_TRADITIONAL_GIS_ORDER);
  OGRCoordinateTransformationH ct = OCTNewCoordinateTransformation(wgs84, utm);
  double x = lon_lat.x(), y = lon_lat.y();
  const bool ok = ct != nullptr && OCTTransform(ct, 1, &x, &y, nullptr) != 0;
  if (ct != nullptr) OCTDestroyCoordinateTransformation(ct);
  OSRDestroySpatialReference(wgs84);
  OSRDestroySpatialReference(utm);
  if (!ok) throw std::runtime_error("test: OSR cannot convert the point");
  return {x, y};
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
