// SPDX-License-Identifier: MIT
#include "deroa/geometry/geotiff.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <memory>
#include <sstream>

#include <cpl_string.h>
#include <gdal_priv.h>

#include "deroa/geometry/atomic_file.hpp"
#include "deroa/geometry/error.hpp"
#include "deroa/geometry/gdal_scope.hpp"
#include "deroa/geometry/input_file.hpp"

namespace deroa::geometry {

namespace {
struct DatasetCloser {
  void operator()(GDALDataset* ds) const { GDALClose(GDALDataset::ToHandle(ds)); }
};
using DatasetPtr = std::unique_ptr<GDALDataset, DatasetCloser>;
}  // namespace

void writeGeoTiff(const std::filesystem::path& path, const LayeredGrid& grid) {
  GdalScope gdal;
  const GridSpec& spec = grid.spec();
  writeAtomically(path, [&](const std::filesystem::path& tmp) {
    errno = 0;
    GDALDriver* driver = GetGDALDriverManager()->GetDriverByName("GTiff");
    CPLStringList options;
    // Band-interleaved so each band's tiles are compressed once, as written (pixel interleave
    // makes GDAL's block cache recompress tiles when bands are written one after another);
    // fast DEFLATE on all cores: a 10 000² six-band map is 2.4 GB before compression.
    options.SetNameValue("COMPRESS", "DEFLATE");
    options.SetNameValue("ZLEVEL", "1");
    options.SetNameValue("NUM_THREADS", "ALL_CPUS");
    options.SetNameValue("INTERLEAVE", "BAND");
    options.SetNameValue("TILED", "YES");
    options.SetNameValue("BIGTIFF", "IF_SAFER");
    DatasetPtr ds(driver->Create(tmp.c_str(), spec.cols, spec.rows,
                                 static_cast<int>(grid.names().size()), GDT_Float32,
                                 options.List()));
    if (!ds) {
      throw Error(path.string() + ": cannot create GeoTIFF" + writeFailureReason(tmp) +
                  gdal.lastError());
    }
    double gt[6] = {spec.origin.x(), spec.cell_size, 0.0, spec.origin.y(), 0.0, -spec.cell_size};
    ds->SetGeoTransform(gt);
    if (!spec.crs_wkt.empty()) ds->SetProjection(spec.crs_wkt.c_str());
    int band_index = 1;
    for (const auto& name : grid.names()) {
      const cv::Mat_<float> data = grid.at(name).mat().isContinuous()
                                       ? grid.at(name).mat()
                                       : cv::Mat_<float>(grid.at(name).mat().clone());
      GDALRasterBand* band = ds->GetRasterBand(band_index++);
      band->SetDescription(name.c_str());
      if (band->RasterIO(GF_Write, 0, 0, spec.cols, spec.rows,
                         const_cast<float*>(data.ptr<float>()), spec.cols, spec.rows, GDT_Float32,
                         0, 0) != CE_None) {
        throw Error(path.string() + ": cannot write band '" + name + "'" + writeFailureReason(tmp) +
                    gdal.lastError());
      }
    }
    // GDAL 3.6 reports a failed final flush only through the error state.
    CPLErrorReset();
    ds.reset();
    if (CPLGetLastErrorType() == CE_Failure || CPLGetLastErrorType() == CE_Fatal) {
      throw Error(path.string() + ": cannot finish writing the GeoTIFF" + writeFailureReason(tmp) +
                  gdal.lastError());
    }
  });
}

LayeredGrid readGeoTiff(const std::filesystem::path& path, double max_bytes) {
  GdalScope gdal;
  const std::string name = path.string();
  requireRegularFile(path, "a GeoTIFF raster");
  DatasetPtr ds(GDALDataset::FromHandle(
      GDALOpenEx(name.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY, nullptr, nullptr, nullptr)));
  if (!ds) throw InputError(name, gdal.openFailure(path, GDAL_OF_RASTER, "raster"));
  double gt[6];
  if (ds->GetGeoTransform(gt) != CE_None)
    throw InputError(name, "raster has no georeference" + gdal.lastError());
  if (!std::all_of(gt, gt + 6, [](double v) { return std::isfinite(v); }) || !(gt[1] > 0.0)) {
    throw InputError(name, "raster georeference is not finite or has no positive cell size");
  }
  if (gt[2] != 0.0 || gt[4] != 0.0 || gt[5] >= 0.0) {
    throw InputError(name, "raster is not north-up (rotated or flipped geotransform)");
  }
  if (std::abs(gt[1] + gt[5]) > 1e-9 * gt[1]) {
    throw InputError(name, "raster cells are not square (" + std::to_string(gt[1]) + " x " +
                               std::to_string(-gt[5]) + " m)");
  }
  GridSpec spec;
  spec.origin = {gt[0], gt[3]};
  spec.cell_size = gt[1];
  spec.rows = ds->GetRasterYSize();
  spec.cols = ds->GetRasterXSize();
  const double bytes =
      static_cast<double>(spec.rows) * spec.cols * ds->GetRasterCount() * sizeof(float);
  if (bytes > max_bytes) {
    std::ostringstream msg;
    msg.precision(3);
    msg << "raster of " << spec.rows << " x " << spec.cols << " cells x " << ds->GetRasterCount()
        << " bands needs about " << bytes / 1e9
        << " GB of memory to read, over the memory budget of " << max_bytes / 1e9
        << " GB; crop or coarsen it "
        << "(gdal_translate -srcwin / -tr), or check that its header is not damaged";
    throw InputError(name, msg.str());
  }
  const char* wkt = ds->GetProjectionRef();
  spec.crs_wkt = wkt != nullptr ? wkt : "";
  LayeredGrid grid(spec);
  for (int b = 1; b <= ds->GetRasterCount(); ++b) {
    GDALRasterBand* band = ds->GetRasterBand(b);
    std::string layer = band->GetDescription();
    if (layer.empty()) layer = "band_" + std::to_string(b);
    Raster<float> raster(spec);
    if (band->RasterIO(GF_Read, 0, 0, spec.cols, spec.rows, raster.mat().ptr<float>(), spec.cols,
                       spec.rows, GDT_Float32, 0, 0) != CE_None) {
      throw InputError(name, "cannot read band " + std::to_string(b) + gdal.lastError());
    }
    int has_nodata = 0;
    const double nodata = band->GetNoDataValue(&has_nodata);
    if (has_nodata) {
      const float nd = static_cast<float>(nodata);
      raster.mat().forEach([&](float& v, const int*) {
        if (v == nd) v = std::nanf("");
      });
    }
    grid.add(layer, std::move(raster));
  }
  return grid;
}

}  // namespace deroa::geometry
