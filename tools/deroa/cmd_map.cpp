// SPDX-License-Identifier: MIT
// deroa map build | info | import | synth
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "deroa/geometry/error.hpp"
#include "deroa/geometry/format.hpp"
#include "deroa/geometry/geotiff.hpp"
#include "deroa/geometry/input_file.hpp"
#include "deroa/mapbuild/bundle.hpp"
#include "deroa/mapbuild/layer_reader.hpp"
#include "deroa/mapbuild/map_builder.hpp"
#include "deroa/mapbuild/preview.hpp"
#include "deroa/mapbuild/prior_import.hpp"
#include "deroa/mapbuild/synth.hpp"

#include "cli.hpp"
#include "output_folder.hpp"

namespace deroa::cli {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// The terrain model of the manifest (resolution, extent, nodes, file size), if any.
void printTerrain(std::ostream& out, const fs::path& dir, const json& manifest) {
  const auto t = manifest.find("terrain");
  if (t == manifest.end() || !t->is_object()) {
    out << "terrain model         none (no DEM, or terrain: false)\n";
    return;
  }
  const fs::path bt = dir / t->value("file", std::string("terrain.bt"));
  std::error_code ec;
  const auto size =
      t->contains("size_bytes") ? (*t)["size_bytes"].get<std::uintmax_t>() : fs::file_size(bt, ec);
  const json& e = (*t)["extent"];
  out << std::fixed << std::setprecision(1);
  out << "terrain model         " << bt.filename().string() << ": OctoMap voxels of "
      << (*t)["resolution_m"].get<double>() << " m, " << (*t)["node_count"].get<std::size_t>()
      << " nodes, " << std::setprecision(2)
      << static_cast<double>(ec ? 0 : size) / (1024.0 * 1024.0) << " MiB on disk\n"
      << std::setprecision(1);
  out << "  extent [m]          x " << e[0].get<double>() << " .. " << e[2].get<double>() << ", y "
      << e[1].get<double>() << " .. " << e[3].get<double>() << ", z "
      << (*t)["z_range"][0].get<double>() << " .. " << (*t)["z_range"][1].get<double>() << "\n";
}

// What the manifest says about the target: the fusion rule, history layers, last known position.
void printKnownTarget(std::ostream& out, const json& parameters) {
  if (!parameters.contains("combine")) return;
  const bool prior_layer = parameters.contains("prior_layer");
  std::string rule = " (Eq. 2)";
  if (parameters["combine"] != "sum") {
    // The pieces the product multiplies: the rings, the prior layer, the weighted sum of the rest.
    const json& w = parameters["weights_used"];
    const bool where = w["road"].get<double>() + w["flatness"].get<double>() +
                           w["shelter"].get<double>() + w["vegetation"].get<double>() +
                           w["history"].get<double>() >
                       0.0;
    rule.clear();
    if (parameters.contains("last_known")) rule += " x rings";
    if (prior_layer) rule += " x prior layer";
    if (where) rule += " x where";
    rule = rule.empty() ? "" : " (" + rule.substr(3) + ")";
  }
  out << "fusion                " << parameters["combine"].get<std::string>() << rule << "\n";
  if (prior_layer) {
    const json& p = parameters["prior_layer"];
    const bool mass = p["prior_kind"] == "mass";
    out << "prior layer           " << (mass ? "mass, read as p = m / max m" : "existence")
        << ", band " << p["band"].get<int>() << ", weight "
        << geometry::formatNumber(parameters["weights_used"]["prior"].get<double>());
    const long obstacles = p["void_cells_as_obstacles"].get<long>() +
                           p["cells_outside_layer_as_obstacles"].get<long>();
    if (obstacles > 0) out << ", " << obstacles << " cells without data as obstacles";
    out << ": " << fs::path(p["path"].get<std::string>()).filename().string() << "\n";
  }
  if (parameters.contains("history")) {
    for (const json& layer : parameters["history"]["layers"]) {
      out << "history layer         " << layer["kind"].get<std::string>() << ", "
          << layer["features_used"].get<long>() << " features, sigma "
          << layer["sigma_m"].get<double>() << " m";
      if (layer.contains("half_life_days")) {
        out << ", half-life " << layer["half_life_days"].get<double>() << " d, "
            << layer["oldest"].get<std::string>().substr(0, 10) << " .. "
            << layer["newest"].get<std::string>().substr(0, 10);
      }
      out << ": " << fs::path(layer["path"].get<std::string>()).filename().string() << "\n";
    }
  }
  if (parameters.contains("last_known")) {
    const json& lk = parameters["last_known"];
    out << "last known position   x " << lk["xy"][0].get<double>() << ", y "
        << lk["xy"][1].get<double>();
    if (lk["model"].contains("category")) {
      out << ", " << lk["model"]["category"].get<std::string>() << " ("
          << lk["model"]["terrain"].get<std::string>() << ")";
    }
    out << "\n  rings               ";
    for (const json& ring : lk["rings"]) {
      out << 100.0 * ring["share"].get<double>() << " % within "
          << ring["radius_m"].get<double>() / 1000.0 << " km; ";
    }
    out << "ring probability inside the region " << 100.0 * lk["mass_inside_region"].get<double>()
        << " %\n";
  }
}

void printSummary(const fs::path& dir, const mapbuild::MapBundle& bundle) {
  const auto& spec = bundle.layers.spec();
  // Built and imported bundles carry their statistics; compute them for older ones.
  const json stats = bundle.manifest.contains("statistics")
                         ? bundle.manifest["statistics"]
                         : mapbuild::bundleStatistics(bundle.layers);
  std::ostringstream out;
  out << std::setprecision(6);
  out << "map bundle            " << dir.string() << "\n";
  out << "grid                  " << spec.rows << " rows x " << spec.cols << " cols of "
      << spec.cell_size << " m (" << spec.height() / 1000 << " km x " << spec.width() / 1000
      << " km)\n";
  out << "CRS                   " << mapbuild::crsName(spec.crs_wkt) << "\n";
  out << std::fixed << std::setprecision(1);
  out << "extent [m]            x " << spec.minX() << " .. " << spec.maxX() << ", y " << spec.minY()
      << " .. " << spec.maxY() << "\n";
  out << std::setprecision(3);
  out << "band value ranges     (min / mean / max)\n";
  for (const auto& band : bundle.layers.names()) {
    const json& s = stats[band];
    out << "  " << std::left << std::setw(20) << band << std::right << s["min"].get<double>()
        << " / " << s["mean"].get<double>() << " / " << s["max"].get<double>()
        << (band == "elevation" ? " m AMSL (highest DEM value per cell)" : "") << "\n";
  }
  out << std::setprecision(1);
  out << "enterable cells with prior p > 0.6   "
      << 100.0 * stats["share_enterable_cells_prior_above_0.6"].get<double>() << " %\n";
  out << "obstacle cells (share of all cells)  " << 100.0 * stats["obstacle_share"].get<double>()
      << " % (" << bundle.obstacles.size() << " obstacle polygons)\n";
  printTerrain(out, dir, bundle.manifest);
  if (bundle.manifest.contains("parameters")) printKnownTarget(out, bundle.manifest["parameters"]);
  std::cout << out.str();
}

int mapBuild(const Dispatch& d, const std::string& config_path, const std::string& out_dir) {
  const auto cfg = mapbuild::loadRegionConfig(config_path);
  std::vector<fs::path> inputs{config_path};
  if (cfg.roads) inputs.push_back(cfg.roads->path);
  if (cfg.dem) inputs.push_back(cfg.dem->path);
  if (cfg.slope) inputs.push_back(cfg.slope->path);
  if (cfg.vegetation) inputs.push_back(cfg.vegetation->path);
  if (cfg.shelter) inputs.push_back(cfg.shelter->path);
  if (cfg.landcover) inputs.push_back(cfg.landcover->path);
  if (cfg.no_fly) inputs.push_back(cfg.no_fly->vector.path);
  if (cfg.search_area) inputs.push_back(cfg.search_area->path);
  if (cfg.prior) inputs.push_back(cfg.prior->path);
  if (cfg.terrain.buildings) inputs.push_back(cfg.terrain.buildings->vector.path);
  for (const auto& layer : cfg.history.layers) inputs.push_back(layer.vector.path);
  if (cfg.last_known && !cfg.last_known->table.empty()) inputs.push_back(cfg.last_known->table);
  const auto output_lock = claimOutputFolder(out_dir, "manifest.json", "deroa map bundle", inputs);
  int stages = 1;
  const auto built = mapbuild::buildMap(cfg, [&](const std::string& stage, int done, int total) {
    stages = total + 1;  // and writing the bundle
    progress(d, "map build", done, stages,
             std::to_string(done + 1) + "/" + std::to_string(stages) + " " + stage);
  });
  progress(d, "map build", stages - 1, stages,
           std::to_string(stages) + "/" + std::to_string(stages) + " writing " + out_dir);
  const auto& spec = built.bundle.layers.spec();
  std::ostringstream title;
  title << cfg.name << ": prior p ("
        << (cfg.combine == mapbuild::Combine::Product ? "product of the factors" : "Eq. 2") << "), "
        << spec.rows << " x " << spec.cols << " cells of " << spec.cell_size << " m";
  mapbuild::writeBundle(
      out_dir, built.bundle,
      mapbuild::previewPng(built.bundle.layers, built.marks, built.bundle.obstacles, title.str()));
  progress(d, "map build", stages, stages, "done");
  for (const auto& note : built.notes) std::cout << "note: " << note << "\n";
  printSummary(out_dir, built.bundle);
  std::string bands;  // from the bundle itself, so the list cannot go stale (e.g. elevation)
  for (const auto& name : built.bundle.layers.names()) bands += (bands.empty() ? "" : ", ") + name;
  std::cout << "wrote " << (fs::path(out_dir) / "layers.tif").string() << " (bands: " << bands
            << ")\n"
            << "      " << (fs::path(out_dir) / "obstacles.geojson").string() << "\n"
            << "      " << (fs::path(out_dir) / "manifest.json").string() << "\n"
            << "      " << (fs::path(out_dir) / "preview.png").string() << "\n";
  if (built.bundle.terrain)
    std::cout << "      " << (fs::path(out_dir) / "terrain.bt").string() << "\n";
  return kOk;
}

int mapInfo(const std::string& dir) {
  printSummary(dir, mapbuild::readBundle(dir));
  return kOk;
}

int mapImport(const mapbuild::PriorImport& in, const std::string& out_dir) {
  geometry::requireRegularFile(in.prior, "a raster");
  const auto output_lock = claimOutputFolder(out_dir, "manifest.json", "deroa map bundle",
                                             {in.prior, in.obstacles, in.search_area});
  const mapbuild::ImportedPrior imported = mapbuild::importPrior(in);
  const mapbuild::MapBundle& bundle = imported.bundle;
  mapbuild::PreviewMarks marks;
  marks.search_area = bundle.search_area;
  mapbuild::writeBundle(
      out_dir, bundle,
      mapbuild::previewPng(bundle.layers, marks, bundle.obstacles,
                           std::string(in.kind == mapbuild::PriorKind::Mass
                                           ? "imported probability of area as p = m / max m: "
                                           : "imported prior p: ") +
                               in.prior.filename().string()));
  for (const auto& note : imported.notes) std::cout << "note: " << note << "\n";
  printSummary(out_dir, bundle);
  return kOk;
}

}  // namespace

void addMapCommands(CLI::App& app, Dispatch& d) {
  CLI::App* map = app.add_subcommand("map", "Build, inspect, import or synthesize prior maps");
  map->require_subcommand(1);

  struct BuildOpts {
    std::string config, out;
  };
  auto b = std::make_shared<BuildOpts>();
  CLI::App* build =
      map->add_subcommand("build", "Build a map bundle from the layers named in region.yaml");
  build->add_option("config", b->config, "region.yaml")->required();
  build->add_option("-o,--out", b->out, "Output bundle folder, e.g. out/region.map")
      ->required()
      ->check(nonEmptyPath());
  build->callback([&d, b] { d.run = [&d, b] { return mapBuild(d, b->config, b->out); }; });

  auto info_dir = std::make_shared<std::string>();
  CLI::App* info =
      map->add_subcommand("info", "Print a bundle's size, CRS, value ranges and shares");
  info->add_option("bundle", *info_dir, "Map bundle folder")->required();
  info->callback([&d, info_dir] { d.run = [info_dir] { return mapInfo(*info_dir); }; });

  struct ImportOpts {
    std::string prior, obstacles, search_area, out;
    double buffer_m = 0.0;
    mapbuild::PriorKind kind = mapbuild::PriorKind::Existence;
  };
  auto i = std::make_shared<ImportOpts>();
  CLI::App* imp = map->add_subcommand("import",
                                      "Wrap a probability raster (existence [0,1] or probability "
                                      "of area, projected metric CRS) as a bundle");
  imp->add_option("prior", i->prior, "Probability raster (GeoTIFF or any GDAL raster)")->required();
  imp->add_option("--prior-kind", i->kind,
                  "What the raster's values are: 'existence' (the probability that a target is "
                  "in each cell, [0,1]) or 'mass' (probability of area summing to 1, or any "
                  "non-negative weights; read as p = m / max m)")
      ->transform(CLI::CheckedTransformer(
          std::map<std::string, mapbuild::PriorKind>{{"existence", mapbuild::PriorKind::Existence},
                                                     {"mass", mapbuild::PriorKind::Mass}},
          CLI::ignore_case))
      ->default_str("existence");
  imp->add_option("--obstacles", i->obstacles, "No-fly polygons (any OGR vector format)");
  imp->add_option("--search-area", i->search_area,
                  "Search-area polygons (any OGR vector format): nothing outside is entered or "
                  "counted");
  imp->add_option("--buffer-m", i->buffer_m, "Safety buffer around the obstacles [m]")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  imp->add_option("-o,--out", i->out, "Output bundle folder")->required()->check(nonEmptyPath());
  imp->callback([&d, i] {
    d.run = [i] {
      return mapImport({i->prior, i->kind, i->obstacles, i->buffer_m, i->search_area}, i->out);
    };
  });

  struct SynthOpts {
    std::string out;
    std::uint64_t seed = 1;
    double width_km = 118, height_km = 121, cell_m = 1000;
  };
  auto s = std::make_shared<SynthOpts>();
  CLI::App* synth = map->add_subcommand(
      "synth",
      "Write a seeded synthetic region (roads GeoPackage, DEM and land-cover GeoTIFF, no-fly "
      "GeoJSON, region.yaml) in UTM 49N, paper-sized by default");
  synth->add_option("-o,--out", s->out, "Output folder")->required()->check(nonEmptyPath());
  synth->add_option("--seed", s->seed, "Random seed")->capture_default_str();
  synth->add_option("--width-km", s->width_km, "East-west size [km]")
      ->capture_default_str()
      ->check(finiteIn(1.0, 2000.0));
  synth->add_option("--height-km", s->height_km, "North-south size [km]")
      ->capture_default_str()
      ->check(finiteIn(1.0, 2000.0));
  synth->add_option("--cell-m", s->cell_m, "Cell size written into region.yaml [m]")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  synth->callback([&d, s] {
    d.run = [s] {
      const auto output_lock = claimOutputFolder(s->out);
      const auto files = mapbuild::synthesizeRegion(
          {s->out, s->seed, s->width_km * 1000, s->height_km * 1000, s->cell_m});
      for (const auto& f : files) std::cout << "wrote " << f.string() << "\n";
      return kOk;
    };
  });
}

}  // namespace deroa::cli
