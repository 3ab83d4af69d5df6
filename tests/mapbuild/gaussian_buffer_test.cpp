// SPDX-License-Identifier: MIT
// Eq. 1 of the DEROA paper against its naive double sum.
#include <cmath>

#include <gtest/gtest.h>

#include "deroa/mapbuild/road_buffer.hpp"

#include "test_support.hpp"

namespace deroa::mapbuild {
namespace {

// A seeded random road mask: scattered road cells, a random walk, and roads on the edges.
cv::Mat randomRoadMask(int rows, int cols, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  cv::Mat mask = cv::Mat::zeros(rows, cols, CV_8U);
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      if (test::uniform01(rng) < 0.04) mask.at<std::uint8_t>(r, c) = 1;
    }
  }
  int r = test::uniformInt(rng, 0, rows - 1), c = test::uniformInt(rng, 0, cols - 1);
  for (int k = 0; k < 3 * (rows + cols); ++k) {
    mask.at<std::uint8_t>(r, c) = 1;
    r = std::clamp(r + test::uniformInt(rng, -1, 1), 0, rows - 1);
    c = std::clamp(c + test::uniformInt(rng, -1, 1), 0, cols - 1);
  }
  switch (seed % 3) {  // roads along the edges
    case 0:
      mask.row(0).setTo(1);
      mask.col(cols - 1).setTo(1);
      break;
    case 1:
      mask.row(rows - 1).setTo(1);
      mask.col(0).setTo(1);
      break;
    default:
      mask.at<std::uint8_t>(0, 0) = mask.at<std::uint8_t>(rows - 1, cols - 1) = 1;
      mask.at<std::uint8_t>(0, cols - 1) = mask.at<std::uint8_t>(rows - 1, 0) = 1;
  }
  return mask;
}

// Eq. 1 literally: p(i,j) = Σ_(m,n)∈Ω 1/(2πσ²) exp(−((i−m)²+(j−n)²)/(2σ²)).
cv::Mat naiveEq1(const cv::Mat& mask, double sigma) {
  std::vector<std::pair<int, int>> roads;
  for (int m = 0; m < mask.rows; ++m) {
    for (int n = 0; n < mask.cols; ++n) {
      if (mask.at<std::uint8_t>(m, n)) roads.emplace_back(m, n);
    }
  }
  cv::Mat out(mask.rows, mask.cols, CV_64F);
  const double norm = 1.0 / (2.0 * M_PI * sigma * sigma);
  for (int i = 0; i < mask.rows; ++i) {
    for (int j = 0; j < mask.cols; ++j) {
      double sum = 0.0;
      for (const auto& [m, n] : roads) {
        const double d2 = double(i - m) * (i - m) + double(j - n) * (j - n);
        sum += norm * std::exp(-d2 / (2.0 * sigma * sigma));
      }
      out.at<double>(i, j) = sum;
    }
  }
  return out;
}

double maxOf(const cv::Mat& m) {
  double hi = 0;
  cv::minMaxLoc(m, nullptr, &hi);
  return hi;
}

const double kSigmas[] = {0.6, 1.5, 3.0, 7.0, 15.0};

TEST(GaussianBuffer, DirectMatchesNaiveEq1OnRandomMasks) {
  int seed = 0;
  for (const auto& size : {cv::Size(53, 37), cv::Size(29, 41), cv::Size(64, 8)}) {
    for (double sigma : kSigmas) {
      const cv::Mat mask = randomRoadMask(size.height, size.width, 100 + seed++);
      const cv::Mat expected = naiveEq1(mask, sigma);
      const cv::Mat got = gaussianBuffer(mask, sigma, BufferMethod::Direct);
      ASSERT_EQ(got.type(), CV_64F);
      ASSERT_EQ(got.size(), mask.size());
      const double hi = maxOf(expected);
      for (int i = 0; i < mask.rows; ++i) {
        for (int j = 0; j < mask.cols; ++j) {
          const double a = got.at<double>(i, j), b = expected.at<double>(i, j);
          ASSERT_LE(std::abs(a - b), 1e-9 * std::abs(b) + 1e-15 * hi)
              << "σ " << sigma << ", " << size << ", cell (" << i << "," << j << "): direct " << a
              << ", naive " << b;
        }
      }
    }
  }
}

TEST(GaussianBuffer, FftMatchesNaiveEq1ToOneMillionthOfTheMaximum) {
  int seed = 50;
  for (const auto& size : {cv::Size(53, 37), cv::Size(29, 41), cv::Size(64, 8)}) {
    for (double sigma : kSigmas) {
      const cv::Mat mask = randomRoadMask(size.height, size.width, 100 + seed++);
      const cv::Mat expected = naiveEq1(mask, sigma);
      cv::Mat got;
      gaussianBuffer(mask, sigma, BufferMethod::Fft).convertTo(got, CV_64F);
      ASSERT_EQ(got.size(), mask.size());
      const double hi = maxOf(expected);
      double worst = 0;
      for (int i = 0; i < mask.rows; ++i) {
        for (int j = 0; j < mask.cols; ++j) {
          worst = std::max(worst, std::abs(got.at<double>(i, j) - expected.at<double>(i, j)));
        }
      }
      EXPECT_LE(worst, 1e-6 * hi) << "σ " << sigma << ", " << size;
    }
  }
}

// Long signals are where single-precision FFT error grows (log n): a 3000-cell row direction,
// sparse roads, σ = 40 cells.
TEST(GaussianBuffer, FftMatchesNaiveEq1OnALongGrid) {
  cv::Mat mask = cv::Mat::zeros(60, 3000, CV_8U);
  std::uint64_t state = 12345;
  for (int k = 0; k < 200; ++k) {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    mask.at<std::uint8_t>(static_cast<int>((state >> 33) % 60),
                          static_cast<int>((state >> 13) % 3000)) = 1;
  }
  const double sigma = 40.0;
  const cv::Mat expected = naiveEq1(mask, sigma);
  cv::Mat got;
  gaussianBuffer(mask, sigma, BufferMethod::Fft).convertTo(got, CV_64F);
  const double hi = maxOf(expected);
  double worst = 0;
  for (int i = 0; i < mask.rows; ++i) {
    for (int j = 0; j < mask.cols; ++j) {
      worst = std::max(worst, std::abs(got.at<double>(i, j) - expected.at<double>(i, j)));
    }
  }
  EXPECT_LE(worst, 1e-6 * hi);
}

TEST(GaussianBuffer, AutoMatchesNaiveEq1) {
  const cv::Mat mask = randomRoadMask(37, 53, 7);
  for (double sigma : kSigmas) {
    const cv::Mat expected = naiveEq1(mask, sigma);
    cv::Mat got;
    gaussianBuffer(mask, sigma).convertTo(got, CV_64F);
    EXPECT_LE(cv::norm(got, expected, cv::NORM_INF), 1e-6 * maxOf(expected)) << "σ " << sigma;
  }
}

TEST(GaussianBuffer, CropReturnsExactlyTheSubBlockOfTheFullResult) {
  const cv::Mat mask = randomRoadMask(37, 53, 11);
  const cv::Rect crops[] = {cv::Rect(5, 7, 20, 11), cv::Rect(0, 0, 53, 1), cv::Rect(52, 0, 1, 37),
                            cv::Rect(10, 30, 43, 7)};
  for (BufferMethod method : {BufferMethod::Direct, BufferMethod::Fft}) {
    for (double sigma : {1.5, 7.0}) {
      const cv::Mat full = gaussianBuffer(mask, sigma, method);
      for (const cv::Rect& crop : crops) {
        const cv::Mat part = gaussianBuffer(mask, sigma, method, crop);
        ASSERT_EQ(part.size(), crop.size());
        EXPECT_EQ(cv::norm(part, full(crop), cv::NORM_INF), 0.0)
            << (method == BufferMethod::Direct ? "direct" : "fft") << ", σ " << sigma << ", crop "
            << crop;
      }
    }
  }
}

TEST(GaussianBuffer, IsolatedRoadCellGivesThePeakAndDecaysWithDistance) {
  cv::Mat mask = cv::Mat::zeros(41, 41, CV_8U);
  mask.at<std::uint8_t>(20, 20) = 1;
  const double sigma = 2.5;
  const cv::Mat p = gaussianBuffer(mask, sigma, BufferMethod::Direct);
  EXPECT_NEAR(p.at<double>(20, 20), 1.0 / (2 * M_PI * sigma * sigma), 1e-15);
  EXPECT_NEAR(p.at<double>(20, 25) / p.at<double>(20, 20), std::exp(-25.0 / (2 * sigma * sigma)),
              1e-12);
  EXPECT_NEAR(p.at<double>(23, 24), p.at<double>(24, 23), 1e-18);  // isotropic
}

TEST(GaussianBuffer, AutoPicksDirectForSmallSigmaAndFftForLarge) {
  // Short kernels: direct, whatever the grid size.
  EXPECT_EQ(autoBufferMethod(0.6, 10000, 10000), BufferMethod::Direct);
  EXPECT_EQ(autoBufferMethod(0.5, 2000, 3000), BufferMethod::Direct);
  // Long kernels on big grids: FFT (the paper-sized 10 000² grid with σ = 250 cells).
  EXPECT_EQ(autoBufferMethod(250.0, 10000, 10000), BufferMethod::Fft);
  EXPECT_EQ(autoBufferMethod(15.0, 2000, 2000), BufferMethod::Fft);
  EXPECT_EQ(autoBufferMethod(7.0, 5000, 5000), BufferMethod::Fft);
  // Monotone in σ on a fixed grid: once Fft, always Fft for larger σ.
  bool fft = false;
  for (double s = 0.1; s < 300; s *= 1.1) {
    const bool now = autoBufferMethod(s, 2000, 2000) == BufferMethod::Fft;
    EXPECT_TRUE(now || !fft) << "σ " << s;
    fft = now;
  }
  EXPECT_TRUE(fft);
}

}  // namespace
}  // namespace deroa::mapbuild
