// Eq. 7-11 at known pixels.
#include <cmath>

#include <gtest/gtest.h>

#include "freespace/screen_to_floor.hpp"

namespace percept::freespace {
namespace {

TEST(ScreenToFloor, TheImagesEdgesLandOnTheMeasuredDistances) {
  FloorDistances d;
  d.height_cm = 30;
  d.blind_cm = 30;      // alpha = 45 degrees
  d.length_cm = 60;     // theta = atan(30 / 90)
  d.half_width_cm = 90; // beta = 45 degrees
  const ScreenToFloor s(d, {640, 480});
  EXPECT_NEAR(s.alpha(), M_PI / 4, 1e-12);
  EXPECT_NEAR(s.theta(), std::atan(30.0 / 90), 1e-12);
  EXPECT_NEAR(s.beta(), M_PI / 4, 1e-12);
  EXPECT_NEAR(s.floor_of({320, 480})->y, 30, 1e-9);  // bottom: blind_y
  EXPECT_NEAR(s.floor_of({320, 0})->y, 90, 1e-9);    // top: blind_y + length_y
  EXPECT_NEAR(s.floor_of({320, 0})->x, 0, 1e-9);
  EXPECT_NEAR(s.floor_of({0, 0})->x, 90, 1e-9);      // top left: length_x, to the left
  EXPECT_NEAR(s.floor_of({640, 0})->x, -90, 1e-9);
  // Half way down, the depression is half way between theta and alpha (eq. 10).
  EXPECT_NEAR(s.floor_of({320, 240})->y, 30 / std::tan((M_PI / 4 + std::atan(30.0 / 90)) / 2), 1e-9);
  EXPECT_FALSE(s.floor_of({-1, 10}));
}

TEST(ScreenToFloor, HalfTheRobotsLengthIsAdded) {
  FloorDistances d;
  d.robot_cm = 18;
  const ScreenToFloor s(d, {640, 480});
  FloorDistances bare = d;
  bare.robot_cm = 0;
  EXPECT_NEAR(s.floor_of({100, 300})->y - ScreenToFloor(bare, {640, 480}).floor_of({100, 300})->y, 9, 1e-9);
}

TEST(ScreenToFloor, MeasuredDistancesAreReadOffThreePoints) {
  const FloorDistances d = measured_distances(26, {0, 40}, {1, 190}, {85, 188});
  EXPECT_EQ(d.blind_cm, 40);
  EXPECT_EQ(d.length_cm, 150);
  EXPECT_EQ(d.half_width_cm, 85);
}

}  // namespace
}  // namespace percept::freespace
