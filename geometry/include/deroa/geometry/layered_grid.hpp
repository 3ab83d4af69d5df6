// SPDX-License-Identifier: MIT
#pragma once

#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "deroa/geometry/raster.hpp"

namespace deroa::geometry {

/// Named float layers over one GridSpec (grid_map's idea). Insertion order is band order.
class LayeredGrid {
 public:
  LayeredGrid() = default;
  explicit LayeredGrid(GridSpec spec) : spec_(std::move(spec)) {}

  /// Adds or replaces a layer. Throws std::invalid_argument if its spec differs from the grid's.
  void add(const std::string& name, Raster<float> layer);
  /// Throws std::out_of_range naming the layer when it is missing.
  const Raster<float>& at(std::string_view name) const;
  bool contains(std::string_view name) const;
  const std::vector<std::string>& names() const { return names_; }
  const GridSpec& spec() const { return spec_; }

 private:
  GridSpec spec_;
  std::vector<std::string> names_;
  std::unordered_map<std::string, Raster<float>> layers_;
};

}  // namespace deroa::geometry
