// Goal posts before robots (posts.hpp): bridged in a body mask, painted
// out of a window for the SVM stage, and bridged where robots' dark
// regions and blobs are found.
#include "vision/detector/posts.hpp"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "vision/detector/box_refine.hpp"
#include "vision/detector/edge_regions.hpp"

namespace percept::vision {
namespace {

constexpr std::uint8_t kYellowCb = 70, kNeutral = 128;

// One row: body (255) with a gap of `gap` px of Cb `gap_cb` at 10.., body on to 40.
std::pair<cv::Mat, cv::Mat> row_with_gap(int gap, std::uint8_t gap_cb) {
  cv::Mat dark(1, 40, CV_8UC1, cv::Scalar(255)), cb(1, 40, CV_8UC1, cv::Scalar(kNeutral));
  dark(cv::Rect(10, 0, gap, 1)).setTo(0);
  cb(cv::Rect(10, 0, gap, 1)).setTo(gap_cb);
  return {dark, cb};
}

TEST(Posts, ANarrowColouredGapBetweenBodyPixelsIsBridged) {
  auto [dark, cb] = row_with_gap(6, kYellowCb);
  EXPECT_EQ(bridge_posts(dark, cb, 8), 6);
  EXPECT_EQ(cv::countNonZero(dark), 40);
}

TEST(Posts, AWideGapANeutralGapAndAGapAtTheEndStay) {
  auto [wide, wide_cb] = row_with_gap(9, kYellowCb);
  EXPECT_EQ(bridge_posts(wide, wide_cb, 8), 0);
  EXPECT_EQ(cv::countNonZero(wide), 31) << "wider than the widest post";
  auto [carpet, carpet_cb] = row_with_gap(6, kNeutral);
  bridge_posts(carpet, carpet_cb, 8);
  EXPECT_EQ(cv::countNonZero(carpet), 34) << "not a post's colour";
  cv::Mat open(1, 40, CV_8UC1, cv::Scalar(255)), cb(1, 40, CV_8UC1, cv::Scalar(kYellowCb));
  open(cv::Rect(34, 0, 6, 1)).setTo(0);
  bridge_posts(open, cb, 8);
  EXPECT_EQ(cv::countNonZero(open), 34) << "no body on its far side";
}

TEST(Posts, AGapToADarkPixelOfAStrongColourStays) {
  auto [dark, cb] = row_with_gap(6, kYellowCb);
  cb.at<std::uint8_t>(0, 16) = 200;  // dark, but blue: a goal's shaded part
  bridge_posts(dark, cb, 8);
  EXPECT_EQ(cv::countNonZero(dark), 34);
}

TEST(Posts, BlurredEdgesOfAPostAreBridgedWithIt) {
  auto [dark, cb] = row_with_gap(6, kYellowCb);
  cb.at<std::uint8_t>(0, 10) = kNeutral;  // a blend of body and post at each side
  cb.at<std::uint8_t>(0, 15) = kNeutral;
  bridge_posts(dark, cb, 8);
  EXPECT_EQ(cv::countNonZero(dark), 40);
}

// A dark body (BGR 40,40,40) with a yellow post (BGR 40,200,220) 8 px wide
// down its middle.
cv::Mat robot_behind_a_post(cv::Size size, int post_px) {
  cv::Mat w(size, CV_8UC3, cv::Scalar(60, 160, 60));
  cv::rectangle(w, cv::Rect(size.width / 8, size.height / 8, size.width * 3 / 4, size.height * 3 / 4), cv::Scalar(40, 40, 40),
                cv::FILLED);
  cv::rectangle(w, cv::Rect(size.width / 2 - post_px / 2, 0, post_px, size.height), cv::Scalar(40, 200, 220), cv::FILLED);
  return w;
}

TEST(Posts, APostBeforeABodyIsPaintedTheBodysColour) {
  const cv::Mat w = robot_behind_a_post({64, 64}, 8);
  const cv::Mat painted = posts_painted(w);
  EXPECT_EQ(painted.at<cv::Vec3b>(32, 32), cv::Vec3b(40, 40, 40));
  EXPECT_EQ(painted.at<cv::Vec3b>(2, 32), w.at<cv::Vec3b>(2, 32)) << "the post above the body stays";
  EXPECT_EQ(w.at<cv::Vec3b>(32, 32), cv::Vec3b(40, 200, 220)) << "the window itself is not painted";
  const cv::Mat wide = robot_behind_a_post({64, 64}, 24);
  EXPECT_EQ(posts_painted(wide).data, wide.data) << "a goal's wall, not a post: nothing painted, no copy";
}

TEST(Posts, ARobotBehindAPostIsOneBlobAndOneRegionAtTheEdge) {
  cv::Mat grey(480, 640, CV_8UC1, cv::Scalar(110)), cr(480, 640, CV_8UC1, cv::Scalar(kNeutral)),
      cb(480, 640, CV_8UC1, cv::Scalar(kNeutral));
  const cv::Rect body(200, 0, 120, 100), post(252, 0, 16, 200);  // cut by the top
  grey(body).setTo(40);
  grey(post).setTo(170);
  cb(post).setTo(kYellowCb);
  const cv::Rect window(180, -30, 160, 160), box(190, 0, 140, 125);
  const auto whole = refine_blob(grey, window, box, true, cb);
  ASSERT_TRUE(whole);
  EXPECT_NEAR(whole->x, body.x, 2);
  EXPECT_NEAR(whole->width, body.width, 2);
  const auto half = refine_blob(grey, window, box, true);  // a half, too small for the box: none
  EXPECT_TRUE(!half || half->width < body.width / 2 + 2) << "without Cb, the post cuts it: " << *half;
  const auto regions = dark_edge_regions(grey, cr, cb);
  ASSERT_EQ(regions.size(), 1u);
  EXPECT_NEAR(regions[0].width, body.width, 4);
  EXPECT_EQ(dark_edge_regions(grey, cr, cb, kTrainingEdgeSearch).size(), 2u) << "as the shipped SVM learnt them";
}

}  // namespace
}  // namespace percept::vision
