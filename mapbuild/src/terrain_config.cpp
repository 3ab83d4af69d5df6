// SPDX-License-Identifier: MIT
#include "terrain_config.hpp"

#include <limits>
#include <string>

namespace deroa::mapbuild::detail {

TerrainConfig terrainConfig(const geometry::YamlSection& root, const std::filesystem::path& base) {
  TerrainConfig t;
  if (root.get("terrain").IsScalar()) {
    if (const auto on = root.flag("terrain")) t.enabled = *on;
    return t;
  }
  const geometry::YamlSection node = root.child("terrain");
  constexpr double kInf = std::numeric_limits<double>::infinity();
  node.read("enabled", t.enabled);
  if (const auto r = node.number("resolution_m", {0.0, kInf, true})) t.resolution_m = *r;
  node.read("max_memory_mb", t.max_memory_mb, {0.0, kInf, true});
  if (node.has("buildings")) {
    const geometry::YamlSection b = node.child("buildings");
    const std::string text = b.text("path").value_or("");
    if (text.empty()) b.fail("needs a 'path'");
    const std::filesystem::path p(text);
    BuildingSource src;
    src.vector = {p.is_absolute() ? p : base / p, b.text("layer").value_or(""),
                  b.text("where").value_or("")};
    b.read("height_field", src.height_field);
    if (src.height_field.empty()) b.failKey("height_field", "must name a numeric attribute");
    b.finish();
    t.buildings = std::move(src);
  }
  node.finish();
  return t;
}

}  // namespace deroa::mapbuild::detail
