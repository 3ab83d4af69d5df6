// SPDX-License-Identifier: MIT
// Parsing of region.yaml's `terrain:` section (kept beside the terrain build, out of config.cpp).
#pragma once

#include <filesystem>

#include "deroa/mapbuild/config.hpp"
#include "yaml_node.hpp"

namespace deroa::mapbuild::detail {

/// `terrain: false`, `terrain: true` or `terrain: {enabled, resolution_m, max_memory_mb,
/// buildings: {path, layer, where, height_field}}`. Throws InputError naming file:line and key.
TerrainConfig terrainConfig(const YamlNode& node, const std::filesystem::path& base);

}  // namespace deroa::mapbuild::detail
