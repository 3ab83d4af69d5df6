// SPDX-License-Identifier: MIT
// Parsing of region.yaml's `terrain:` section (kept beside the terrain build, out of config.cpp).
#pragma once

#include <filesystem>

#include "deroa/geometry/yaml_section.hpp"
#include "deroa/mapbuild/config.hpp"

namespace deroa::mapbuild::detail {

/// The `terrain:` key of region.yaml's top level `root`: `false`, `true` or `{enabled,
/// resolution_m, max_memory_mb, buildings: {path, layer, where, height_field}}`. Throws
/// InputError naming file:line and key.
TerrainConfig terrainConfig(const geometry::YamlSection& root, const std::filesystem::path& base);

}  // namespace deroa::mapbuild::detail
