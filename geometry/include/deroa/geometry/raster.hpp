// SPDX-License-Identifier: MIT
#pragma once

#include <utility>

#include <opencv2/core.hpp>

#include "deroa/geometry/grid_spec.hpp"

namespace deroa::geometry {

/// A single-band grid: a row-major `cv::Mat_<T>` with its GridSpec attached.
/// Element (row, col) is cell (row, col); OpenCV and GDAL share the memory layout.
template <typename T>
class Raster {
 public:
  Raster() = default;
  explicit Raster(GridSpec spec, T fill = T{})
      : spec_(std::move(spec)), data_(spec_.rows, spec_.cols, fill) {}
  Raster(GridSpec spec, cv::Mat_<T> data) : spec_(std::move(spec)), data_(std::move(data)) {
    CV_Assert(data_.rows == spec_.rows && data_.cols == spec_.cols);
  }

  const GridSpec& spec() const { return spec_; }
  const cv::Mat_<T>& mat() const { return data_; }
  cv::Mat_<T>& mat() { return data_; }
  int rows() const { return spec_.rows; }
  int cols() const { return spec_.cols; }
  bool empty() const { return data_.empty(); }  ///< default-constructed: no cells

  T& operator()(Cell c) { return data_(c.row, c.col); }
  const T& operator()(Cell c) const { return data_(c.row, c.col); }
  T& operator()(int row, int col) { return data_(row, col); }
  const T& operator()(int row, int col) const { return data_(row, col); }

 private:
  GridSpec spec_;
  cv::Mat_<T> data_;
};

}  // namespace deroa::geometry
