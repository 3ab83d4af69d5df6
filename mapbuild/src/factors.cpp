// SPDX-License-Identifier: MIT
#include "deroa/mapbuild/factors.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace deroa::mapbuild {

using geometry::Raster;

Raster<float> slopeDegrees(const Raster<float>& dem) {
  const int rows = dem.rows();
  const int cols = dem.cols();
  const double s = dem.spec().cell_size;
  Raster<float> slope(dem.spec(), std::numeric_limits<float>::quiet_NaN());
  auto z = [&](int r, int c) {
    return static_cast<double>(dem(std::clamp(r, 0, rows - 1), std::clamp(c, 0, cols - 1)));
  };
  cv::parallel_for_(cv::Range(0, rows), [&](const cv::Range& range) {
    for (int r = range.start; r < range.end; ++r) {
      for (int c = 0; c < cols; ++c) {
        const double a = z(r - 1, c - 1), b = z(r - 1, c), cc = z(r - 1, c + 1);
        const double d = z(r, c - 1), e = z(r, c), f = z(r, c + 1);
        const double g = z(r + 1, c - 1), h = z(r + 1, c), i = z(r + 1, c + 1);
        // Horn (1981): weighted central differences over the 3×3 window.
        const double dzdx = ((cc + 2 * f + i) - (a + 2 * d + g)) / (8 * s);
        const double dzdy = ((g + 2 * h + i) - (a + 2 * b + cc)) / (8 * s);
        const double deg = std::atan(std::hypot(dzdx, dzdy)) * 180.0 / M_PI;
        // Horn's weights skip the centre; a void there must still void the slope.
        slope(r, c) =
            std::isnan(e) ? std::numeric_limits<float>::quiet_NaN() : static_cast<float>(deg);
      }
    }
  });
  return slope;
}

Raster<float> flatnessFromSlope(const Raster<float>& slope_deg, double max_slope_deg) {
  Raster<float> out(slope_deg.spec());
  for (int r = 0; r < out.rows(); ++r) {
    for (int c = 0; c < out.cols(); ++c) {
      const float v = slope_deg(r, c);
      out(r, c) =
          std::isnan(v) ? v : static_cast<float>(std::clamp(1.0 - v / max_slope_deg, 0.0, 1.0));
    }
  }
  return out;
}

Raster<float> normalizedToUnit(const Raster<float>& raster, double lo, double hi) {
  Raster<float> out(raster.spec());
  const double span = hi - lo;
  for (int r = 0; r < out.rows(); ++r) {
    for (int c = 0; c < out.cols(); ++c) {
      const float v = raster(r, c);
      out(r, c) = std::isnan(v) ? v : static_cast<float>(std::clamp((v - lo) / span, 0.0, 1.0));
    }
  }
  return out;
}

Raster<float> blockMean(const Raster<float>& fine, int k, const geometry::GridSpec& coarse) {
  Raster<float> out(coarse, std::numeric_limits<float>::quiet_NaN());
  for (int r = 0; r < coarse.rows; ++r) {
    for (int c = 0; c < coarse.cols; ++c) {
      double sum = 0.0;
      int n = 0;
      for (int fr = r * k; fr < std::min((r + 1) * k, fine.rows()); ++fr) {
        for (int fc = c * k; fc < std::min((c + 1) * k, fine.cols()); ++fc) {
          const float v = fine(fr, fc);
          if (!std::isnan(v)) {
            sum += v;
            ++n;
          }
        }
      }
      if (n > 0) out(r, c) = static_cast<float>(sum / n);
    }
  }
  return out;
}

long fillNaN(Raster<float>& raster, float fill) {
  long filled = 0;
  for (int r = 0; r < raster.rows(); ++r) {
    float* row = raster.mat()[r];
    for (int c = 0; c < raster.cols(); ++c) {
      if (std::isnan(row[c])) {
        row[c] = fill;
        ++filled;
      }
    }
  }
  return filled;
}

std::pair<double, double> finiteRange(const Raster<float>& raster) {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  for (int r = 0; r < raster.rows(); ++r) {
    const float* row = raster.mat()[r];
    for (int c = 0; c < raster.cols(); ++c) {
      if (!std::isnan(row[c])) {
        lo = std::min(lo, static_cast<double>(row[c]));
        hi = std::max(hi, static_cast<double>(row[c]));
      }
    }
  }
  if (lo > hi) return {std::nan(""), std::nan("")};
  return {lo, hi};
}

MissingCells missingCells(const Raster<float>& raster, const std::array<double, 4>& footprint) {
  const geometry::GridSpec& spec = raster.spec();
  const double tolerance = 1e-6 * spec.cell_size;
  MissingCells out;
  for (int r = 0; r < raster.rows(); ++r) {
    const double top = spec.maxY() - r * spec.cell_size;
    const bool rows_inside =
        top - spec.cell_size >= footprint[1] - tolerance && top <= footprint[3] + tolerance;
    for (int c = 0; c < raster.cols(); ++c) {
      if (!std::isnan(raster(r, c))) continue;
      const double left = spec.minX() + c * spec.cell_size;
      const bool inside = rows_inside && left >= footprint[0] - tolerance &&
                          left + spec.cell_size <= footprint[2] + tolerance;
      ++(inside ? out.voids : out.outside);
    }
  }
  return out;
}

std::string describeMissing(const MissingCells& missing, const std::string& layer_name) {
  const auto cells = [](long n) { return std::to_string(n) + (n == 1 ? " cell" : " cells"); };
  std::string text;
  if (missing.voids > 0) text = cells(missing.voids) + " on voids of " + layer_name;
  if (missing.outside > 0) {
    text += (text.empty() ? cells(missing.outside) + " outside " + layer_name
                          : " and " + cells(missing.outside) + " outside it") +
            " (the grid reaches past it)";
  }
  return text;
}

}  // namespace deroa::mapbuild
