// SPDX-License-Identifier: MIT
#include "deroa/mapbuild/bundle.hpp"

#include <cmath>

#include "deroa/geometry/atomic_file.hpp"
#include "deroa/geometry/error.hpp"
#include "deroa/geometry/geotiff.hpp"
#include "deroa/geometry/input_file.hpp"
#include "deroa/mapbuild/layer_reader.hpp"

namespace deroa::mapbuild {

namespace fs = std::filesystem;

void writeBundle(const fs::path& dir, const MapBundle& bundle,
                 const std::vector<unsigned char>& preview_png) {
  const fs::path parent = fs::absolute(dir).parent_path();
  std::error_code ec;
  fs::create_directories(parent, ec);
  if (ec || !fs::is_directory(parent)) {
    throw InputError(dir.string(), "cannot create the output folder " + parent.string());
  }
  geometry::writeAtomically(dir, [&](const fs::path& tmp) {
    if (!fs::create_directory(tmp, ec) || ec) {
      throw InputError(dir.string(), "output location is not writable (" + ec.message() + ")");
    }
    geometry::writeGeoTiff(tmp / "layers.tif", bundle.layers);
    writePolygonsGeoJson(tmp / "obstacles.geojson", bundle.obstacles, bundle.layers.spec().crs_wkt);
    nlohmann::json manifest = bundle.manifest;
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
  const std::string name = dir.string();
  geometry::requireFolder(dir, "a map bundle folder (made by 'deroa map build' or 'deroa map import')",
                          "map bundle not found (expected a folder made by 'deroa map build' or "
                          "'deroa map import')");
  const fs::path tif = dir / "layers.tif";
  geometry::requireRegularFile(tif, "a GeoTIFF raster", "missing: the bundle has no layers.tif");
  MapBundle bundle;
  bundle.layers = geometry::readGeoTiff(tif);
  for (const char* band : {"prior", "obstacle"}) {
    if (!bundle.layers.contains(band)) {
      throw InputError(tif.string(), std::string("has no band named '") + band + "'");
    }
  }
  for (const auto& band : bundle.layers.names()) {
    const cv::Mat_<float>& m = bundle.layers.at(band).mat();
    if (cv::countNonZero(m == m) != static_cast<int>(m.total())) {  // NaN ≠ NaN
      throw InputError(tif.string(), "band '" + band + "' holds NaN/nodata cells");
    }
  }
  double lo = 0, hi = 0;
  cv::minMaxLoc(bundle.layers.at("prior").mat(), &lo, &hi);
  if (lo < 0.0 || hi > 1.0) {
    throw InputError(tif.string(), "band 'prior' has values outside [0,1] (" + std::to_string(lo) +
                                       " to " + std::to_string(hi) + ")");
  }
  const cv::Mat_<float>& obstacle = bundle.layers.at("obstacle").mat();
  if (cv::countNonZero((obstacle != 0.0f) & (obstacle != 1.0f)) > 0) {
    throw InputError(tif.string(), "band 'obstacle' has values other than 0 and 1");
  }
  if (bundle.layers.spec().crs_wkt.empty()) throw InputError(tif.string(), "has no CRS");
  // Both are written with every bundle; without them a damaged copy would plan without its
  // no-fly polygons (geofences) or without the check of its terrain model.
  const fs::path polys = dir / "obstacles.geojson";
  const fs::path manifest = dir / "manifest.json";
  for (const fs::path& part : {polys, manifest}) {
    geometry::requireRegularFile(part, "a file", "missing: the bundle is incomplete (rebuild it "
                                                 "with 'deroa map build' or 'deroa map import')");
  }
  {
    bundle.manifest = nlohmann::json::parse(geometry::readInputFile(manifest, "a JSON file"), nullptr, false);
    if (bundle.manifest.is_discarded()) throw InputError(manifest.string(), "is not valid JSON");
    const auto t = bundle.manifest.find("terrain");
    if (t != bundle.manifest.end() && t->is_object()) {
      const auto file = t->find("file");
      if (file != t->end() && !file->is_string()) {
        throw InputError(manifest.string(), "key 'terrain.file' must be a string");
      }
      const fs::path bt = dir / (file != t->end() ? file->get<std::string>() : "terrain.bt");
      geometry::requireRegularFile(bt, "an OctoMap file", "missing: manifest.json lists a terrain model");
      bundle.terrain_bt = bt;
    }
  }
  bundle.obstacles = readPolygonsGeoJson(polys);
  return bundle;
}

}  // namespace deroa::mapbuild
