// SPDX-License-Identifier: MIT
// Reports (detections, clues, searched areas, lost and landed UAVs) from GeoJSON and CSV.
#include <memory>

#include "deroa/feedback/flight_log.hpp"
#include "deroa/geometry/crs_transform.hpp"
#include "deroa/geometry/error.hpp"
#include "deroa/geometry/format.hpp"

#include "log_input.hpp"

namespace deroa::feedback {

namespace fs = std::filesystem;
using detail::Fields;
using geometry::formatNumber;

namespace {

using LonLatRing = std::vector<Eigen::Vector2d>;

struct LonLatPolygon {
  LonLatRing outer;
  std::vector<LonLatRing> holes;
};

// A report as read, its area still in lon/lat until the file's one PROJ call.
struct PendingReport {
  Report report;
  std::vector<LonLatPolygon> area;
  std::string where;  ///< "feature 3", "row 7"
  std::string area_key;
};

struct GeometryDeleter {
  void operator()(OGRGeometry* g) const { OGRGeometryFactory::destroyGeometry(g); }
};

LonLatRing ringOf(const OGRLinearRing* ring, const Fields& fields, const std::string& key) {
  LonLatRing out;
  if (ring == nullptr) return out;
  for (int i = 0; i < ring->getNumPoints(); ++i) {
    detail::checkLonLat(ring->getX(i), ring->getY(i), fields.file(), fields.where(), key);
    out.emplace_back(ring->getX(i), ring->getY(i));
  }
  return out;
}

LonLatPolygon polygonOf(const OGRPolygon* p, const Fields& fields, const std::string& key) {
  LonLatPolygon out;
  out.outer = ringOf(p->getExteriorRing(), fields, key);
  for (int i = 0; i < p->getNumInteriorRings(); ++i) {
    out.holes.push_back(ringOf(p->getInteriorRing(i), fields, key));
  }
  return out;
}

// A Point sets the report's point, a Polygon or MultiPolygon its area; false for other types.
bool takeGeometry(const OGRGeometry& g, PendingReport& p, const Fields& fields,
                  const std::string& key) {
  const OGRwkbGeometryType type = wkbFlatten(g.getGeometryType());
  if (type == wkbPoint && !g.IsEmpty()) {
    const auto* pt = g.toPoint();
    detail::checkLonLat(pt->getX(), pt->getY(), fields.file(), fields.where(), key);
    p.report.point_lon_lat = Eigen::Vector2d(pt->getX(), pt->getY());
    return true;
  }
  if (type == wkbPolygon) {
    p.area.push_back(polygonOf(g.toPolygon(), fields, key));
    return true;
  }
  if (type == wkbMultiPolygon) {
    for (const OGRPolygon* poly : *g.toMultiPolygon())
      p.area.push_back(polygonOf(poly, fields, key));
    return !p.area.empty();
  }
  return false;
}

std::optional<ReportKind> kindOf(const std::string& text) {
  for (ReportKind k : {ReportKind::Detection, ReportKind::Clue, ReportKind::Searched,
                       ReportKind::Lost, ReportKind::Landed}) {
    if (text == reportKindName(k)) return k;
  }
  return std::nullopt;
}

// The fields every format shares; the position comes from the caller.
PendingReport reportFields(const Fields& fields, const MissionClock& clock) {
  PendingReport p;
  p.where = fields.where();
  p.report.source = fields.file() + ": " + fields.where();
  const auto kind_text = fields.text("kind");
  const char* kinds = "detection, clue, searched, lost or landed";
  if (!kind_text) fields.fail("kind", std::string("is missing; expected ") + kinds);
  const auto kind = kindOf(*kind_text);
  if (!kind)
    fields.fail("kind", std::string("must be ") + kinds + ", found " + detail::quoted(*kind_text));
  p.report.kind = *kind;
  const auto t = fields.time("time_s", "time", clock);
  if (!t) {
    fields.fail("time_s",
                "is missing (and so is 'time'); expected the report's time, in "
                "seconds from the mission start or as an ISO 8601 date-time");
  }
  p.report.time_s = *t;
  p.report.uav = fields.uav("uav");
  p.report.team = fields.text("team").value_or("");
  if (!p.report.uav && p.report.team.empty()) {
    fields.fail("uav",
                "is missing (and so is 'team'); expected who reports: a UAV id or a "
                "ground team's name");
  }
  if ((*kind == ReportKind::Lost || *kind == ReportKind::Landed) && !p.report.uav) {
    fields.fail("uav",
                std::string("is missing; a ") + kind_text->c_str() + " report names its UAV");
  }
  const auto confidence = fields.number("confidence", "a probability in (0, 1]");
  if (confidence && !(*confidence > 0 && *confidence <= 1)) {
    fields.fail("confidence", "must be in (0, 1], found " + formatNumber(*confidence, 10));
  }
  p.report.confidence = confidence.value_or(1.0);
  const auto radius = fields.number("radius_m", "a radius in metres");
  if (radius && *radius < 0) {
    fields.fail("radius_m", "must be ≥ 0 m, found " + formatNumber(*radius, 10));
  }
  p.report.radius_m = radius.value_or(0.0);
  p.report.p_d = fields.number("p_d", "a probability of detection in (0, 1]");
  if (p.report.p_d && !(*p.report.p_d > 0 && *p.report.p_d <= 1)) {
    fields.fail("p_d", "must be in (0, 1], found " + formatNumber(*p.report.p_d, 10));
  }
  return p;
}

// What a report of its kind needs, once its position is known.
void checkPosition(const PendingReport& p, const Fields& fields, const std::string& position_key) {
  const Report& r = p.report;
  const bool located = r.point_lon_lat.has_value() || !p.area.empty();
  if ((r.kind == ReportKind::Detection || r.kind == ReportKind::Clue) && !located) {
    fields.fail(position_key, std::string("is missing; a ") + reportKindName(r.kind) +
                                  " report needs a point or an area");
  }
  if (r.kind == ReportKind::Searched) {
    if (p.area.empty() && !(r.point_lon_lat && r.radius_m > 0)) {
      fields.fail(position_key,
                  "gives no area; a searched report needs a polygon, or a point "
                  "with radius_m > 0");
    }
    if (!r.p_d)
      fields.fail("p_d", "is missing; a searched report needs the searchers' p_d in (0, 1]");
  }
}

std::vector<PendingReport> geoJsonReports(GDALDataset& ds, const fs::path& file,
                                          const MissionClock& clock) {
  OGRLayer& layer = detail::onlyLayer(ds, file);
  std::vector<PendingReport> out;
  int number = 0;
  layer.ResetReading();
  while (detail::FeaturePtr f{layer.GetNextFeature()}) {
    const Fields fields(*f, file.string(), "feature " + std::to_string(++number));
    PendingReport p = reportFields(fields, clock);
    p.area_key = "geometry";
    if (const OGRGeometry* g = f->GetGeometryRef()) {
      if (!takeGeometry(*g, p, fields, "geometry")) {
        fields.fail("geometry", std::string("is a ") + detail::geometryName(*g) +
                                    ", expected a Point, Polygon or MultiPolygon (or null for "
                                    "lost / landed)");
      }
    }
    checkPosition(p, fields, "geometry");
    out.push_back(std::move(p));
  }
  return out;
}

std::vector<PendingReport> csvReports(GDALDataset& ds, const fs::path& file,
                                      const MissionClock& clock) {
  OGRLayer& layer = detail::onlyLayer(ds, file);
  const OGRFeatureDefn* defn = layer.GetLayerDefn();
  const auto has = [&](const char* column) { return defn->GetFieldIndex(column) >= 0; };
  const char* columns = "kind, time_s or time, uav or team, and lat/lon or wkt";
  if (!has("kind")) {
    throw InputError(file.string(),
                     std::string("header: key 'kind' missing; expected the columns ") + columns);
  }
  if (!has("time_s") && !has("time")) {
    throw InputError(
        file.string(),
        std::string("header: key 'time_s' missing (and so is 'time'); expected the columns ") +
            columns);
  }
  std::vector<PendingReport> out;
  int row = 0;
  layer.ResetReading();
  while (detail::FeaturePtr f{layer.GetNextFeature()}) {
    const Fields fields(*f, file.string(), "row " + std::to_string(++row));
    PendingReport p = reportFields(fields, clock);
    p.area_key = "wkt";
    const auto lat = fields.number("lat", "a latitude in degrees");
    const auto lon = fields.number("lon", "a longitude in degrees");
    if (lat.has_value() != lon.has_value()) {
      fields.fail(lat ? "lon" : "lat", std::string("is missing while '") + (lat ? "lat" : "lon") +
                                           "' is given; a point needs both");
    }
    const auto wkt = fields.text("wkt");
    if (lat && wkt)
      fields.fail("wkt", "is given with lat/lon; a report has a point or an area, not both");
    if (lat) {
      detail::checkLonLat(*lon, *lat, fields.file(), fields.where(), "lat'/'lon");
      p.report.point_lon_lat = Eigen::Vector2d(*lon, *lat);
    }
    if (wkt) {
      OGRGeometry* raw = nullptr;
      if (OGRGeometryFactory::createFromWkt(wkt->c_str(), nullptr, &raw) != OGRERR_NONE ||
          raw == nullptr) {
        OGRGeometryFactory::destroyGeometry(raw);
        fields.fail("wkt", "must be a POLYGON or MULTIPOLYGON in lon/lat (WKT), found " +
                               detail::quoted(*wkt));
      }
      const std::unique_ptr<OGRGeometry, GeometryDeleter> g(raw);
      const OGRwkbGeometryType type = wkbFlatten(g->getGeometryType());
      if ((type != wkbPolygon && type != wkbMultiPolygon) || !takeGeometry(*g, p, fields, "wkt")) {
        fields.fail("wkt", std::string("is a ") + detail::geometryName(*g) +
                               ", expected a POLYGON or MULTIPOLYGON in lon/lat");
      }
    }
    checkPosition(p, fields, "lat'/'lon' or 'wkt");
    out.push_back(std::move(p));
  }
  return out;
}

// One PROJ call for every point and vertex of the file, then the polygon checks in the map CRS.
std::vector<Report> finished(std::vector<PendingReport> pending, const fs::path& file,
                             const std::string& crs_wkt) {
  std::vector<Eigen::Vector2d> lon_lat;
  for (const PendingReport& p : pending) {
    if (p.report.point_lon_lat) lon_lat.push_back(*p.report.point_lon_lat);
    for (const LonLatPolygon& poly : p.area) {
      lon_lat.insert(lon_lat.end(), poly.outer.begin(), poly.outer.end());
      for (const auto& h : poly.holes) lon_lat.insert(lon_lat.end(), h.begin(), h.end());
    }
  }
  const auto xy = lon_lat.empty() ? lon_lat : geometry::fromLonLat(lon_lat, crs_wkt, file.string());
  std::size_t n = 0;
  const auto take = [&](const LonLatRing& ring) {
    geometry::Ring out(xy.begin() + static_cast<std::ptrdiff_t>(n),
                       xy.begin() + static_cast<std::ptrdiff_t>(n + ring.size()));
    n += ring.size();
    return out;
  };
  std::vector<Report> out;
  for (PendingReport& p : pending) {
    if (p.report.point_lon_lat) p.report.point = xy[n++];
    for (std::size_t i = 0; i < p.area.size(); ++i) {
      geometry::Polygon poly;
      poly.outer = take(p.area[i].outer);
      for (const auto& h : p.area[i].holes) poly.holes.push_back(take(h));
      const std::string polygon =
          p.area.size() > 1 ? ", polygon " + std::to_string(i + 1) : std::string();
      p.report.area.push_back(geometry::validatedPolygon(
          std::move(poly),
          file.string() + ": " + p.where + ": key '" + p.area_key + "'" + polygon));
    }
    out.push_back(std::move(p.report));
  }
  return out;
}

}  // namespace

const char* reportKindName(ReportKind kind) {
  switch (kind) {
    case ReportKind::Detection:
      return "detection";
    case ReportKind::Clue:
      return "clue";
    case ReportKind::Searched:
      return "searched";
    case ReportKind::Lost:
      return "lost";
    case ReportKind::Landed:
      return "landed";
  }
  return "unknown";
}

std::vector<Report> readReports(const fs::path& file, const std::string& crs_wkt,
                                const MissionClock& clock) {
  const detail::LogFormat format = detail::formatOf(file, false);
  geometry::GdalScope gdal;
  const auto ds = detail::openLog(file, format, "a report log (GeoJSON or CSV)", gdal);
  auto pending = format == detail::LogFormat::Csv ? csvReports(*ds, file, clock)
                                                  : geoJsonReports(*ds, file, clock);
  return finished(std::move(pending), file, crs_wkt);
}

}  // namespace deroa::feedback
