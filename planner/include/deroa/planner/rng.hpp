// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <cstdint>

namespace deroa::planner {

/// The planner's only random engine: MT19937-64, the engine the C++ standard fixes as
/// std::mt19937_64, so the same seed gives the same numbers on every platform (a test checks
/// them against std::mt19937_64). Written out because libstdc++'s state refresh branches on a
/// random bit of every word, which on x86-64 without -march costs a misprediction per draw
/// (about 5× the draw); here the bit selects the constant by a mask.
class Rng {
 public:
  using result_type = std::uint64_t;

  explicit Rng(std::uint64_t seed = 5489U) {
    state_[0] = seed;
    for (int i = 1; i < kN; ++i) {
      const std::uint64_t x = state_[static_cast<std::size_t>(i - 1)];
      state_[static_cast<std::size_t>(i)] =
          6364136223846793005ULL * (x ^ (x >> 62)) + static_cast<std::uint64_t>(i);
    }
  }

  result_type operator()() {
    if (index_ >= kN) {
      refill();
    }
    std::uint64_t y = state_[static_cast<std::size_t>(index_++)];
    y ^= (y >> 29) & 0x5555555555555555ULL;
    y ^= (y << 17) & 0x71D67FFFEDA60000ULL;
    y ^= (y << 37) & 0xFFF7EEE000000000ULL;
    return y ^ (y >> 43);
  }

  static constexpr result_type min() { return 0; }
  static constexpr result_type max() { return ~0ULL; }

 private:
  static constexpr int kN = 312;
  static constexpr int kM = 156;

  /// The next kN words of state (the standard's generation step, kN times).
  void refill() {
    auto twist = [](std::uint64_t upper, std::uint64_t lower, std::uint64_t far) {
      const std::uint64_t y = (upper & ~0x7FFFFFFFULL) | (lower & 0x7FFFFFFFULL);
      return far ^ (y >> 1) ^ ((0ULL - (y & 1ULL)) & 0xB5026F5AA96619E9ULL);
    };
    std::array<std::uint64_t, kN>& x = state_;
    for (int k = 0; k < kN - kM; ++k) {
      x[k] = twist(x[k], x[k + 1], x[k + kM]);
    }
    for (int k = kN - kM; k < kN - 1; ++k) {
      x[k] = twist(x[k], x[k + 1], x[k + kM - kN]);
    }
    x[kN - 1] = twist(x[kN - 1], x[0], x[kM - 1]);
    index_ = 0;
  }

  std::array<std::uint64_t, kN> state_{};
  int index_ = kN;
};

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
constexpr std::uint64_t kTargetStream = 1;           ///< simulated target positions
constexpr std::uint64_t kSensorStream = 2;           ///< simulated sensor reports
constexpr std::uint64_t kFaultStream = 3;            ///< random failure times
constexpr std::uint64_t kAllocationStream = 4;       ///< k-means++ seeds of the area allocation
constexpr std::uint64_t kTargetMotionStream = 5;     ///< simulated targets' moves
constexpr std::uint64_t kUavStreamBase = 100;        ///< + UAV index: each UAV's optimizer
constexpr std::uint64_t kFlightStreamBase = 100000;  ///< + UAV index: deroa fly's position noise
constexpr std::uint64_t kFlightFailureStreamBase = 200000;  ///< + UAV index: its random failure

/// SplitMix64 finalizer: derives independent stream seeds from (seed, stream id).
inline std::uint64_t mixSeed(std::uint64_t seed, std::uint64_t stream) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ULL * (stream + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

}  // namespace deroa::planner
