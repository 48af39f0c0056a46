#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "vision/detector/box_refine.hpp"

namespace percept::vision {
namespace {

// A bright disc (the ball in Cr) on a darker, noisy floor.
cv::Mat scene(cv::Point centre, int radius) {
  cv::Mat img(120, 160, CV_8UC1, cv::Scalar(100));
  cv::RNG rng(7);
  cv::Mat noise(img.size(), CV_8UC1);
  rng.fill(noise, cv::RNG::UNIFORM, 0, 10);
  img += noise;
  cv::circle(img, centre, radius, cv::Scalar(180), cv::FILLED);
  return img;
}

TEST(RefineBlob, TheDiscsOwnBoxReplacesAnOffAndTooSmallWindowBox) {
  const cv::Mat img = scene({70, 60}, 12);  // disc box 58..82 x 48..72
  // A window a few pixels off and a scale step small, its box inside.
  const cv::Rect window(56, 44, 30, 30), box(60, 48, 24, 24);
  const auto r = refine_blob(img, window, box);
  ASSERT_TRUE(r);
  EXPECT_NEAR(r->x, 58, 1);
  EXPECT_NEAR(r->y, 48, 1);
  EXPECT_NEAR(r->width, 25, 1);
  EXPECT_NEAR(r->height, 25, 1);
}

TEST(RefineBlob, AWindowAtTheImageEdgeGivesTheVisiblePart) {
  const cv::Mat img = scene({5, 60}, 12);  // cut by the left edge: x 0..17
  const auto r = refine_blob(img, cv::Rect(-12, 44, 32, 32), cv::Rect(-8, 48, 24, 24));
  ASSERT_TRUE(r);
  EXPECT_EQ(r->x, 0);
  EXPECT_NEAR(r->width, 18, 1);
}

TEST(RefineBlob, NothingBrightOrSomethingElseKeepsTheWindowBox) {
  const cv::Mat flat = scene({-100, -100}, 1);
  // Noise alone splits into specks: none is plausible as the object.
  EXPECT_FALSE(refine_blob(flat, cv::Rect(40, 30, 30, 30), cv::Rect(44, 34, 22, 22)));
  // A long bright line through the window is not the box either.
  cv::Mat line = scene({-100, -100}, 1);
  cv::line(line, {0, 45}, {159, 45}, cv::Scalar(200), 3);
  EXPECT_FALSE(refine_blob(line, cv::Rect(40, 30, 30, 30), cv::Rect(44, 34, 22, 22)));
  EXPECT_EQ(parse_refine("blob"), Refine::kBlob);
  EXPECT_THROW(parse_refine("blobby"), std::invalid_argument);
}

}  // namespace
}  // namespace percept::vision
