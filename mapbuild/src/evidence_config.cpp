// SPDX-License-Identifier: MIT
#include "evidence_config.hpp"

#include <limits>
#include <string>

#include "deroa/geometry/iso_time.hpp"

namespace deroa::mapbuild::detail {

namespace {

namespace fs = std::filesystem;
using geometry::YamlSection;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kSecondsPerDay = 86400.0;

std::optional<double> isoTime(const YamlSection& node, const std::string& key) {
  const auto text = node.text(key);
  if (!text) return std::nullopt;
  const auto t = geometry::parseIsoTime(*text);
  if (!t) {
    node.failKey(key, "must be an ISO 8601 date-time with a zone (2026-06-01T08:00:00Z), found '" +
                          *text + "'");
  }
  return t;
}

fs::path pathUnder(const YamlSection& node, const std::string& key, const fs::path& base) {
  const std::string text = node.text(key).value_or("");
  if (text.empty()) node.fail("needs a '" + key + "'");
  const fs::path p(text);
  return p.is_absolute() ? p : base / p;
}

// σ as sigma_m, or radius_m = 2σ as for the road buffer.
double sigmaOf(const YamlSection& n) {
  if (n.has("sigma_m") && n.has("radius_m")) {
    n.fail("takes either 'sigma_m' or 'radius_m' (σ = radius / 2), not both");
  }
  if (!n.has("sigma_m") && !n.has("radius_m")) n.fail("needs 'sigma_m' (or 'radius_m')");
  // Up to 100 km: a wider kernel is flat over any region a search covers.
  const geometry::NumberRange range{0.0, 1e5, true};
  if (const auto r = n.number("radius_m", {0.0, 2e5, true})) return *r / 2.0;
  return *n.number("sigma_m", range);
}

HistoryLayer historyLayer(const YamlSection& n, const fs::path& base) {
  HistoryLayer layer;
  const std::string kind = n.text("kind").value_or("");
  if (kind == "tracks") {
    layer.kind = HistoryLayer::Kind::Tracks;
  } else if (kind == "sightings") {
    layer.kind = HistoryLayer::Kind::Sightings;
  } else {
    n.failKey("kind", kind.empty() ? "is required: 'tracks' (lines) or 'sightings' (points)"
                                   : "must be 'tracks' or 'sightings', found '" + kind + "'");
  }
  layer.vector = {pathUnder(n, "path", base), n.text("layer").value_or(""),
                  n.text("where").value_or(""), n.path()};
  layer.sigma_m = sigmaOf(n);
  n.read("weight", layer.weight, {0.0, kInf, true});
  if (const auto days = n.number("half_life_days", {0.0, kInf, true})) {
    layer.half_life_s = *days * kSecondsPerDay;
  }
  n.read("time_field", layer.time_field);
  n.read("vertex_times_field", layer.vertex_times_field);
  n.read("weight_field", layer.weight_field);
  layer.default_time_s = isoTime(n, "default_time");
  if (layer.default_time_s && !layer.half_life_s) {
    n.failKey("default_time", "is only used with 'half_life_days' (times matter for the decay)");
  }
  n.finish();
  return layer;
}

}  // namespace

HistoryConfig historyConfig(const YamlSection& root, const fs::path& base) {
  HistoryConfig h;
  if (!root.has("history")) return h;
  const YamlSection n = root.child("history");
  h.as_of_s = isoTime(n, "as_of");
  const std::vector<YAML::Node> items = n.list("layers", "history layers");
  for (std::size_t i = 0; i < items.size(); ++i) {
    h.layers.push_back(historyLayer(n.item("layers", i), base));
    const HistoryLayer& layer = h.layers.back();
    if (layer.half_life_s && !h.as_of_s) {
      n.item("layers", i)
          .failKey("half_life_days",
                   "decays from history.as_of, which is not given (the time the map is for)");
    }
  }
  n.finish();
  return h;
}

std::optional<LastKnownConfig> lastKnownConfig(const YamlSection& root, const fs::path& base) {
  if (!root.has("last_known")) return std::nullopt;
  const YamlSection n = root.child("last_known");
  LastKnownConfig lkp;
  if (const auto xy = n.numbers<2>("xy")) lkp.xy = Eigen::Vector2d((*xy)[0], (*xy)[1]);
  lkp.lat_lon = n.numbers<2>("lat_lon");
  if (lkp.xy.has_value() == lkp.lat_lon.has_value()) {
    n.fail("needs exactly one of 'xy: [x, y]' (grid CRS, m) and 'lat_lon: [lat, lon]'");
  }
  if (lkp.lat_lon) {
    const auto [lat, lon] = *lkp.lat_lon;
    if (!(std::abs(lat) <= 90.0 && std::abs(lon) <= 180.0)) {
      n.failKey("lat_lon", "must be [latitude, longitude] within ±90 and ±180 degrees");
    }
  }
  lkp.time_s = isoTime(n, "time");
  n.read("category", lkp.category);
  n.read("terrain", lkp.terrain);
  const bool by_category = !lkp.category.empty();
  if (n.has("radii_km")) {
    if (by_category) n.fail("takes either 'category' (with 'terrain') or 'radii_km', not both");
    const std::vector<YAML::Node> radii = n.list("radii_km", "ring radii [km]");
    for (std::size_t i = 0; i < radii.size(); ++i) {
      lkp.radii_m.push_back(
          1000.0 * n.numberAt(radii[i], n.keyPath("radii_km") + "[" + std::to_string(i) + "]"));
    }
    if (n.has("quantiles")) {
      lkp.quantiles.clear();
      const std::vector<YAML::Node> q = n.list("quantiles", "shares found within radii_km");
      for (std::size_t i = 0; i < q.size(); ++i) {
        lkp.quantiles.push_back(
            n.numberAt(q[i], n.keyPath("quantiles") + "[" + std::to_string(i) + "]"));
      }
    }
    if (lkp.quantiles.size() != lkp.radii_m.size()) {
      n.failKey("radii_km", "gives " + std::to_string(lkp.radii_m.size()) + " radii for " +
                                std::to_string(lkp.quantiles.size()) +
                                " quantiles (default 0.25, 0.50, 0.75, 0.95): one per quantile");
    }
  } else if (!by_category) {
    n.fail("needs 'category' and 'terrain' (a row of the lost-person table) or 'radii_km'");
  } else if (lkp.terrain.empty()) {
    n.fail("needs 'terrain' with its 'category' (e.g. temperate-mountainous)");
  }
  if (n.has("table")) {
    if (!by_category) n.failKey("table", "is read for a 'category'; 'radii_km' needs no table");
    lkp.table = pathUnder(n, "table", base);
  }
  n.finish();
  return lkp;
}

}  // namespace deroa::mapbuild::detail
