// SPDX-License-Identifier: MIT
// The history kernel density: deposits against a finely sampled reference, the whole density
// against a naive double sum over random points and tracks, and the time decay.
#include "deroa/mapbuild/history_density.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "deroa/mapbuild/road_buffer.hpp"

#include "test_support.hpp"

namespace deroa::mapbuild {
namespace {

using geometry::GridSpec;

GridSpec grid(int rows, int cols, double cell) {
  GridSpec spec;
  spec.origin = {371234.5, 4716789.25};
  spec.cell_size = cell;
  spec.rows = rows;
  spec.cols = cols;
  return spec;
}

// Points anywhere (some off the grid), and tracks of a few segments in random directions,
// also along cell edges and through cell corners.
std::vector<HistoryDeposit> randomDeposits(const GridSpec& spec, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> x(spec.minX() - spec.cell_size, spec.maxX());
  std::uniform_real_distribution<double> y(spec.minY() - spec.cell_size, spec.maxY());
  std::uniform_real_distribution<double> w(0.1, 2.0);
  std::vector<HistoryDeposit> out;
  for (int i = 0; i < 25; ++i) {
    const Eigen::Vector2d p(x(rng), y(rng));
    out.push_back({p, p, w(rng)});
  }
  for (int t = 0; t < 6; ++t) {
    Eigen::Vector2d p(x(rng), y(rng));
    for (int k = 0; k < 5; ++k) {
      const Eigen::Vector2d q = p + Eigen::Vector2d(x(rng) - p.x(), y(rng) - p.y()) * 0.3;
      out.push_back({p, q, w(rng)});
      p = q;
    }
  }
  // Along a cell edge and exactly through cell corners.
  const Eigen::Vector2d corner = spec.origin + Eigen::Vector2d(3, -2) * spec.cell_size;
  out.push_back({corner, corner + Eigen::Vector2d(4, 0) * spec.cell_size, 1.0});
  out.push_back({corner, corner + Eigen::Vector2d(3, -3) * spec.cell_size, 1.0});
  return out;
}

// The deposit rule by brute force: each segment sampled at many points, each sample leaving
// its share of weight × length (in cells) in the cell that holds it.
cv::Mat sampledDeposits(const GridSpec& spec, const std::vector<HistoryDeposit>& deposits) {
  constexpr int kSamples = 20000;
  cv::Mat cells = cv::Mat::zeros(spec.rows, spec.cols, CV_64F);
  const auto add = [&](const Eigen::Vector2d& p, double w) {
    const int c = static_cast<int>(std::floor((p.x() - spec.origin.x()) / spec.cell_size));
    const int r = static_cast<int>(std::floor((spec.origin.y() - p.y()) / spec.cell_size));
    if (r >= 0 && r < spec.rows && c >= 0 && c < spec.cols) cells.at<double>(r, c) += w;
  };
  for (const auto& d : deposits) {
    if (d.a == d.b) {
      add(d.a, d.weight);
      continue;
    }
    const double length_cells = (d.b - d.a).norm() / spec.cell_size;
    for (int k = 0; k < kSamples; ++k) {
      add(d.a + (k + 0.5) / kSamples * (d.b - d.a), d.weight * length_cells / kSamples);
    }
  }
  return cells;
}

TEST(HistoryDensity, DepositsMatchAFinelySampledTrack) {
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 5; ++trial) {
    const GridSpec spec = grid(23, 31, 50.0);
    const auto deposits = randomDeposits(spec, rng);
    const cv::Mat fast = depositedWeights(spec, deposits);
    const cv::Mat slow = sampledDeposits(spec, deposits);
    // Sampling misplaces at most one sample's share per cell edge crossed.
    double worst = 0.0;
    for (int r = 0; r < spec.rows; ++r) {
      for (int c = 0; c < spec.cols; ++c) {
        worst = std::max(worst, std::abs(fast.at<double>(r, c) - slow.at<double>(r, c)));
      }
    }
    EXPECT_LT(worst, 5e-3) << "trial " << trial;
    EXPECT_NEAR(cv::sum(fast)[0], cv::sum(slow)[0], 1e-3 * cv::sum(slow)[0]) << "trial " << trial;
  }
}

TEST(HistoryDensity, AStraightTrackLeavesItsLengthAndATrackAlongAnEdgeCountsOnce) {
  const GridSpec spec = grid(10, 10, 100.0);
  const Eigen::Vector2d a = spec.origin + Eigen::Vector2d(150.0, -450.0);
  const cv::Mat cells = depositedWeights(spec, {{a, a + Eigen::Vector2d(600.0, 0.0), 2.0}});
  EXPECT_NEAR(cv::sum(cells)[0], 2.0 * 6.0, 1e-12);
  EXPECT_NEAR(cells.at<double>(4, 1), 2.0 * 0.5, 1e-12);  // half a cell at the start
  EXPECT_NEAR(cells.at<double>(4, 3), 2.0, 1e-12);
  const Eigen::Vector2d edge = spec.origin + Eigen::Vector2d(200.0, -300.0);
  const cv::Mat on_edge = depositedWeights(spec, {{edge, edge + Eigen::Vector2d(300.0, 0.0), 1.0}});
  EXPECT_NEAR(cv::sum(on_edge)[0], 3.0, 1e-12);
}

// The density the map builder makes, against Eq. 1 summed literally over every cell pair.
TEST(HistoryDensity, KernelDensityMatchesANaiveSumOnRandomPointsAndTracks) {
  std::mt19937_64 rng(11);
  for (const double sigma_cells : {0.8, 2.5, 7.0}) {
    const GridSpec spec = grid(37, 41, 30.0);
    const auto deposits = randomDeposits(spec, rng);
    const cv::Mat cells = depositedWeights(spec, deposits);  // checked on its own above
    const double norm = 1.0 / (2.0 * M_PI * sigma_cells * sigma_cells);
    cv::Mat naive = cv::Mat::zeros(spec.rows, spec.cols, CV_64F);
    for (int i = 0; i < spec.rows; ++i) {
      for (int j = 0; j < spec.cols; ++j) {
        double sum = 0.0;
        for (int m = 0; m < spec.rows; ++m) {
          for (int n = 0; n < spec.cols; ++n) {
            const double w = cells.at<double>(m, n);
            if (w == 0.0) continue;
            const double d2 = double(i - m) * (i - m) + double(j - n) * (j - n);
            sum += w * norm * std::exp(-d2 / (2.0 * sigma_cells * sigma_cells));
          }
        }
        naive.at<double>(i, j) = sum;
      }
    }
    double peak = 0.0;
    cv::minMaxLoc(naive, nullptr, &peak);
    for (const BufferMethod method : {BufferMethod::Direct, BufferMethod::Fft}) {
      cv::Mat fast;
      gaussianBuffer(cells, sigma_cells, method).convertTo(fast, CV_64F);
      EXPECT_LT(cv::norm(fast, naive, cv::NORM_INF), 1e-5 * peak)
          << "σ " << sigma_cells << (method == BufferMethod::Fft ? " FFT" : " direct");
    }
  }
}

TEST(HistoryDensity, DecayHalvesTheWeightAtOneHalfLife) {
  const double h = 30.0 * 86400.0;
  EXPECT_DOUBLE_EQ(decayFactor(0.0, h), 1.0);
  EXPECT_DOUBLE_EQ(decayFactor(h, h), 0.5);
  EXPECT_DOUBLE_EQ(decayFactor(3.0 * h, h), 0.125);
  EXPECT_NEAR(decayFactor(0.5 * h, h), std::sqrt(0.5), 1e-15);
}

}  // namespace
}  // namespace deroa::mapbuild
