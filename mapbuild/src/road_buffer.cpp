// SPDX-License-Identifier: MIT
#include "deroa/mapbuild/road_buffer.hpp"

#include <algorithm>
#include <cmath>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "deroa/geometry/cell_iterators.hpp"

namespace deroa::mapbuild {

namespace {

// Beyond 9σ a road cell adds less than exp(−40.5) ≈ 2.6e-18 of its peak.
constexpr double kKernelSigmas = 9.0;
// Direct convolution costs 2(2r+1) multiply-adds per cell, the FFT path about 2·log2(n)
// butterflies per cell with a larger constant. Measured (tests/bench/map_bench.cpp, README):
// on 1000² cells FFT wins from r ≈ 7 on; on small grids direct wins even at r = 23 because
// everything stays in cache. Direct is chosen when the kernel is short or the work is small.
constexpr int kDirectMaxRadius = 6;
constexpr double kDirectMaxTaps = 2e7;  // cells × taps below which direct takes < ~10 ms

int kernelRadius(double sigma_cells, int extent) {
  return std::min(extent, static_cast<int>(std::ceil(kKernelSigmas * sigma_cells)));
}

// 1-D factor of Eq. 1's kernel: g(k) = exp(−k²/2σ²) / (√(2π) σ), so that g(a)·g(b) equals the
// 2-D kernel 1/(2πσ²) exp(−(a²+b²)/2σ²).
cv::Mat gaussianKernel1D(double sigma_cells, int radius) {
  cv::Mat k(2 * radius + 1, 1, CV_64F);
  const double norm = 1.0 / (std::sqrt(2.0 * M_PI) * sigma_cells);
  for (int i = -radius; i <= radius; ++i) {
    k.at<double>(i + radius) = norm * std::exp(-0.5 * i * i / (sigma_cells * sigma_cells));
  }
  return k;
}

// Convolves every row of `src` (any depth) with the symmetric kernel g (zero outside the row)
// and keeps output columns [col0, col0 + out_cols), as CV_32F. By FFT: each row is zero-padded
// to a length N ≥ cols + radius + 1 so that the circular convolution equals the linear one.
// Single precision: OpenCV's float DFT is ~6× faster than its double one at these lengths,
// and the error stays below 1e-6 of the maximum (tested against the naive Eq. 1).
cv::Mat convolveRowsFft(const cv::Mat& src, double sigma_cells, int col0, int out_cols) {
  const int cols = src.cols;
  const int radius = kernelRadius(sigma_cells, cols);
  const int n = cv::getOptimalDFTSize(cols + radius + 1);
  const cv::Mat g = gaussianKernel1D(sigma_cells, radius);
  cv::Mat kernel_row = cv::Mat::zeros(1, n, CV_32F);
  for (int i = -radius; i <= radius; ++i) {
    kernel_row.at<float>((i + n) % n) = static_cast<float>(g.at<double>(i + radius));
  }
  cv::Mat kernel_spectrum;
  cv::dft(kernel_row, kernel_spectrum, cv::DFT_ROWS);

  cv::Mat dst(src.rows, out_cols, CV_32F);
  constexpr int kBlockRows =
      8;  // 8 rows of ~10⁴ floats stay in cache (measured: 64 rows was 2× slower)
  const int blocks = (src.rows + kBlockRows - 1) / kBlockRows;
  cv::parallel_for_(cv::Range(0, blocks), [&](const cv::Range& range) {
    cv::Mat block(kBlockRows, n, CV_32F);
    cv::Mat spectrum_block;
    cv::repeat(kernel_spectrum, kBlockRows, 1, spectrum_block);
    cv::Mat spectrum;
    cv::Mat result;
    for (int b = range.start; b < range.end; ++b) {
      const int r0 = b * kBlockRows;
      const int count = std::min(kBlockRows, src.rows - r0);
      if (cv::countNonZero(src.rowRange(r0, r0 + count)) == 0) {  // no road: nothing to spread
        dst.rowRange(r0, r0 + count).setTo(0.0);
        continue;
      }
      block.setTo(0.0);
      cv::Mat head = block(cv::Rect(0, 0, cols, count));
      src.rowRange(r0, r0 + count).convertTo(head, CV_32F);
      cv::dft(block, spectrum, cv::DFT_ROWS, count);
      cv::mulSpectrums(spectrum, spectrum_block, spectrum, cv::DFT_ROWS);
      cv::idft(spectrum, result, cv::DFT_ROWS | cv::DFT_SCALE | cv::DFT_REAL_OUTPUT, count);
      result(cv::Rect(col0, 0, out_cols, count)).copyTo(dst.rowRange(r0, r0 + count));
    }
  });
  return dst;
}

// Cache-friendly parallel transpose in square tiles (cv::transpose walks whole columns of
// non-square matrices, which costs seconds at 10⁸ cells).
template <typename T>
cv::Mat transposed(const cv::Mat& src) {
  constexpr int kTile = 64;
  cv::Mat dst(src.cols, src.rows, src.type());
  const int tile_rows = (src.rows + kTile - 1) / kTile;
  cv::parallel_for_(cv::Range(0, tile_rows), [&](const cv::Range& range) {
    for (int tr = range.start; tr < range.end; ++tr) {
      const int r0 = tr * kTile, r1 = std::min(src.rows, r0 + kTile);
      for (int c0 = 0; c0 < src.cols; c0 += kTile) {
        const int c1 = std::min(src.cols, c0 + kTile);
        for (int r = r0; r < r1; ++r) {
          const T* in = src.ptr<T>(r);
          for (int c = c0; c < c1; ++c) dst.ptr<T>(c)[r] = in[c];
        }
      }
    }
  });
  return dst;
}

}  // namespace

geometry::Raster<std::uint8_t> burnRoads(const geometry::GridSpec& spec,
                                         const std::vector<Polyline>& roads) {
  geometry::Raster<std::uint8_t> mask(spec, 0);
  for (const auto& line : roads) {
    for (std::size_t i = 0; i + 1 < line.size(); ++i) {
      for (geometry::Cell c : geometry::cellsOnSegment(spec, line[i], line[i + 1])) {
        if (spec.contains(c)) mask(c) = 1;
      }
    }
  }
  return mask;
}

BufferMethod autoBufferMethod(double sigma_cells, int rows, int cols) {
  const int rx = kernelRadius(sigma_cells, cols);
  const int ry = kernelRadius(sigma_cells, rows);
  const double taps = static_cast<double>(rows) * cols * (2.0 * rx + 1 + 2.0 * ry + 1);
  return std::max(rx, ry) <= kDirectMaxRadius || taps <= kDirectMaxTaps ? BufferMethod::Direct
                                                                        : BufferMethod::Fft;
}

cv::Mat gaussianBuffer(const cv::Mat& road_mask, double sigma_cells, BufferMethod method,
                       cv::Rect crop) {
  CV_Assert(sigma_cells > 0 && road_mask.channels() == 1);
  if (crop.empty()) crop = cv::Rect(0, 0, road_mask.cols, road_mask.rows);
  CV_Assert((crop & cv::Rect(0, 0, road_mask.cols, road_mask.rows)) == crop);
  if (method == BufferMethod::Auto)
    method = autoBufferMethod(sigma_cells, road_mask.rows, road_mask.cols);
  if (method == BufferMethod::Direct) {
    cv::Mat src;
    road_mask.convertTo(src, CV_64F);
    const cv::Mat kx = gaussianKernel1D(sigma_cells, kernelRadius(sigma_cells, src.cols));
    const cv::Mat ky = gaussianKernel1D(sigma_cells, kernelRadius(sigma_cells, src.rows));
    cv::Mat dst;
    cv::sepFilter2D(src, dst, CV_64F, kx, ky, cv::Point(-1, -1), 0.0, cv::BORDER_CONSTANT);
    return dst(crop).clone();
  }
  // Columns first, as rows of the transposed 8-bit mask (a cheap transpose), keeping the
  // cropped rows; then the rows of that result transposed back, keeping the cropped columns.
  // One float transpose in all, and no pass touches cells outside the crop it keeps.
  // A 0/1 road mask transposes as bytes; weighted cells (history densities) as floats.
  cv::Mat columns_done;
  if (road_mask.depth() == CV_8U) {
    columns_done =
        convolveRowsFft(transposed<std::uint8_t>(road_mask), sigma_cells, crop.y, crop.height);
  } else {
    cv::Mat weights;
    road_mask.convertTo(weights, CV_32F);
    columns_done = convolveRowsFft(transposed<float>(weights), sigma_cells, crop.y, crop.height);
  }
  cv::Mat rows_in = transposed<float>(columns_done);
  columns_done.release();
  cv::Mat both = convolveRowsFft(rows_in, sigma_cells, crop.x, crop.width);
  // The sum is ≥ 0; FFT round-off leaves values of about −1e-8 of the maximum far from roads.
  cv::max(both, 0.0, both);
  return both;
}

}  // namespace deroa::mapbuild
