#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "vision/detector/edge_regions.hpp"
#include "vision/haar/cascade_trainer.hpp"

namespace percept::vision {
namespace {

// A neutral chroma plane (128, a little noise) with regions painted in.
cv::Mat neutral_plane() {
  cv::Mat p(480, 640, CV_8UC1);
  cv::RNG rng(3);
  rng.fill(p, cv::RNG::UNIFORM, 120, 137);
  return p;
}

// The frame's grey plane: the carpet's brightness, no robots.
cv::Mat bright_grey() { return cv::Mat(480, 640, CV_8UC1, cv::Scalar(110)); }

void expect_near(const cv::Rect& got, const cv::Rect& want, int px) {
  EXPECT_NEAR(got.x, want.x, px) << got;
  EXPECT_NEAR(got.y, want.y, px) << got;
  EXPECT_NEAR(got.br().x, want.br().x, px) << got;
  EXPECT_NEAR(got.br().y, want.br().y, px) << got;
}

TEST(EdgeRegions, FindsLargeRegionsOfEitherColourAtTheEdgeOnly) {
  cv::Mat p = neutral_plane();
  const cv::Rect yellow_goal(0, 0, 344, 160), blue_goal(560, 200, 80, 96);
  p(yellow_goal).setTo(70);   // far below neutral: yellow
  p(blue_goal).setTo(190);    // far above: blue
  p(cv::Rect(250, 300, 120, 80)).setTo(60);   // large, but in the middle: the cascade's to find
  p(cv::Rect(400, 0, 40, 12)).setTo(60);      // at the edge, but shorter than asked for
  p(cv::Rect(0, 400, 200, 50)).setTo(110);    // at the edge, but only 18 off neutral
  const auto found = edge_regions(p, bright_grey(), 24);
  ASSERT_EQ(found.size(), 2u);
  const bool yellow_first = found[0].x == 0;
  expect_near(found[yellow_first ? 0 : 1], yellow_goal, 4);
  expect_near(found[yellow_first ? 1 : 0], blue_goal, 4);
}

TEST(EdgeRegions, ARegionOnADarkBodyIsARobotsMarkerNotAGoal) {
  cv::Mat p = neutral_plane(), grey = bright_grey();
  const cv::Rect marker(0, 0, 160, 44), body(0, 0, 260, 300);
  p(marker).setTo(190);
  grey(body).setTo(45);  // the robot's dark top face and body around the marker
  EXPECT_TRUE(edge_regions(p, grey, 24).empty());
  grey(body).setTo(110);  // the same region on the carpet: a goal's
  EXPECT_EQ(edge_regions(p, grey, 24).size(), 1u);
}

TEST(EdgeRegions, GivesTheWindowTheCascadeWouldHaveHadOnTheRegion) {
  cv::Mat p = neutral_plane();
  const cv::Rect goal(0, 0, 640, 172);  // seen close: wider than the image, cut at the top
  p(goal).setTo(60);
  const cv::Size window(36, 12);
  const auto windows = edge_region_windows(p, bright_grey(), window, 0.15);
  ASSERT_EQ(windows.size(), 1u);
  const cv::Rect& w = windows[0];
  EXPECT_NEAR(static_cast<double>(w.width) / w.height, 3.0, 0.02);  // the window's shape
  EXPECT_EQ((w & goal), goal) << "the window holds the whole region, " << w;
  expect_near(object_box(w, 0.15), cv::Rect(0, -21, 640, 214), 3);  // the region at the window's 3:1, about its centre
  EXPECT_TRUE(edge_region_windows(neutral_plane(), bright_grey(), window, 0.15).empty());
}

// Dark grey regions at the edge: a robot's body cut by the top edge, one
// cut by the side; not a sliver under half of a robot, not a dark region
// of colour (a blue goal in dim light), not one clear of the edge.
TEST(DarkEdgeRegions, FindsRobotsBodiesCutByTheEdgeShowingHalfOfOneOrMore) {
  cv::Mat grey = bright_grey(), cr = neutral_plane(), cb = neutral_plane();
  const cv::Rect top_cut(300, 0, 120, 80), side_cut(0, 200, 70, 100);
  grey(top_cut).setTo(40);
  grey(side_cut).setTo(40);
  grey(cv::Rect(616, 100, 24, 80)).setTo(40);  // at the right edge, a quarter as wide as tall: a sliver
  grey(cv::Rect(100, 0, 160, 40)).setTo(40);   // at the top, a quarter as tall as wide
  grey(cv::Rect(200, 300, 100, 100)).setTo(40);  // clear of the edge: the cascade's
  const cv::Rect blue(520, 0, 100, 90);
  grey(blue).setTo(50);
  cb(blue).setTo(170);
  const auto found = dark_edge_regions(grey, cr, cb);
  ASSERT_EQ(found.size(), 2u);
  const bool top_first = found[0].y == 0;
  expect_near(found[top_first ? 0 : 1], top_cut, 4);
  expect_near(found[top_first ? 1 : 0], side_cut, 4);
  const auto windows = dark_edge_region_windows(grey, cr, cb, {20, 20}, 0.15);
  ASSERT_EQ(windows.size(), 2u);
  for (const cv::Rect& w : windows) {
    EXPECT_EQ(w.width, w.height) << "the robot cascade's square window";
    EXPECT_TRUE((w & top_cut) == top_cut || (w & side_cut) == side_cut) << w;
  }
  grey.setTo(110);
  EXPECT_TRUE(dark_edge_regions(grey, cr, cb).empty());
}

// A robot behind another at the left edge: its body (short, its bottom
// high) and the taller one in front are one dark region; the piece up to
// where the region's bottom drops is a region too (pieces_behind), and
// only the whole without it. Not where the bottom slopes gently.
TEST(DarkEdgeRegions, ARobotBehindJoinedToTheOneInFrontIsAPieceOfItsOwn) {
  cv::Mat grey = bright_grey(), cr = neutral_plane(), cb = neutral_plane();
  const cv::Rect behind(0, 100, 80, 60), front(80, 60, 200, 200);
  grey(behind).setTo(40);
  grey(front).setTo(40);
  const cv::Rect whole = behind | front;
  const auto found = dark_edge_regions(grey, cr, cb);
  ASSERT_EQ(found.size(), 2u);
  expect_near(found[0], whole, 4);
  expect_near(found[1], behind, 4);
  DarkEdgeSearch without;
  without.pieces_behind = false;
  const auto alone = dark_edge_regions(grey, cr, cb, without);
  ASSERT_EQ(alone.size(), 1u);
  expect_near(alone[0], whole, 4);
  EXPECT_EQ(dark_edge_regions(grey, cr, cb, kTrainingEdgeSearch).size(), 1u);
  // A bottom that falls a row every 8 px (a body seen slanting): no step.
  grey.setTo(110);
  for (int x = 0; x < 280; ++x) grey(cv::Rect(x, 100, 1, 60 + x / 8)).setTo(40);
  EXPECT_EQ(dark_edge_regions(grey, cr, cb).size(), 1u);
}

// The ball's Cr at the edge: a ball cut by the side edge, showing more
// than half of itself; not a sliver, not a region below neutral, not one
// short of the window.
TEST(BrightEdgeRegions, FindsBallsCutByTheEdgeShowingHalfOfOneOrMore) {
  cv::Mat cr = neutral_plane();
  const cv::Rect cut(0, 100, 16, 24);
  cr(cut).setTo(175);
  cr(cv::Rect(632, 300, 8, 24)).setTo(175);   // a third of a ball
  cr(cv::Rect(300, 0, 24, 20)).setTo(90);     // green, below neutral
  cr(cv::Rect(400, 0, 24, 12)).setTo(175);    // at the top, half as tall as wide: shows half
  cr(cv::Rect(200, 200, 24, 24)).setTo(175);  // clear of the edge: the cascade's
  const auto found = bright_edge_regions(cr, 20);
  ASSERT_EQ(found.size(), 1u);
  expect_near(found[0], cut, 4);
  EXPECT_EQ(bright_edge_regions(cr, 12).size(), 2u) << "with a lower height, the top one too";
  const auto windows = bright_edge_region_windows(cr, {20, 20}, 0.15);
  ASSERT_EQ(windows.size(), 1u);
  EXPECT_EQ(windows[0] & cut, cut);
}

}  // namespace
}  // namespace percept::vision
