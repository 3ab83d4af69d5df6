// SPDX-License-Identifier: MIT
#include "deroa/mapbuild/config.hpp"

#include <algorithm>

#include "deroa/geometry/error.hpp"
#include "deroa/geometry/format.hpp"
#include "deroa/geometry/yaml_section.hpp"

#include "evidence_config.hpp"
#include "terrain_config.hpp"

namespace deroa::mapbuild {

namespace {

using geometry::NumberRange;
using geometry::YamlSection;
namespace fs = std::filesystem;

constexpr double kInf = std::numeric_limits<double>::infinity();
const NumberRange kPositive{0.0, kInf, true};
const NumberRange kNonNegative{0.0, kInf, false};
const NumberRange kUnit{0.0, 1.0, false};

fs::path resolvedPath(const YamlSection& node, const fs::path& base) {
  const std::string text = node.text("path").value_or("");
  if (text.empty()) node.fail("needs a 'path'");
  const fs::path p(text);
  return p.is_absolute() ? p : base / p;
}

int bandOf(const YamlSection& node) {
  return static_cast<int>(node.integer("band", 1).value_or(1));
}

VectorSource vectorSource(const YamlSection& node, const fs::path& base) {
  const fs::path path = resolvedPath(node, base);
  return {path, node.text("layer").value_or(""), node.text("where").value_or(""), node.path()};
}

RasterSource rasterSource(const YamlSection& node, const fs::path& base) {
  RasterSource src{resolvedPath(node, base), bandOf(node), std::nullopt,
                   node.number("nodata_fill", kUnit).value_or(0.0)};
  if ((src.range = node.numbers<2>("range")) && !((*src.range)[1] > (*src.range)[0])) {
    node.failKey("range", "must be [lo, hi] with hi > lo");
  }
  node.finish();
  return src;
}

void readRegion(const YamlSection& region, RegionConfig& cfg) {
  region.read("crs", cfg.crs);
  if ((cfg.extent = region.numbers<4>("extent"))) {
    const auto& e = *cfg.extent;
    if (!(e[2] > e[0] && e[3] > e[1])) {
      region.failKey("extent", "must be [xmin, ymin, xmax, ymax] with xmax > xmin and ymax > ymin");
    }
  }
  region.read("extent_of", cfg.extent_of);
  if (cfg.extent && !cfg.extent_of.empty())
    region.fail("takes either 'extent' or 'extent_of', not both");
  if (!cfg.extent && cfg.extent_of.empty())
    region.fail("needs 'extent' (with 'crs') or 'extent_of: <layer>'");
  if (cfg.extent && cfg.crs.empty()) region.fail("needs 'crs' for its 'extent'");
  region.read("cell_size_m", cfg.cell_size_m, kPositive);
  region.finish();
}

LandcoverSource landcoverSource(const YamlSection& n, const fs::path& base) {
  LandcoverSource lc{resolvedPath(n, base), bandOf(n), {}};
  if (!n.has("classes")) n.fail("needs 'classes' (class code → {vegetation, shelter})");
  const YamlSection classes = n.child("classes");
  for (const auto& kv : classes.node()) {
    const long long code = classes.integerAt(kv.first, classes.keyPath(kv.first.Scalar()));
    const int c = static_cast<int>(code);
    if (lc.classes.count(c) != 0) {
      classes.failAt(kv.first, classes.keyPath(std::to_string(c)), "is given twice");
    }
    const YamlSection values(kv.second, classes.source(), classes.keyPath(std::to_string(c)));
    lc.classes[c] = {values.number("vegetation", kUnit).value_or(0.0),
                     values.number("shelter", kUnit).value_or(0.0)};
    values.finish();
  }
  if (lc.classes.empty()) n.failKey("classes", "lists no class");
  n.finish();
  return lc;
}

void readLayers(const YamlSection& layers, const fs::path& base, RegionConfig& cfg) {
  if (layers.has("roads")) {
    const YamlSection n = layers.child("roads");
    cfg.roads = vectorSource(n, base);
    n.finish();
  }
  if (layers.has("dem")) {
    const YamlSection n = layers.child("dem");
    cfg.dem = DemSource{resolvedPath(n, base), bandOf(n)};
    n.finish();
  }
  if (layers.has("slope")) {
    const YamlSection n = layers.child("slope");
    const std::string units = n.text("units").value_or("degrees");
    if (units != "degrees" && units != "percent") {
      n.failKey("units", "must be 'degrees' or 'percent', found '" + units + "'");
    }
    cfg.slope = SlopeSource{resolvedPath(n, base), bandOf(n), units == "percent"};
    n.finish();
  }
  if (layers.has("vegetation")) cfg.vegetation = rasterSource(layers.child("vegetation"), base);
  if (layers.has("shelter")) cfg.shelter = rasterSource(layers.child("shelter"), base);
  if (layers.has("landcover")) cfg.landcover = landcoverSource(layers.child("landcover"), base);
  if (layers.has("no_fly")) {
    const YamlSection n = layers.child("no_fly");
    const VectorSource source = vectorSource(n, base);
    cfg.no_fly = NoFlySource{source, n.number("buffer_m", kNonNegative).value_or(0.0)};
    n.finish();
  }
  if (layers.has("search_area")) {
    const YamlSection n = layers.child("search_area");
    cfg.search_area = vectorSource(n, base);
    n.finish();
  }
  if (layers.has("prior")) {
    const YamlSection n = layers.child("prior");
    PriorLayerSource prior{resolvedPath(n, base), bandOf(n)};
    const std::string kind = n.text("kind").value_or("existence");
    if (kind != "existence" && kind != "mass") {
      n.failKey("kind",
                "must be 'existence' (the probability that a target is in each cell, [0,1]) or "
                "'mass' (probability of area, or any non-negative weights), found '" +
                    kind + "'");
    }
    prior.kind = kind == "mass" ? PriorKind::Mass : PriorKind::Existence;
    cfg.prior = prior;
    n.finish();
  }
  if (cfg.dem && cfg.slope) layers.fail("takes either 'dem' or 'slope', not both");
  if (cfg.landcover && (cfg.vegetation || cfg.shelter)) {
    layers.fail(
        "has 'landcover', which already feeds vegetation and shelter; drop "
        "'vegetation'/'shelter' or 'landcover'");
  }
  layers.finish();
}

void readRoadBuffer(const YamlSection& n, RegionConfig& cfg) {
  n.read("normalize", cfg.normalize);
  if (cfg.normalize != "line" && cfg.normalize != "max") {
    n.failKey("normalize", "must be 'line' or 'max', found '" + cfg.normalize + "'");
  }
  if (n.has("sigma_m") && n.has("radius_m")) {
    n.fail("takes either 'sigma_m' or 'radius_m' (σ = radius / 2), not both");
  }
  if ((cfg.radius_m = n.number("radius_m", kPositive))) cfg.sigma_m = *cfg.radius_m / 2.0;
  n.read("sigma_m", cfg.sigma_m, kPositive);
  // Beyond that the halo (halo_sigmas · σ) overflows any projected CRS and the roads window
  // becomes meaningless; such a buffer is flat over any region anyway.
  constexpr double kMaxSigmaM = 1e7;
  if (cfg.sigma_m > kMaxSigmaM) {
    n.failKey(n.has("radius_m") ? "radius_m" : "sigma_m",
              "gives a σ over 1e7 m (10 000 km); use a smaller buffer");
  }
  n.read("halo_sigmas", cfg.halo_sigmas, {0.0, 10.0});
  n.finish();
}

void readWeights(const YamlSection& n, RegionConfig& cfg) {
  FusionWeights& w = cfg.weights;
  n.read("road", w.road, kNonNegative);
  n.read("flatness", w.flatness, kNonNegative);
  n.read("shelter", w.shelter, kNonNegative);
  n.read("vegetation", w.vegetation, kNonNegative);
  n.read("history", w.history, kNonNegative);
  n.read("last_known", w.last_known, kNonNegative);
  n.read("prior", w.prior, kNonNegative);
  n.finish();
}

void readDropFactors(const YamlSection& root, RegionConfig& cfg) {
  const std::vector<YAML::Node> items = root.list("drop_factors", "factor names", false);
  for (std::size_t i = 0; i < items.size(); ++i) {
    const std::string at = "drop_factors[" + std::to_string(i) + "]";
    const std::string f = root.textAt(items[i], at);
    if (f != "road" && f != "flatness" && f != "shelter" && f != "vegetation" && f != "history" &&
        f != "last_known" && f != "prior") {
      root.failAt(items[i], at,
                  "names an unknown factor '" + f +
                      "' (road, flatness, shelter, vegetation, history, last_known, prior)");
    }
    cfg.drop_factors.push_back(f);
  }
}

RegionConfig regionConfigFrom(const YamlSection& root, const fs::path& yaml) {
  const fs::path base = yaml.parent_path();
  RegionConfig cfg;
  cfg.file = yaml;
  cfg.name = root.text("name").value_or(fs::absolute(yaml).parent_path().filename().string());
  if (!root.has("region")) {
    throw InputError(yaml.string(),
                     "the 'region' section is missing (crs, extent or "
                     "extent_of, cell_size_m)");
  }
  readRegion(root.child("region"), cfg);
  readLayers(root.child("layers"), base, cfg);
  readRoadBuffer(root.child("road_buffer"), cfg);
  const YamlSection flatness = root.child("flatness");
  flatness.read("max_slope_deg", cfg.max_slope_deg, {0.0, 90.0, true});
  flatness.finish();
  cfg.history = detail::historyConfig(root, base);
  cfg.last_known = detail::lastKnownConfig(root, base);
  readWeights(root.child("weights"), cfg);
  const std::string combine = root.text("combine").value_or("sum");
  if (combine != "sum" && combine != "product") {
    root.failKey("combine", "must be 'sum' (Eq. 2) or 'product', found '" + combine + "'");
  }
  cfg.combine = combine == "product" ? Combine::Product : Combine::Sum;
  readDropFactors(root, cfg);
  // A factor that is dropped and has no weight of its own in 'weights' gets none: the weights
  // the user wrote for the kept factors must sum to 1, not those plus defaults never written.
  // (Without a 'weights' section the defaults stay and are renormalized over the kept ones.)
  if (root.has("weights")) {
    const YamlSection n = root.child("weights");
    FusionWeights& w = cfg.weights;
    for (const auto& f : cfg.drop_factors) {
      if (n.has(f)) continue;
      (f == "road"         ? w.road
       : f == "flatness"   ? w.flatness
       : f == "shelter"    ? w.shelter
       : f == "history"    ? w.history
       : f == "last_known" ? w.last_known
       : f == "prior"      ? w.prior
                           : w.vegetation) = 0.0;
    }
  }
  if (root.has("terrain")) {
    cfg.terrain = detail::terrainConfig(root, base);
    if (cfg.terrain.buildings && !cfg.dem) {
      root.failKey("terrain",
                   "has 'buildings', which need layers.dem (heights are added to the "
                   "ground)");
    }
    if (cfg.terrain.enabled && !cfg.dem) {
      root.failKey("terrain", "is built from layers.dem, which is not given");
    }
  }
  const YamlSection limits = root.child("limits");
  if (const auto cells = limits.number("max_cells", kPositive)) {
    cfg.max_cells = static_cast<std::int64_t>(*cells);
  }
  if (const auto gb = limits.number("max_memory_gb", kPositive)) cfg.max_memory_gb = *gb;
  limits.finish();
  root.finish();
  return cfg;
}

}  // namespace

RegionConfig loadRegionConfig(const fs::path& yaml) {
  // yaml-cpp throws from lookups in unusual documents (e.g. a mapping used as a key); those
  // are still the user's file to fix, so they become InputErrors with the position.
  try {
    return regionConfigFrom(YamlSection::load(yaml), yaml);
  } catch (const YAML::Exception& e) {
    throw InputError(yaml.string() + ":" + std::to_string(e.mark.line + 1) + ":" +
                         std::to_string(e.mark.column + 1),
                     "unexpected YAML structure (" + e.msg + ")");
  }
}

}  // namespace deroa::mapbuild
