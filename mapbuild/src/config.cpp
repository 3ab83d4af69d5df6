// SPDX-License-Identifier: MIT
#include "deroa/mapbuild/config.hpp"

#include <algorithm>

#include "terrain_config.hpp"
#include "deroa/geometry/error.hpp"
#include "deroa/geometry/yaml_checks.hpp"
#include "yaml_node.hpp"

namespace deroa::mapbuild {

namespace {

using detail::YamlNode;
namespace fs = std::filesystem;

fs::path resolvedPath(const YamlNode& node, const fs::path& base) {
  const std::string text = node.text("path", "");
  if (text.empty()) node.fail("missing 'path'");
  const fs::path p(text);
  return p.is_absolute() ? p : base / p;
}

int bandOf(const YamlNode& node) {
  const int band = node.integer("band", 1);
  if (band < 1) node.child("band").fail("band numbers start at 1");
  return band;
}

VectorSource vectorSource(const YamlNode& node, const fs::path& base) {
  return {resolvedPath(node, base), node.text("layer", ""), node.text("where", ""), node.keyPath()};
}

double unitValue(const YamlNode& node, const std::string& key, double fallback) {
  const double v = node.number(key, fallback);
  if (v < 0.0 || v > 1.0) node.child(key).fail("expected a value in [0,1], found " + std::to_string(v));
  return v;
}

RasterSource rasterSource(const YamlNode& node, const fs::path& base) {
  node.allowOnly({"path", "band", "range", "nodata_fill"});
  RasterSource src{resolvedPath(node, base), bandOf(node), std::nullopt, unitValue(node, "nodata_fill", 0.0)};
  if (node.has("range")) {
    src.range = node.numbers<2>("range");
    if (!((*src.range)[1] > (*src.range)[0])) node.child("range").fail("expected [lo, hi] with hi > lo");
  }
  return src;
}

double positive(const YamlNode& node, const std::string& key, double fallback) {
  const double v = node.number(key, fallback);
  if (!(v > 0.0)) node.child(key).fail("must be > 0, found " + std::to_string(v));
  return v;
}

RegionConfig regionConfigFrom(const YamlNode& root, const fs::path& yaml);


}  // namespace

RegionConfig loadRegionConfig(const fs::path& yaml) {
  // yaml-cpp throws from lookups in unusual documents (e.g. a mapping used as a key); those
  // are still the user's file to fix, so they become InputErrors with the position.
  try {
    const YamlNode root = YamlNode::load(yaml);
    geometry::rejectDuplicateYamlKeys(root.raw(), yaml.string());
    return regionConfigFrom(root, yaml);
  } catch (const YAML::Exception& e) {
    throw InputError(yaml.string() + ":" + std::to_string(e.mark.line + 1) + ":" +
                         std::to_string(e.mark.column + 1),
                     "unexpected YAML structure (" + e.msg + ")");
  }
}

namespace {

RegionConfig regionConfigFrom(const YamlNode& root, const fs::path& yaml) {
  root.allowOnly({"name", "region", "layers", "road_buffer", "flatness", "weights", "drop_factors",
                  "limits", "terrain"});
  const fs::path base = yaml.parent_path();
  RegionConfig cfg;
  cfg.file = yaml;
  cfg.name = root.text("name", fs::absolute(yaml).parent_path().filename().string());

  if (!root.has("region")) root.fail("missing the 'region' section (crs, extent or extent_of, cell_size_m)");
  const YamlNode region = root.child("region");
  region.allowOnly({"crs", "extent", "extent_of", "cell_size_m"});
  cfg.crs = region.text("crs", "");
  if (region.has("extent")) {
    cfg.extent = region.numbers<4>("extent");
    const auto& e = *cfg.extent;
    if (!(e[2] > e[0] && e[3] > e[1])) region.child("extent").fail("expected [xmin, ymin, xmax, ymax] with xmax > xmin and ymax > ymin");
  }
  cfg.extent_of = region.text("extent_of", "");
  if (cfg.extent && !cfg.extent_of.empty()) region.fail("give either 'extent' or 'extent_of', not both");
  if (!cfg.extent && cfg.extent_of.empty()) region.fail("give 'extent' (with 'crs') or 'extent_of: <layer>'");
  if (cfg.extent && cfg.crs.empty()) region.fail("'extent' needs 'crs'");
  cfg.cell_size_m = positive(region, "cell_size_m", cfg.cell_size_m);

  if (root.has("layers")) {
    const YamlNode layers = root.child("layers");
    layers.allowOnly({"roads", "dem", "slope", "vegetation", "shelter", "landcover", "no_fly"});
    if (layers.has("roads")) {
      const YamlNode n = layers.child("roads");
      n.allowOnly({"path", "layer", "where"});
      cfg.roads = vectorSource(n, base);
    }
    if (layers.has("dem")) {
      const YamlNode n = layers.child("dem");
      n.allowOnly({"path", "band"});
      cfg.dem = DemSource{resolvedPath(n, base), bandOf(n)};
    }
    if (layers.has("slope")) {
      const YamlNode n = layers.child("slope");
      n.allowOnly({"path", "band", "units"});
      const std::string units = n.text("units", "degrees");
      if (units != "degrees" && units != "percent") n.child("units").fail("expected 'degrees' or 'percent', found '" + units + "'");
      cfg.slope = SlopeSource{resolvedPath(n, base), bandOf(n), units == "percent"};
    }
    if (layers.has("vegetation")) cfg.vegetation = rasterSource(layers.child("vegetation"), base);
    if (layers.has("shelter")) cfg.shelter = rasterSource(layers.child("shelter"), base);
    if (layers.has("landcover")) {
      const YamlNode n = layers.child("landcover");
      n.allowOnly({"path", "band", "classes"});
      LandcoverSource lc{resolvedPath(n, base), bandOf(n), {}};
      if (!n.has("classes")) n.fail("missing 'classes' (class code → {vegetation, shelter})");
      const YamlNode classes = n.child("classes");
      classes.requireMap();
      for (const auto& kv : classes.raw()) {
        const YamlNode key(kv.first, yaml.string(), classes.keyPath());
        const int code = key.asInteger();
        if (lc.classes.count(code) != 0) key.fail("class " + std::to_string(code) + " is given twice");
        const YamlNode values(kv.second, yaml.string(), classes.keyPath() + "." + std::to_string(code));
        values.allowOnly({"vegetation", "shelter"});
        lc.classes[code] = {unitValue(values, "vegetation", 0.0), unitValue(values, "shelter", 0.0)};
      }
      if (lc.classes.empty()) classes.fail("no classes listed");
      cfg.landcover = std::move(lc);
    }
    if (layers.has("no_fly")) {
      const YamlNode n = layers.child("no_fly");
      n.allowOnly({"path", "layer", "where", "buffer_m"});
      const double buffer = n.number("buffer_m", 0.0);
      if (buffer < 0) n.child("buffer_m").fail("must be ≥ 0");
      cfg.no_fly = NoFlySource{vectorSource(n, base), buffer};
    }
    if (cfg.dem && cfg.slope) layers.fail("give either 'dem' or 'slope', not both");
    if (cfg.landcover && (cfg.vegetation || cfg.shelter)) {
      layers.fail("'landcover' already feeds vegetation and shelter; drop 'vegetation'/'shelter' or 'landcover'");
    }
  }

  if (root.has("road_buffer")) {
    const YamlNode n = root.child("road_buffer");
    n.allowOnly({"sigma_m", "radius_m", "halo_sigmas", "normalize"});
    cfg.normalize = n.text("normalize", cfg.normalize);
    if (cfg.normalize != "line" && cfg.normalize != "max") {
      n.child("normalize").fail("expected 'line' or 'max', found '" + cfg.normalize + "'");
    }
    if (n.has("sigma_m") && n.has("radius_m")) n.fail("give either 'sigma_m' or 'radius_m' (σ = radius / 2), not both");
    if (n.has("radius_m")) {
      cfg.radius_m = positive(n, "radius_m", 5000.0);
      cfg.sigma_m = *cfg.radius_m / 2.0;
    }
    cfg.sigma_m = positive(n, "sigma_m", cfg.sigma_m);
    // Beyond that the halo (halo_sigmas · σ) overflows any projected CRS and the roads window
    // becomes meaningless; such a buffer is flat over any region anyway.
    constexpr double kMaxSigmaM = 1e7;
    if (cfg.sigma_m > kMaxSigmaM) {
      n.child(n.has("radius_m") ? "radius_m" : "sigma_m")
          .fail("gives a σ over 1e7 m (10 000 km); use a smaller buffer");
    }
    cfg.halo_sigmas = n.number("halo_sigmas", cfg.halo_sigmas);
    if (cfg.halo_sigmas < 0 || cfg.halo_sigmas > 10) n.child("halo_sigmas").fail("expected a value in [0, 10]");
  }
  if (root.has("flatness")) {
    const YamlNode n = root.child("flatness");
    n.allowOnly({"max_slope_deg"});
    cfg.max_slope_deg = positive(n, "max_slope_deg", cfg.max_slope_deg);
    if (cfg.max_slope_deg > 90) n.child("max_slope_deg").fail("must be ≤ 90");
  }
  if (root.has("weights")) {
    const YamlNode n = root.child("weights");
    n.allowOnly({"road", "flatness", "shelter", "vegetation"});
    FusionWeights& w = cfg.weights;
    w.road = n.number("road", w.road);
    w.flatness = n.number("flatness", w.flatness);
    w.shelter = n.number("shelter", w.shelter);
    w.vegetation = n.number("vegetation", w.vegetation);
    for (const char* key : {"road", "flatness", "shelter", "vegetation"}) {
      if (n.has(key) && n.child(key).asNumber() < 0) n.child(key).fail("weights must be ≥ 0");
    }
  }
  if (root.has("drop_factors")) {
    const YamlNode n = root.child("drop_factors");
    if (!n.isSequence()) n.fail("expected a list of factor names");
    for (std::size_t i = 0; i < n.raw().size(); ++i) {
      const YamlNode item(n.raw()[i], yaml.string(), n.keyPath() + "[" + std::to_string(i) + "]");
      const std::string f = item.asText();
      if (f != "road" && f != "flatness" && f != "shelter" && f != "vegetation") {
        item.fail("unknown factor '" + f + "' (road, flatness, shelter, vegetation)");
      }
      cfg.drop_factors.push_back(f);
    }
  }
  // A factor that is dropped and has no weight of its own in 'weights' gets none: the weights
  // the user wrote for the kept factors must sum to 1, not those plus defaults never written.
  // (Without a 'weights' section the defaults stay and are renormalized over the kept ones.)
  if (root.has("weights")) {
    const YamlNode n = root.child("weights");
    FusionWeights& w = cfg.weights;
    for (const auto& f : cfg.drop_factors) {
      if (n.has(f)) continue;
      (f == "road" ? w.road : f == "flatness" ? w.flatness : f == "shelter" ? w.shelter : w.vegetation) = 0.0;
    }
  }
  if (root.has("terrain")) {
    cfg.terrain = detail::terrainConfig(root.child("terrain"), base);
    if (cfg.terrain.buildings && !cfg.dem) root.child("terrain").fail("'buildings' needs layers.dem (heights are added to the ground)");
    if (cfg.terrain.enabled && !cfg.dem) {
      root.child("terrain").fail("the terrain model is built from layers.dem, which is not given");
    }
  }
  if (root.has("limits")) {
    const YamlNode n = root.child("limits");
    n.allowOnly({"max_cells", "max_memory_gb"});
    cfg.max_cells = static_cast<std::int64_t>(positive(n, "max_cells", static_cast<double>(cfg.max_cells)));
    if (n.has("max_memory_gb")) cfg.max_memory_gb = positive(n, "max_memory_gb", 1.0);
  }
  return cfg;
}

}  // namespace

}  // namespace deroa::mapbuild
