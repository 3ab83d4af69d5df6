// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <random>

namespace deroa::planner {

/// The planner's only random engine. Its output sequence is fixed by the C++ standard, so the
/// same seed gives the same numbers on every platform.
using Rng = std::mt19937_64;

/// A uniform double in [0, 1) from the top 53 bits of one engine draw. Written by hand because
/// std::uniform_real_distribution is implementation-defined across standard libraries.
inline double uniform01(Rng& rng) {
  return static_cast<double>(rng() >> 11) * (1.0 / 9007199254740992.0);  // 2^-53
}

/// A uniform integer in [0, n) for n ≥ 1 (multiply-shift on 32 bits; bias < n / 2^32).
inline int uniformIndex(Rng& rng, int n) {
  const std::uint64_t r = rng() >> 32;
  return static_cast<int>((r * static_cast<std::uint64_t>(n)) >> 32);
}

/// Stream ids for mixSeed: each random process of a mission has its own engine, so changing
/// one (e.g. the number of targets) does not shift the others.
constexpr std::uint64_t kTargetStream = 1;     ///< simulated target positions
constexpr std::uint64_t kSensorStream = 2;     ///< simulated sensor reports
constexpr std::uint64_t kFaultStream = 3;      ///< random failure times
constexpr std::uint64_t kAllocationStream = 4;  ///< k-means++ seeds of the area allocation
constexpr std::uint64_t kUavStreamBase = 100;  ///< + UAV index: each UAV's optimizer

/// SplitMix64 finalizer: derives independent stream seeds from (seed, stream id).
inline std::uint64_t mixSeed(std::uint64_t seed, std::uint64_t stream) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ULL * (stream + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

}  // namespace deroa::planner
