// SPDX-License-Identifier: MIT
#include "deroa/geometry/crs_transform.hpp"

#include <cmath>
#include <memory>
#include <sstream>

#include <ogr_spatialref.h>

#include "deroa/geometry/error.hpp"
#include "deroa/geometry/gdal_scope.hpp"

namespace deroa::geometry {

namespace {

struct TransformDeleter {
  void operator()(OGRCoordinateTransformation* ct) const {
    OGRCoordinateTransformation::DestroyCT(ct);
  }
};
using TransformPtr = std::unique_ptr<OGRCoordinateTransformation, TransformDeleter>;

std::vector<Eigen::Vector2d> transform(const std::vector<Eigen::Vector2d>& in,
                                       const std::string& crs_wkt, const std::string& source,
                                       bool to_wgs84) {
  if (crs_wkt.empty()) {
    throw InputError(source,
                     "the map has no CRS, so its positions cannot be georeferenced "
                     "(rebuild the map with region.crs set)");
  }
  GdalScope gdal;
  OGRSpatialReference map_srs;
  if (map_srs.importFromWkt(crs_wkt.c_str()) != OGRERR_NONE) {
    throw InputError(source, "the map CRS is not valid WKT" + gdal.lastError());
  }
  OGRSpatialReference wgs84;
  if (wgs84.SetWellKnownGeogCS("WGS84") != OGRERR_NONE) {
    throw Error("cannot set up WGS 84" + gdal.lastError());
  }
  // Longitude first on the geographic side, easting first on the projected side, whatever
  // the EPSG axis order says.
  map_srs.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  wgs84.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  TransformPtr ct(to_wgs84 ? OGRCreateCoordinateTransformation(&map_srs, &wgs84)
                           : OGRCreateCoordinateTransformation(&wgs84, &map_srs));
  if (!ct) {
    throw InputError(source,
                     "PROJ cannot convert between the map CRS and WGS 84" + gdal.lastError());
  }
  std::vector<double> x(in.size());
  std::vector<double> y(in.size());
  for (std::size_t i = 0; i < in.size(); ++i) {
    x[i] = in[i].x();
    y[i] = in[i].y();
  }
  std::vector<int> ok(in.size(), 0);
  const bool all =
      in.empty() || ct->Transform(in.size(), x.data(), y.data(), nullptr, nullptr, ok.data()) != 0;
  std::vector<Eigen::Vector2d> out(in.size());
  for (std::size_t i = 0; i < in.size(); ++i) {
    if (!all || ok[i] == 0 || !std::isfinite(x[i]) || !std::isfinite(y[i])) {
      std::ostringstream s;
      s.precision(12);
      s << "point (" << in[i].x() << ", " << in[i].y() << ") cannot be converted "
        << (to_wgs84 ? "to" : "from") << " WGS 84" << gdal.lastError();
      throw InputError(source, s.str());
    }
    out[i] = {x[i], y[i]};
  }
  return out;
}

}  // namespace

std::vector<Eigen::Vector2d> toLonLat(const std::vector<Eigen::Vector2d>& xy,
                                      const std::string& crs_wkt, const std::string& source) {
  return transform(xy, crs_wkt, source, true);
}

std::vector<Eigen::Vector2d> fromLonLat(const std::vector<Eigen::Vector2d>& lon_lat,
                                        const std::string& crs_wkt, const std::string& source) {
  return transform(lon_lat, crs_wkt, source, false);
}

}  // namespace deroa::geometry
