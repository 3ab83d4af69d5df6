// SPDX-License-Identifier: MIT
#include "terrain_config.hpp"

#include <string>

namespace deroa::mapbuild::detail {

TerrainConfig terrainConfig(const YamlNode& node, const std::filesystem::path& base) {
  TerrainConfig t;
  if (node.isScalar()) {
    const std::string v = node.asText();
    if (v != "false" && v != "true") {
      node.fail("expected true, false or a map {enabled, resolution_m, max_memory_mb, buildings}");
    }
    t.enabled = v == "true";
    return t;
  }
  node.allowOnly({"enabled", "resolution_m", "max_memory_mb", "buildings"});
  t.enabled = node.boolean("enabled", true);
  if (node.has("resolution_m")) {
    const double r = node.number("resolution_m", 0.0);
    if (!(r > 0.0)) node.child("resolution_m").fail("must be > 0, found " + std::to_string(r));
    t.resolution_m = r;
  }
  t.max_memory_mb = node.number("max_memory_mb", t.max_memory_mb);
  if (!(t.max_memory_mb > 0.0)) node.child("max_memory_mb").fail("must be > 0");
  if (node.has("buildings")) {
    const YamlNode b = node.child("buildings");
    b.allowOnly({"path", "layer", "where", "height_field"});
    const std::string text = b.text("path", "");
    if (text.empty()) b.fail("missing 'path'");
    const std::filesystem::path p(text);
    BuildingSource src;
    src.vector = {p.is_absolute() ? p : base / p, b.text("layer", ""), b.text("where", "")};
    src.height_field = b.text("height_field", src.height_field);
    if (src.height_field.empty()) b.child("height_field").fail("must name a numeric attribute");
    t.buildings = std::move(src);
  }
  return t;
}

}  // namespace deroa::mapbuild::detail
