// SPDX-License-Identifier: MIT
#include "dem_checks.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

#include "deroa/geometry/error.hpp"
#include "deroa/geometry/format.hpp"
#include "deroa/mapbuild/layer_reader.hpp"

namespace deroa::mapbuild::detail {

namespace {

using geometry::GridSpec;

// The first of some cells found, with how many there are.
struct Finding {
  long count = 0;
  float value = 0.0f;
  float rise = 0.0f;  // above the highest neighbour (spikes) [m]
  std::string place;  // of the first
};

// "x 380550, y 4700950 (map row 0, col 5)", or nothing when the cell's centre lies outside the
// region (the strips reach one cell beyond it) or cannot be projected.
std::optional<std::string> placeInRegion(const NativeStrip& strip, int r, int c,
                                         const GridSpec& spec) {
  const auto centre = strip.centre(strip.first_row + r, strip.first_col + c);
  if (!centre) return std::nullopt;
  const auto cell = geometry::cellAt(spec, *centre);
  if (!cell) return std::nullopt;
  std::ostringstream s;
  s << std::fixed;
  s.precision(0);
  s << "x " << centre->x() << ", y " << centre->y() << " (map row " << cell->row << ", col "
    << cell->col << ")";
  return s.str();
}

void record(Finding& f, const std::string& place, float value, float rise) {
  if (f.count++ == 0) {
    f.place = place;
    f.value = value;
    f.rise = rise;
  }
}

// How far cell (r, c) stands above the highest of its neighbours with data [m]; −∞ when
// fewer than three of them have data (an edge or a void around it).
float riseAboveNeighbours(const cv::Mat_<float>& v, int r, int c) {
  float highest = -HUGE_VALF;
  int neighbours = 0;
  for (int dr = -1; dr <= 1; ++dr) {
    for (int dc = -1; dc <= 1; ++dc) {
      const int nr = r + dr, nc = c + dc;
      if ((dr == 0 && dc == 0) || nr < 0 || nc < 0 || nr >= v.rows || nc >= v.cols) continue;
      const float n = v(nr, nc);
      if (std::isnan(n)) continue;
      highest = std::max(highest, n);
      ++neighbours;
    }
  }
  return neighbours < 3 ? -HUGE_VALF : v(r, c) - highest;
}

std::string spikeNote(const Finding& spikes, const DemSource& dem, double min_rise, double cell_m) {
  return "elevation: " + std::to_string(spikes.count) + " cell(s) of " +
         dem.path.filename().string() + " stand more than " + geometry::formatNumber(min_rise, 4) +
         " m above all their neighbours, steeper than " + geometry::formatNumber(kSpikeSlopeDeg) +
         " degrees all round at its " + geometry::formatNumber(cell_m, 4) +
         " m cells (no real terrain does); the "
         "first, " +
         geometry::formatNumber(spikes.value) + " m, is " + geometry::formatNumber(spikes.rise, 5) +
         " m above them at " + spikes.place +
         ". The terrain model and the exported altitudes keep them: check the "
         "DEM there and mask or fill bad cells (gdal_calc.py, gdal_fillnodata.py)";
}

}  // namespace

DemCheck checkDemValues(const DemSource& dem, const GridSpec& spec) {
  Finding implausible, spikes;
  double min_rise = kSpikeRiseM;
  double cell_m = 0.0;
  forEachNativeStrip(dem.path, dem.band, spec, [&](const NativeStrip& strip) {
    cell_m = strip.cell_m;
    min_rise = std::max(kSpikeRiseM, strip.cell_m * std::tan(kSpikeSlopeDeg * M_PI / 180.0));
    const cv::Mat_<float>& v = strip.values;
    for (int r = strip.own_begin; r < strip.own_end; ++r) {
      for (int c = 0; c < v.cols; ++c) {
        const float z = v(r, c);
        if (std::isnan(z)) continue;
        const bool plausible = z >= kLowestGroundM && z <= kHighestGroundM;
        const float rise = plausible ? riseAboveNeighbours(v, r, c) : 0.0f;
        if (plausible && !(rise > min_rise)) continue;
        if (const auto place = placeInRegion(strip, r, c, spec)) {
          record(plausible ? spikes : implausible, *place, z, rise);
        }
      }
    }
  });
  if (implausible.count > 0) {
    throw InputError(dem.path.string(),
                     std::to_string(implausible.count) +
                         " cell(s) inside the region hold values "
                         "outside the range of Earth's surface (" +
                         geometry::formatNumber(kLowestGroundM) + " to " +
                         geometry::formatNumber(kHighestGroundM) + " m); the first, " +
                         geometry::formatNumber(implausible.value) + " m, at " + implausible.place +
                         ". If they mark voids, declare that value "
                         "as nodata (gdal_edit.py -a_nodata VALUE); otherwise fix the DEM");
  }
  if (spikes.count == 0) return {};
  return {spikes.count, spikeNote(spikes, dem, min_rise, cell_m)};
}

}  // namespace deroa::mapbuild::detail
