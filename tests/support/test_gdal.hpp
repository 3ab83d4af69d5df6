// SPDX-License-Identifier: MIT
// Builds small rasters and reads outputs through GDAL's C API, independently of the code under
// test.
#pragma once

#include <array>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <cpl_conv.h>
#include <cpl_error.h>
#include <gdal.h>
#include <ogr_api.h>
#include <ogr_srs_api.h>

namespace deroa::test {

inline void registerGdal() {
  static const bool once = [] {
    GDALAllRegister();
    return true;
  }();
  (void)once;
}

/// A vector dataset opened read-only (h is null when it cannot be opened), closed on scope exit.
struct Dataset {
  GDALDatasetH h = nullptr;
  explicit Dataset(const std::filesystem::path& path) {
    registerGdal();
    h = GDALOpenEx(path.c_str(), GDAL_OF_VECTOR | GDAL_OF_READONLY, nullptr, nullptr, nullptr);
  }
  ~Dataset() {
    if (h) GDALClose(h);
  }
  Dataset(const Dataset&) = delete;
  Dataset& operator=(const Dataset&) = delete;
};

/// An OGR feature, destroyed on scope exit; fields read by name.
struct Feature {
  OGRFeatureH h;
  explicit Feature(OGRFeatureH f) : h(f) {}
  ~Feature() {
    if (h) OGR_F_Destroy(h);
  }
  Feature(const Feature&) = delete;
  Feature& operator=(const Feature&) = delete;
  int index(const char* name) const { return OGR_F_GetFieldIndex(h, name); }
  std::string field(const char* name) const {
    const int i = index(name);
    return i < 0 ? std::string("<no field ") + name + ">" : OGR_F_GetFieldAsString(h, i);
  }
};

/// WKT of an EPSG code (e.g. 32631), via OSR.
inline std::string epsgWkt(int code) {
  registerGdal();
  OGRSpatialReferenceH srs = OSRNewSpatialReference(nullptr);
  if (OSRImportFromEPSG(srs, code) != OGRERR_NONE) {
    OSRDestroySpatialReference(srs);
    throw std::runtime_error("test: unknown EPSG code " + std::to_string(code));
  }
  char* wkt = nullptr;
  OSRExportToWkt(srs, &wkt);
  std::string out = wkt != nullptr ? wkt : "";
  CPLFree(wkt);
  OSRDestroySpatialReference(srs);
  return out;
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

/// True when two WKT strings describe the same CRS (OSRIsSame).
inline bool sameCrs(const std::string& a, const std::string& b) {
  registerGdal();
  OGRSpatialReferenceH sa = OSRNewSpatialReference(a.c_str());
  OGRSpatialReferenceH sb = OSRNewSpatialReference(b.c_str());
  const bool same = sa != nullptr && sb != nullptr && OSRIsSame(sa, sb);
  if (sa) OSRDestroySpatialReference(sa);
  if (sb) OSRDestroySpatialReference(sb);
  return same;
}

/// Writes a single- or multi-band Float32 GeoTIFF. `gt` is the GDAL geotransform; `wkt` may be
/// empty (no CRS). `bands[b]` holds rows·cols values, row-major.
inline void writeFloatTiff(const std::filesystem::path& path, int rows, int cols,
                           const std::array<double, 6>& gt, const std::string& wkt,
                           const std::vector<std::vector<float>>& bands,
                           std::optional<double> nodata = std::nullopt) {
  registerGdal();
  GDALDriverH driver = GDALGetDriverByName("GTiff");
  GDALDatasetH ds = GDALCreate(driver, path.c_str(), cols, rows, static_cast<int>(bands.size()),
                               GDT_Float32, nullptr);
  if (ds == nullptr) throw std::runtime_error("test: cannot create " + path.string());
  double g[6] = {gt[0], gt[1], gt[2], gt[3], gt[4], gt[5]};
  GDALSetGeoTransform(ds, g);
  if (!wkt.empty()) GDALSetProjection(ds, wkt.c_str());
  for (std::size_t b = 0; b < bands.size(); ++b) {
    GDALRasterBandH band = GDALGetRasterBand(ds, static_cast<int>(b) + 1);
    if (nodata) GDALSetRasterNoDataValue(band, *nodata);
    std::vector<float> data = bands[b];
    if (GDALRasterIO(band, GF_Write, 0, 0, cols, rows, data.data(), cols, rows, GDT_Float32, 0,
                     0) != CE_None) {
      GDALClose(ds);
      throw std::runtime_error("test: cannot write " + path.string());
    }
  }
  GDALClose(ds);
}

/// What a test needs to know about a GeoTIFF, read with the GDAL C API.
struct TiffInfo {
  int rows = 0, cols = 0, bands = 0;
  std::array<double, 6> gt{};
  bool has_gt = false;
  std::string wkt;
  std::vector<std::string> descriptions;
  std::vector<std::vector<float>> data;  ///< per band, row-major
};

inline std::optional<TiffInfo> readTiff(const std::filesystem::path& path) {
  registerGdal();
  CPLPushErrorHandler(CPLQuietErrorHandler);
  GDALDatasetH ds = GDALOpen(path.c_str(), GA_ReadOnly);
  CPLPopErrorHandler();
  if (ds == nullptr) return std::nullopt;
  TiffInfo info;
  info.rows = GDALGetRasterYSize(ds);
  info.cols = GDALGetRasterXSize(ds);
  info.bands = GDALGetRasterCount(ds);
  double g[6];
  info.has_gt = GDALGetGeoTransform(ds, g) == CE_None;
  for (int i = 0; i < 6; ++i) info.gt[i] = g[i];
  const char* wkt = GDALGetProjectionRef(ds);
  info.wkt = wkt != nullptr ? wkt : "";
  for (int b = 1; b <= info.bands; ++b) {
    GDALRasterBandH band = GDALGetRasterBand(ds, b);
    const char* d = GDALGetDescription(band);
    info.descriptions.emplace_back(d != nullptr ? d : "");
    std::vector<float> values(static_cast<std::size_t>(info.rows) * info.cols);
    if (GDALRasterIO(band, GF_Read, 0, 0, info.cols, info.rows, values.data(), info.cols, info.rows,
                     GDT_Float32, 0, 0) != CE_None) {
      GDALClose(ds);
      return std::nullopt;
    }
    info.data.push_back(std::move(values));
  }
  GDALClose(ds);
  return info;
}

}  // namespace deroa::test
