// SPDX-License-Identifier: MIT
// The furniture of a map picture: the scale bar stands for its length at the grid's metres per
// pixel, the north arrow points to true north (the meridian convergence of a transverse
// Mercator zone, from its formula), the ticks sit where their coordinates are, and the legend
// draws every entry.
#include <cmath>

#include <gtest/gtest.h>

#include "deroa/geometry/crs_transform.hpp"
#include "deroa/mapbuild/preview.hpp"

#include "picture_test_support.hpp"

namespace deroa::mapbuild {
namespace {

MapPicture picture(const geometry::GridSpec& spec) {
  geometry::Raster<float> p(spec, 0.3F), obstacle(spec, 0.0F);
  return renderProbability(p, obstacle, "test map");
}

double metresPerPixel(const MapPicture& pic, const geometry::GridSpec& spec) {
  return spec.cell_size / pic.scale;
}

bool isRoundLength(double metres) {
  const double decade = std::pow(10.0, std::floor(std::log10(metres) + 1e-9));
  const double f = metres / decade;
  return std::abs(f - 1.0) < 1e-9 || std::abs(f - 2.0) < 1e-9 || std::abs(f - 5.0) < 1e-9;
}

TEST(MapPicture, ScaleBarLengthMatchesTheMetresPerPixel) {
  for (const auto& [rows, cols, cell] :
       {std::tuple{90, 120, 100.0}, std::tuple{120, 120, 30.0}, std::tuple{40, 700, 250.0},
        std::tuple{2000, 1500, 10.0}}) {
    const geometry::GridSpec spec = test::andorraSpec(rows, cols, cell);
    const MapPicture pic = picture(spec);
    const MapPicture::ScaleBar& s = pic.scale_bar;
    SCOPED_TRACE(std::to_string(rows) + " x " + std::to_string(cols) + " of " +
                 std::to_string(cell) + " m");
    EXPECT_TRUE(isRoundLength(s.metres)) << s.metres;
    EXPECT_LE(s.metres, spec.width() / 4.0 + 1e-9);
    EXPECT_GT(s.metres, spec.width() / 10.0);
    EXPECT_NEAR(s.bar.width * metresPerPixel(pic, spec), s.metres, metresPerPixel(pic, spec));
    // Drawn as it is recorded: black from its first pixel, white in its second quarter, its
    // frame at its last pixel, nothing beyond.
    const int y = s.bar.y + s.bar.height / 2;
    EXPECT_TRUE(test::isDark(pic.image, {s.bar.x + 1, y}));
    EXPECT_TRUE(test::isWhite(pic.image, {s.bar.x + s.bar.width * 3 / 8, y}));
    EXPECT_TRUE(test::isDark(pic.image, {s.bar.x + s.bar.width - 1, y}));
    EXPECT_TRUE(test::isWhite(pic.image, {s.bar.x + s.bar.width + 2, y}));
  }
}

TEST(MapPicture, NorthArrowPointsToTrueNorth) {
  const geometry::GridSpec spec = test::andorraSpec(90, 120, 100.0);
  const MapPicture pic = picture(spec);
  ASSERT_TRUE(pic.north.true_north);
  // Meridian convergence of a transverse Mercator zone: γ = atan(tan(λ − λ0)·sin φ), grid north
  // east of true north where γ > 0; the arrow is turned from grid north by −γ.
  const Eigen::Vector2d centre(spec.minX() + spec.width() / 2, spec.minY() + spec.height() / 2);
  const Eigen::Vector2d ll = geometry::toLonLat({centre}, spec.crs_wkt).front();
  const double deg = M_PI / 180.0;
  const double gamma = std::atan(std::tan((ll.x() - 3.0) * deg) * std::sin(ll.y() * deg)) / deg;
  EXPECT_NEAR(pic.north.grid_angle_deg, -gamma, 0.01);
  EXPECT_GT(pic.north.grid_angle_deg, 0.5);  // west of 3° E: true north is east of grid north
  // The arrow as drawn points that way, and its shaft is ink.
  const cv::Point d = pic.north.tip - pic.north.tail;
  EXPECT_NEAR(std::atan2(d.x, -d.y) / deg, pic.north.grid_angle_deg, 4.0);
  EXPECT_GT(std::hypot(d.x, d.y), 20.0);
  EXPECT_TRUE(test::isDark(pic.image, (pic.north.tip + pic.north.tail) / 2));
}

TEST(MapPicture, WithoutACrsTheArrowIsGridNorthAndNoLatitudeIsTicked) {
  geometry::GridSpec spec = test::andorraSpec(60, 80, 100.0);
  spec.crs_wkt.clear();
  const MapPicture pic = picture(spec);
  EXPECT_FALSE(pic.north.true_north);
  EXPECT_EQ(pic.north.grid_angle_deg, 0.0);
  EXPECT_EQ(pic.north.tip.x, pic.north.tail.x);
  EXPECT_LT(pic.north.tip.y, pic.north.tail.y);
  for (const auto& t : pic.ticks) {
    EXPECT_TRUE(t.axis == MapPicture::Tick::Axis::X || t.axis == MapPicture::Tick::Axis::Y);
  }
}

TEST(MapPicture, TicksSitWhereTheirCoordinatesAre) {
  const geometry::GridSpec spec = test::andorraSpec(90, 120, 100.0);
  const MapPicture pic = picture(spec);
  const double m_px = metresPerPixel(pic, spec);
  const int map_bottom = static_cast<int>(pic.offset.y + spec.rows * pic.scale);
  const int map_right = static_cast<int>(pic.offset.x + spec.cols * pic.scale);
  int counts[4] = {0, 0, 0, 0};
  double step[4] = {0, 0, 0, 0}, last[4] = {0, 0, 0, 0};
  for (const MapPicture::Tick& t : pic.ticks) {
    const int a = static_cast<int>(t.axis);
    if (counts[a] == 1) step[a] = std::abs(t.value - last[a]);
    if (counts[a] > 1) {
      EXPECT_NEAR(std::abs(t.value - last[a]), step[a], 1e-9 * step[a]);
    }
    last[a] = t.value;
    ++counts[a];
    switch (t.axis) {
      case MapPicture::Tick::Axis::X:
        EXPECT_NEAR(t.pixel, pic.offset.x + (t.value - spec.minX()) / m_px, 1.0);
        EXPECT_TRUE(test::isDark(pic.image, {t.pixel, map_bottom + 3}));
        break;
      case MapPicture::Tick::Axis::Y:
        EXPECT_NEAR(t.pixel, pic.offset.y + (spec.maxY() - t.value) / m_px, 1.0);
        EXPECT_TRUE(test::isDark(pic.image, {static_cast<int>(pic.offset.x) - 3, t.pixel}));
        break;
      case MapPicture::Tick::Axis::Lon: {  // along the top edge
        const Eigen::Vector2d xy(spec.minX() + (t.pixel - pic.offset.x) * m_px, spec.maxY());
        const Eigen::Vector2d ll = geometry::toLonLat({xy}, spec.crs_wkt).front();
        const Eigen::Vector2d next =
            geometry::toLonLat({xy + Eigen::Vector2d(m_px, 0)}, spec.crs_wkt).front();
        EXPECT_NEAR(ll.x(), t.value, std::abs(next.x() - ll.x()));  // within a pixel
        EXPECT_TRUE(test::isDark(pic.image, {t.pixel, static_cast<int>(pic.offset.y) - 3}));
        break;
      }
      case MapPicture::Tick::Axis::Lat: {  // along the right edge
        const Eigen::Vector2d xy(spec.maxX(), spec.maxY() - (t.pixel - pic.offset.y) * m_px);
        const Eigen::Vector2d ll = geometry::toLonLat({xy}, spec.crs_wkt).front();
        const Eigen::Vector2d next =
            geometry::toLonLat({xy - Eigen::Vector2d(0, m_px)}, spec.crs_wkt).front();
        EXPECT_NEAR(ll.y(), t.value, std::abs(next.y() - ll.y()));
        EXPECT_TRUE(test::isDark(pic.image, {map_right + 3, t.pixel}));
        break;
      }
    }
  }
  for (const int n : counts) EXPECT_GE(n, 2);
  EXPECT_GE(counts[0], 4);  // about every 120 px over a 900 px map
}

TEST(MapPicture, LegendDrawsEveryEntryBelowTheMapGrowingThePicture) {
  const geometry::GridSpec spec = test::andorraSpec(50, 60, 100.0);
  MapPicture pic = picture(spec);
  const int rows_before = pic.image.rows;
  std::vector<LegendEntry> entries;
  for (int k = 1; k <= 60; ++k) {
    entries.push_back(boxEntry("entry " + std::to_string(k), {0, 0, 200}));
  }
  drawLegend(pic, entries);
  ASSERT_EQ(pic.legend.size(), entries.size());
  EXPECT_GT(pic.image.rows, rows_before);  // 60 entries need several rows
  for (std::size_t k = 0; k < entries.size(); ++k) {
    EXPECT_EQ(pic.legend[k].first, entries[k].label);
    const cv::Rect& r = pic.legend[k].second;
    ASSERT_TRUE(cv::Rect(0, 0, pic.image.cols, pic.image.rows).contains(r.br() - cv::Point(1, 1)));
    EXPECT_GT(r.y, pic.offset.y + spec.rows * pic.scale);  // under the map
    const cv::Vec3b mid = pic.image.at<cv::Vec3b>((r.tl() + r.br()) / 2);
    EXPECT_EQ(mid, cv::Vec3b(0, 0, 200)) << entries[k].label;
  }
}

}  // namespace
}  // namespace deroa::mapbuild
