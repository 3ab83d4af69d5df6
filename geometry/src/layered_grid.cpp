// SPDX-License-Identifier: MIT
#include "deroa/geometry/layered_grid.hpp"

#include <algorithm>
#include <stdexcept>

namespace deroa::geometry {

void LayeredGrid::add(const std::string& name, Raster<float> layer) {
  if (layer.spec() != spec_) {
    throw std::invalid_argument("layer '" + name + "' has a grid spec different from the map's");
  }
  if (!contains(name)) names_.push_back(name);
  layers_[name] = std::move(layer);
}

const Raster<float>& LayeredGrid::at(std::string_view name) const {
  const auto it = layers_.find(std::string(name));
  if (it == layers_.end()) throw std::out_of_range("no layer named '" + std::string(name) + "'");
  return it->second;
}

bool LayeredGrid::contains(std::string_view name) const {
  return layers_.count(std::string(name)) != 0;
}

}  // namespace deroa::geometry
