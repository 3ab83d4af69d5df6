// SPDX-License-Identifier: MIT
#include "deroa/mapbuild/prior_import.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

#include "deroa/geometry/error.hpp"
#include "deroa/geometry/format.hpp"
#include "deroa/geometry/geotiff.hpp"
#include "deroa/geometry/input_file.hpp"
#include "deroa/mapbuild/layer_reader.hpp"
#include "deroa/mapbuild/map_builder.hpp"
#include "deroa/mapbuild/search_area.hpp"

namespace deroa::mapbuild {

using nlohmann::json;

namespace {

// Whether an existence map looks like probability of area: its values sum to about 1 and its
// peak is far below the high-probability threshold (0.6 by default), so read as existence
// every cell would be nearly certainly empty.
std::optional<std::string> looksLikeMass(double sum, double peak, const std::string& use_mass) {
  if (std::abs(sum - 1.0) > 0.05 || peak >= 0.1) return std::nullopt;
  return "the values sum to " + geometry::formatNumber(std::round(sum * 1000.0) / 1000.0) +
         " and peak at " + geometry::formatNumber(peak) +
         ", far below the planner's 0.6 threshold: this looks like a probability-of-area map "
         "(mass per cell), read here as the probability that a target is in each cell, so every "
         "cell counts as nearly certainly empty; " +
         use_mass;
}

// How the user asks for mass: map import's option or the region.yaml key.
std::string useMass(const std::string& yaml_key) {
  return yaml_key.empty() ? "pass --prior-kind mass" : "set " + yaml_key + ".kind: mass";
}

std::string keyPrefix(const std::string& yaml_key) {
  return yaml_key.empty() ? "" : "key '" + yaml_key + "': ";
}

}  // namespace

bool validPriorValue(float v, PriorKind kind) {
  return std::isfinite(v) && v >= 0.0f && (kind == PriorKind::Mass || v <= 1.0f);
}

InputError invalidPriorValues(long count, PriorKind kind, const std::string& file,
                              const std::string& yaml_key) {
  return InputError(
      file, keyPrefix(yaml_key) + std::to_string(count) +
                (kind == PriorKind::Mass
                     ? " cells hold negative (or infinite) values; a probability-of-area map "
                       "holds non-negative mass per cell"
                     : " cells hold values outside [0,1]; a prior is a probability per cell "
                       "(for a probability-of-area map, or any non-negative weights, " +
                           useMass(yaml_key) + ")"));
}

ConvertedPrior priorFromValues(const geometry::Raster<float>& values, PriorKind kind,
                               const std::string& file, const std::string& yaml_key,
                               const std::optional<SourceValues>& source) {
  const geometry::GridSpec& spec = values.spec();
  ConvertedPrior out{geometry::Raster<float>(spec, 0.0f), geometry::Raster<std::uint8_t>(spec, 0)};
  long invalid = 0;
  for (int r = 0; r < spec.rows; ++r) {
    for (int c = 0; c < spec.cols; ++c) {
      const float v = values(r, c);
      if (std::isnan(v)) {
        out.nodata(r, c) = 1;
        ++out.nodata_cells;
      } else if (!validPriorValue(v, kind)) {
        ++invalid;
      } else {
        out.prior(r, c) = v;
        out.sum += v;
        out.peak = std::max(out.peak, static_cast<double>(v));
      }
    }
  }
  if (invalid > 0) throw invalidPriorValues(invalid, kind, file, yaml_key);
  if (out.nodata_cells == spec.cellCount()) {
    throw InputError(file, keyPrefix(yaml_key) + "raster holds only nodata");
  }
  if (kind == PriorKind::Mass) {
    if (!(out.peak > 0.0)) {
      throw InputError(
          file, keyPrefix(yaml_key) + "holds no mass: every cell is 0 (nothing to search for)");
    }
    out.prior.mat() *= 1.0 / out.peak;
  } else if (auto note = looksLikeMass(source ? out.sum * source->cells_per_value : out.sum,
                                       source ? source->peak : out.peak, useMass(yaml_key))) {
    out.note = file + ": " + *note;
  }
  return out;
}

json priorConversionRecord(const ConvertedPrior& converted, PriorKind kind) {
  json record = {{"prior_kind", kind == PriorKind::Mass ? "mass" : "existence"}};
  if (kind == PriorKind::Mass) {
    record["mass_to_prior"] = {
        {"rule",
         "p = m / max m (the relative map scaled to a peak of 1; Eq. 9 normalizes p to "
         "one target, so it is unchanged)"},
        {"mass_sum", converted.sum},
        {"mass_max", converted.peak}};
  }
  return record;
}

ImportedPrior importPrior(const PriorImport& in) {
  const std::string prior_path = in.prior.string();
  geometry::requireRegularFile(in.prior, "a raster");
  geometry::LayeredGrid source = geometry::readGeoTiff(in.prior);
  geometry::GridSpec spec = source.spec();
  if (spec.crs_wkt.empty()) {
    throw InputError(prior_path, "raster has no CRS; assign one (e.g. gdal_edit.py -a_srs)");
  }
  spec.crs_wkt = projectedMetricCrsWkt(spec.crs_wkt, prior_path);
  const geometry::Raster<float>& band = source.at(source.names().front());
  ConvertedPrior converted =
      priorFromValues(geometry::Raster<float>(spec, band.mat()), in.kind, prior_path);
  geometry::Raster<float>& prior = converted.prior;
  const geometry::Raster<std::uint8_t>& nodata = converted.nodata;
  ImportedPrior out;
  if (converted.note) out.notes.push_back(*converted.note);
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
  std::vector<geometry::Polygon> search_area;
  if (!in.search_area.empty()) {
    search_area =
        readPolygons({in.search_area, "", ""}, spec.crs_wkt,
                     std::array<double, 4>{spec.minX(), spec.minY(), spec.maxX(), spec.maxY()});
    layers.add(kSearchAreaBand, searchAreaBand(spec, search_area, in.search_area.string()));
    inputs.push_back({{"role", "search_area"},
                      {"path", in.search_area.string()},
                      {"sha256", sha256File(in.search_area)}});
  }
  json parameters = priorConversionRecord(converted, in.kind);
  parameters["no_fly_buffer_m"] = in.buffer_m;
  parameters["nodata_cells_as_obstacles"] = converted.nodata_cells;
  out.bundle.manifest = {{"format", "deroa-map-bundle"},
                         {"format_version", 1},
                         {"kind", "imported"},
                         {"bands", layers.names()},
                         {"inputs", inputs},
                         {"parameters", parameters},
                         {"statistics", bundleStatistics(layers)}};
  out.bundle.layers = std::move(layers);
  out.bundle.obstacles = std::move(obstacles);
  out.bundle.search_area = std::move(search_area);
  return out;
}

}  // namespace deroa::mapbuild
