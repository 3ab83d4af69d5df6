// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "deroa/geometry/error.hpp"
#include "deroa/geometry/raster.hpp"
#include "deroa/mapbuild/bundle.hpp"
#include "deroa/mapbuild/config.hpp"

namespace deroa::mapbuild {

/// A probability raster's values as the prior p: the one rule of `map import` and of map
/// build's `layers.prior` (PriorKind: existence as it is, mass as p = m / max m).
struct ConvertedPrior {
  geometry::Raster<float> prior;          ///< p ∈ [0, 1]; 0 where the value is NaN (nodata)
  geometry::Raster<std::uint8_t> nodata;  ///< 1 where the value is NaN
  long nodata_cells = 0;
  double sum = 0.0;   ///< of the values outside nodata (the mass, or the existence values)
  double peak = 0.0;  ///< their maximum
  /// For an existence map that looks like mass (values summing to 1 ± 0.05, peak below 0.1):
  /// "<file>: the values sum to ... ", for the notes.
  std::optional<std::string> note{};
};

/// Whether one value of a probability raster of this kind is valid: finite and ≥ 0, and for
/// existence ≤ 1 (NaN, nodata, is handled by the caller).
bool validPriorValue(float value, PriorKind kind);

/// The error for `count` invalid values (validPriorValue) of a raster: names `file`, and
/// `yaml_key` ("layers.prior") when the raster comes from region.yaml, else map import's
/// --prior-kind.
InputError invalidPriorValues(long count, PriorKind kind, const std::string& file,
                              const std::string& yaml_key = "");

/// How resampled values relate to the raster's own cells.
struct SourceValues {
  /// A map cell's area over a raster cell's: each value is the mean of that many raster cells,
  /// so Σ values · cells_per_value is the raster's own sum.
  double cells_per_value = 1.0;
  double peak = 0.0;  ///< the largest of the raster's own cells
};

/// Converts a raster's values (NaN = nodata) into the prior by `kind`.
/// @param file, yaml_key name the raster in messages and the note (as invalidPriorValues)
/// @param source the raster's own cells when `values` were resampled: the looks-like-mass note
///        tests their sum and peak (a mean over coarser cells no longer sums to 1); without,
///        the values' own
/// @throws InputError naming the file: invalid values (invalidPriorValues), only nodata, or for
///         mass no mass at all.
ConvertedPrior priorFromValues(const geometry::Raster<float>& values, PriorKind kind,
                               const std::string& file, const std::string& yaml_key = "",
                               const std::optional<SourceValues>& source = std::nullopt);

/// The manifest's record of a conversion: "prior_kind" and, for mass, "mass_to_prior" (the rule,
/// the sum and the maximum of the mass).
nlohmann::json priorConversionRecord(const ConvertedPrior& converted, PriorKind kind);

/// What `deroa map import` wraps as a bundle.
struct PriorImport {
  std::filesystem::path prior;  ///< a raster in a projected metric CRS
  PriorKind kind = PriorKind::Existence;
  std::filesystem::path obstacles;    ///< no-fly polygons (any OGR vector format); empty = none
  double buffer_m = 0.0;              ///< safety buffer around them [m]
  std::filesystem::path search_area;  ///< search-area polygons (any OGR format); empty = none
};

struct ImportedPrior {
  MapBundle bundle;
  std::vector<std::string> notes;  ///< e.g. a map that looks like mass read as existence
};

/// A bundle of the raster's first band as the prior (converted by `kind`), its grid and CRS:
/// nodata cells and cells the buffered obstacles touch become obstacles (prior 0 there); with
/// a search area, its band and polygons; the manifest records the inputs with checksums and
/// the conversion.
/// @throws InputError naming the file: no CRS or not projected in metres, existence values
///         outside [0, 1] or negative mass (with their count), no mass at all, only nodata,
///         unreadable obstacles, a search area off the map or invalid.
ImportedPrior importPrior(const PriorImport& source);

}  // namespace deroa::mapbuild
