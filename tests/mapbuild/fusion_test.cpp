// SPDX-License-Identifier: MIT
#include "deroa/mapbuild/fusion.hpp"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "deroa/geometry/error.hpp"

#include "test_support.hpp"

namespace deroa::mapbuild {
namespace {

using geometry::GridSpec;
using geometry::Raster;

GridSpec smallGrid() {
  GridSpec spec;
  spec.origin = {500000, 4000000};
  spec.cell_size = 100;
  spec.rows = 13;
  spec.cols = 17;
  return spec;
}

void expectWeightError(const FusionWeights& w, const std::string& must_contain) {
  try {
    validateWeights(w, "configs/region.yaml");
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("configs/region.yaml"), std::string::npos) << msg;
    EXPECT_NE(msg.find(must_contain), std::string::npos) << msg;
  }
}

TEST(Fusion, WeightsNotSummingToOneAreAnInputError) {
  expectWeightError({0.5, 0.2, 0.2, 0.2}, "sum");
  expectWeightError({0.7, 0.1, 0.1, 0.0}, "sum");
  expectWeightError({0.0, 0.0, 0.0, 0.0}, "sum");
}

TEST(Fusion, NegativeOrNonFiniteWeightIsAnInputError) {
  expectWeightError({1.2, -0.2, 0.0, 0.0}, "flatness");  // sums to 1 but negative
  expectWeightError({0.5, 0.5, std::nan(""), 0.0}, "shelter");
  expectWeightError({0.5, 0.5, 0.0, std::numeric_limits<double>::infinity()}, "vegetation");
}

TEST(Fusion, ValidWeightsPass) {
  EXPECT_NO_THROW(validateWeights({0.7, 0.1, 0.1, 0.1}, "x"));
  EXPECT_NO_THROW(validateWeights({1.0, 0.0, 0.0, 0.0}, "x"));
  EXPECT_NO_THROW(validateWeights({0.25, 0.25, 0.25, 0.25}, "x"));
  EXPECT_NO_THROW(validateWeights(FusionWeights{}, "x"));  // the defaults
}

TEST(Fusion, ConstantLayersGiveTheConstantWeightedSum) {
  const GridSpec spec = smallGrid();
  const double c[4] = {0.4, 0.8, 0.25, 0.6};
  const Factors f{Raster<float>(spec, float(c[0])), Raster<float>(spec, float(c[1])),
                  Raster<float>(spec, float(c[2])), Raster<float>(spec, float(c[3]))};
  const Raster<std::uint8_t> none(spec, 0);
  for (const FusionWeights& w :
       {FusionWeights{0.7, 0.1, 0.1, 0.1}, FusionWeights{0.25, 0.25, 0.25, 0.25},
        FusionWeights{0.0, 1.0, 0.0, 0.0}}) {
    const auto prior = fuse(f, w, none);
    const double expected =
        w.road * c[0] + w.flatness * c[1] + w.shelter * c[2] + w.vegetation * c[3];
    for (int r = 0; r < spec.rows; ++r) {
      for (int col = 0; col < spec.cols; ++col) {
        ASSERT_NEAR(prior(r, col), expected, 1e-6);
      }
    }
  }
}

TEST(Fusion, RandomLayersMatchEq2AndObstacleCellsAreZero) {
  const GridSpec spec = smallGrid();
  std::mt19937_64 rng(17);
  Factors f{Raster<float>(spec), Raster<float>(spec), Raster<float>(spec), Raster<float>(spec)};
  Raster<std::uint8_t> obstacle(spec, 0);
  for (int r = 0; r < spec.rows; ++r) {
    for (int c = 0; c < spec.cols; ++c) {
      f.road_buffer(r, c) = float(test::uniform01(rng));
      f.flatness(r, c) = float(test::uniform01(rng));
      f.shelter(r, c) = float(test::uniform01(rng));
      f.vegetation(r, c) = float(test::uniform01(rng));
      obstacle(r, c) = test::uniform01(rng) < 0.2 ? 1 : 0;
    }
  }
  obstacle(0, 0) = 1;
  const FusionWeights w{0.55, 0.15, 0.2, 0.1};
  const auto prior = fuse(f, w, obstacle);
  for (int r = 0; r < spec.rows; ++r) {
    for (int c = 0; c < spec.cols; ++c) {
      if (obstacle(r, c)) {
        EXPECT_EQ(prior(r, c), 0.0f);
      } else {
        const double p = w.road * f.road_buffer(r, c) + w.flatness * f.flatness(r, c) +
                         w.shelter * f.shelter(r, c) + w.vegetation * f.vegetation(r, c);
        EXPECT_NEAR(prior(r, c), p, 1e-6);
        EXPECT_GE(prior(r, c), 0.0f);
        EXPECT_LE(prior(r, c), 1.0f);
      }
    }
  }
}

// Six random factors; the sum adds history and last_known with their weights, the product
// multiplies the factors raised to their weights and scales the best enterable cell to 1.
Factors randomFactors(const GridSpec& spec, std::mt19937_64& rng) {
  Factors f{Raster<float>(spec), Raster<float>(spec), Raster<float>(spec),
            Raster<float>(spec), Raster<float>(spec), Raster<float>(spec)};
  for (Raster<float>* layer :
       {&f.road_buffer, &f.flatness, &f.shelter, &f.vegetation, &f.history, &f.last_known}) {
    for (int r = 0; r < spec.rows; ++r) {
      for (int c = 0; c < spec.cols; ++c) (*layer)(r, c) = float(test::uniform01(rng));
    }
  }
  return f;
}

TEST(Fusion, TheSumAddsHistoryAndLastKnownWithTheirWeights) {
  const GridSpec spec = smallGrid();
  std::mt19937_64 rng(3);
  const Factors f = randomFactors(spec, rng);
  const FusionWeights w{0.3, 0.1, 0.05, 0.05, 0.2, 0.3};
  EXPECT_NO_THROW(validateWeights(w, "x"));
  const auto prior = fuse(f, w, Raster<std::uint8_t>(spec, 0));
  for (int r = 0; r < spec.rows; ++r) {
    for (int c = 0; c < spec.cols; ++c) {
      const double p = 0.3 * f.road_buffer(r, c) + 0.1 * f.flatness(r, c) + 0.05 * f.shelter(r, c) +
                       0.05 * f.vegetation(r, c) + 0.2 * f.history(r, c) + 0.3 * f.last_known(r, c);
      ASSERT_NEAR(prior(r, c), p, 1e-6);
    }
  }
}

TEST(Fusion, TheProductMatchesAHandComputation) {
  // By hand: weights road 0.6, flatness 0.2 (renormalized: 0.75, 0.25), last_known exponent 2.
  // Cell A: road 0.5, flatness 1, rings 1:   (0.75·0.5 + 0.25·1) · 1²   = 0.625
  // Cell B: road 1, flatness 0, rings 0.5:   (0.75·1 + 0.25·0) · 0.5²   = 0.1875
  // Cell C: road 0, flatness 0, rings 1:     0 (a cell no factor but the rings favours)
  // Cell D: the best by the factors, but an obstacle. Scaled by 1 / 0.625.
  GridSpec spec = smallGrid();
  spec.rows = 1;
  spec.cols = 4;
  Factors f{Raster<float>(spec, 0.0f), Raster<float>(spec, 0.0f), Raster<float>(spec, 0.0f),
            Raster<float>(spec, 0.0f), Raster<float>(spec, 0.0f), Raster<float>(spec, 0.0f)};
  const float road[4] = {0.5f, 1.0f, 0.0f, 1.0f}, flat[4] = {1.0f, 0.0f, 0.0f, 1.0f},
              rings[4] = {1.0f, 0.5f, 1.0f, 1.0f};
  for (int c = 0; c < 4; ++c) {
    f.road_buffer(0, c) = road[c];
    f.flatness(0, c) = flat[c];
    f.last_known(0, c) = rings[c];
  }
  Raster<std::uint8_t> obstacle(spec, 0);
  obstacle(0, 3) = 1;
  const FusionWeights w{0.6, 0.2, 0.0, 0.0, 0.0, 2.0};
  EXPECT_NO_THROW(validateWeights(w, "x", Combine::Product));  // need not sum to 1
  expectWeightError(w, "sum");                                 // as a sum they are refused
  const auto prior = fuse(f, w, obstacle, Combine::Product);
  EXPECT_NEAR(prior(0, 0), 1.0, 1e-6);
  EXPECT_NEAR(prior(0, 1), 0.1875 / 0.625, 1e-6);
  EXPECT_EQ(prior(0, 2), 0.0f);
  EXPECT_EQ(prior(0, 3), 0.0f);
}

TEST(Fusion, TheProductOfRandomLayersIsRingsTimesTheRenormalizedSum) {
  const GridSpec spec = smallGrid();
  std::mt19937_64 rng(29);
  const Factors f = randomFactors(spec, rng);
  const FusionWeights w{0.8, 0.3, 0.0, 0.1, 0.5, 1.0};
  const auto prior = fuse(f, w, Raster<std::uint8_t>(spec, 0), Combine::Product);
  cv::Mat expected(spec.rows, spec.cols, CV_64F);
  for (int r = 0; r < spec.rows; ++r) {
    for (int c = 0; c < spec.cols; ++c) {
      const double where = (0.8 * f.road_buffer(r, c) + 0.3 * f.flatness(r, c) +
                            0.1 * f.vegetation(r, c) + 0.5 * f.history(r, c)) /
                           1.7;
      expected.at<double>(r, c) = where * f.last_known(r, c);
    }
  }
  double best = 0.0;
  cv::minMaxLoc(expected, nullptr, &best);
  for (int r = 0; r < spec.rows; ++r) {
    for (int c = 0; c < spec.cols; ++c) {
      ASSERT_NEAR(prior(r, c), expected.at<double>(r, c) / best, 1e-5);
    }
  }
}

// Seven random factors: the six above and the prior layer.
Factors randomFactorsWithPrior(const GridSpec& spec, std::mt19937_64& rng) {
  Factors f = randomFactors(spec, rng);
  f.prior_layer = Raster<float>(spec);
  for (int r = 0; r < spec.rows; ++r) {
    for (int c = 0; c < spec.cols; ++c) f.prior_layer(r, c) = float(test::uniform01(rng));
  }
  return f;
}

TEST(Fusion, TheSumAddsThePriorLayerWithItsWeight) {
  const GridSpec spec = smallGrid();
  std::mt19937_64 rng(5);
  const Factors f = randomFactorsWithPrior(spec, rng);
  Raster<std::uint8_t> obstacle(spec, 0);
  obstacle(2, 3) = 1;
  const FusionWeights w{0.2, 0.1, 0.05, 0.05, 0.1, 0.1, 0.4};
  EXPECT_NO_THROW(validateWeights(w, "x"));
  const auto prior = fuse(f, w, obstacle);
  for (int r = 0; r < spec.rows; ++r) {
    for (int c = 0; c < spec.cols; ++c) {
      const double p = 0.2 * f.road_buffer(r, c) + 0.1 * f.flatness(r, c) + 0.05 * f.shelter(r, c) +
                       0.05 * f.vegetation(r, c) + 0.1 * f.history(r, c) +
                       0.1 * f.last_known(r, c) + 0.4 * f.prior_layer(r, c);
      ASSERT_NEAR(prior(r, c), obstacle(r, c) ? 0.0 : p, 1e-6) << r << "," << c;
    }
  }
  // Its weight counts toward the sum of 1.
  expectWeightError({0.7, 0.1, 0.1, 0.1, 0.0, 0.0, 0.2}, "prior 0.2");
  expectWeightError({0.7, 0.1, 0.1, 0.1, 0.0, 0.0, -0.1}, "weights.prior");
}

TEST(Fusion, ThePriorLayerAloneIsItselfInTheSum) {
  const GridSpec spec = smallGrid();
  std::mt19937_64 rng(6);
  Factors f = randomFactorsWithPrior(spec, rng);
  const auto prior = fuse(f, {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0}, Raster<std::uint8_t>(spec, 0));
  for (int r = 0; r < spec.rows; ++r) {
    for (int c = 0; c < spec.cols; ++c) ASSERT_EQ(prior(r, c), f.prior_layer(r, c));
  }
}

TEST(Fusion, TheProductRaisesThePriorLayerToItsWeight) {
  const GridSpec spec = smallGrid();
  std::mt19937_64 rng(31);
  const Factors f = randomFactorsWithPrior(spec, rng);
  Raster<std::uint8_t> obstacle(spec, 0);
  obstacle(4, 4) = 1;
  // Rings and prior layer with a where; prior layer and where; rings and prior layer only.
  for (const FusionWeights& w :
       {FusionWeights{0.8, 0.3, 0.0, 0.1, 0.5, 1.5, 0.7}, FusionWeights{0.5, 0.5, 0, 0, 0, 0, 2.0},
        FusionWeights{0, 0, 0, 0, 0, 1.0, 1.0}}) {
    EXPECT_NO_THROW(validateWeights(w, "x", Combine::Product));
    const auto prior = fuse(f, w, obstacle, Combine::Product);
    const double where_weight = w.road + w.flatness + w.shelter + w.vegetation + w.history;
    cv::Mat expected(spec.rows, spec.cols, CV_64F);
    for (int r = 0; r < spec.rows; ++r) {
      for (int c = 0; c < spec.cols; ++c) {
        double where = 1.0;
        if (where_weight > 0.0) {
          where = (w.road * f.road_buffer(r, c) + w.flatness * f.flatness(r, c) +
                   w.shelter * f.shelter(r, c) + w.vegetation * f.vegetation(r, c) +
                   w.history * f.history(r, c)) /
                  where_weight;
        }
        const double rings = w.last_known > 0.0 ? std::pow(f.last_known(r, c), w.last_known) : 1.0;
        const double layer = std::pow(f.prior_layer(r, c), w.prior);
        expected.at<double>(r, c) = obstacle(r, c) ? 0.0 : where * rings * layer;
      }
    }
    double best = 0.0;
    cv::minMaxLoc(expected, nullptr, &best);
    for (int r = 0; r < spec.rows; ++r) {
      for (int c = 0; c < spec.cols; ++c) {
        ASSERT_NEAR(prior(r, c), expected.at<double>(r, c) / best, 1e-5)
            << r << "," << c << " ω_p " << w.prior;
      }
    }
  }
}

}  // namespace
}  // namespace deroa::mapbuild
