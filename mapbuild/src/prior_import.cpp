// SPDX-License-Identifier: MIT
#include "deroa/mapbuild/prior_import.hpp"

#include <cmath>

#include "deroa/geometry/error.hpp"
#include "deroa/geometry/geotiff.hpp"
#include "deroa/geometry/input_file.hpp"
#include "deroa/mapbuild/layer_reader.hpp"
#include "deroa/mapbuild/map_builder.hpp"

namespace deroa::mapbuild {

using nlohmann::json;

MapBundle importPrior(const PriorImport& in) {
  const std::string prior_path = in.prior.string();
  geometry::requireRegularFile(in.prior, "a raster");
  geometry::LayeredGrid source = geometry::readGeoTiff(in.prior);
  geometry::GridSpec spec = source.spec();
  if (spec.crs_wkt.empty()) {
    throw InputError(prior_path, "raster has no CRS; assign one (e.g. gdal_edit.py -a_srs)");
  }
  spec.crs_wkt = projectedMetricCrsWkt(spec.crs_wkt, prior_path);
  const geometry::Raster<float>& band = source.at(source.names().front());
  geometry::Raster<float> prior(spec);
  geometry::Raster<std::uint8_t> nodata(spec, 0);
  long outside = 0;
  for (int r = 0; r < spec.rows; ++r) {
    for (int c = 0; c < spec.cols; ++c) {
      const float v = band(r, c);
      if (std::isnan(v)) {
        nodata(r, c) = 1;
        prior(r, c) = 0.0f;
      } else if (v < 0.0f || v > 1.0f) {
        ++outside;
      } else {
        prior(r, c) = v;
      }
    }
  }
  if (outside > 0) {
    throw InputError(prior_path, std::to_string(outside) +
                                     " cells hold values outside [0,1]; a prior is a probability "
                                     "per cell (rescale it first)");
  }
  if (cv::countNonZero(nodata.mat()) == spec.cellCount()) {
    throw InputError(prior_path, "raster holds only nodata");
  }
  std::vector<geometry::Polygon> obstacles;
  json inputs =
      json::array({{{"role", "prior"}, {"path", prior_path}, {"sha256", sha256File(in.prior)}}});
  if (!in.obstacles.empty()) {
    const auto polys = readPolygons({in.obstacles, "", ""}, spec.crs_wkt, std::nullopt);
    obstacles = geometry::bufferedUnion(polys, in.buffer_m);
    inputs.push_back({{"role", "no_fly"},
                      {"path", in.obstacles.string()},
                      {"sha256", sha256File(in.obstacles)}});
  }
  const auto mask = geometry::rasterizePolygons(spec, obstacles);
  geometry::Raster<float> obstacle(spec);
  for (int r = 0; r < spec.rows; ++r) {
    for (int c = 0; c < spec.cols; ++c) {
      const bool blocked = mask(r, c) || nodata(r, c);
      obstacle(r, c) = blocked ? 1.0f : 0.0f;
      if (blocked) prior(r, c) = 0.0f;
    }
  }
  geometry::LayeredGrid layers(spec);
  layers.add("prior", prior);
  layers.add("obstacle", obstacle);
  MapBundle bundle{layers, obstacles, {}};
  bundle.manifest = {{"format", "deroa-map-bundle"},
                     {"format_version", 1},
                     {"kind", "imported"},
                     {"bands", layers.names()},
                     {"inputs", inputs},
                     {"parameters",
                      {{"no_fly_buffer_m", in.buffer_m},
                       {"nodata_cells_as_obstacles", cv::countNonZero(nodata.mat())}}},
                     {"statistics", bundleStatistics(layers)}};
  return bundle;
}

}  // namespace deroa::mapbuild
