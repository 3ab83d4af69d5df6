// SPDX-License-Identifier: MIT
#include "deroa/mapbuild/synth.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <memory>
#include <random>
#include <sstream>

#include <cpl_string.h>
#include <gdal_priv.h>
#include <ogr_spatialref.h>
#include <ogrsf_frmts.h>

#include "deroa/geometry/atomic_file.hpp"
#include "deroa/geometry/error.hpp"
#include "deroa/geometry/gdal_scope.hpp"

namespace deroa::mapbuild {

namespace fs = std::filesystem;

namespace {

constexpr int kEpsg = 32649;
constexpr double kOriginX = 680'000.0;    // west edge [m]
constexpr double kOriginY = 3'900'000.0;  // north edge [m]
constexpr double kDemCell = 250.0;        // [m]
constexpr double kLandcoverCell = 250.0;  // [m]

// Portable uniform [0,1): std::uniform_real_distribution differs across standard libraries.
double uniform01(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

struct Town {
  double x, y, radius;  // [m]
};

// Value noise: random values on a lattice, smoothly interpolated, summed over octaves.
class FractalNoise {
 public:
  FractalNoise(std::mt19937_64& rng, double width, double height, double base_spacing,
               int octaves) {
    double spacing = base_spacing;
    for (int o = 0; o < octaves; ++o, spacing /= 2) {
      Octave oct{spacing,
                 static_cast<int>(width / spacing) + 3,
                 static_cast<int>(height / spacing) + 3,
                 {}};
      oct.values.resize(static_cast<std::size_t>(oct.nx) * oct.ny);
      for (double& v : oct.values) v = uniform01(rng);
      octaves_.push_back(std::move(oct));
    }
  }
  // In [0,1).
  double at(double x, double y) const {
    double sum = 0.0, norm = 0.0, amp = 1.0;
    for (const auto& o : octaves_) {
      const double u = x / o.spacing, v = y / o.spacing;
      const int i = static_cast<int>(u), j = static_cast<int>(v);
      const double fu = smooth(u - i), fv = smooth(v - j);
      auto val = [&](int a, int b) { return o.values[static_cast<std::size_t>(b) * o.nx + a]; };
      const double top = val(i, j) * (1 - fu) + val(i + 1, j) * fu;
      const double bottom = val(i, j + 1) * (1 - fu) + val(i + 1, j + 1) * fu;
      sum += amp * (top * (1 - fv) + bottom * fv);
      norm += amp;
      amp *= 0.5;
    }
    return sum / norm;
  }

 private:
  static double smooth(double t) { return t * t * (3 - 2 * t); }
  struct Octave {
    double spacing;
    int nx, ny;
    std::vector<double> values;
  };
  std::vector<Octave> octaves_;
};

struct DatasetCloser {
  void operator()(GDALDataset* ds) const { GDALClose(GDALDataset::ToHandle(ds)); }
};

OGRSpatialReference utm49n() {
  OGRSpatialReference srs;
  srs.importFromEPSG(kEpsg);
  srs.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  return srs;
}

template <typename T>
void writeRaster(const fs::path& path, const std::vector<T>& data, int cols, int rows, double cell,
                 GDALDataType type, double nodata, const geometry::GdalScope& gdal) {
  geometry::writeAtomically(path, [&](const fs::path& tmp) {
    CPLStringList options;
    options.SetNameValue("COMPRESS", "DEFLATE");
    options.SetNameValue("TILED", "YES");
    std::unique_ptr<GDALDataset, DatasetCloser> ds(
        GetGDALDriverManager()->GetDriverByName("GTiff")->Create(tmp.c_str(), cols, rows, 1, type,
                                                                 options.List()));
    if (!ds) throw Error(path.string() + ": cannot create" + gdal.lastError());
    double gt[6] = {kOriginX, cell, 0, kOriginY, 0, -cell};
    ds->SetGeoTransform(gt);
    const OGRSpatialReference srs = utm49n();
    ds->SetSpatialRef(&srs);
    GDALRasterBand* band = ds->GetRasterBand(1);
    band->SetNoDataValue(nodata);
    if (band->RasterIO(GF_Write, 0, 0, cols, rows, const_cast<T*>(data.data()), cols, rows, type, 0,
                       0) != CE_None) {
      throw Error(path.string() + ": cannot write" + gdal.lastError());
    }
  });
}

}  // namespace

std::vector<fs::path> synthesizeRegion(const SynthOptions& opt) {
  geometry::GdalScope gdal;
  std::error_code ec;
  fs::create_directories(opt.out_dir, ec);
  if (ec)
    throw InputError(opt.out_dir.string(),
                     "cannot create the output folder (" + ec.message() + ")");
  std::mt19937_64 rng(opt.seed);
  const double w = opt.width_m, h = opt.height_m;

  // Relief: mountains rise to the west (as west of Zhengzhou), the east is a plain.
  FractalNoise relief(rng, w, h, 30'000.0, 6);
  auto elevation = [&](double x, double y) {  // x, y from the north-west corner, y down [m]
    const double west = std::clamp(1.0 - x / (0.45 * w), 0.0, 1.0);
    const double n = relief.at(x, y);
    return 80.0 + 120.0 * n + 1400.0 * west * west * n;
  };

  // Towns on low ground, away from the edges.
  std::vector<Town> towns;
  for (int tries = 0; towns.size() < 9 && tries < 2000; ++tries) {
    const double x = (0.08 + 0.84 * uniform01(rng)) * w, y = (0.08 + 0.84 * uniform01(rng)) * h;
    if (elevation(x, y) > 400) continue;
    bool far = true;
    for (const auto& t : towns) far = far && std::hypot(t.x - x, t.y - y) > 0.18 * std::min(w, h);
    if (far) towns.push_back({x, y, (2.0 + 3.0 * uniform01(rng)) * 1000.0});
  }

  // Roads: highways between nearby towns (jittered polylines), street grids inside towns.
  struct Road {
    std::vector<std::pair<double, double>> pts;
    const char* highway;
  };
  std::vector<Road> roads;
  for (std::size_t a = 0; a < towns.size(); ++a) {
    std::vector<std::pair<double, std::size_t>> by_distance;
    for (std::size_t b = 0; b < towns.size(); ++b) {
      if (b != a)
        by_distance.push_back({std::hypot(towns[a].x - towns[b].x, towns[a].y - towns[b].y), b});
    }
    std::sort(by_distance.begin(), by_distance.end());
    for (std::size_t k = 0; k < std::min<std::size_t>(2, by_distance.size()); ++k) {
      const std::size_t b = by_distance[k].second;
      if (b < a && k == 0) continue;  // the pair was joined from the other end
      Road r{{}, k == 0 ? "primary" : "secondary"};
      const int n = 24;
      double drift = 0.0;
      for (int i = 0; i <= n; ++i) {
        const double t = static_cast<double>(i) / n;
        drift = (i == 0 || i == n) ? 0.0 : 0.8 * drift + (uniform01(rng) - 0.5) * 1500.0;
        const double dx = towns[b].x - towns[a].x, dy = towns[b].y - towns[a].y;
        const double len = std::hypot(dx, dy);
        r.pts.push_back(
            {towns[a].x + t * dx - dy / len * drift, towns[a].y + t * dy + dx / len * drift});
      }
      roads.push_back(std::move(r));
    }
  }
  for (const auto& t : towns) {
    for (double o = -t.radius; o <= t.radius; o += 700.0) {
      roads.push_back({{{t.x - t.radius, t.y + o}, {t.x + t.radius, t.y + o}}, "residential"});
      roads.push_back({{{t.x + o, t.y - t.radius}, {t.x + o, t.y + t.radius}}, "residential"});
    }
  }
  // A motorway across the plain, edge to edge (roads outside the region matter for the halo).
  {
    Road m{{}, "motorway"};
    const double y0 = (0.3 + 0.4 * uniform01(rng)) * h;
    for (int i = 0; i <= 30; ++i) {
      m.pts.push_back({-5000.0 + i * (w + 10000.0) / 30.0, y0 + 4000.0 * std::sin(i / 5.0)});
    }
    roads.push_back(std::move(m));
  }

  std::vector<fs::path> written;
  const fs::path roads_path = opt.out_dir / "roads.gpkg";
  geometry::writeAtomically(roads_path, [&](const fs::path& tmp) {
    std::unique_ptr<GDALDataset, DatasetCloser> ds(
        GetGDALDriverManager()->GetDriverByName("GPKG")->Create(tmp.c_str(), 0, 0, 0, GDT_Unknown,
                                                                nullptr));
    if (!ds) throw Error(roads_path.string() + ": cannot create" + gdal.lastError());
    OGRSpatialReference srs = utm49n();
    OGRLayer* layer = ds->CreateLayer("roads", &srs, wkbLineString, nullptr);
    OGRFieldDefn field("highway", OFTString);
    if (layer == nullptr || layer->CreateField(&field) != OGRERR_NONE ||
        layer->StartTransaction() != OGRERR_NONE) {
      throw Error(roads_path.string() + ": cannot create the roads layer" + gdal.lastError());
    }
    for (const auto& r : roads) {
      OGRFeature f(layer->GetLayerDefn());
      f.SetField("highway", r.highway);
      OGRLineString ls;
      for (const auto& [x, y] : r.pts) ls.addPoint(kOriginX + x, kOriginY - y);
      f.SetGeometry(&ls);
      if (layer->CreateFeature(&f) != OGRERR_NONE) {
        throw Error(roads_path.string() + ": cannot write a road" + gdal.lastError());
      }
    }
    if (layer->CommitTransaction() != OGRERR_NONE) {
      throw Error(roads_path.string() + ": cannot write the roads" + gdal.lastError());
    }
  });
  written.push_back(roads_path);

  const int dem_cols = static_cast<int>(std::ceil(w / kDemCell)),
            dem_rows = static_cast<int>(std::ceil(h / kDemCell));
  std::vector<std::int16_t> dem(static_cast<std::size_t>(dem_cols) * dem_rows);
  for (int r = 0; r < dem_rows; ++r) {
    for (int c = 0; c < dem_cols; ++c) {
      dem[static_cast<std::size_t>(r) * dem_cols + c] = static_cast<std::int16_t>(
          std::lround(elevation((c + 0.5) * kDemCell, (r + 0.5) * kDemCell)));
    }
  }
  writeRaster(opt.out_dir / "dem.tif", dem, dem_cols, dem_rows, kDemCell, GDT_Int16, -32768, gdal);
  written.push_back(opt.out_dir / "dem.tif");

  // Land cover with the Andorra sample's codes: 1 forest, 3 grass, 4 farmland, 5 water,
  // 6 built-up, 7 bare rock.
  FractalNoise cover(rng, w, h, 12'000.0, 4);
  const double river_y = (0.2 + 0.6 * uniform01(rng)) * h;
  const int lc_cols = static_cast<int>(std::ceil(w / kLandcoverCell)),
            lc_rows = static_cast<int>(std::ceil(h / kLandcoverCell));
  std::vector<std::uint8_t> lc(static_cast<std::size_t>(lc_cols) * lc_rows);
  for (int r = 0; r < lc_rows; ++r) {
    for (int c = 0; c < lc_cols; ++c) {
      const double x = (c + 0.5) * kLandcoverCell, y = (r + 0.5) * kLandcoverCell;
      const double z = elevation(x, y), n = cover.at(x, y);
      std::uint8_t code = 4;
      if (std::abs(y - river_y - 3000.0 * std::sin(x / 9000.0)) < 400.0)
        code = 5;
      else if (z > 1100)
        code = 7;
      else if (z > 450)
        code = n > 0.35 ? 1 : 3;
      else if (n > 0.72)
        code = 1;
      else if (n < 0.2)
        code = 3;
      for (const auto& t : towns) {
        if (std::hypot(x - t.x, y - t.y) < t.radius) code = 6;
      }
      lc[static_cast<std::size_t>(r) * lc_cols + c] = code;
    }
  }
  writeRaster(opt.out_dir / "landcover.tif", lc, lc_cols, lc_rows, kLandcoverCell, GDT_Byte, 255,
              gdal);
  written.push_back(opt.out_dir / "landcover.tif");

  // No-fly zones: an airport beside the largest town and a restricted circle in the hills.
  const Town& big = *std::max_element(
      towns.begin(), towns.end(), [](const Town& a, const Town& b) { return a.radius < b.radius; });
  std::ostringstream nofly;
  nofly.precision(10);
  auto ring_json = [&](const std::vector<std::pair<double, double>>& ring) {
    std::ostringstream s;
    s.precision(10);
    s << "[[";
    for (std::size_t i = 0; i <= ring.size(); ++i) {
      const auto& [x, y] = ring[i % ring.size()];
      s << (i ? "," : "") << "[" << kOriginX + x << "," << kOriginY - y << "]";
    }
    s << "]]";
    return s.str();
  };
  const double ax = std::min(w - 6000.0, big.x + big.radius + 2500.0), ay = big.y;
  std::vector<std::pair<double, double>> airport = {{ax - 2000, ay - 1200},
                                                    {ax + 2000, ay - 1200},
                                                    {ax + 2000, ay + 1200},
                                                    {ax - 2000, ay + 1200}};
  std::vector<std::pair<double, double>> circle;
  const double cx = 0.2 * w, cy = (0.25 + 0.5 * uniform01(rng)) * h;
  for (int k = 0; k < 24; ++k)
    circle.push_back(
        {cx + 6000.0 * std::cos(-k * M_PI / 12), cy + 6000.0 * std::sin(-k * M_PI / 12)});
  nofly << "{\"type\":\"FeatureCollection\",\"name\":\"no_fly\",\"crs\":{\"type\":\"name\","
           "\"properties\":{\"name\":\"urn:ogc:def:crs:EPSG::"
        << kEpsg << "\"}},\"features\":["
        << "{\"type\":\"Feature\",\"properties\":{\"name\":\"airport\"},\"geometry\":{\"type\":"
           "\"Polygon\",\"coordinates\":"
        << ring_json(airport) << "}},"
        << "{\"type\":\"Feature\",\"properties\":{\"name\":\"restricted "
           "area\"},\"geometry\":{\"type\":\"Polygon\",\"coordinates\":"
        << ring_json(circle) << "}}]}\n";
  geometry::writeTextFile(opt.out_dir / "no_fly.geojson", nofly.str());
  written.push_back(opt.out_dir / "no_fly.geojson");

  std::ostringstream yaml;
  yaml << std::fixed << std::setprecision(0);
  yaml << "# Synthetic paper-sized region written by `deroa map synth --seed " << opt.seed << "`.\n"
       << "name: synthetic-zhengzhou\n"
       << "region:\n  crs: EPSG:" << kEpsg << "\n"
       << "  extent: [" << kOriginX << ", " << kOriginY - h << ", " << kOriginX + w << ", "
       << kOriginY << "]\n"
       << "  cell_size_m: " << opt.cell_size_m << "\n"
       << "layers:\n"
       << "  roads: {path: roads.gpkg, layer: roads}\n"
       << "  dem: {path: dem.tif}\n"
       << "  landcover:\n    path: landcover.tif\n    classes:\n"
       << "      1: {vegetation: 1.0, shelter: 1.0}   # forest\n"
       << "      3: {vegetation: 0.6, shelter: 0.1}   # grass\n"
       << "      4: {vegetation: 0.4, shelter: 0.0}   # farmland\n"
       << "      5: {vegetation: 0.0, shelter: 0.0}   # water\n"
       << "      6: {vegetation: 0.1, shelter: 0.9}   # built-up\n"
       << "      7: {vegetation: 0.0, shelter: 0.2}   # bare rock\n"
       << "  no_fly: {path: no_fly.geojson, buffer_m: 500}\n"
       << "road_buffer: {radius_m: 5000}   # the paper's buffer radius; sigma = radius / 2\n"
       << "weights: {road: 0.7, flatness: 0.1, shelter: 0.1, vegetation: 0.1}\n";
  geometry::writeTextFile(opt.out_dir / "region.yaml", yaml.str());
  written.push_back(opt.out_dir / "region.yaml");
  return written;
}

}  // namespace deroa::mapbuild
