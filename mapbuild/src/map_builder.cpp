// SPDX-License-Identifier: MIT
#include "deroa/mapbuild/map_builder.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <set>
#include <sstream>

#include <opencv2/imgproc.hpp>

#include "deroa/geometry/crs_transform.hpp"
#include "deroa/geometry/error.hpp"
#include "deroa/geometry/format.hpp"
#include "deroa/geometry/iso_time.hpp"
#include "deroa/geometry/memory.hpp"
#include "deroa/mapbuild/distance_rings.hpp"
#include "deroa/mapbuild/factors.hpp"
#include "deroa/mapbuild/fusion.hpp"
#include "deroa/mapbuild/history_density.hpp"
#include "deroa/mapbuild/layer_reader.hpp"
#include "deroa/mapbuild/prior_import.hpp"
#include "deroa/mapbuild/search_area.hpp"
#include "deroa/mapbuild/terrain_build.hpp"

namespace deroa::mapbuild {

namespace fs = std::filesystem;
using geometry::GridSpec;
using geometry::Raster;
using nlohmann::json;

namespace {

// Fine grids for DEM slope and land-cover fractions stay under this many cells.
constexpr std::int64_t kMaxFineCells = 64'000'000;
// History features up to this many σ outside the region still raise the density inside it
// (beyond, a feature adds under 3.4e-4 of its peak).
constexpr double kHistoryHaloSigmas = 4.0;

const fs::path* layerPath(const RegionConfig& cfg, const std::string& key) {
  if (key == "roads" && cfg.roads) return &cfg.roads->path;
  if (key == "dem" && cfg.dem) return &cfg.dem->path;
  if (key == "slope" && cfg.slope) return &cfg.slope->path;
  if (key == "vegetation" && cfg.vegetation) return &cfg.vegetation->path;
  if (key == "shelter" && cfg.shelter) return &cfg.shelter->path;
  if (key == "landcover" && cfg.landcover) return &cfg.landcover->path;
  if (key == "no_fly" && cfg.no_fly) return &cfg.no_fly->vector.path;
  if (key == "prior" && cfg.prior) return &cfg.prior->path;
  return nullptr;
}

// The grid a raster layer is processed on before it meets the map grid: cells about the
// size of the layer's own (so slope sees the DEM's relief and land-cover classes keep their
// shapes), aligned with the map grid and an integer factor finer or coarser than it.
struct WorkGrid {
  GridSpec spec;
  int factor = 1;  ///< map cell / work cell (finer) or work cell / map cell (coarser)
  bool finer = false;
};

WorkGrid workGridFor(const GridSpec& spec, double native_cell_m) {
  WorkGrid wg{spec, 1, native_cell_m < spec.cell_size};
  if (wg.finer) {
    int k = std::max(1, static_cast<int>(std::floor(spec.cell_size / native_cell_m)));
    while (k > 1 && spec.cellCount() * k * k > kMaxFineCells) --k;
    wg.factor = k;
    wg.spec.cell_size = spec.cell_size / k;
    wg.spec.rows = spec.rows * k;
    wg.spec.cols = spec.cols * k;
  } else {
    const int m = std::max(1, static_cast<int>(std::floor(native_cell_m / spec.cell_size)));
    wg.factor = m;
    wg.spec.cell_size = spec.cell_size * m;
    wg.spec.rows = (spec.rows + m - 1) / m;
    wg.spec.cols = (spec.cols + m - 1) / m;
  }
  return wg;
}

// A work-grid raster on the map grid: mean of the k×k work cells of each map cell, or the
// coarse cells interpolated (bilinear) or repeated (nearest) onto the map cells.
Raster<float> onMapGrid(const Raster<float>& work, const WorkGrid& wg, const GridSpec& spec,
                        bool interpolate) {
  if (wg.factor == 1) return Raster<float>(spec, work.mat());
  if (wg.finer) return blockMean(work, wg.factor, spec);
  cv::Mat up;
  cv::resize(work.mat(), up, cv::Size(wg.spec.cols * wg.factor, wg.spec.rows * wg.factor), 0, 0,
             interpolate ? cv::INTER_LINEAR : cv::INTER_NEAREST);
  return Raster<float>(spec, cv::Mat_<float>(up(cv::Rect(0, 0, spec.cols, spec.rows)).clone()));
}

json inputRecord(const std::string& role, const fs::path& path) {
  return {{"role", role}, {"path", path.string()}, {"sha256", sha256File(path)}};
}

// Bands of a bundle hold no NaN (validated), so OpenCV's vectorized reductions apply.
json describe(const Raster<float>& r) {
  double lo = 0.0, hi = 0.0;
  cv::minMaxLoc(r.mat(), &lo, &hi);
  return {{"min", lo}, {"max", hi}, {"mean", cv::mean(r.mat())[0]}};
}

// Vegetation and shelter per cell of `classes` (land-cover codes, NaN where there is no data)
// through the class table. Codes that are not whole numbers or not in the table are errors.
std::pair<Raster<float>, Raster<float>> coverFromClasses(const Raster<float>& classes,
                                                         const LandcoverSource& lc,
                                                         const std::string& source) {
  const GridSpec& fine = classes.spec();
  Raster<float> veg(fine), shel(fine);
  std::map<int, long> unknown;
  long fractional = 0;
  float first_fractional = 0.0f;
  float last_code = std::numeric_limits<float>::quiet_NaN();  // land cover comes in long runs
  CoverValues last_values;
  bool last_known = false;
  for (int r = 0; r < fine.rows; ++r) {
    for (int c = 0; c < fine.cols; ++c) {
      const float v = classes(r, c);
      if (std::isnan(v)) {
        veg(r, c) = shel(r, c) = v;
        continue;
      }
      if (v != std::floor(v) || std::abs(v) > 2e9f) {
        if (fractional++ == 0) first_fractional = v;
        continue;
      }
      if (v != last_code) {
        const auto it = lc.classes.find(static_cast<int>(v));
        last_code = v;
        last_known = it != lc.classes.end();
        if (last_known) last_values = it->second;
      }
      if (!last_known) {
        ++unknown[static_cast<int>(v)];
        continue;
      }
      veg(r, c) = static_cast<float>(last_values.vegetation);
      shel(r, c) = static_cast<float>(last_values.shelter);
    }
  }
  if (fractional > 0) {
    throw InputError(lc.path.string(),
                     std::to_string(fractional) + " of its cells sampled in the region (" +
                         geometry::formatNumber(fine.cell_size) +
                         " m) hold values that are not whole class codes "
                         "(the first " +
                         geometry::formatNumber(first_fractional) +
                         "); layers.landcover takes a "
                         "categorical raster of integer codes: give a continuous cover raster "
                         "as layers.vegetation or layers.shelter instead");
  }
  if (!unknown.empty()) {
    std::string list;
    for (const auto& [code, n] : unknown)
      list +=
          (list.empty() ? "" : ", ") + std::to_string(code) + " (" + std::to_string(n) + " cells)";
    throw InputError(lc.path.string(), "class code(s) " + list +
                                           " occur in the region but are not listed under "
                                           "layers.landcover.classes in " +
                                           source);
  }
  return {std::move(veg), std::move(shel)};
}

// The area region.yaml asks for, before it is snapped to whole cells.
struct RegionBox {
  std::array<double, 4> box{};  // xmin, ymin, xmax, ymax in crs_wkt [m]
  std::string crs_wkt;
  std::string what;  // "the extent" or "the extent of dem.tif (extent_of: dem)"
};

RegionBox regionBox(const RegionConfig& cfg) {
  const std::string source = cfg.file.string();
  if (cfg.extent)
    return {*cfg.extent, projectedMetricCrsWkt(cfg.crs, source + ": region.crs"), "the extent"};
  const fs::path* path = layerPath(cfg, cfg.extent_of);
  if (path == nullptr) {
    throw InputError(source, "region.extent_of names '" + cfg.extent_of +
                                 "', which is not a layer of this config");
  }
  const std::string wkt = cfg.crs.empty() ? layerExtent(*path, "").crs_wkt : cfg.crs;
  RegionBox b;
  b.crs_wkt =
      projectedMetricCrsWkt(wkt, cfg.crs.empty() ? path->string() : source + ": region.crs");
  b.box = layerExtent(*path, b.crs_wkt).box;
  b.what = "the extent of " + path->filename().string() + " (extent_of: " + cfg.extent_of + ")";
  return b;
}

GridSpec gridOver(const RegionBox& region, const RegionConfig& cfg) {
  const std::string source = cfg.file.string();
  const std::array<double, 4>& box = region.box;
  GridSpec spec;
  spec.crs_wkt = region.crs_wkt;
  spec.cell_size = cfg.cell_size_m;
  spec.origin = {box[0], box[3]};
  const double cols = std::ceil((box[2] - box[0]) / cfg.cell_size_m - 1e-9);
  const double rows = std::ceil((box[3] - box[1]) / cfg.cell_size_m - 1e-9);
  if (!(cols >= 1 && rows >= 1)) throw InputError(source, "region extent is empty");
  if (box[2] - box[0] < cfg.cell_size_m || box[3] - box[1] < cfg.cell_size_m) {
    throw InputError(source, "region.cell_size_m (" + geometry::formatNumber(cfg.cell_size_m) +
                                 " m) is larger than "
                                 "the region (" +
                                 geometry::formatNumber(box[2] - box[0]) + " x " +
                                 geometry::formatNumber(box[3] - box[1]) + " m)");
  }
  if (rows * cols > static_cast<double>(cfg.max_cells) || rows > 2e9 || cols > 2e9) {
    throw InputError(source, "the grid would have " + geometry::formatNumber(rows) + " × " +
                                 geometry::formatNumber(cols) + " = " +
                                 geometry::formatNumber(rows * cols) +
                                 " cells, over the limit of " +
                                 geometry::formatNumber(static_cast<double>(cfg.max_cells)) +
                                 " (limits.max_cells); use a larger region.cell_size_m");
  }
  spec.cols = static_cast<int>(cols);
  spec.rows = static_cast<int>(rows);
  return spec;
}

// The grid grows east and south to whole cells: past the data when the box is a layer's.
std::optional<std::string> growthNote(const RegionBox& region, const GridSpec& spec) {
  const double east = spec.maxX() - region.box[2];
  const double south = region.box[1] - spec.minY();
  if (east <= 1e-6 * spec.cell_size && south <= 1e-6 * spec.cell_size) return std::nullopt;
  return "region: " + region.what + " is not a whole number of " +
         geometry::formatNumber(spec.cell_size) + " m cells; the grid reaches " +
         geometry::formatNumber(east) + " m further east and " + geometry::formatNumber(south) +
         " m further south" + (region.what == "the extent" ? "" : ", past the layer");
}

}  // namespace

double estimatedBuildBytes(const GridSpec& spec, int halo_cells) {
  const GridSpec grown = geometry::grownBy(spec, halo_cells);
  return 40.0 * static_cast<double>(spec.cellCount()) +
         10.0 * static_cast<double>(grown.cellCount());
}

GridSpec regionGrid(const RegionConfig& cfg) {
  return gridOver(regionBox(cfg), cfg);
}

namespace {

/// The weights the factors are fused with: region.yaml's, a dropped factor at 0 and, for the
/// sum, the rest renormalized (with a note). Weights first: they are the cheapest thing to get
/// wrong.
FusionWeights usedWeights(const RegionConfig& cfg, std::vector<std::string>& notes) {
  const std::string source = cfg.file.string();
  validateWeights(cfg.weights, source, cfg.combine);
  FusionWeights w = cfg.weights;
  const std::set<std::string> drop(cfg.drop_factors.begin(), cfg.drop_factors.end());
  const std::pair<const char*, bool> fed[] = {
      {"road", cfg.roads.has_value()},           {"flatness", cfg.dem || cfg.slope},
      {"shelter", cfg.shelter || cfg.landcover}, {"vegetation", cfg.vegetation || cfg.landcover},
      {"history", !cfg.history.layers.empty()},  {"last_known", cfg.last_known.has_value()},
      {"prior", cfg.prior.has_value()}};
  auto weight_of = [&](const std::string& f) -> double& {
    if (f == "road") return w.road;
    if (f == "flatness") return w.flatness;
    if (f == "shelter") return w.shelter;
    if (f == "history") return w.history;
    if (f == "last_known") return w.last_known;
    if (f == "prior") return w.prior;
    return w.vegetation;
  };
  // What is known about the target must count: a section without a weight is a mistake.
  for (const char* name : {"history", "last_known", "prior"}) {
    const std::string n = name;
    const bool given = n == "history"      ? !cfg.history.layers.empty()
                       : n == "last_known" ? cfg.last_known.has_value()
                                           : cfg.prior.has_value();
    if (given && !drop.count(name) && !(weight_of(name) > 0.0)) {
      throw InputError(
          source, "'" + (n == "prior" ? "layers.prior" : n) + "' is given but weights." + n +
                      " is 0, so it would not count; give it a weight" +
                      (cfg.combine == Combine::Sum ? " (and lower the others so that they sum to 1)"
                                                   : " (an exponent: 1 takes it as it is)"));
    }
  }
  for (const auto& [factor, has_layer] : fed) {
    const std::string name = factor;
    if (drop.count(name)) {
      weight_of(name) = 0.0;
    } else if (!has_layer && weight_of(name) > 0.0) {
      throw InputError(source, "weights." + name + " is " +
                                   geometry::formatNumber(weight_of(name)) +
                                   " but no layer feeds that factor; add the layer or list '" +
                                   name + "' under drop_factors");
    }
  }
  const double kept =
      w.road + w.flatness + w.shelter + w.vegetation + w.history + w.last_known + w.prior;
  if (kept <= 0.0) throw InputError(source, "every factor with a weight was dropped");
  if (cfg.combine == Combine::Product) {
    // The product needs a factor raised to its weight (the rings, the prior layer) and a second
    // piece of evidence to multiply it with.
    const int multiplied = (w.last_known > 0.0 ? 1 : 0) + (w.prior > 0.0 ? 1 : 0);
    const bool where = kept > w.last_known + w.prior;
    if (multiplied == 0) {
      throw InputError(source,
                       "combine: product multiplies the distance rings of 'last_known' (or "
                       "layers.prior) with the other factors; give last_known or layers.prior "
                       "(with a weight) or use combine: sum");
    }
    if (multiplied == 1 && !where) {
      throw InputError(source, std::string("combine: product multiplies the ") +
                                   (w.last_known > 0.0 ? "last_known rings" : "prior layer") +
                                   " with the other factors, but no other factor has a weight");
    }
  }
  if (!drop.empty() && cfg.combine == Combine::Sum) {
    w = {w.road / kept,    w.flatness / kept,   w.shelter / kept, w.vegetation / kept,
         w.history / kept, w.last_known / kept, w.prior / kept};
    std::string names;
    for (const auto& f : drop) names += (names.empty() ? "" : ", ") + f;
    std::string note = "dropped factor(s) " + names + "; weights renormalized to road " +
                       geometry::formatNumber(w.road) + ", flatness " +
                       geometry::formatNumber(w.flatness) + ", shelter " +
                       geometry::formatNumber(w.shelter) + ", vegetation " +
                       geometry::formatNumber(w.vegetation);
    if (w.history > 0.0) note += ", history " + geometry::formatNumber(w.history);
    if (w.last_known > 0.0) note += ", last_known " + geometry::formatNumber(w.last_known);
    if (w.prior > 0.0) note += ", prior " + geometry::formatNumber(w.prior);
    notes.push_back(note);
  }
  return w;
}

/// Refuses a build whose estimated peak memory is over limits.max_memory_gb (or 80 % of this
/// machine's), before any layer is read.
void checkBuildMemory(const RegionConfig& cfg, const GridSpec& spec) {
  const int halo =
      cfg.roads ? static_cast<int>(std::ceil(cfg.halo_sigmas * cfg.sigma_m / spec.cell_size)) : 0;
  const double need = estimatedBuildBytes(spec, halo);
  const double budget =
      cfg.max_memory_gb > 0 ? cfg.max_memory_gb * 1e9 : geometry::defaultMemoryBudgetBytes();
  if (need <= budget) return;
  std::ostringstream msg;
  msg.precision(3);
  msg << "building " << spec.rows << " x " << spec.cols << " cells";
  if (halo > 0) msg << " with a road halo of " << halo << " cells (halo_sigmas x sigma_m)";
  msg << " needs about " << need / 1e9 << " GB of memory, over the budget of " << budget / 1e9
      << " GB (limits.max_memory_gb; default 80 % of this machine's memory); use a larger "
         "region.cell_size_m, a smaller region"
      << (halo > 0 ? " or a smaller road_buffer.sigma_m" : "");
  throw InputError(cfg.file.string(), msg.str());
}

/// One `deroa map build`: each stage reads its layers onto the grid, fills its factor and
/// records its inputs and parameters for the manifest.
class MapBuild {
 public:
  MapBuild(const RegionConfig& cfg, const ProgressCallback& progress)
      : cfg_(cfg), progress_(progress) {}

  BuiltMap run() {
    w_ = usedWeights(cfg_, out_.notes);
    // The stages this region needs, so that progress can say how far the build is.
    struct Stage {
      std::string name;
      std::function<void()> run;
    };
    std::vector<Stage> stages;
    stages.reserve(12);
    stages.push_back(Stage{"grid", [this] { grid(); }});
    if (cfg_.roads && w_.road > 0.0)
      stages.push_back(Stage{"roads and their buffer", [this] { roads(); }});
    // The terrain stage checks the DEM's values, before the slope reads it too.
    if (cfg_.dem) stages.push_back(Stage{"terrain", [this] { terrain(); }});
    if ((cfg_.dem || cfg_.slope) && w_.flatness > 0.0) {
      stages.push_back(Stage{"slope", [this] { flatness(); }});
    }
    if (cfg_.vegetation && w_.vegetation > 0.0) {
      stages.push_back(Stage{"vegetation", [this] {
                               coverRaster(*cfg_.vegetation, "vegetation", factors_.vegetation);
                             }});
    }
    if (cfg_.shelter && w_.shelter > 0.0) {
      stages.push_back(
          Stage{"shelter", [this] { coverRaster(*cfg_.shelter, "shelter", factors_.shelter); }});
    }
    if (cfg_.landcover && (w_.vegetation > 0.0 || w_.shelter > 0.0)) {
      stages.push_back(Stage{"land cover", [this] { landcover(); }});
    }
    if (w_.history > 0.0) stages.push_back(Stage{"history", [this] { history(); }});
    if (w_.last_known > 0.0)
      stages.push_back(Stage{"last known position", [this] { lastKnown(); }});
    if (w_.prior > 0.0) stages.push_back(Stage{"prior layer", [this] { priorLayer(); }});
    Raster<std::uint8_t> obstacle;
    stages.push_back(Stage{"obstacles", [this, &obstacle] { obstacle = obstacles(); }});
    stages.push_back(Stage{"fusion", [this, &obstacle] { fuseIntoBundle(obstacle); }});
    if (cfg_.search_area) stages.push_back(Stage{"search area", [this] { searchArea(); }});
    for (std::size_t k = 0; k < stages.size(); ++k) {
      if (progress_)
        progress_(stages[k].name, static_cast<int>(k), static_cast<int>(stages.size()));
      stages[k].run();
    }
    return std::move(out_);
  }

 private:
  void grid() {
    const RegionBox asked = regionBox(cfg_);
    spec_ = gridOver(asked, cfg_);
    if (auto note = growthNote(asked, spec_)) out_.notes.push_back(std::move(*note));
    checkBuildMemory(cfg_, spec_);
    params_ = {{"cell_size_m", spec_.cell_size},
               {"weights_given", weightsJson(cfg_.weights)},
               {"weights_used", weightsJson(w_)},
               {"drop_factors", cfg_.drop_factors}};
    if (knowsTarget()) params_["combine"] = cfg_.combine == Combine::Sum ? "sum" : "product";
  }

  /// Whether region.yaml says anything about the target itself (history, last known position,
  /// or the product rule); without, the manifest keeps the layout of Eq. 2 alone.
  bool knowsTarget() const {
    return !cfg_.history.layers.empty() || cfg_.last_known || cfg_.prior ||
           cfg_.combine == Combine::Product || cfg_.weights.history > 0.0 ||
           cfg_.weights.last_known > 0.0 || cfg_.weights.prior > 0.0;
  }

  json weightsJson(const FusionWeights& w) const {
    json j = {{"road", w.road},
              {"flatness", w.flatness},
              {"shelter", w.shelter},
              {"vegetation", w.vegetation}};
    if (knowsTarget()) {
      j["history"] = w.history;
      j["last_known"] = w.last_known;
    }
    // Only with a prior layer (or its weight), so that earlier regions keep their manifests.
    if (cfg_.prior || cfg_.weights.prior > 0.0) j["prior"] = w.prior;
    return j;
  }

  /// Roads and the Gaussian buffer (Eq. 1), burnt on a grid grown by a halo so roads just
  /// outside the region still raise the buffer inside it.
  void roads() {
    const RegionConfig& cfg = cfg_;
    const double sigma_cells = cfg.sigma_m / spec_.cell_size;
    const int halo = static_cast<int>(std::ceil(cfg.halo_sigmas * sigma_cells));
    const GridSpec halo_spec = geometry::grownBy(spec_, halo);
    const LinesRead lines =
        readLines(*cfg.roads, spec_.crs_wkt,
                  {halo_spec.minX(), halo_spec.minY(), halo_spec.maxX(), halo_spec.maxY()});
    inputs_.push_back(inputRecord("roads", cfg.roads->path));
    inputs_.back()["layer"] = cfg.roads->layer;
    inputs_.back()["where"] = cfg.roads->where;
    inputs_.back()["features_in_layer"] = lines.features_in_layer;
    inputs_.back()["features_used"] = lines.features_used;
    const auto mask = burnRoads(halo_spec, lines.lines);
    const BufferMethod method = autoBufferMethod(sigma_cells, halo_spec.rows, halo_spec.cols);
    cv::Mat p_rb = gaussianBuffer(mask.mat(), sigma_cells, method,
                                  cv::Rect(halo, halo, spec_.cols, spec_.rows));
    double max_value = 0.0;
    cv::minMaxLoc(p_rb, nullptr, &max_value);
    if (!(max_value > 0.0)) {
      throw InputError(cfg.roads->path.string(), "no road lies within reach of the region");
    }
    const bool by_line = cfg.normalize == "line";
    const double scale = by_line ? std::sqrt(2.0 * M_PI) * sigma_cells : 1.0 / max_value;
    factors_.road_buffer = Raster<float>(spec_);
    p_rb.convertTo(factors_.road_buffer.mat(), CV_32F, scale);
    if (by_line) cv::min(factors_.road_buffer.mat(), 1.0f, factors_.road_buffer.mat());
    params_["road_buffer"] = {
        {"sigma_m", cfg.sigma_m},
        {"radius_m", cfg.radius_m ? json(*cfg.radius_m) : json(nullptr)},
        {"radius_to_sigma", "sigma = radius / 2"},
        {"sigma_cells", sigma_cells},
        {"halo_cells", halo},
        {"method", method == BufferMethod::Direct ? "direct separable" : "separable FFT"},
        {"road_cells_in_halo_grid", cv::countNonZero(mask.mat())},
        {"eq1_max_in_region", max_value},
        {"normalize", cfg.normalize},
        {"normalization", by_line ? "min(1, Eq. 1 * sqrt(2 pi) * sigma_cells): 1 on an isolated "
                                    "straight road"
                                  : "Eq. 1 divided by its maximum over the region"}};
    for (const auto& line : lines.lines) out_.marks.roads.push_back(line);
  }

  /// Elevation band and terrain voxel model (terrain occlusion), from the DEM.
  void terrain() {
    terrain_ = buildTerrain(cfg_, spec_);
    out_.notes.insert(out_.notes.end(), terrain_.notes.begin(), terrain_.notes.end());
  }

  /// Terrain flatness from a DEM (Horn slope on a grid at about the DEM's resolution, then
  /// averaged per cell) or from a slope raster.
  void flatness() {
    const RegionConfig& cfg = cfg_;
    Raster<float> slope;
    if (cfg.dem) {
      inputs_.push_back(inputRecord("dem", cfg.dem->path));
      const WorkGrid wg = workGridFor(spec_, nativeCellSizeIn(cfg.dem->path, spec_.crs_wkt));
      const Raster<float> dem =
          readRasterOnGrid(cfg.dem->path, cfg.dem->band, wg.spec, Resampling::Bilinear);
      slope = onMapGrid(slopeDegrees(dem), wg, spec_, true);
      params_["flatness"]["slope_from"] =
          "DEM, Horn's method on " + geometry::formatNumber(wg.spec.cell_size) + " m cells, " +
          (wg.finer ? "averaged per map cell" : "interpolated (bilinear) to map cells");
    } else {
      inputs_.push_back(inputRecord("slope", cfg.slope->path));
      slope = readRasterOnGrid(cfg.slope->path, cfg.slope->band, spec_, Resampling::Average);
      if (cfg.slope->percent) {
        slope.mat().forEach([](float& v, const int*) {
          v = static_cast<float>(std::atan(v / 100.0) * 180.0 / M_PI);
        });
      }
      params_["flatness"]["slope_from"] =
          cfg.slope->percent ? "slope raster [percent]" : "slope raster [degrees]";
    }
    factors_.flatness = flatnessFromSlope(slope, cfg.max_slope_deg);
    const fs::path& layer = cfg.dem ? cfg.dem->path : cfg.slope->path;
    const MissingCells missing =
        missingCells(factors_.flatness, layerExtent(layer, spec_.crs_wkt).box);
    fillNaN(factors_.flatness, 0.0f);
    params_["flatness"]["max_slope_deg"] = cfg.max_slope_deg;
    params_["flatness"]["formula"] = "p_s = clamp(1 - slope / max_slope_deg, 0, 1)";
    params_["flatness"]["void_cells_set_to_0"] = missing.voids;
    params_["flatness"]["cells_outside_layer_set_to_0"] = missing.outside;
    if (missing.total() > 0) {
      out_.notes.push_back("flatness: " + describeMissing(missing, layer.filename().string()) +
                           " have no slope: set to 0");
    }
  }

  /// A continuous vegetation or shelter raster, normalized to [0, 1].
  void coverRaster(const RasterSource& src, const char* role, Raster<float>& factor) {
    inputs_.push_back(inputRecord(role, src.path));
    const Raster<float> raw = readRasterOnGrid(src.path, src.band, spec_, Resampling::Average);
    std::array<double, 2> range{};
    if (src.range) {
      range = *src.range;
    } else {
      const auto [lo, hi] = finiteRange(raw);
      range = {std::min(0.0, lo), std::max(1.0, hi)};
    }
    factor = normalizedToUnit(raw, range[0], range[1]);
    const long filled = fillNaN(factor, static_cast<float>(src.nodata_fill));
    params_[role] = {{"range", range}, {"nodata_fill", src.nodata_fill}, {"nodata_cells", filled}};
  }

  /// Vegetation and shelter from land cover through region.yaml's class table.
  void landcover() {
    const LandcoverSource& lc = *cfg_.landcover;
    inputs_.push_back(inputRecord("landcover", lc.path));
    const WorkGrid wg = workGridFor(spec_, nativeCellSizeIn(lc.path, spec_.crs_wkt));
    const GridSpec& fine = wg.spec;
    const Raster<float> classes = readRasterOnGrid(lc.path, lc.band, fine, Resampling::Nearest);
    const auto [veg, shel] = coverFromClasses(classes, lc, cfg_.file.string());
    factors_.vegetation = onMapGrid(veg, wg, spec_, false);
    factors_.shelter = onMapGrid(shel, wg, spec_, false);
    const long filled = fillNaN(factors_.vegetation, 0.0f);
    fillNaN(factors_.shelter, 0.0f);
    json table = json::object();
    for (const auto& [code, v] : lc.classes) {
      table[std::to_string(code)] = {{"vegetation", v.vegetation}, {"shelter", v.shelter}};
    }
    params_["landcover"] = {{"classes", table},
                            {"sampled_at_m", fine.cell_size},
                            {"aggregation", wg.finer ? "mean of class values per map cell"
                                                     : "class value at the map cell"},
                            {"nodata_cells_set_to_0", filled}};
  }

  /// The history factor: per layer, the kernel density (Eq. 1's Gaussian sum over the cells the
  /// features leave their weight in, each weight decayed by its age at history.as_of), divided
  /// by its maximum in the region; then the layers' weighted mean.
  void history() {
    const HistoryConfig& h = cfg_.history;
    double weight_sum = 0.0;
    for (const HistoryLayer& layer : h.layers) weight_sum += layer.weight;
    factors_.history = Raster<float>(spec_, 0.0f);
    json layers = json::array();
    for (const HistoryLayer& layer : h.layers) {
      const double sigma_cells = layer.sigma_m / spec_.cell_size;
      const int halo = static_cast<int>(std::ceil(kHistoryHaloSigmas * sigma_cells));
      const GridSpec grown = geometry::grownBy(spec_, halo);
      const bool decays = layer.half_life_s.has_value();
      const HistoryRead read = readHistory(
          layer, spec_.crs_wkt, {grown.minX(), grown.minY(), grown.maxX(), grown.maxY()}, decays);
      const bool tracks = layer.kind == HistoryLayer::Kind::Tracks;
      double oldest = std::numeric_limits<double>::infinity();
      double newest = -oldest;
      const auto decayed = [&](double weight, double t, const std::string& where) {
        if (!decays) return weight;
        if (t > *h.as_of_s) {
          throw InputError(where, "key '" + layer.time_field + "' gives " +
                                      geometry::formatIsoTime(t) + ", after history.as_of " +
                                      geometry::formatIsoTime(*h.as_of_s) +
                                      " (the time the map is for)");
        }
        oldest = std::min(oldest, t);
        newest = std::max(newest, t);
        return weight * decayFactor(*h.as_of_s - t, *layer.half_life_s);
      };
      std::vector<HistoryDeposit> deposits;
      for (const HistoryFeature& f : read.features) {
        const auto& v = f.vertices;
        if (!tracks) {
          deposits.push_back({v[0], v[0], decayed(f.weight, f.time_s.value_or(0.0), f.where)});
          out_.marks.history_points.push_back(v[0]);
          continue;
        }
        for (std::size_t k = 0; k + 1 < v.size(); ++k) {
          // A segment counts at the time it was walked: the middle of its vertices' times.
          const double t = f.vertex_times_s.empty()
                               ? f.time_s.value_or(0.0)
                               : 0.5 * (f.vertex_times_s[k] + f.vertex_times_s[k + 1]);
          deposits.push_back({v[k], v[k + 1], decayed(f.weight, t, f.where)});
        }
        out_.marks.history_tracks.push_back(v);
      }
      const cv::Mat cells = depositedWeights(grown, deposits);
      const BufferMethod method = autoBufferMethod(sigma_cells, grown.rows, grown.cols);
      cv::Mat density =
          gaussianBuffer(cells, sigma_cells, method, cv::Rect(halo, halo, spec_.cols, spec_.rows));
      double peak = 0.0;
      cv::minMaxLoc(density, nullptr, &peak);
      if (!(peak > 0.0)) {
        throw InputError(layer.vector.path.string(),
                         "key '" + layer.vector.yaml_key +
                             "': its features leave no weight inside the region (all weights "
                             "0, or every feature too far out)");
      }
      cv::Mat share;
      density.convertTo(share, CV_32F, layer.weight / weight_sum / peak);
      factors_.history.mat() += share;
      inputs_.push_back(inputRecord("history", layer.vector.path));
      json record = {
          {"kind", tracks ? "tracks" : "sightings"},
          {"path", layer.vector.path.string()},
          {"sigma_m", layer.sigma_m},
          {"weight", layer.weight},
          {"features_in_layer", read.features_in_layer},
          {"features_used", read.features.size()},
          {"density_peak", peak},
          {"method", method == BufferMethod::Direct ? "direct separable" : "separable FFT"}};
      if (decays) {
        record["half_life_days"] = *layer.half_life_s / 86400.0;
        record["oldest"] = geometry::formatIsoTime(oldest);
        record["newest"] = geometry::formatIsoTime(newest);
      }
      layers.push_back(std::move(record));
    }
    cv::min(factors_.history.mat(), 1.0f, factors_.history.mat());  // rounding only
    params_["history"] = {{"layers", layers},
                          {"normalization",
                           "each layer's density divided by its maximum in the region, then "
                           "the layers' mean weighted by their 'weight'"},
                          {"deposit",
                           "a point its weight in its cell, a track weight x length in the cell "
                           "/ cell size in each cell it crosses"}};
    if (h.as_of_s) params_["history"]["as_of"] = geometry::formatIsoTime(*h.as_of_s);
  }

  /// The last-known-position factor: the distance rings' probability mass per cell (the
  /// lost-person statistics of the subject's category, or the radii given), divided by its
  /// maximum.
  void lastKnown() {
    const LastKnownConfig& lk = *cfg_.last_known;
    const std::string source = cfg_.file.string();
    Eigen::Vector2d xy = lk.xy.value_or(Eigen::Vector2d::Zero());
    if (lk.lat_lon) {
      xy = geometry::fromLonLat({{(*lk.lat_lon)[1], (*lk.lat_lon)[0]}}, spec_.crs_wkt, source)[0];
    }
    if (!geometry::cellAt(spec_, xy)) {
      using geometry::formatCoordinate;
      throw InputError(source, std::string("key 'last_known.") + (lk.xy ? "xy" : "lat_lon") +
                                   "' lies outside the region: x " + formatCoordinate(xy.x()) +
                                   ", y " + formatCoordinate(xy.y()) + " m, the grid spans x " +
                                   formatCoordinate(spec_.minX()) + "–" +
                                   formatCoordinate(spec_.maxX()) + ", y " +
                                   formatCoordinate(spec_.minY()) + "–" +
                                   formatCoordinate(spec_.maxY()));
    }
    RingQuantiles quantiles;
    json origin;
    if (lk.radii_m.empty()) {
      RingTable table = builtinRingTable();
      if (!lk.table.empty()) {
        table = extendedBy(std::move(table), loadRingTable(lk.table));
        inputs_.push_back(inputRecord("lost_person_table", lk.table));
      }
      const RingRow& row =
          lookupRing(table, lk.category, lk.terrain, source, "last_known.category");
      quantiles = row.quantiles;
      origin = {{"category", row.category}, {"terrain", row.terrain}, {"source", row.source}};
    } else {
      quantiles = {lk.quantiles, lk.radii_m};
      validateRingQuantiles(quantiles, source, "last_known.radii_km");
      origin = {{"source", "last_known.radii_km of region.yaml"}};
    }
    const DistanceRings rings(quantiles);
    const cv::Mat mass = ringCellMass(rings, spec_, xy).mat();
    double peak = 0.0;
    cv::minMaxLoc(mass, nullptr, &peak);
    factors_.last_known = Raster<float>(spec_);
    mass.convertTo(factors_.last_known.mat(), CV_32F, peak > 0.0 ? 1.0 / peak : 0.0);
    json ring_list = json::array();
    for (std::size_t i = 0; i < quantiles.radii_m.size(); ++i) {
      ring_list.push_back(
          {{"share", quantiles.probabilities[i]}, {"radius_m", quantiles.radii_m[i]}});
      out_.marks.rings.emplace_back(quantiles.probabilities[i], quantiles.radii_m[i]);
    }
    out_.marks.last_known = xy;
    const double inside = cv::sum(mass)[0];
    params_["last_known"] = {{"xy", {xy.x(), xy.y()}},
                             {"rings", ring_list},
                             {"model", origin},
                             {"mass_inside_region", inside},
                             {"density",
                              "radial CDF through the ring quantiles (monotone cubic in ln r vs "
                              "probit), uniform in bearing; per cell its integral, divided by the "
                              "maximum"}};
    if (lk.time_s) params_["last_known"]["time"] = geometry::formatIsoTime(*lk.time_s);
    if (inside < 0.9) {
      out_.notes.push_back("last_known: only " + geometry::formatNumber(100.0 * inside, 3) +
                           " % of the distance-ring probability lies inside the region; the "
                           "rest is beyond its edges");
    }
  }

  /// The prior layer (layers.prior): averaged onto the map cells and converted by its kind as
  /// map import converts a raster (existence as it is, mass as m / max m); cells without data
  /// become obstacles, as in map import.
  void priorLayer() {
    const std::string file = cfg_.prior->path.string();
    const std::string key = "layers.prior";
    try {
      readPriorLayer(key);
    } catch (const InputError& e) {
      // The reader's errors (missing file, no such band, no CRS) name the file; say which key
      // gave it, as the conversion's errors do.
      const std::string what = e.what();
      const std::string prefix = file + ": ";
      if (what.rfind(prefix, 0) != 0 || what.find("key '" + key) != std::string::npos) throw;
      throw InputError(file, "key '" + key + "': " + what.substr(prefix.size()));
    }
  }

  void readPriorLayer(const std::string& key) {
    const PriorLayerSource& src = *cfg_.prior;
    const std::string file = src.path.string();
    const SourceValues native = checkPriorNativeValues(src, key);
    // The mean of the layer's cells in each map cell: for mass that is the mass per area times
    // a constant (a map cell's area), which p = m / max m divides out, so the relative map is
    // kept whether the layer's cells are finer or coarser than the map's.
    const Raster<float> values = readRasterOnGrid(src.path, src.band, spec_, Resampling::Average);
    ConvertedPrior converted = priorFromValues(values, src.kind, file, key, native);
    const MissingCells missing = missingCells(values, layerExtent(src.path, spec_.crs_wkt).box);
    if (converted.note) out_.notes.push_back(*converted.note);
    if (missing.total() > 0) {
      out_.notes.push_back("prior: " + describeMissing(missing, src.path.filename().string()) +
                           " have no prior: obstacles (as map import makes nodata cells)");
    }
    inputs_.push_back(inputRecord("prior", src.path));
    inputs_.back()["band"] = src.band;
    inputs_.back()["kind"] = src.kind == PriorKind::Mass ? "mass" : "existence";
    json record = priorConversionRecord(converted, src.kind);
    record["path"] = file;
    record["band"] = src.band;
    record["resampling"] =
        "mean of the layer's cells in each map cell (GDAL average), then converted by its kind "
        "as map import does";
    record["void_cells_as_obstacles"] = missing.voids;
    record["cells_outside_layer_as_obstacles"] = missing.outside;
    params_["prior_layer"] = std::move(record);
    factors_.prior_layer = std::move(converted.prior);
    prior_nodata_ = std::move(converted.nodata);
  }

  /// The prior layer's own cells inside the region must be valid for its kind before they are
  /// averaged (a negative cell beside positive ones would be hidden in their mean); returns
  /// their peak (over the region and one cell around it) and how many of them a map cell holds,
  /// for the looks-like-mass note.
  SourceValues checkPriorNativeValues(const PriorLayerSource& src, const std::string& key) const {
    long invalid = 0;
    SourceValues native;
    double cell_m = spec_.cell_size;
    forEachNativeStrip(src.path, src.band, spec_, [&](const NativeStrip& strip) {
      cell_m = strip.cell_m;
      const cv::Mat_<float>& v = strip.values;
      for (int r = strip.own_begin; r < strip.own_end; ++r) {
        for (int c = 0; c < v.cols; ++c) {
          const float value = v(r, c);
          if (std::isnan(value)) continue;
          if (validPriorValue(value, src.kind)) {
            native.peak = std::max(native.peak, static_cast<double>(value));
            continue;
          }
          // The strips reach one cell beyond the region: count only the cells inside it.
          const auto centre = strip.centre(strip.first_row + r, strip.first_col + c);
          if (centre && geometry::cellAt(spec_, *centre)) ++invalid;
        }
      }
    });
    if (invalid > 0) throw invalidPriorValues(invalid, src.kind, src.path.string(), key);
    native.cells_per_value = (spec_.cell_size / cell_m) * (spec_.cell_size / cell_m);
    return native;
  }

  /// No-fly polygons grown by the safety buffer; every cell they touch is an obstacle.
  Raster<std::uint8_t> obstacles() {
    if (cfg_.no_fly) {
      inputs_.push_back(inputRecord("no_fly", cfg_.no_fly->vector.path));
      const double b = cfg_.no_fly->buffer_m;
      const auto polys = readPolygons(cfg_.no_fly->vector, spec_.crs_wkt,
                                      std::array<double, 4>{spec_.minX() - b, spec_.minY() - b,
                                                            spec_.maxX() + b, spec_.maxY() + b});
      out_.bundle.obstacles = geometry::bufferedUnion(polys, b);
      params_["no_fly"] = {{"buffer_m", b},
                           {"polygons_read", polys.size()},
                           {"polygons_after_buffer_union", out_.bundle.obstacles.size()},
                           {"rasterization", "every cell the buffered polygon touches"}};
      if (polys.empty()) out_.notes.push_back("no-fly layer has no polygon inside the region");
    }
    Raster<std::uint8_t> obstacle = geometry::rasterizePolygons(spec_, out_.bundle.obstacles);
    if (cfg_.no_fly && cv::countNonZero(obstacle.mat()) == spec_.cellCount()) {
      throw InputError(cfg_.no_fly->vector.path.string(),
                       "no-fly zones cover every cell of the region");
    }
    if (!prior_nodata_.mat().empty()) {
      cv::bitwise_or(obstacle.mat(), prior_nodata_.mat(), obstacle.mat());
      if (cv::countNonZero(obstacle.mat()) == spec_.cellCount()) {
        throw InputError(cfg_.prior->path.string(),
                         "key 'layers.prior': its cells without data and the no-fly zones cover "
                         "every cell of the region");
      }
    }
    return obstacle;
  }

  /// The prior (Eq. 2) and the bundle's bands and manifest.
  /// The search-area band and polygons, added to the fused bundle.
  void searchArea() {
    const VectorSource& src = *cfg_.search_area;
    inputs_.push_back(inputRecord("search_area", src.path));
    out_.bundle.manifest["inputs"] = inputs_;
    const auto polygons =
        readPolygons(src, spec_.crs_wkt,
                     std::array<double, 4>{spec_.minX(), spec_.minY(), spec_.maxX(), spec_.maxY()});
    out_.bundle.layers.add(kSearchAreaBand, searchAreaBand(spec_, polygons, src.path.string()));
    out_.bundle.search_area = polygons;
    out_.bundle.manifest["bands"] = out_.bundle.layers.names();
    out_.bundle.manifest["statistics"] = bundleStatistics(out_.bundle.layers);
    out_.marks.search_area = polygons;
  }

  void fuseIntoBundle(const Raster<std::uint8_t>& obstacle) {
    for (Raster<float>* f :
         {&factors_.road_buffer, &factors_.flatness, &factors_.shelter, &factors_.vegetation}) {
      if (f->mat().empty()) *f = Raster<float>(spec_, 0.0f);
    }
    const Raster<float> prior = fuse(factors_, w_, obstacle, cfg_.combine);
    if (cfg_.combine == Combine::Product && !(cv::countNonZero(prior.mat() > 0.0f) > 0)) {
      throw InputError(cfg_.file.string(),
                       "combine: product gives 0 in every enterable cell (some factor with a "
                       "weight is 0 wherever the others are not)");
    }
    Raster<float> obstacle_f(spec_);
    obstacle.mat().convertTo(obstacle_f.mat(), CV_32F);
    geometry::LayeredGrid layers(spec_);
    layers.add("prior", prior);
    layers.add("road_buffer", factors_.road_buffer);
    layers.add("flatness", factors_.flatness);
    layers.add("shelter", factors_.shelter);
    layers.add("vegetation", factors_.vegetation);
    layers.add("obstacle", obstacle_f);
    if (w_.history > 0.0) layers.add(kHistoryBand, factors_.history);
    if (w_.last_known > 0.0) layers.add(kLastKnownBand, factors_.last_known);
    if (w_.prior > 0.0) layers.add(kPriorLayerBand, factors_.prior_layer);
    if (cfg_.dem) layers.add(kElevationBand, terrain_.elevation);
    json manifest = {{"format", "deroa-map-bundle"},
                     {"format_version", 1},
                     {"kind", "built"},
                     {"name", cfg_.name},
                     {"config", cfg_.file.string()},
                     {"config_sha256", sha256File(cfg_.file)},
                     {"bands", layers.names()},
                     {"inputs", inputs_},
                     {"parameters", params_},
                     {"fusion", fusionText()},
                     {"statistics", bundleStatistics(layers)}};
    if (terrain_.model) manifest["terrain"] = terrain_.manifest;
    if (cfg_.dem) manifest["parameters"]["elevation"] = terrain_.parameters;
    out_.bundle.layers = std::move(layers);
    out_.bundle.manifest = std::move(manifest);
    out_.bundle.terrain = terrain_.model;
  }

  std::string fusionText() const {
    if (cfg_.combine == Combine::Product) {
      std::string text = "prior = ";
      if (w_.last_known > 0.0) text += "last_known_band^last_known * ";
      if (w_.prior > 0.0) text += "prior_layer_band^prior * ";
      if (w_.road + w_.flatness + w_.shelter + w_.vegetation + w_.history > 0.0) {
        text +=
            "(road*road_buffer + flatness*flatness + shelter*shelter + vegetation*vegetation + "
            "history*history) / (road + flatness + shelter + vegetation + history)";
      } else {
        text.resize(text.size() - 3);  // the last " * "
      }
      return text +
             " (weights_used), 0 in obstacle cells, divided by its maximum over the enterable "
             "cells";
    }
    std::string text =
        "prior = road*road_buffer + flatness*flatness + shelter*shelter + vegetation*vegetation";
    if (w_.history > 0.0) text += " + history*history";
    if (w_.last_known > 0.0) text += " + last_known*last_known";
    if (w_.prior > 0.0) text += " + prior*prior_layer";
    return text + " (Eq. 2, weights_used), 0 in obstacle cells";
  }

  const RegionConfig& cfg_;
  const ProgressCallback& progress_;
  FusionWeights w_;
  GridSpec spec_;
  json inputs_ = json::array();
  json params_;
  Factors factors_;                    // a factor without a layer (weight 0) stays 0 everywhere
  Raster<std::uint8_t> prior_nodata_;  // the prior layer's cells without data: obstacles
  BuiltTerrain terrain_;
  BuiltMap out_;
};

}  // namespace

BuiltMap buildMap(const RegionConfig& cfg, const ProgressCallback& progress) {
  return MapBuild(cfg, progress).run();
}

json bundleStatistics(const geometry::LayeredGrid& layers) {
  json stats = json::object();
  for (const auto& name : layers.names()) stats[name] = describe(layers.at(name));
  if (layers.contains("prior") && layers.contains("obstacle")) {
    const auto& prior = layers.at("prior").mat();
    const auto& obstacle = layers.at("obstacle").mat();
    const long total = static_cast<long>(prior.total());
    const long blocked = cv::countNonZero(obstacle);
    const long high = cv::countNonZero((prior > 0.6f) & (obstacle == 0.0f));
    stats["cells"] = total;
    stats["obstacle_share"] = static_cast<double>(blocked) / total;
    stats["share_enterable_cells_prior_above_0.6"] =
        total > blocked ? static_cast<double>(high) / (total - blocked) : 0.0;
  }
  return stats;
}

}  // namespace deroa::mapbuild
