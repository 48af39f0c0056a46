// The placements CSV: columns by name in any order, defaults for the
// optional ones, and errors that name the line and the column.
#include <gtest/gtest.h>

#include "calibration/placement.hpp"

namespace percept::calibration {
namespace {

std::string error_of(const std::string& csv) {
  try {
    parse_placements(csv, "map.csv");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "(parsed)";
}

TEST(Placements, ColumnsAreFoundByNameAndOptionalOnesDefault) {
  const auto p = parse_placements(
      "dist_cm,angle_deg,extra,tilt_deg,box_x_px,box_y_px,box_w_px,box_h_px,image\r\n"
      "40,-8,x,35,100,200,20,30,cal/a.png\r\n"
      "\n"
      "55.5,16.5,,50,10,20,8,6,\n",
      "map.csv");
  ASSERT_EQ(p.size(), 2u);
  EXPECT_DOUBLE_EQ(p[0].truth.range_cm, 40);
  EXPECT_DOUBLE_EQ(p[0].truth.bearing_deg, -8);
  EXPECT_DOUBLE_EQ(p[0].seen.tilt_deg, 35);
  EXPECT_DOUBLE_EQ(p[0].seen.pan_deg, 0) << "no pan column: the head straight";
  EXPECT_DOUBLE_EQ(p[0].seen.centroid.x, 110) << "no centroid: the box's centre";
  EXPECT_DOUBLE_EQ(p[0].seen.centroid.y, 215);
  EXPECT_EQ(p[0].image, "cal/a.png");
  EXPECT_EQ(p[1].image, "");
  EXPECT_DOUBLE_EQ(p[1].seen.box.height, 6);
}

TEST(Placements, PanAndCentroidAreReadWhenGiven) {
  const auto p = parse_placements(
      "tilt_deg,pan_deg,angle_deg,dist_cm,centroid_x_px,centroid_y_px,box_x_px,box_y_px,box_w_px,box_h_px\n"
      "20,-15,3,60,111.5,222.25,100,200,20,30\n",
      "m");
  ASSERT_EQ(p.size(), 1u);
  EXPECT_DOUBLE_EQ(p[0].seen.pan_deg, -15);
  EXPECT_DOUBLE_EQ(p[0].seen.centroid.x, 111.5);
  EXPECT_DOUBLE_EQ(p[0].seen.centroid.y, 222.25);
}

TEST(Placements, BadRowsAreRefusedNamingLineAndColumn) {
  const std::string header = "tilt_deg,angle_deg,dist_cm,box_x_px,box_y_px,box_w_px,box_h_px\n";
  EXPECT_EQ(error_of(header + "35,0,40,1,2,3,4\n35,zero,40,1,2,3,4\n"), "map.csv:3: angle_deg 'zero' is not a number");
  EXPECT_EQ(error_of(header + "35,0,40,1,2,3\n"), "map.csv:2: no box_h_px");
  EXPECT_EQ(error_of(header + "35,0,40,1,2,0,4\n"), "map.csv:2: the box is empty");
  EXPECT_EQ(error_of(header + "35,0,-4,1,2,3,4\n"), "map.csv:2: dist_cm must be positive");
  EXPECT_EQ(error_of(header + "35,0,40,1,2,3,inf\n"), "map.csv:2: box_h_px 'inf' is not a number");
  EXPECT_EQ(error_of(header + "35,0,40e,1,2,3,4\n"), "map.csv:2: dist_cm '40e' is not a number");
  EXPECT_EQ(error_of(""), "map.csv: empty (a header line is required)");
  EXPECT_EQ(error_of("angle_deg\n5\n"), "map.csv:2: no tilt_deg");
}

TEST(Placements, AMissingFileIsNamed) {
  EXPECT_THROW(read_placements("/nonexistent/calibration.csv"), std::runtime_error);
}

}  // namespace
}  // namespace percept::calibration
