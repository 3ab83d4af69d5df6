// SPDX-License-Identifier: MIT
// GDAL/OGR/PROJ live here (and in geometry/src/geotiff.cpp) only.
#include <cerrno>
#include <cmath>
#include <limits>
#include <map>
#include <memory>

#include <cpl_string.h>
#include <gdal_priv.h>
#include <gdal_utils.h>
#include <ogr_spatialref.h>
#include <ogrsf_frmts.h>

#include "deroa/geometry/atomic_file.hpp"
#include "deroa/geometry/error.hpp"
#include "deroa/geometry/gdal_scope.hpp"
#include "deroa/geometry/input_file.hpp"
#include "deroa/geometry/iso_time.hpp"
#include "deroa/mapbuild/layer_reader.hpp"

namespace deroa::mapbuild {

namespace fs = std::filesystem;
using geometry::GdalScope;
using geometry::GridSpec;
using geometry::Polygon;
using geometry::Raster;

namespace {

struct DatasetCloser {
  void operator()(GDALDataset* ds) const { GDALClose(GDALDataset::ToHandle(ds)); }
};
using DatasetPtr = std::unique_ptr<GDALDataset, DatasetCloser>;

struct TransformDeleter {
  void operator()(OGRCoordinateTransformation* ct) const {
    OGRCoordinateTransformation::DestroyCT(ct);
  }
};
using TransformPtr = std::unique_ptr<OGRCoordinateTransformation, TransformDeleter>;

DatasetPtr openDataset(const fs::path& path, unsigned flags, const GdalScope& gdal,
                       const char* what) {
  geometry::requireRegularFile(path, std::string("a ") + what);
  DatasetPtr ds(GDALDataset::FromHandle(
      GDALOpenEx(path.c_str(), flags | GDAL_OF_READONLY, nullptr, nullptr, nullptr)));
  if (!ds) throw InputError(path.string(), gdal.openFailure(path, flags, what));
  return ds;
}

OGRSpatialReference srsFromWkt(const std::string& wkt) {
  OGRSpatialReference srs;
  srs.importFromWkt(wkt.c_str());
  srs.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  return srs;
}

std::string toWkt(const OGRSpatialReference& srs) {
  char* wkt = nullptr;
  srs.exportToWkt(&wkt);
  std::string out = wkt != nullptr ? wkt : "";
  CPLFree(wkt);
  return out;
}

// Transformation from `from` to the grid CRS; nullptr when they are the same CRS or when
// grid_wkt is empty (coordinates taken as they are).
TransformPtr transformTo(const OGRSpatialReference& from, const std::string& grid_wkt,
                         const std::string& source) {
  if (grid_wkt.empty()) return nullptr;
  OGRSpatialReference src = from;
  src.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  OGRSpatialReference dst = srsFromWkt(grid_wkt);
  if (src.IsSame(&dst)) return nullptr;
  TransformPtr ct(OGRCreateCoordinateTransformation(&src, &dst));
  if (!ct) throw InputError(source, "cannot reproject from the layer's CRS to the grid CRS");
  return ct;
}

std::array<double, 4> transformBox(const std::array<double, 4>& box,
                                   OGRCoordinateTransformation* ct, const std::string& source) {
  if (ct == nullptr) return box;
  std::array<double, 4> out{};
  if (!ct->TransformBounds(box[0], box[1], box[2], box[3], &out[0], &out[1], &out[2], &out[3],
                           21)) {
    throw InputError(source, "cannot reproject the layer's extent to the grid CRS");
  }
  return out;
}

bool boxesMeet(const std::array<double, 4>& a, const std::array<double, 4>& b) {
  return a[0] <= b[2] && b[0] <= a[2] && a[1] <= b[3] && b[1] <= a[3];
}

OGRLayer* pickLayer(GDALDataset& ds, const VectorSource& src, const GdalScope& gdal) {
  const std::string name = src.path.string();
  if (ds.GetLayerCount() == 0) throw InputError(name, "file holds no vector layer");
  OGRLayer* layer = src.layer.empty() ? ds.GetLayer(0) : ds.GetLayerByName(src.layer.c_str());
  if (layer == nullptr) {
    std::string names;
    for (int i = 0; i < ds.GetLayerCount(); ++i) {
      names += (i ? ", " : "") + std::string(ds.GetLayer(i)->GetName());
    }
    throw InputError(name, "no layer named '" + src.layer + "' (layers: " + names + ")");
  }
  if (layer->GetSpatialRef() == nullptr) {
    throw InputError(name, "layer '" + std::string(layer->GetName()) + "' has no CRS");
  }
  if (!src.where.empty()) {
    // "key 'layers.no_fly.where': " when the source came from region.yaml.
    const std::string key = src.yaml_key.empty() ? "" : "key '" + src.yaml_key + ".where': ";
    const auto invalid = [&] {
      throw InputError(
          name, key + "invalid attribute filter 'where: " + src.where + "'" + gdal.lastError());
    };
    if (layer->SetAttributeFilter(src.where.c_str()) != OGRERR_NONE) invalid();
    // SQL drivers (GeoPackage, SQLite) accept any filter here and fail only when it runs:
    // the count is then -1 and reading gives no feature at all.
    const GIntBig matching = layer->GetFeatureCount(TRUE);
    if (matching < 0) invalid();
    if (matching == 0) {
      throw InputError(name, key + "no feature of layer '" + layer->GetName() +
                                 "' matches 'where: " + src.where + "'");
    }
  }
  return layer;
}

// Appends the line work of a geometry (lines, and the rings of polygons).
void collectLines(const OGRGeometry* g, std::vector<Polyline>& out) {
  if (g == nullptr) return;
  const OGRwkbGeometryType type = wkbFlatten(g->getGeometryType());
  if (type == wkbLineString || type == wkbLinearRing) {
    const auto* ls = g->toLineString();
    Polyline line;
    line.reserve(static_cast<std::size_t>(ls->getNumPoints()));
    for (int i = 0; i < ls->getNumPoints(); ++i) line.emplace_back(ls->getX(i), ls->getY(i));
    if (line.size() >= 2) out.push_back(std::move(line));
  } else if (type == wkbPolygon) {
    for (const auto* ring : *g->toPolygon()) collectLines(ring, out);
  } else if (OGR_GT_IsSubClassOf(type, wkbGeometryCollection)) {
    for (const auto* part : *g->toGeometryCollection()) collectLines(part, out);
  }
}

geometry::Ring ringOf(const OGRLinearRing* ring) {
  geometry::Ring r;
  for (int i = 0; i < ring->getNumPoints(); ++i) r.emplace_back(ring->getX(i), ring->getY(i));
  return r;
}

// The polygons of a Polygon or MultiPolygon geometry, validated; anything else is an error.
std::vector<Polygon> validatedPolygonsOf(const OGRGeometry* g, const std::string& where,
                                         const char* expected) {
  std::vector<Polygon> out;
  auto add = [&](const OGRPolygon* poly) {
    Polygon p;
    p.outer = ringOf(poly->getExteriorRing());
    for (int i = 0; i < poly->getNumInteriorRings(); ++i) {
      p.holes.push_back(ringOf(poly->getInteriorRing(i)));
    }
    out.push_back(geometry::validatedPolygon(std::move(p), where));
  };
  const OGRwkbGeometryType type = wkbFlatten(g->getGeometryType());
  if (type == wkbPolygon) {
    add(g->toPolygon());
  } else if (type == wkbMultiPolygon) {
    for (const auto* part : *g->toMultiPolygon()) add(part);
  } else {
    throw InputError(where,
                     std::string("is a ") + OGRGeometryTypeToName(type) + ", expected " + expected);
  }
  return out;
}

const char* resamplingName(Resampling r) {
  switch (r) {
    case Resampling::Nearest:
      return "near";
    case Resampling::Bilinear:
      return "bilinear";
    case Resampling::Average:
      return "average";
    case Resampling::Mode:
      return "mode";
    case Resampling::Max:
      return "max";
  }
  return "near";
}

// A raster's dataset, its band, georeference and CRS, checked as every raster reader checks them.
struct OpenRaster {
  DatasetPtr ds;
  GDALRasterBand* band = nullptr;
  double gt[6] = {};
};

OpenRaster openRaster(const fs::path& path, int band, const GdalScope& gdal) {
  const std::string name = path.string();
  OpenRaster r{openDataset(path, GDAL_OF_RASTER, gdal, "raster")};
  if (band < 1 || band > r.ds->GetRasterCount()) {
    throw InputError(name, "has no band " + std::to_string(band) + " (it has " +
                               std::to_string(r.ds->GetRasterCount()) + ")");
  }
  if (r.ds->GetGeoTransform(r.gt) != CE_None)
    throw InputError(name, "raster has no georeference" + gdal.lastError());
  if (r.ds->GetSpatialRef() == nullptr)
    throw InputError(name, "raster has no CRS" + gdal.lastError());
  r.band = r.ds->GetRasterBand(band);
  return r;
}

double cellSizeIn(const OpenRaster& r, const std::string& grid_wkt, const std::string& name) {
  const double* gt = r.gt;
  const double x1 = gt[0] + gt[1] * r.ds->GetRasterXSize();
  const double y1 = gt[3] + gt[5] * r.ds->GetRasterYSize();
  TransformPtr ct = transformTo(*r.ds->GetSpatialRef(), grid_wkt, name);
  const auto box = transformBox(
      {std::min(gt[0], x1), std::min(gt[3], y1), std::max(gt[0], x1), std::max(gt[3], y1)},
      ct.get(), name);
  const double area = (box[2] - box[0]) * (box[3] - box[1]);
  return std::sqrt(area / (static_cast<double>(r.ds->GetRasterXSize()) * r.ds->GetRasterYSize()));
}

// Strips of about this many cells.
constexpr double kStripCells = 4e6;

}  // namespace

std::string projectedMetricCrsWkt(const std::string& crs, const std::string& source) {
  GdalScope gdal;
  OGRSpatialReference srs;
  if (srs.SetFromUserInput(crs.c_str()) != OGRERR_NONE) {
    throw InputError(source, "unknown CRS '" + crs + "'" + gdal.lastError());
  }
  if (!srs.IsProjected()) {
    throw InputError(source, "CRS '" + crsName(toWkt(srs)) +
                                 "' is not projected; use a metric projected CRS (e.g. UTM)");
  }
  if (std::abs(srs.GetLinearUnits() - 1.0) > 1e-9) {
    throw InputError(source, "CRS '" + crsName(toWkt(srs)) + "' is not in metres");
  }
  return toWkt(srs);
}

std::string crsName(const std::string& wkt) {
  if (wkt.empty()) return "(no CRS)";
  OGRSpatialReference srs;
  if (srs.importFromWkt(wkt.c_str()) != OGRERR_NONE) return "(unreadable CRS)";
  std::string name = srs.GetName() != nullptr ? srs.GetName() : "(unnamed CRS)";
  const char* auth = srs.GetAuthorityName(nullptr);
  const char* code = srs.GetAuthorityCode(nullptr);
  if (auth != nullptr && code != nullptr) name += std::string(" (") + auth + ":" + code + ")";
  return name;
}

LayerExtent layerExtent(const fs::path& path, const std::string& target_wkt) {
  GdalScope gdal;
  DatasetPtr ds =
      openDataset(path, GDAL_OF_RASTER | GDAL_OF_VECTOR, gdal, "raster or vector layer");
  const std::string name = path.string();
  LayerExtent out{};
  const OGRSpatialReference* srs = nullptr;
  if (ds->GetRasterCount() > 0) {
    double gt[6];
    if (ds->GetGeoTransform(gt) != CE_None)
      throw InputError(name, "raster has no georeference" + gdal.lastError());
    const double x1 = gt[0] + gt[1] * ds->GetRasterXSize();
    const double y1 = gt[3] + gt[5] * ds->GetRasterYSize();
    out.box = {std::min(gt[0], x1), std::min(gt[3], y1), std::max(gt[0], x1), std::max(gt[3], y1)};
    srs = ds->GetSpatialRef();
  } else {
    if (ds->GetLayerCount() == 0) throw InputError(name, "file holds no layer");
    OGREnvelope env;
    OGRLayer* layer = ds->GetLayer(0);
    if (layer->GetExtent(&env, TRUE) != OGRERR_NONE)
      throw InputError(name, "layer has no features");
    out.box = {env.MinX, env.MinY, env.MaxX, env.MaxY};
    srs = layer->GetSpatialRef();
  }
  if (srs == nullptr) throw InputError(name, "layer has no CRS" + gdal.lastError());
  out.crs_wkt = toWkt(*srs);
  if (!target_wkt.empty()) {
    TransformPtr ct = transformTo(*srs, target_wkt, name);
    out.box = transformBox(out.box, ct.get(), name);
    out.crs_wkt = target_wkt;
  }
  return out;
}

LinesRead readLines(const VectorSource& src, const std::string& grid_wkt,
                    const std::array<double, 4>& window) {
  GdalScope gdal;
  const std::string name = src.path.string();
  DatasetPtr ds = openDataset(src.path, GDAL_OF_VECTOR, gdal, "vector layer");
  OGRLayer* layer = pickLayer(*ds, src, gdal);
  LinesRead out;
  out.features_in_layer = static_cast<long>(layer->GetFeatureCount(TRUE));
  if (out.features_in_layer == 0) {
    throw InputError(name, src.where.empty() ? "layer has no features"
                                             : "no feature matches 'where: " + src.where + "'");
  }
  TransformPtr ct = transformTo(*layer->GetSpatialRef(), grid_wkt, name);
  // Spatial filter in the layer's own CRS: the window's bounds taken back.
  if (ct) {
    TransformPtr back(ct->GetInverse());
    if (back) {
      const auto w = transformBox(window, back.get(), name);
      layer->SetSpatialFilterRect(w[0], w[1], w[2], w[3]);
    }
  } else {
    layer->SetSpatialFilterRect(window[0], window[1], window[2], window[3]);
  }
  layer->ResetReading();
  long in_window = 0;
  std::string first_type;  // of the first feature in the window that gave no line
  for (auto& feature : *layer) {
    OGRGeometry* g = feature->GetGeometryRef();
    if (g == nullptr || g->IsEmpty()) continue;
    if (ct && g->transform(ct.get()) != OGRERR_NONE) {
      throw InputError(name, "feature " + std::to_string(feature->GetFID()) +
                                 " cannot be reprojected to the grid CRS");
    }
    OGREnvelope env;
    g->getEnvelope(&env);
    if (!boxesMeet({env.MinX, env.MinY, env.MaxX, env.MaxY}, window)) continue;
    ++in_window;
    const std::size_t before = out.lines.size();
    collectLines(g, out.lines);
    if (out.lines.size() > before) {
      ++out.features_used;
    } else if (first_type.empty()) {
      first_type = OGRGeometryTypeToName(g->getGeometryType());
    }
  }
  if (out.lines.empty() && in_window > 0) {
    throw InputError(name, "none of the layer's " + std::to_string(in_window) +
                               " features within reach of the region has a line geometry (the "
                               "first is a " +
                               first_type +
                               "); roads need LineString or "
                               "MultiLineString features (polygons count by their rings)");
  }
  if (out.lines.empty()) {
    throw InputError(name, "none of the layer's " + std::to_string(out.features_in_layer) +
                               " features has line work inside the region (does the layer "
                               "overlap the region? check its CRS and extent)");
  }
  return out;
}

std::vector<Polygon> readPolygons(const VectorSource& src, const std::string& grid_wkt,
                                  const std::optional<std::array<double, 4>>& window) {
  GdalScope gdal;
  const std::string name = src.path.string();
  DatasetPtr ds = openDataset(src.path, GDAL_OF_VECTOR, gdal, "vector layer");
  OGRLayer* layer = pickLayer(*ds, src, gdal);
  TransformPtr ct = transformTo(*layer->GetSpatialRef(), grid_wkt, name);
  std::vector<Polygon> out;
  layer->ResetReading();
  for (auto& feature : *layer) {
    OGRGeometry* g = feature->GetGeometryRef();
    const std::string where = name + ": feature " + std::to_string(feature->GetFID());
    if (g == nullptr || g->IsEmpty()) continue;
    if (ct && g->transform(ct.get()) != OGRERR_NONE) {
      throw InputError(where, "cannot be reprojected to the grid CRS");
    }
    OGREnvelope env;
    g->getEnvelope(&env);
    if (window && !boxesMeet({env.MinX, env.MinY, env.MaxX, env.MaxY}, *window)) continue;
    for (auto& p : validatedPolygonsOf(g, where, "Polygon or MultiPolygon"))
      out.push_back(std::move(p));
  }
  return out;
}

std::vector<geometry::Building> readBuildings(const BuildingSource& src,
                                              const std::string& grid_wkt,
                                              const std::array<double, 4>& window) {
  GdalScope gdal;
  const std::string name = src.vector.path.string();
  DatasetPtr ds = openDataset(src.vector.path, GDAL_OF_VECTOR, gdal, "vector layer");
  OGRLayer* layer = pickLayer(*ds, src.vector, gdal);
  const int field = layer->GetLayerDefn()->GetFieldIndex(src.height_field.c_str());
  if (field < 0) {
    throw InputError(name, "has no attribute '" + src.height_field +
                               "' (terrain.buildings.height_field: building heights [m])");
  }
  TransformPtr ct = transformTo(*layer->GetSpatialRef(), grid_wkt, name);
  std::vector<geometry::Building> out;
  layer->ResetReading();
  for (auto& feature : *layer) {
    OGRGeometry* g = feature->GetGeometryRef();
    const std::string where = name + ": feature " + std::to_string(feature->GetFID());
    if (g == nullptr || g->IsEmpty()) continue;
    if (!feature->IsFieldSetAndNotNull(field)) {
      throw InputError(where, "has no '" + src.height_field + "' value (building height [m])");
    }
    const double h = feature->GetFieldAsDouble(field);
    if (!(std::isfinite(h) && h > 0.0)) {
      throw InputError(where, "has '" + src.height_field +
                                  "' = " + feature->GetFieldAsString(field) +
                                  "; building heights must be numbers > 0 [m]");
    }
    if (ct && g->transform(ct.get()) != OGRERR_NONE) {
      throw InputError(where, "cannot be reprojected to the grid CRS");
    }
    OGREnvelope env;
    g->getEnvelope(&env);
    if (!boxesMeet({env.MinX, env.MinY, env.MaxX, env.MaxY}, window)) continue;
    for (auto& p : validatedPolygonsOf(g, where, "a building Polygon or MultiPolygon")) {
      out.push_back({std::move(p), h});
    }
  }
  return out;
}

Raster<float> readRasterOnGrid(const fs::path& path, int band, const GridSpec& spec,
                               Resampling resampling) {
  GdalScope gdal;
  const std::string name = path.string();
  const OpenRaster raster = openRaster(path, band, gdal);
  GDALDataset* ds = raster.ds.get();

  // Select the band (in-memory VRT), then warp it onto the grid.
  CPLStringList translate_args;
  translate_args.AddString("-of");
  translate_args.AddString("VRT");
  translate_args.AddString("-b");
  translate_args.AddString(std::to_string(band).c_str());
  std::unique_ptr<GDALTranslateOptions, decltype(&GDALTranslateOptionsFree)> topts(
      GDALTranslateOptionsNew(translate_args.List(), nullptr), GDALTranslateOptionsFree);
  DatasetPtr vrt(
      GDALDataset::FromHandle(GDALTranslate("", GDALDataset::ToHandle(ds), topts.get(), nullptr)));
  if (!vrt) throw InputError(name, "cannot read band " + std::to_string(band) + gdal.lastError());

  CPLStringList args;
  for (const char* a : {"-of", "MEM", "-ot", "Float32", "-dstnodata", "nan", "-multi", "-wo",
                        "NUM_THREADS=ALL_CPUS", "-wm", "512", "-r"}) {
    args.AddString(a);
  }
  args.AddString(resamplingName(resampling));
  args.AddString("-t_srs");
  args.AddString(spec.crs_wkt.c_str());
  args.AddString("-te");
  for (double v : {spec.minX(), spec.minY(), spec.maxX(), spec.maxY()}) {
    args.AddString(CPLSPrintf("%.17g", v));
  }
  args.AddString("-ts");
  args.AddString(std::to_string(spec.cols).c_str());
  args.AddString(std::to_string(spec.rows).c_str());
  std::unique_ptr<GDALWarpAppOptions, decltype(&GDALWarpAppOptionsFree)> wopts(
      GDALWarpAppOptionsNew(args.List(), nullptr), GDALWarpAppOptionsFree);
  GDALDatasetH src_handle = GDALDataset::ToHandle(vrt.get());
  int usage_error = 0;
  DatasetPtr warped(
      GDALDataset::FromHandle(GDALWarp("", nullptr, 1, &src_handle, wopts.get(), &usage_error)));
  if (!warped) throw InputError(name, "cannot resample onto the grid" + gdal.lastError());

  Raster<float> out(spec);
  if (warped->GetRasterBand(1)->RasterIO(GF_Read, 0, 0, spec.cols, spec.rows,
                                         out.mat().ptr<float>(), spec.cols, spec.rows, GDT_Float32,
                                         0, 0) != CE_None) {
    throw InputError(name, "cannot read the resampled raster" + gdal.lastError());
  }
  if (cv::countNonZero(out.mat() == out.mat()) == 0) {  // NaN != NaN
    throw InputError(name,
                     "no valid value inside the region (all nodata, or the raster does "
                     "not overlap the region)");
  }
  return out;
}

double nativeCellSizeIn(const fs::path& path, const std::string& grid_wkt) {
  GdalScope gdal;
  return cellSizeIn(openRaster(path, 1, gdal), grid_wkt, path.string());
}

void forEachNativeStrip(const fs::path& path, int band, const GridSpec& spec,
                        const std::function<void(const NativeStrip&)>& visit) {
  GdalScope gdal;
  const std::string name = path.string();
  const OpenRaster r = openRaster(path, band, gdal);
  double inverse[6];
  if (!GDALInvGeoTransform(const_cast<double*>(r.gt), inverse)) {
    throw InputError(name, "raster georeference cannot be inverted");
  }
  // The grid's extent in raster rows and columns, one cell more on every side.
  const std::string raster_wkt = toWkt(*r.ds->GetSpatialRef());
  TransformPtr to_raster = transformTo(srsFromWkt(spec.crs_wkt), raster_wkt, name);
  const auto box =
      transformBox({spec.minX(), spec.minY(), spec.maxX(), spec.maxY()}, to_raster.get(), name);
  double col_lo = HUGE_VAL, col_hi = -HUGE_VAL, row_lo = HUGE_VAL, row_hi = -HUGE_VAL;
  for (const double x : {box[0], box[2]}) {
    for (const double y : {box[1], box[3]}) {
      double col = 0.0, row = 0.0;
      GDALApplyGeoTransform(inverse, x, y, &col, &row);
      col_lo = std::min(col_lo, col);
      col_hi = std::max(col_hi, col);
      row_lo = std::min(row_lo, row);
      row_hi = std::max(row_hi, row);
    }
  }
  const int width = r.ds->GetRasterXSize(), height = r.ds->GetRasterYSize();
  const auto clamped = [](double v, int hi) {
    return static_cast<int>(std::clamp(v, 0.0, double(hi)));
  };
  const int col0 = clamped(std::floor(col_lo) - 1, width),
            col1 = clamped(std::ceil(col_hi) + 1, width);
  const int row0 = clamped(std::floor(row_lo) - 1, height),
            row1 = clamped(std::ceil(row_hi) + 1, height);
  if (col0 >= col1 || row0 >= row1) return;

  TransformPtr to_grid = transformTo(*r.ds->GetSpatialRef(), spec.crs_wkt, name);
  NativeStrip strip;
  strip.first_col = col0;
  strip.cell_m = cellSizeIn(r, spec.crs_wkt, name);
  strip.centre = [&](int row, int col) -> std::optional<Eigen::Vector2d> {
    double x = 0.0, y = 0.0;
    GDALApplyGeoTransform(const_cast<double*>(r.gt), col + 0.5, row + 0.5, &x, &y);
    if (to_grid && !to_grid->Transform(1, &x, &y)) return std::nullopt;
    return Eigen::Vector2d(x, y);
  };
  int has_nodata = 0;
  const double nodata = r.band->GetNoDataValue(&has_nodata);
  const int cols = col1 - col0;
  const int step = std::max(1, static_cast<int>(kStripCells / cols));
  for (int own = row0; own < row1; own += step) {
    const int own_end = std::min(own + step, row1);
    const int top = std::max(own - 1, 0), bottom = std::min(own_end + 1, height);
    strip.values.create(bottom - top, cols);
    if (r.band->RasterIO(GF_Read, col0, top, cols, bottom - top, strip.values.ptr<float>(), cols,
                         bottom - top, GDT_Float32, 0, 0) != CE_None) {
      throw InputError(name, "cannot read rows " + std::to_string(top) + " to " +
                                 std::to_string(bottom - 1) + gdal.lastError());
    }
    if (has_nodata) {
      const auto nd = static_cast<float>(nodata);
      strip.values.forEach([nd](float& v, const int*) {
        if (v == nd) v = std::numeric_limits<float>::quiet_NaN();
      });
    }
    strip.first_row = top;
    strip.own_begin = own - top;
    strip.own_end = own_end - top;
    visit(strip);
  }
}

void writePolygonsGeoJson(const fs::path& path, const std::vector<Polygon>& polygons,
                          const std::string& crs_wkt) {
  GdalScope gdal;
  geometry::writeAtomically(path, [&](const fs::path& tmp) {
    GDALDriver* driver = GetGDALDriverManager()->GetDriverByName("GeoJSON");
    DatasetPtr ds(driver->Create(tmp.c_str(), 0, 0, 0, GDT_Unknown, nullptr));
    if (!ds) throw Error(path.string() + ": cannot create file" + gdal.lastError());
    OGRSpatialReference srs = srsFromWkt(crs_wkt);
    CPLStringList options;
    options.SetNameValue("RFC7946", "NO");
    options.SetNameValue("COORDINATE_PRECISION", "3");
    OGRLayer* layer =
        ds->CreateLayer("obstacles", crs_wkt.empty() ? nullptr : &srs, wkbPolygon, options.List());
    if (layer == nullptr) throw Error(path.string() + ": cannot create layer" + gdal.lastError());
    OGRFieldDefn area_field("area_m2", OFTReal);
    layer->CreateField(&area_field);
    for (const auto& p : polygons) {
      OGRFeature feature(layer->GetLayerDefn());
      OGRPolygon poly;
      auto add_ring = [&](const geometry::Ring& ring) {
        OGRLinearRing r;
        for (const auto& v : ring) r.addPoint(v.x(), v.y());
        r.closeRings();
        poly.addRing(&r);
      };
      add_ring(p.outer);
      for (const auto& h : p.holes) add_ring(h);
      feature.SetGeometry(&poly);
      feature.SetField("area_m2", geometry::area(p));
      if (layer->CreateFeature(&feature) != OGRERR_NONE) {
        throw Error(path.string() + ": cannot write a polygon" + gdal.lastError());
      }
    }
    // The GeoJSON driver writes on close and reports a failure only through the error state.
    CPLErrorReset();
    errno = 0;
    ds.reset();
    if (CPLGetLastErrorType() == CE_Failure || CPLGetLastErrorType() == CE_Fatal) {
      throw Error(path.string() + ": cannot write the file" + geometry::writeFailureReason(tmp) +
                  gdal.lastError());
    }
  });
}

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// A time field of a feature: an OGR date-time (with a zone), a date (00:00 UTC) or ISO 8601
// text. nullopt when the field is unset.
std::optional<double> timeOfField(const OGRFeature& f, int index, const std::string& where,
                                  const std::string& key) {
  if (index < 0 || !f.IsFieldSetAndNotNull(index)) return std::nullopt;
  const OGRFieldType type = f.GetFieldDefnRef(index)->GetType();
  const std::string shown = f.GetFieldAsString(index);
  const auto bad = [&](const std::string& problem) -> InputError {
    return InputError(where,
                      "key '" + key + "' " + problem + ", found '" + shown.substr(0, 60) + "'");
  };
  if (type == OFTDateTime || type == OFTDate) {
    int y = 0, mo = 0, d = 0, h = 0, mi = 0, tz = 0;
    float sec = 0.0f;
    f.GetFieldAsDateTime(index, &y, &mo, &d, &h, &mi, &sec, &tz);
    // OGR's zone flag: 0 unknown, 1 local time, 100 UTC, 100 ± n for n quarter hours.
    if (type == OFTDateTime && tz < 2) throw bad("has no zone (Z or ±hh:mm)");
    const int offset_min = type == OFTDate ? 0 : (tz - 100) * 15;
    const auto t = geometry::unixFromCivil(y, mo, d, h, mi, sec, offset_min);
    if (!t) throw bad("is not a valid date-time");
    return t;
  }
  if (type == OFTString) {
    if (const auto t = geometry::parseIsoTime(shown)) return t;
    throw bad("must be an ISO 8601 date-time with a zone (2025-07-14T09:31:05Z)");
  }
  throw bad("must be an ISO 8601 date-time, not a " +
            std::string(OGRFieldDefn::GetFieldTypeName(type)));
}

// The times of a list field, one per vertex: a string list, or text holding a JSON-like list
// of strings (nested for multi-part tracks, flattened here in vertex order).
std::vector<double> vertexTimes(const OGRFeature& f, int index, const std::string& where,
                                const std::string& key) {
  std::vector<std::string> texts;
  const OGRFieldType type = f.GetFieldDefnRef(index)->GetType();
  if (type == OFTStringList) {
    for (char** p = f.GetFieldAsStringList(index); p != nullptr && *p != nullptr; ++p) {
      texts.emplace_back(*p);
    }
  } else {
    // ["2025-…Z", …] or [["…", …], […]]: every quoted string in order.
    const std::string text = f.GetFieldAsString(index);
    for (std::size_t i = text.find('"'); i != std::string::npos; i = text.find('"', i + 1)) {
      const std::size_t end = text.find('"', i + 1);
      if (end == std::string::npos) break;
      texts.push_back(text.substr(i + 1, end - i - 1));
      i = end;
    }
  }
  std::vector<double> out;
  for (std::size_t k = 0; k < texts.size(); ++k) {
    const auto t = geometry::parseIsoTime(texts[k]);
    if (!t) {
      throw InputError(where, "key '" + key + "' vertex " + std::to_string(k + 1) +
                                  ": must be an ISO 8601 date-time with a zone, found '" +
                                  texts[k].substr(0, 60) + "'");
    }
    out.push_back(*t);
  }
  return out;
}

double weightOfField(const OGRFeature& f, const std::string& field, const std::string& where) {
  if (field.empty()) return 1.0;
  const int index = f.GetFieldIndex(field.c_str());
  if (index < 0 || !f.IsFieldSetAndNotNull(index)) {
    throw InputError(where, "key '" + field + "' (weight_field) is missing");
  }
  const OGRFieldType type = f.GetFieldDefnRef(index)->GetType();
  const double w = f.GetFieldAsDouble(index);
  if ((type != OFTReal && type != OFTInteger && type != OFTInteger64) || !std::isfinite(w) ||
      w < 0.0) {
    throw InputError(where, "key '" + field + "' (weight_field) must be a number >= 0, found '" +
                                std::string(f.GetFieldAsString(index)).substr(0, 60) + "'");
  }
  return w;
}

void appendVertices(const OGRGeometry* g, std::vector<std::vector<Eigen::Vector2d>>& parts,
                    bool lines) {
  const OGRwkbGeometryType type = wkbFlatten(g->getGeometryType());
  if (lines && type == wkbLineString) {
    const auto* ls = g->toLineString();
    std::vector<Eigen::Vector2d> part;
    for (int i = 0; i < ls->getNumPoints(); ++i) part.emplace_back(ls->getX(i), ls->getY(i));
    parts.push_back(std::move(part));
  } else if (!lines && type == wkbPoint) {
    parts.push_back({{g->toPoint()->getX(), g->toPoint()->getY()}});
  } else if (OGR_GT_IsSubClassOf(type, wkbGeometryCollection)) {
    for (const auto* part : *g->toGeometryCollection()) appendVertices(part, parts, lines);
  } else {
    throw std::invalid_argument(OGRGeometryTypeToName(type));
  }
}

bool meets(const std::vector<Eigen::Vector2d>& vertices, const std::array<double, 4>& window) {
  std::array<double, 4> box{kInfinity, kInfinity, -kInfinity, -kInfinity};
  for (const auto& v : vertices) {
    box = {std::min(box[0], v.x()), std::min(box[1], v.y()), std::max(box[2], v.x()),
           std::max(box[3], v.y())};
  }
  return boxesMeet(box, window);
}

// GPX track points as tracks, one per <trkseg>, each point's time from its <time>.
std::vector<HistoryFeature> gpxTrackSegments(OGRLayer& points, OGRCoordinateTransformation* ct,
                                             const HistoryLayer& layer, bool read_times) {
  const std::string name = layer.vector.path.string();
  std::map<std::pair<GIntBig, GIntBig>, HistoryFeature> segments;
  points.ResetReading();
  for (auto& f : points) {
    const auto key =
        std::make_pair(f->GetFieldAsInteger64("track_fid"), f->GetFieldAsInteger64("track_seg_id"));
    HistoryFeature& seg = segments[key];
    if (seg.where.empty()) {
      seg.where = name + ": track " + std::to_string(key.first + 1) + ", segment " +
                  std::to_string(key.second + 1);
    }
    OGRGeometry* g = f->GetGeometryRef();
    if (g == nullptr || g->IsEmpty()) continue;
    if (ct && g->transform(ct) != OGRERR_NONE) {
      throw InputError(seg.where, "cannot be reprojected to the grid CRS");
    }
    seg.vertices.emplace_back(g->toPoint()->getX(), g->toPoint()->getY());
    if (read_times) {
      const std::string where = seg.where + ", point " + std::to_string(seg.vertices.size());
      const auto t = timeOfField(*f, f->GetFieldIndex("time"), where, "time");
      if (!t && !layer.default_time_s) {
        throw InputError(where, "key 'time' is missing (and history layer has no default_time)");
      }
      seg.vertex_times_s.push_back(t ? *t : *layer.default_time_s);
    }
  }
  std::vector<HistoryFeature> out;
  for (auto& [key, seg] : segments) {
    if (seg.vertices.size() >= 2) out.push_back(std::move(seg));
  }
  return out;
}

}  // namespace

HistoryRead readHistory(const HistoryLayer& layer, const std::string& grid_wkt,
                        const std::array<double, 4>& window, bool read_times) {
  GdalScope gdal;
  const VectorSource& src = layer.vector;
  const std::string name = src.path.string();
  const bool tracks = layer.kind == HistoryLayer::Kind::Tracks;
  DatasetPtr ds = openDataset(src.path, GDAL_OF_VECTOR, gdal, "vector layer");
  const bool gpx = std::string(ds->GetDriver()->GetDescription()) == "GPX";
  VectorSource chosen = src;
  if (gpx && chosen.layer.empty()) chosen.layer = tracks ? "track_points" : "waypoints";
  OGRLayer* ogr_layer = pickLayer(*ds, chosen, gdal);
  TransformPtr ct = transformTo(*ogr_layer->GetSpatialRef(), grid_wkt, name);
  HistoryRead out;
  out.features_in_layer = static_cast<long>(ogr_layer->GetFeatureCount(TRUE));
  std::vector<HistoryFeature> all;
  if (gpx && chosen.layer == "track_points") {
    all = gpxTrackSegments(*ogr_layer, ct.get(), layer, read_times);
  } else {
    const int time_index = ogr_layer->GetLayerDefn()->GetFieldIndex(layer.time_field.c_str());
    const int vertex_index =
        ogr_layer->GetLayerDefn()->GetFieldIndex(layer.vertex_times_field.c_str());
    ogr_layer->ResetReading();
    for (auto& f : *ogr_layer) {
      const std::string where = name + ": feature " + std::to_string(f->GetFID());
      OGRGeometry* g = f->GetGeometryRef();
      if (g == nullptr || g->IsEmpty()) continue;
      if (ct && g->transform(ct.get()) != OGRERR_NONE) {
        throw InputError(where, "cannot be reprojected to the grid CRS");
      }
      std::vector<std::vector<Eigen::Vector2d>> parts;
      try {
        appendVertices(g, parts, tracks);
      } catch (const std::invalid_argument& e) {
        throw InputError(where, std::string("is a ") + e.what() + "; a " +
                                    (tracks ? "tracks layer needs LineString features"
                                            : "sightings layer needs Point features"));
      }
      HistoryFeature base;
      base.where = where;
      base.weight = weightOfField(*f, layer.weight_field, where);
      std::vector<double> times;
      if (read_times) {
        base.time_s = timeOfField(*f, time_index, where, layer.time_field);
        if (tracks && vertex_index >= 0 && f->IsFieldSetAndNotNull(vertex_index)) {
          times = vertexTimes(*f, vertex_index, where, layer.vertex_times_field);
        }
        if (!base.time_s && times.empty()) {
          if (!layer.default_time_s) {
            throw InputError(where, "key '" + layer.time_field +
                                        "' is missing; the layer decays (half_life_days), so "
                                        "every feature needs a time, or give default_time");
          }
          base.time_s = layer.default_time_s;
        }
      }
      std::size_t vertices = 0;
      for (const auto& part : parts) vertices += part.size();
      if (!times.empty() && times.size() != vertices) {
        throw InputError(where, "key '" + layer.vertex_times_field + "' has " +
                                    std::to_string(times.size()) + " times for " +
                                    std::to_string(vertices) + " vertices, expected one each");
      }
      std::size_t first = 0;
      for (auto& part : parts) {
        HistoryFeature feature = base;
        if (!times.empty()) {
          feature.vertex_times_s.assign(times.begin() + static_cast<long>(first),
                                        times.begin() + static_cast<long>(first + part.size()));
        }
        first += part.size();
        feature.vertices = std::move(part);
        if (tracks && feature.vertices.size() < 2) continue;
        all.push_back(std::move(feature));
      }
    }
  }
  for (auto& f : all) {
    if (meets(f.vertices, window)) out.features.push_back(std::move(f));
  }
  if (out.features.empty()) {
    throw InputError(name, "key '" + src.yaml_key + "': none of the layer's " +
                               std::to_string(out.features_in_layer) + " features (" +
                               (tracks ? "tracks" : "sightings") +
                               ") lies within reach of the region (the region grown by 4 σ); "
                               "check the layer's CRS and extent");
  }
  return out;
}

std::vector<Polygon> readPolygonsGeoJson(const fs::path& path) {
  GdalScope gdal;
  DatasetPtr ds = openDataset(path, GDAL_OF_VECTOR, gdal, "vector layer");
  if (ds->GetLayerCount() == 0) return {};
  // Bundle polygons are in the map CRS by construction: read coordinates without reprojection
  // (a GeoJSON "crs" member cannot name every CRS).
  OGRLayer* layer = ds->GetLayer(0);
  if (layer->GetFeatureCount(TRUE) == 0) return {};
  return readPolygons({path, layer->GetName(), ""}, "", std::nullopt);
}

}  // namespace deroa::mapbuild
