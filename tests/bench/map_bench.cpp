// SPDX-License-Identifier: MIT
// Gaussian buffer (Eq. 1): naive double sum vs separable direct vs separable FFT.
//   deroa_map_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <cmath>
#include <random>

#include <benchmark/benchmark.h>

#include "deroa/mapbuild/road_buffer.hpp"

namespace {

using deroa::mapbuild::BufferMethod;
using deroa::mapbuild::gaussianBuffer;

// A road mask with about `density` of its cells on roads (seeded, fixed).
cv::Mat randomRoads(int rows, int cols, double density) {
  std::mt19937_64 rng(42);
  cv::Mat mask = cv::Mat::zeros(rows, cols, CV_8U);
  const auto n = static_cast<long>(density * rows * cols);
  for (long k = 0; k < n; ++k) {
    mask.at<std::uint8_t>(static_cast<int>(rng() % rows), static_cast<int>(rng() % cols)) = 1;
  }
  return mask;
}

// Eq. 1 as written: for every cell, a sum over every road cell.
cv::Mat naiveEq1(const cv::Mat& mask, double sigma) {
  std::vector<cv::Point> roads;
  cv::findNonZero(mask, roads);
  cv::Mat out(mask.size(), CV_64F);
  const double norm = 1.0 / (2 * M_PI * sigma * sigma);
  for (int i = 0; i < mask.rows; ++i) {
    for (int j = 0; j < mask.cols; ++j) {
      double sum = 0.0;
      for (const auto& p : roads) {
        const double d2 = (i - p.y) * (i - p.y) + (j - p.x) * (j - p.x);
        sum += norm * std::exp(-d2 / (2 * sigma * sigma));
      }
      out.at<double>(i, j) = sum;
    }
  }
  return out;
}

// The paper-sized grid: 121 × 118 cells of 1 km, σ = 2.5 km (buffer radius 5 km).
void BM_PaperGridNaive(benchmark::State& state) {
  const cv::Mat mask = randomRoads(121, 118, 0.08);
  for (auto _ : state) benchmark::DoNotOptimize(naiveEq1(mask, 2.5));
  state.SetItemsProcessed(state.iterations() * mask.total());
}
BENCHMARK(BM_PaperGridNaive)->Unit(benchmark::kMillisecond);

void BM_PaperGridDirect(benchmark::State& state) {
  const cv::Mat mask = randomRoads(121, 118, 0.08);
  for (auto _ : state) benchmark::DoNotOptimize(gaussianBuffer(mask, 2.5, BufferMethod::Direct));
  state.SetItemsProcessed(state.iterations() * mask.total());
}
BENCHMARK(BM_PaperGridDirect)->Unit(benchmark::kMillisecond);

void BM_PaperGridFft(benchmark::State& state) {
  const cv::Mat mask = randomRoads(121, 118, 0.08);
  for (auto _ : state) benchmark::DoNotOptimize(gaussianBuffer(mask, 2.5, BufferMethod::Fft));
  state.SetItemsProcessed(state.iterations() * mask.total());
}
BENCHMARK(BM_PaperGridFft)->Unit(benchmark::kMillisecond);

// 1000 × 1000 cells, σ in cells as the argument: where direct stops paying.
void BM_MegaDirect(benchmark::State& state) {
  const cv::Mat mask = randomRoads(1000, 1000, 0.01);
  const double sigma = static_cast<double>(state.range(0)) / 2.0;
  for (auto _ : state) benchmark::DoNotOptimize(gaussianBuffer(mask, sigma, BufferMethod::Direct));
  state.SetItemsProcessed(state.iterations() * mask.total());
}
BENCHMARK(BM_MegaDirect)
    ->Arg(2)
    ->Arg(5)
    ->Arg(8)
    ->Arg(12)
    ->Arg(20)
    ->Arg(50)
    ->Unit(benchmark::kMillisecond);

void BM_MegaFft(benchmark::State& state) {
  const cv::Mat mask = randomRoads(1000, 1000, 0.01);
  const double sigma = static_cast<double>(state.range(0)) / 2.0;
  for (auto _ : state) benchmark::DoNotOptimize(gaussianBuffer(mask, sigma, BufferMethod::Fft));
  state.SetItemsProcessed(state.iterations() * mask.total());
}
BENCHMARK(BM_MegaFft)
    ->Arg(2)
    ->Arg(5)
    ->Arg(8)
    ->Arg(12)
    ->Arg(20)
    ->Arg(50)
    ->Arg(500)
    ->Unit(benchmark::kMillisecond);

// 10 000 × 10 000 cells, σ = 250 cells (2.5 km at 10 m): cells per second of the automatic path.
void BM_TenThousandSquared(benchmark::State& state) {
  const cv::Mat mask = randomRoads(10000, 10000, 0.001);
  for (auto _ : state) benchmark::DoNotOptimize(gaussianBuffer(mask, 250.0));
  state.SetItemsProcessed(state.iterations() * mask.total());
}
BENCHMARK(BM_TenThousandSquared)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
