// SPDX-License-Identifier: MIT
#include "deroa/mapbuild/bundle.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "deroa/geometry/atomic_file.hpp"
#include "deroa/geometry/error.hpp"
#include "deroa/geometry/format.hpp"
#include "deroa/geometry/geotiff.hpp"
#include "deroa/geometry/input_file.hpp"
#include "deroa/mapbuild/layer_reader.hpp"
#include "deroa/mapbuild/terrain_build.hpp"

namespace deroa::mapbuild {

namespace fs = std::filesystem;
using geometry::GridSpec;
using nlohmann::json;

namespace {

const char* kRebuild = "rebuild the bundle with 'deroa map build' or 'deroa map import'";

// "180 x 180 cells of 100 m from (371000, 4716000), WGS 84 / UTM zone 31N (EPSG:32631)"
std::string describeGrid(int rows, int cols, double cell, double x0, double y0,
                         const std::string& crs) {
  return std::to_string(rows) + " x " + std::to_string(cols) + " cells of " +
         geometry::formatNumber(cell, 10) + " m from (" + geometry::formatNumber(x0, 10) + ", " +
         geometry::formatNumber(y0, 10) + "), " + crs;
}

// The bands read from layers.tif: "prior" and "obstacle" present, no NaN, in range.
void checkBands(const geometry::LayeredGrid& layers, const fs::path& tif) {
  for (const char* band : {"prior", "obstacle"}) {
    if (!layers.contains(band)) {
      throw InputError(tif.string(), std::string("has no band named '") + band + "'");
    }
  }
  for (const auto& band : layers.names()) {
    const cv::Mat_<float>& m = layers.at(band).mat();
    if (cv::countNonZero(m == m) != static_cast<int>(m.total())) {  // NaN ≠ NaN
      throw InputError(tif.string(), "band '" + band + "' holds NaN/nodata cells");
    }
  }
  double lo = 0, hi = 0;
  cv::minMaxLoc(layers.at("prior").mat(), &lo, &hi);
  if (lo < 0.0 || hi > 1.0) {
    throw InputError(tif.string(), "band 'prior' has values outside [0,1] (" + std::to_string(lo) +
                                       " to " + std::to_string(hi) + ")");
  }
  const cv::Mat_<float>& obstacle = layers.at("obstacle").mat();
  if (cv::countNonZero((obstacle != 0.0f) & (obstacle != 1.0f)) > 0) {
    throw InputError(tif.string(), "band 'obstacle' has values other than 0 and 1");
  }
  if (layers.contains(kSearchAreaBand)) {
    const cv::Mat_<float>& area = layers.at(kSearchAreaBand).mat();
    if (cv::countNonZero((area != 0.0f) & (area != 1.0f)) > 0) {
      throw InputError(tif.string(), "band 'search_area' has values other than 0 and 1");
    }
  }
  if (layers.spec().crs_wkt.empty()) throw InputError(tif.string(), "has no CRS");
}

json readManifest(const fs::path& manifest) {
  json m = json::parse(geometry::readInputFile(manifest, "a JSON file"), nullptr, false);
  if (m.is_discarded()) throw InputError(manifest.string(), "is not valid JSON");
  if (!m.is_object()) throw InputError(manifest.string(), "is not a JSON object");
  return m;
}

// The manifest's grid is layers.tif's: same size, geotransform and CRS.
void checkGrid(const json& manifest, const GridSpec& spec, const fs::path& manifest_path,
               const fs::path& tif) {
  const auto g = manifest.find("grid");
  if (g == manifest.end() || !g->is_object()) {
    throw InputError(manifest_path.string(), "has no 'grid' section; " + std::string(kRebuild));
  }
  std::string stated;
  bool same = false;
  try {
    const int rows = g->at("rows").get<int>(), cols = g->at("cols").get<int>();
    const double cell = g->at("cell_size_m").get<double>();
    const double x0 = g->at("origin_x").get<double>(), y0 = g->at("origin_y").get<double>();
    const std::string crs = g->at("crs").get<std::string>();
    stated = describeGrid(rows, cols, cell, x0, y0, crs);
    const double tolerance = 1e-6 * spec.cell_size;
    same = rows == spec.rows && cols == spec.cols && std::abs(cell - spec.cell_size) <= tolerance &&
           std::abs(x0 - spec.origin.x()) <= tolerance &&
           std::abs(y0 - spec.origin.y()) <= tolerance && crs == crsName(spec.crs_wkt);
  } catch (const json::exception& e) {
    throw InputError(manifest_path.string(),
                     std::string("'grid' section is incomplete (") + e.what() + ")");
  }
  if (!same) {
    throw InputError(manifest_path.string(),
                     "states a grid of " + stated + ", but " + tif.string() + " has " +
                         describeGrid(spec.rows, spec.cols, spec.cell_size, spec.origin.x(),
                                      spec.origin.y(), crsName(spec.crs_wkt)) +
                         ": the files come from different bundles; " + kRebuild);
  }
}

// A file of the bundle is the one its manifest section ("layers", "terrain") recorded: same
// size, same SHA-256. Bundles written before the manifest recorded them pass on the other checks.
void checkRecordedFile(const json& section, const fs::path& file, const fs::path& manifest_path) {
  std::error_code ec;
  const auto size = section.find("size_bytes");
  if (size != section.end() && size->is_number_unsigned() &&
      size->get<std::uintmax_t>() != fs::file_size(file, ec)) {
    throw InputError(file.string(), "is " + std::to_string(fs::file_size(file, ec)) +
                                        " bytes, but " + manifest_path.string() + " records " +
                                        std::to_string(size->get<std::uintmax_t>()) +
                                        " (damaged, or from another bundle); " + kRebuild);
  }
  const auto sha = section.find("sha256");
  if (sha != section.end() && sha->is_string() && sha256File(file) != sha->get<std::string>()) {
    throw InputError(file.string(), "does not match the SHA-256 in " + manifest_path.string() +
                                        " (damaged, or from another bundle); " + kRebuild);
  }
}

// The terrain model the manifest lists: present, the recorded file, over the map grid.
fs::path checkTerrain(const json& t, const fs::path& dir, const GridSpec& spec,
                      const fs::path& manifest_path) {
  const auto file = t.find("file");
  if (file != t.end() && !file->is_string()) {
    throw InputError(manifest_path.string(), "key 'terrain.file' must be a string");
  }
  const fs::path bt = dir / (file != t.end() ? file->get<std::string>() : "terrain.bt");
  geometry::requireRegularFile(bt, "an OctoMap file",
                               "missing: manifest.json lists a terrain model");
  checkRecordedFile(t, bt, manifest_path);
  // The terrain grid starts at the map grid's north-west corner and covers it with whole voxels.
  const geometry::TerrainGeoref g = terrainGeoref(t, spec.crs_wkt, manifest_path.string());
  const double tol = 1e-6 * spec.cell_size;
  const auto& e = g.extent;
  const bool over_grid = std::abs(e[0] - spec.minX()) <= tol &&
                         std::abs(e[3] - spec.maxY()) <= tol && e[2] >= spec.maxX() - tol &&
                         e[2] < spec.maxX() + g.resolution_m + tol && e[1] <= spec.minY() + tol &&
                         e[1] > spec.minY() - g.resolution_m - tol;
  if (!over_grid) {
    throw InputError(manifest_path.string(),
                     "its terrain model covers x " + geometry::formatNumber(e[0], 10) + " .. " +
                         geometry::formatNumber(e[2], 10) + ", y " +
                         geometry::formatNumber(e[1], 10) + " .. " +
                         geometry::formatNumber(e[3], 10) + ", not the grid of layers.tif (x " +
                         geometry::formatNumber(spec.minX(), 10) + " .. " +
                         geometry::formatNumber(spec.maxX(), 10) + ", y " +
                         geometry::formatNumber(spec.minY(), 10) + " .. " +
                         geometry::formatNumber(spec.maxY(), 10) + "); " + kRebuild);
  }
  return bt;
}

}  // namespace

json gridRecord(const GridSpec& spec) {
  return {{"crs", crsName(spec.crs_wkt)},
          {"origin_x", spec.origin.x()},
          {"origin_y", spec.origin.y()},
          {"cell_size_m", spec.cell_size},
          {"rows", spec.rows},
          {"cols", spec.cols},
          {"extent", {spec.minX(), spec.minY(), spec.maxX(), spec.maxY()}}};
}

void writeBundle(const fs::path& dir, const MapBundle& bundle,
                 const std::vector<unsigned char>& preview_png) {
  geometry::writeFolderAtomically(dir, [&](const fs::path& tmp) {
    const fs::path tif = tmp / "layers.tif";
    geometry::writeGeoTiff(tif, bundle.layers);
    writePolygonsGeoJson(tmp / "obstacles.geojson", bundle.obstacles, bundle.layers.spec().crs_wkt);
    if (!bundle.search_area.empty()) {
      writePolygonsGeoJson(tmp / "search_area.geojson", bundle.search_area,
                           bundle.layers.spec().crs_wkt);
    }
    json manifest = bundle.manifest;
    manifest["grid"] = gridRecord(bundle.layers.spec());
    manifest["layers"] = {
        {"file", "layers.tif"}, {"size_bytes", fs::file_size(tif)}, {"sha256", sha256File(tif)}};
    if (bundle.terrain) {
      const fs::path bt = tmp / "terrain.bt";
      bundle.terrain->save(bt);
      manifest["terrain"]["size_bytes"] = fs::file_size(bt);
      manifest["terrain"]["sha256"] = sha256File(bt);
    }
    geometry::writeTextFile(tmp / "manifest.json", manifest.dump(2) + "\n");
    if (!preview_png.empty()) {
      geometry::writeTextFile(tmp / "preview.png",
                              std::string(preview_png.begin(), preview_png.end()));
    }
  });
}

MapBundle readBundle(const fs::path& dir) {
  geometry::requireFolder(dir,
                          "a map bundle folder (made by 'deroa map build' or 'deroa map import')",
                          "map bundle not found (expected a folder made by 'deroa map build' or "
                          "'deroa map import')");
  const fs::path tif = dir / "layers.tif";
  geometry::requireRegularFile(tif, "a GeoTIFF raster", "missing: the bundle has no layers.tif");
  MapBundle bundle;
  bundle.layers = geometry::readGeoTiff(tif);
  checkBands(bundle.layers, tif);
  // Both are written with every bundle; without them a damaged copy would plan without its
  // no-fly polygons (geofences) or without the check of its terrain model.
  const fs::path polys = dir / "obstacles.geojson";
  const fs::path manifest = dir / "manifest.json";
  for (const fs::path& part : {polys, manifest}) {
    geometry::requireRegularFile(
        part, "a file", "missing: the bundle is incomplete (" + std::string(kRebuild) + ")");
  }
  bundle.manifest = readManifest(manifest);
  checkGrid(bundle.manifest, bundle.layers.spec(), manifest, tif);
  const auto layers = bundle.manifest.find("layers");
  if (layers != bundle.manifest.end() && layers->is_object())
    checkRecordedFile(*layers, tif, manifest);
  const auto t = bundle.manifest.find("terrain");
  if (t != bundle.manifest.end() && t->is_object()) {
    bundle.terrain_bt = checkTerrain(*t, dir, bundle.layers.spec(), manifest);
  }
  bundle.obstacles = readPolygonsGeoJson(polys);
  if (bundle.layers.contains(kSearchAreaBand)) {
    const fs::path area = dir / "search_area.geojson";
    geometry::requireRegularFile(area, "a file",
                                 "missing: the bundle has a search_area band but no polygons (" +
                                     std::string(kRebuild) + ")");
    bundle.search_area = readPolygonsGeoJson(area);
  }
  return bundle;
}

}  // namespace deroa::mapbuild
