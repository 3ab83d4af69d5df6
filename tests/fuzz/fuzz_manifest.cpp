// SPDX-License-Identifier: MIT
// Map-bundle reader with a fuzzed manifest.json (and a valid tiny layers.tif; corpus/manifest/
// tiny.json states its grid, so mutations reach the checks after the grid check).
#include "deroa/geometry/error.hpp"
#include "deroa/geometry/geotiff.hpp"
#include "deroa/mapbuild/bundle.hpp"
#include "deroa/mapbuild/layer_reader.hpp"

#include "fuzz_support.hpp"

namespace {
std::filesystem::path bundle() {
  static const std::filesystem::path dir = [] {
    const auto d = deroa::fuzz::scratch() / "tiny.map";
    std::filesystem::create_directories(d);
    deroa::geometry::GridSpec spec;
    spec.origin = {380000.0, 4707000.0};
    spec.cell_size = 100.0;
    spec.rows = 4;
    spec.cols = 5;
    spec.crs_wkt = "EPSG:32631";
    deroa::geometry::LayeredGrid layers(spec);
    layers.add("prior", deroa::geometry::Raster<float>(spec, 0.5f));
    layers.add("obstacle", deroa::geometry::Raster<float>(spec, 0.0f));
    deroa::geometry::writeGeoTiff(d / "layers.tif", layers);
    deroa::mapbuild::writePolygonsGeoJson(d / "obstacles.geojson", {}, spec.crs_wkt);
    return d;
  }();
  return dir;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto dir = bundle();
  std::ofstream(dir / "manifest.json", std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  try {
    deroa::mapbuild::readBundle(dir);
  } catch (const deroa::Error&) {
  }
  return 0;
}
