// SPDX-License-Identifier: MIT
// geometry::toLonLat / fromLonLat (PROJ through OGR): the round trip map CRS → WGS 84 → map CRS
// lands in the same cell, the values agree with OSR's C API, and a map without a CRS is refused.
#include "deroa/geometry/crs_transform.hpp"

#include <random>

#include <gtest/gtest.h>

#include "deroa/geometry/error.hpp"
#include "deroa/geometry/grid_spec.hpp"

#include "export_test_support.hpp"

namespace deroa::test {
namespace {

geometry::GridSpec andorraSpec() {
  geometry::GridSpec spec;
  spec.origin = {371000.0, 4716000.0};
  spec.cell_size = 100.0;
  spec.rows = 180;
  spec.cols = 180;
  spec.crs_wkt = epsgWkt(32631);
  return spec;
}

TEST(CrsTransform, RoundTripOfRandomPointsLandsInTheSameCell) {
  const geometry::GridSpec spec = andorraSpec();
  std::mt19937_64 rng(4);
  std::vector<Eigen::Vector2d> xy;
  for (int i = 0; i < 2000; ++i) {
    xy.emplace_back(uniform(rng, spec.minX(), spec.maxX()), uniform(rng, spec.minY(), spec.maxY()));
  }
  for (int r : {0, spec.rows - 1}) {  // the four corner cells' centres too
    for (int c : {0, spec.cols - 1}) xy.push_back(geometry::cellCenter(spec, {r, c}));
  }
  const auto ll = geometry::toLonLat(xy, spec.crs_wkt);
  const auto back = geometry::fromLonLat(ll, spec.crs_wkt);
  ASSERT_EQ(back.size(), xy.size());
  for (std::size_t i = 0; i < xy.size(); ++i) {
    const auto a = geometry::cellAt(spec, xy[i]);
    const auto b = geometry::cellAt(spec, back[i]);
    ASSERT_TRUE(a && b);
    EXPECT_EQ(*a, *b) << "point " << i;
    EXPECT_LT((back[i] - xy[i]).norm(), 1e-6) << "point " << i << " [m]";
  }
}

TEST(CrsTransform, AgreesWithOsrAndUsesLongitudeLatitudeOrder) {
  const geometry::GridSpec spec = andorraSpec();
  const std::vector<Eigen::Vector2d> xy = {{380500.0, 4707000.0}, {371050.0, 4715950.0}};
  const auto ll = geometry::toLonLat(xy, spec.crs_wkt);
  const auto expected = lonLatByOsr(spec.crs_wkt, {{380500.0, 4707000.0}, {371050.0, 4715950.0}});
  for (std::size_t i = 0; i < xy.size(); ++i) {
    EXPECT_NEAR(ll[i].x(), expected[i][0], 1e-9);
    EXPECT_NEAR(ll[i].y(), expected[i][1], 1e-9);
  }
  // Andorra la Vella: about 1.52° E, 42.51° N.
  EXPECT_NEAR(ll[0].x(), 1.52, 0.05);
  EXPECT_NEAR(ll[0].y(), 42.51, 0.05);
}

TEST(CrsTransform, EmptyCrsIsAnInputErrorNamingTheSource) {
  try {
    geometry::toLonLat({{0.0, 0.0}}, "", "out/m/map.json");
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("out/m/map.json"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("no CRS"), std::string::npos) << e.what();
  }
  EXPECT_THROW(geometry::fromLonLat({{0.0, 0.0}}, "", "x"), InputError);
}

TEST(CrsTransform, UnusableCrsIsAnInputError) {
  EXPECT_THROW(geometry::toLonLat({{0.0, 0.0}}, "PROJCS[\"broken", "x"), InputError);
}

TEST(CrsTransform, EmptyInputGivesEmptyOutput) {
  EXPECT_TRUE(geometry::toLonLat({}, andorraSpec().crs_wkt).empty());
}

}  // namespace
}  // namespace deroa::test
