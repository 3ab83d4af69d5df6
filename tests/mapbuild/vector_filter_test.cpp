// SPDX-License-Identifier: MIT
// The `where:` attribute filter of vector layers (roads, no_fly): a filter that fails and a
// filter that matches nothing are InputErrors naming the file and the key, also with SQL
// drivers (GeoPackage), where OGR accepts any filter and fails only when it runs.
#include <string>
#include <vector>

#include <gdal_utils.h>
#include <gtest/gtest.h>

#include "deroa/geometry/error.hpp"
#include "deroa/mapbuild/layer_reader.hpp"

#include "test_gdal.hpp"
#include "test_support.hpp"

namespace deroa::mapbuild {
namespace {

namespace fs = std::filesystem;

// Two squares (landuse residential, forest) and one road, in UTM 31N.
const char* kGeoJson = R"({"type": "FeatureCollection",
 "crs": {"type": "name", "properties": {"name": "urn:ogc:def:crs:EPSG::32631"}},
 "features": [
  {"type": "Feature", "properties": {"landuse": "residential"},
   "geometry": {"type": "Polygon", "coordinates": [[[380100, 4700100], [380200, 4700100],
     [380200, 4700200], [380100, 4700200], [380100, 4700100]]]}},
  {"type": "Feature", "properties": {"landuse": "forest"},
   "geometry": {"type": "Polygon", "coordinates": [[[380500, 4700500], [380600, 4700500],
     [380600, 4700600], [380500, 4700600], [380500, 4700500]]]}},
  {"type": "Feature", "properties": {"landuse": "road"},
   "geometry": {"type": "LineString", "coordinates": [[380000, 4700800], [381000, 4700800]]}}]})";

const std::array<double, 4> kWindow{380000, 4700000, 381000, 4701000};

fs::path writeGeoJson(const test::TempDir& dir) {
  const fs::path path = dir / "layer.geojson";
  test::writeFile(path, kGeoJson);
  return path;
}

// The same features as a GeoPackage (layer "layer"), converted by GDAL itself.
fs::path writeGpkg(const test::TempDir& dir) {
  test::registerGdal();
  const fs::path src = writeGeoJson(dir);
  const fs::path out = dir / "layer.gpkg";
  GDALDatasetH in = GDALOpenEx(src.c_str(), GDAL_OF_VECTOR, nullptr, nullptr, nullptr);
  if (in == nullptr) throw std::runtime_error("test: cannot open " + src.string());
  char* args[] = {const_cast<char*>("-f"), const_cast<char*>("GPKG"), const_cast<char*>("-nln"),
                  const_cast<char*>("layer"), nullptr};
  GDALVectorTranslateOptions* opts = GDALVectorTranslateOptionsNew(args, nullptr);
  GDALDatasetH ds = GDALVectorTranslate(out.c_str(), nullptr, 1, &in, opts, nullptr);
  GDALVectorTranslateOptionsFree(opts);
  GDALClose(in);
  if (ds == nullptr) throw std::runtime_error("test: cannot write " + out.string());
  GDALClose(ds);
  return out;
}

template <typename F>
std::string inputErrorOf(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError";
  return "";
}

void expectAll(const std::string& msg, const std::vector<std::string>& parts) {
  for (const auto& p : parts)
    EXPECT_NE(msg.find(p), std::string::npos) << "'" << p << "' not in: " << msg;
}

TEST(VectorFilter, AFilterThatMatchesSomeFeaturesKeepsOnlyThem) {
  test::TempDir dir;
  const std::string wkt = test::epsgWkt(32631);
  for (const fs::path& path : {writeGeoJson(dir), writeGpkg(dir)}) {
    const auto polys =
        readPolygons({path, "", "landuse = 'residential'", "layers.no_fly"}, wkt, kWindow);
    EXPECT_EQ(polys.size(), 1u) << path;
  }
}

TEST(VectorFilter, AFailingFilterOnAGeoPackageNamesFileKeyAndGdalsReason) {
  test::TempDir dir;
  const fs::path gpkg = writeGpkg(dir);
  const std::string wkt = test::epsgWkt(32631);
  expectAll(inputErrorOf([&] {
              readPolygons({gpkg, "", "landuze = 'residential'", "layers.no_fly"}, wkt, kWindow);
            }),
            {gpkg.string(), "key 'layers.no_fly.where'", "invalid attribute filter",
             "landuze = 'residential'", "GDAL:", "landuze"});
  const std::string roads = inputErrorOf([&] {
    readLines({gpkg, "", "hihgway = 'primary'", "layers.roads"}, wkt, kWindow);
  });
  expectAll(roads,
            {gpkg.string(), "key 'layers.roads.where'", "invalid attribute filter", "hihgway"});
  EXPECT_EQ(roads.find("-1 features"), std::string::npos) << roads;
}

TEST(VectorFilter, AFailingFilterOnGeoJsonIsTheSameError) {
  test::TempDir dir;
  const fs::path path = writeGeoJson(dir);
  expectAll(inputErrorOf([&] {
              readPolygons({path, "", "landuze = 'residential'", "layers.no_fly"},
                           test::epsgWkt(32631), kWindow);
            }),
            {path.string(), "key 'layers.no_fly.where'", "invalid attribute filter"});
}

TEST(VectorFilter, AFilterThatMatchesNothingIsAnInputErrorForNoFlyAsForRoads) {
  test::TempDir dir;
  const std::string wkt = test::epsgWkt(32631);
  for (const fs::path& path : {writeGeoJson(dir), writeGpkg(dir)}) {
    expectAll(inputErrorOf([&] {
                readPolygons({path, "", "landuse = 'airport'", "layers.no_fly"}, wkt, kWindow);
              }),
              {path.string(), "key 'layers.no_fly.where'", "no feature of layer 'layer' matches",
               "landuse = 'airport'"});
    expectAll(inputErrorOf([&] {
                readLines({path, "", "landuse = 'airport'", "layers.roads"}, wkt, kWindow);
              }),
              {path.string(), "key 'layers.roads.where'", "no feature of layer 'layer' matches"});
  }
}

}  // namespace
}  // namespace deroa::mapbuild
