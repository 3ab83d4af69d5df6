// SPDX-License-Identifier: MIT
#pragma once

#include <vector>

#include <opencv2/core.hpp>

#include "deroa/geometry/raster.hpp"

namespace deroa::mapbuild {

using Polyline = std::vector<Eigen::Vector2d>;  ///< vertices in the grid CRS [m]

/// Road mask Ω_r: 1 in every cell a road segment passes through (supercover), else 0.
geometry::Raster<std::uint8_t> burnRoads(const geometry::GridSpec& spec,
                                         const std::vector<Polyline>& roads);

enum class BufferMethod {
  Auto,    ///< Direct when the kernel is short, Fft otherwise
  Direct,  ///< separable direct convolution in double precision, cost ∝ σ per cell
  Fft,     ///< separable convolution by row-wise float FFT, cost ∝ log(n) per cell whatever σ
};

/// Eq. 1 of the DEROA paper: p_rb(i,j) = Σ_(m,n)∈Ω_r 1/(2πσ²) exp(−((i−m)²+(j−n)²)/(2σ²)),
/// with σ in cells, summing over the road cells of `road_mask` (cells beyond its edge count as
/// no road); a mask of weights (any depth: the history densities) weighs each cell by its value.
/// Returns the values for the cells of `crop` (empty = the whole mask): CV_64F from Direct, CV_32F
/// from Fft (single-precision transforms, error below 1e-6 of the maximum). Contributions below
/// 3e-18 of a road cell's peak (beyond 9σ) are left out.
cv::Mat gaussianBuffer(const cv::Mat& road_mask, double sigma_cells,
                       BufferMethod method = BufferMethod::Auto, cv::Rect crop = {});

/// Which method Auto picks for this σ [cells] on a rows × cols mask (the cheaper one).
BufferMethod autoBufferMethod(double sigma_cells, int rows, int cols);

}  // namespace deroa::mapbuild
