// SPDX-License-Identifier: MIT
// paths.png: the legend lists every UAV in its own colour (and the faulty mark only when a UAV
// failed, each group of a mixed fleet), and the time marks sit on the tracks where the UAVs
// were at those minutes.
#include <gtest/gtest.h>

#include "deroa/planner/planner.hpp"

#include "picture_test_support.hpp"
#include "planner_test_support.hpp"
#include "render_paths.hpp"

namespace deroa::cli {
namespace {

planner::PlanningMap andorraMap(std::uint64_t seed) {
  const planner::PlanningMap random = planner::test::randomMap(40, 50, seed, 4, 1, 200.0);
  const geometry::GridSpec spec = test::andorraSpec(40, 50, 200.0);
  planner::PlanningMap map;
  map.prior = geometry::Raster<float>(spec, random.prior.mat().clone());
  map.obstacle = geometry::Raster<std::uint8_t>(spec, random.obstacle.mat().clone());
  return map;
}

planner::MissionConfig mission(int uavs, std::uint64_t seed) {
  planner::MissionConfig cfg = planner::test::smallConfig(uavs, seed);
  cfg.sensor_radius_m = 300.0;
  cfg.separation_m = 300.0;
  cfg.duration_s = 25.0 * 60.0;
  cfg.bases = {{375000.0 + 5000.0, 4712000.0 - 4000.0}};
  return cfg;
}

// The legend entry labelled `label`, or nullptr.
const std::pair<std::string, cv::Rect>* entry(const mapbuild::MapPicture& pic,
                                              const std::string& label) {
  for (const auto& e : pic.legend) {
    if (e.first == label) return &e;
  }
  return nullptr;
}

bool hasColour(const cv::Mat& image, const cv::Rect& r, const cv::Scalar& bgr) {
  for (int y = r.y; y < r.br().y; ++y) {
    for (int x = r.x; x < r.br().x; ++x) {
      const cv::Vec3b v = image.at<cv::Vec3b>(y, x);
      if (v == cv::Vec3b(static_cast<uchar>(bgr[0]), static_cast<uchar>(bgr[1]),
                         static_cast<uchar>(bgr[2]))) {
        return true;
      }
    }
  }
  return false;
}

TEST(PathsPicture, LegendListsEveryUavInItsColourAndTheFaultyMarkOnlyWhenOneFailed) {
  const planner::PlanningMap map = andorraMap(3);
  for (const bool fault : {false, true}) {
    planner::MissionConfig cfg = mission(7, 3);
    if (fault) {
      cfg.fault_mode = planner::FaultMode::Scheduled;
      cfg.scheduled_faults = {{2, 400.0}};
    }
    const planner::MissionResult result = planner::planMission(map, cfg);
    const mapbuild::MapPicture pic = pathsPicture(map, result, "test");
    SCOPED_TRACE(fault ? "with a fault" : "no fault");
    for (const auto& uav : result.uavs) {
      const auto* e = entry(pic, "UAV " + std::to_string(uav.id));
      ASSERT_NE(e, nullptr) << "UAV " << uav.id;
      EXPECT_TRUE(hasColour(pic.image, e->second, uavColor(uav.id))) << "UAV " << uav.id;
    }
    EXPECT_EQ(entry(pic, "faulty: where the UAV failed") != nullptr, fault);
    EXPECT_NE(entry(pic, "start"), nullptr);
    EXPECT_NE(entry(pic, "end"), nullptr);
    EXPECT_NE(entry(pic, "every 5 min of flight"), nullptr);  // 25 min: marks every 5 min
  }
}

TEST(PathsPicture, EachGroupOfAMixedFleetHasAnEntry) {
  const planner::PlanningMap map = andorraMap(5);
  planner::MissionConfig cfg = mission(3, 5);
  planner::VehicleGroup fast, slow;
  fast.name = "fast wings";
  fast.count = 1;
  fast.vehicle = planner::VehicleType::FixedWing;
  fast.speed_mps = 80.0 / 3.6;
  fast.altitude_m = 300.0;
  slow.name = "slow rotors";
  slow.count = 2;
  slow.speed_mps = 40.0 / 3.6;
  slow.altitude_m = 120.0;
  cfg.groups = {fast, slow};
  const planner::MissionResult result = planner::planMission(map, cfg);
  const mapbuild::MapPicture pic = pathsPicture(map, result, "test");
  EXPECT_NE(entry(pic, "fast wings (fixed-wing)"), nullptr);
  EXPECT_NE(entry(pic, "slow rotors (multirotor)"), nullptr);
  EXPECT_NE(entry(pic, "home base"), nullptr);
  for (int id = 1; id <= 3; ++id) EXPECT_NE(entry(pic, "UAV " + std::to_string(id)), nullptr);
}

TEST(PathsPicture, TimeMarksSitWhereTheUavWasAtThoseMinutes) {
  const planner::PlanningMap map = andorraMap(8);
  const planner::MissionResult result = planner::planMission(map, mission(1, 8));
  const mapbuild::MapPicture pic = pathsPicture(map, result, "test");
  const auto& track = result.uavs.front().track;
  const geometry::GridSpec& spec = map.prior.spec();
  int marks = 0;
  for (double t = 300.0; t < track.back().time_s; t += 300.0) {
    std::size_t k = 1;
    while (track[k].time_s < t) ++k;
    const double f = (t - track[k - 1].time_s) / (track[k].time_s - track[k - 1].time_s);
    const Eigen::Vector2d xy = track[k - 1].xy + f * (track[k].xy - track[k - 1].xy);
    // A mark is a white dot ringed in the UAV's colour: white at its centre.
    EXPECT_TRUE(test::isWhite(pic.image, pic.toPixel(spec, xy))) << "minute " << t / 60;
    ++marks;
  }
  EXPECT_GE(marks, 4);
}

}  // namespace
}  // namespace deroa::cli
