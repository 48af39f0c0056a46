#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "render/renderer.hpp"
#include "vision/detector/ground_prior.hpp"
#include "vision/detector/marker_windows.hpp"
#include "vision/haar/cascade_trainer.hpp"

namespace percept::vision {
namespace {

// A Cb plane at neutral and a grey plane of the carpet's brightness, with
// a robot's top face (grey 85, neutral) holding a yellow marker (Cb 70,
// an ellipse twice as wide as tall) at `centre`.
struct Planes {
  cv::Mat cb = cv::Mat(480, 640, CV_8UC1, cv::Scalar(128));
  cv::Mat grey = cv::Mat(480, 640, CV_8UC1, cv::Scalar(115));
  void robot_top(cv::Point centre, cv::Size marker_half) {
    const cv::Size face(marker_half.width * 2, marker_half.height * 2);
    cv::ellipse(grey, centre, face, 0, 0, 360, cv::Scalar(85), cv::FILLED);
    cv::ellipse(cb, centre, marker_half, 0, 0, 360, cv::Scalar(70), cv::FILLED);
  }
};

// A blue marker seen nearly edge-on, two rows tall across two half-size
// rows (odd first row): averaged with the face round it, each half-size
// row falls under the colour threshold, so marker_regions misses it;
// thin_marker_regions, any of four pixels, finds it. A marker
// marker_regions finds is not found again; a yellow line is not sought.
TEST(MarkerWindows, AThinMarkerMissedAtHalfSizeIsFoundByAnyOfItsFourPixels) {
  Planes p;
  cv::ellipse(p.grey, {300, 201}, {40, 10}, 0, 0, 360, cv::Scalar(60), cv::FILLED);  // the top face, dark
  p.cb(cv::Rect(280, 201, 32, 2)).setTo(180);
  EXPECT_TRUE(marker_regions(p.cb, p.grey).empty());
  FrameChannels planes = FrameChannels::of_planes(p.grey, {}, p.cb);
  const auto thin = thin_marker_regions(planes, marker_regions(planes));
  ASSERT_EQ(thin.size(), 1u);
  EXPECT_NEAR(thin[0].x, 280, 2);
  EXPECT_NEAR(thin[0].width, 32, 3);
  EXPECT_LE(thin[0].height, 4);

  Planes whole;  // a blue marker seen from above
  cv::ellipse(whole.grey, {200, 150}, {40, 16}, 0, 0, 360, cv::Scalar(85), cv::FILLED);
  cv::ellipse(whole.cb, {200, 150}, {20, 8}, 0, 0, 360, cv::Scalar(190), cv::FILLED);
  FrameChannels whole_planes = FrameChannels::of_planes(whole.grey, {}, whole.cb);
  const auto found = marker_regions(whole_planes);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_TRUE(thin_marker_regions(whole_planes, found).empty());
  EXPECT_EQ(thin_marker_regions(whole_planes, {}).size(), 1u) << "the same marker, when marker_regions' are not given";

  Planes yellow;  // a thin yellow line: not searched (the carpet's noise would be yellow too)
  cv::ellipse(yellow.grey, {300, 201}, {40, 10}, 0, 0, 360, cv::Scalar(60), cv::FILLED);
  yellow.cb(cv::Rect(280, 201, 32, 2)).setTo(70);
  FrameChannels yellow_planes = FrameChannels::of_planes(yellow.grey, {}, yellow.cb);
  EXPECT_TRUE(thin_marker_regions(yellow_planes, {}).empty());
}

TEST(MarkerWindows, FindsAMarkerOnARobotsTopFaceOnly) {
  Planes p;
  p.robot_top({200, 150}, {20, 8});
  const auto found = marker_regions(p.cb, p.grey);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_NEAR(found[0].x, 180, 2);
  EXPECT_NEAR(found[0].width, 41, 3);
  EXPECT_NEAR(found[0].height, 17, 3);

  Planes carpet;  // the same colour on the carpet (Cb 23 off neutral round it): a ball, a goal's part
  carpet.cb.setTo(105);
  cv::ellipse(carpet.cb, {200, 150}, {20, 8}, 0, 0, 360, cv::Scalar(70), cv::FILLED);
  EXPECT_TRUE(marker_regions(carpet.cb, carpet.grey).empty());

  Planes wall;  // before a light wall
  wall.grey.setTo(170);
  cv::ellipse(wall.cb, {200, 150}, {20, 8}, 0, 0, 360, cv::Scalar(70), cv::FILLED);
  EXPECT_TRUE(marker_regions(wall.cb, wall.grey).empty());

  Planes tall;  // taller than wide: a goal's post, not a disc seen from above
  tall.robot_top({200, 150}, {8, 20});
  EXPECT_TRUE(marker_regions(tall.cb, tall.grey).empty());

  Planes beside;  // a blue marker touching a yellow goal's post behind the robot (light, Cb far below neutral)
  const cv::Rect post(219, 110, 10, 90);
  cv::ellipse(beside.grey, {200, 150}, {40, 16}, 0, 0, 360, cv::Scalar(85), cv::FILLED);
  beside.grey(post).setTo(170);
  beside.cb(post).setTo(70);
  cv::ellipse(beside.cb, {200, 150}, {20, 8}, 0, 0, 360, cv::Scalar(190), cv::FILLED);
  const auto blue = marker_regions(beside.cb, beside.grey);
  ASSERT_EQ(blue.size(), 1u) << "the marker, apart from the post of the other colour";
  EXPECT_NEAR(blue[0].x, 180, 2);
  EXPECT_LE(blue[0].height, 20);

  Planes joined;  // a yellow marker touching a yellow goal's side wall before the robot: one region
  joined.robot_top({200, 150}, {20, 8});
  const cv::Rect side(216, 100, 12, 110);
  joined.grey(side).setTo(150);
  joined.cb(side).setTo(70);
  const auto split = marker_regions(joined.cb, joined.grey);
  ASSERT_EQ(split.size(), 1u) << "the marker, apart from the wall";
  EXPECT_NEAR(split[0].x, 180, 2);
  EXPECT_LE(split[0].br().x, side.x + 2);
  EXPECT_LE(split[0].height, 20);

  Planes cut;  // cut by the image's left edge: of no known width
  cut.robot_top({10, 150}, {20, 8});
  EXPECT_TRUE(marker_regions(cut.cb, cut.grey).empty());
}

TEST(MarkerWindows, TheRobotsBoxIsTheMarkerGrownByItsShareAndStandsOnTheFloor) {
  Planes p;
  p.robot_top({320, 200}, {22, 6});
  const double share = 0.55, margin = 0.15;
  const cv::Size window(20, 20);
  EXPECT_TRUE(marker_windows(marker_regions(p.cb, p.grey), p.cb.size(), 0, nullptr, window, margin).empty()) << "share 0: none";

  // No prior: as tall as wide.
  const auto square = marker_windows(marker_regions(p.cb, p.grey), p.cb.size(), share, nullptr, window, margin);
  ASSERT_EQ(square.size(), 1u);
  const cv::Rect box = object_box(square[0], margin);
  EXPECT_NEAR(box.width, 45 / share, 4);
  EXPECT_NEAR(box.x + box.width / 2.0, 320, 2);
  EXPECT_NEAR(box.height, box.width, 3);
  EXPECT_NEAR(box.y, 200 - 6.5 / share, 3) << "the face's top: the marker's grown about its centre";

  // With the prior: the box's bottom where a robot standing there is as
  // tall as the box.
  const sim::Renderer r({}, {}, sim::FieldSpec{});
  const GroundPrior prior(r.camera(), r.head().camera_in_robot(0, 30), Profile{Shape::kBox, 15.4});
  const auto standing = marker_windows(marker_regions(p.cb, p.grey), p.cb.size(), share, &prior, window, margin);
  ASSERT_EQ(standing.size(), 1u);
  const cv::Rect b = object_box(standing[0], margin);
  const auto range = prior.height_range(b.br().y);
  ASSERT_TRUE(range);
  EXPECT_NEAR(b.height, (range->first + range->second) / 2, 0.1 * b.height);
}

}  // namespace
}  // namespace percept::vision
