// SPDX-License-Identifier: MIT
#pragma once

#include <ogr_spatialref.h>
#include <opencv2/core.hpp>

#include "deroa/geometry/grid_spec.hpp"

namespace deroa::test {

/// WKT of WGS 84 / UTM zone 31N (EPSG:32631), the CRS of the Andorra sample.
inline std::string utm31nWkt() {
  OGRSpatialReference srs;
  srs.importFromEPSG(32631);
  char* wkt = nullptr;
  srs.exportToWkt(&wkt);
  std::string out(wkt);
  CPLFree(wkt);
  return out;
}

/// A grid of `rows` × `cols` cells of `cell_size` m in the Andorra valleys (UTM 31N), west of
/// the zone's central meridian (3° E), so true north is not grid north.
inline geometry::GridSpec andorraSpec(int rows, int cols, double cell_size) {
  geometry::GridSpec spec;
  spec.rows = rows;
  spec.cols = cols;
  spec.cell_size = cell_size;
  spec.origin = {375000.0, 4712000.0};
  spec.crs_wkt = utm31nWkt();
  return spec;
}

/// Whether the pixel is (nearly) white.
inline bool isWhite(const cv::Mat& image, cv::Point p) {
  const cv::Vec3b v = image.at<cv::Vec3b>(p);
  return v[0] > 235 && v[1] > 235 && v[2] > 235;
}

/// Whether the pixel is dark (ink).
inline bool isDark(const cv::Mat& image, cv::Point p) {
  const cv::Vec3b v = image.at<cv::Vec3b>(p);
  return v[0] < 90 && v[1] < 90 && v[2] < 90;
}

}  // namespace deroa::test
