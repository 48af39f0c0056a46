#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>

#include <opencv2/imgproc.hpp>

#include "vision/detector/box_refine.hpp"
#include "vision/detector/detector.hpp"

namespace percept::vision {
namespace {

// A noisy floor, grey level 100..109.
cv::Mat floor_image(cv::Size size, std::uint64_t seed) {
  cv::Mat img(size, CV_8UC1, cv::Scalar(100));
  cv::Mat noise(img.size(), CV_8UC1);
  cv::RNG(seed).fill(noise, cv::RNG::UNIFORM, 0, 10);
  return img + noise;
}

// A bright disc (the ball in Cr) on it.
cv::Mat scene(cv::Point centre, int radius) {
  cv::Mat img = floor_image({160, 120}, 7);
  cv::circle(img, centre, radius, cv::Scalar(180), cv::FILLED);
  return img;
}

// Each of r's corners within `tolerance` px of want's.
void expect_corners_near(const cv::Rect& r, const cv::Rect& want, int tolerance) {
  EXPECT_NEAR(r.x, want.x, tolerance) << r << " against " << want;
  EXPECT_NEAR(r.y, want.y, tolerance) << r << " against " << want;
  EXPECT_NEAR(r.br().x, want.br().x, tolerance) << r << " against " << want;
  EXPECT_NEAR(r.br().y, want.br().y, tolerance) << r << " against " << want;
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

TEST(RefineBlob, ADarkBodyCutByTheTopEdgeGivesItsVisiblePart) {
  cv::Mat img = scene({-100, -100}, 1);
  cv::rectangle(img, cv::Rect(50, 0, 40, 30), cv::Scalar(30), cv::FILLED);  // a robot's lower body at the top
  // The window reaches past the top edge; its box (clipped) runs far below the body.
  const auto r = refine_blob(img, cv::Rect(40, -30, 60, 80), cv::Rect(48, 0, 44, 42), true);
  ASSERT_TRUE(r);
  EXPECT_EQ(*r, cv::Rect(50, 0, 40, 30));
  EXPECT_FALSE(refine_blob(img, cv::Rect(40, -30, 60, 80), cv::Rect(48, 0, 44, 42), false) == cv::Rect(50, 0, 40, 30));
}

TEST(RefineBlob, ALargeWindowIsReadHalvedAndItsBoxComesBackWithinAPixelOrTwo) {
  cv::Mat img = floor_image({640, 480}, 9);
  const cv::Rect body(101, 83, 257, 291);  // a robot seen close
  cv::rectangle(img, body, cv::Scalar(30), cv::FILLED);
  const auto r = refine_blob(img, cv::Rect(60, 40, 340, 340), cv::Rect(90, 70, 280, 300), true);
  ASSERT_TRUE(r);
  expect_corners_near(*r, body, 2);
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

TEST(OrangeMiddle, TheBallIsOrangeAYellowPostOrAWhiteLineIsNot) {
  cv::Mat cr(120, 160, CV_8UC1, cv::Scalar(110));                   // the carpet
  cv::circle(cr, {40, 60}, 12, cv::Scalar(175), cv::FILLED);           // the ball
  cr(cv::Rect(100, 20, 10, 80)).setTo(143);                             // a yellow goal's post
  cr.rowRange(110, 116).setTo(128);                                      // a white line
  EXPECT_TRUE(orange_middle(cr, {28, 48, 25, 25}));
  EXPECT_FALSE(orange_middle(cr, {95, 20, 20, 80}));
  EXPECT_FALSE(orange_middle(cr, {60, 108, 10, 10}));
  EXPECT_FALSE(orange_middle(cr, {200, 200, 10, 10})) << "outside the plane";
  // Just above and at kMaxYellowCr.
  cv::Mat flat(20, 20, CV_8UC1, cv::Scalar(kMaxYellowCr + 1));
  EXPECT_TRUE(orange_middle(flat, {0, 0, 20, 20}));
  flat.setTo(kMaxYellowCr);
  EXPECT_FALSE(orange_middle(flat, {0, 0, 20, 20}));
}

// A robot behind another, cut by the top edge: its body (grey 35, rows
// 0..49) shows beside the body in front (grey 40, rows 20..119, columns
// 60..139), and the two join in grey, so its dark box ran on to row 119.
TEST(TrimBehind, TheBoxOfARobotBehindEndsWhereItsOwnBodyDoesBesideTheOneInFront) {
  cv::Mat img = floor_image({200, 160}, 5);
  cv::rectangle(img, cv::Rect(20, 0, 70, 50), cv::Scalar(35), cv::FILLED);
  const cv::Rect front(60, 20, 80, 100);
  cv::rectangle(img, front, cv::Scalar(40), cv::FILLED);
  const cv::Rect joined(20, 0, 120, 120);
  EXPECT_EQ(trim_behind(img, joined, {front}), cv::Rect(20, 0, 120, 50));
  // Nothing in front: as it was.
  EXPECT_EQ(trim_behind(img, joined, {}), joined);
  // Under a fifth of its columns free of the robot in front: as it was.
  EXPECT_EQ(trim_behind(img, joined, {cv::Rect(25, 20, 115, 100)}), joined);
  // A robot in front that only covers rows below the box frees its columns.
  EXPECT_EQ(trim_behind(img, cv::Rect(20, 0, 70, 50), {cv::Rect(60, 60, 80, 60)}), cv::Rect(20, 0, 70, 50));
}

TEST(TrimBehind, ABottomAFewRowsHigherInTheFreeColumnsIsTheBodysCurveAndStays) {
  cv::Mat img = floor_image({200, 160}, 6);
  // A body whose bottom in its left columns (free) is 3 rows above its
  // bottom in the middle, where a robot in front overlaps its last rows.
  cv::rectangle(img, cv::Rect(20, 0, 60, 37), cv::Scalar(35), cv::FILLED);
  cv::rectangle(img, cv::Rect(40, 37, 40, 3), cv::Scalar(35), cv::FILLED);
  const cv::Rect front(40, 38, 100, 80);
  cv::rectangle(img, front, cv::Scalar(40), cv::FILLED);
  EXPECT_EQ(trim_behind(img, cv::Rect(20, 0, 60, 40), {front}), cv::Rect(20, 0, 60, 40));
}

// Cb of a yellow goal (far below neutral) in two parts beside a robot
// (neutral), over carpet (a little below neutral) and a white wall.
cv::Mat goal_scene() {
  cv::Mat cb(120, 200, CV_8UC1, cv::Scalar(128));  // wall
  cb.rowRange(70, 120).setTo(100);                 // carpet
  cb(cv::Rect(40, 40, 120, 36)).setTo(55);         // the goal
  cb(cv::Rect(90, 30, 30, 60)).setTo(127);         // a robot in front of it
  cv::Mat noise(cb.size(), CV_8UC1);
  cv::RNG(3).fill(noise, cv::RNG::UNIFORM, 0, 6);
  return cb + noise;
}

TEST(RefineColour, TheGoalsColouredPartsGiveItsBox) {
  const cv::Mat cb = goal_scene();
  const auto r = refine_colour(cb, cv::Rect(30, 20, 150, 60));
  ASSERT_TRUE(r);
  expect_corners_near(*r, cv::Rect(40, 40, 120, 36), 1);
}

TEST(RefineColour, AWindowOnPartOfTheGoalGrowsToTheWholeGoalPastTheRobotInFront) {
  cv::Mat cb = goal_scene();
  // Two things of the goal's colour that are not the goal: a robot's
  // marker (small) in its rows, and a large patch well below them.
  cb(cv::Rect(170, 50, 8, 3)).setTo(55);
  cb(cv::Rect(20, 100, 60, 20)).setTo(55);
  // The window ends at x 70; the goal's left part runs on to the robot at
  // 90, its right part from 120 to 160.
  const auto r = refine_colour(cb, cv::Rect(30, 20, 40, 60));
  ASSERT_TRUE(r);
  EXPECT_NEAR(r->x, 40, 1);
  EXPECT_NEAR(r->br().x, 160, 4);  // grown at a quarter of the resolution
  EXPECT_NEAR(r->y, 40, 4);
  EXPECT_NEAR(r->br().y, 76, 4);
}

TEST(RefineColour, ARobotsMarkerBesideTheGoalJoinsItsBoxOnlyWhenNotSeenOnTheDarkBody) {
  cv::Mat cb = goal_scene();
  cb(cv::Rect(170, 44, 28, 26)).setTo(55);  // a robot's marker seen close, of the goal's colour, in its rows
  cv::Mat grey(cb.size(), CV_8UC1, cv::Scalar(120));
  grey(cv::Rect(90, 30, 30, 60)).setTo(40);  // the robot in front of the goal
  grey(cv::Rect(164, 30, 36, 60)).setTo(40);  // the marker's robot: its dark body round the marker
  const cv::Rect window(30, 20, 40, 60);
  const auto blind = refine_colour(cb, window);
  ASSERT_TRUE(blind);
  EXPECT_GT(blind->br().x, 190) << "without the grey plane the marker joins";
  const auto r = refine_colour(cb, window, grey);
  ASSERT_TRUE(r);
  EXPECT_NEAR(r->x, 40, 1);
  EXPECT_NEAR(r->br().x, 160, 4) << "the goal's right part beside the robot in front still joins, the marker does not";
}

// A window on a robot's marker alone, seen close (of the blue goal's
// colour, ringed by the robot's dark top face): no goal, when the grey
// plane shows the body.
TEST(RefineColour, AWindowOnARobotsMarkerAloneIsNoGoal) {
  cv::Mat cb(120, 200, CV_8UC1, cv::Scalar(128));
  cb.rowRange(70, 120).setTo(105);                                          // carpet
  cv::ellipse(cb, {100, 40}, {34, 10}, 0, 0, 360, cv::Scalar(200), cv::FILLED);  // the marker
  cv::Mat grey(cb.size(), CV_8UC1, cv::Scalar(150));
  grey(cv::Rect(50, 24, 100, 80)).setTo(40);  // the body and its top face
  cv::ellipse(grey, {100, 40}, {34, 10}, 0, 0, 360, cv::Scalar(90), cv::FILLED);
  const cv::Rect window(60, 20, 80, 40);
  const auto blind = refine_colour(cb, window);
  ASSERT_TRUE(blind) << "without the grey plane it is a strong colour like a goal's";
  EXPECT_NEAR(blind->width, 68, 4);
  EXPECT_FALSE(refine_colour(cb, window, grey));
}

// The goal scene's yellow goal (Cr 142), and an orange obstacle (Cb as
// yellow's, Cr 156) beside it on the wall, the window on both: with the
// Cr plane the obstacle joins no goal's box, and a window on the obstacle alone gives none.
TEST(RefineColour, OrangeBesideAYellowGoalIsNotOfIt) {
  cv::Mat cb = goal_scene();
  cb(cv::Rect(168, 44, 28, 20)).setTo(58);  // the obstacle, just right of the goal
  cv::Mat cr(cb.size(), CV_8UC1, cv::Scalar(128));
  cr(cv::Rect(40, 40, 120, 36)).setTo(142);
  cr(cv::Rect(168, 44, 28, 20)).setTo(156);
  const cv::Rect window(30, 20, 150, 60);
  const auto blind = refine_colour(cb, window);
  ASSERT_TRUE(blind);
  EXPECT_NEAR(blind->br().x, 196, 4) << "without Cr the obstacle is the goal's colour";
  const auto r = refine_colour(cb, window, {}, cr);
  ASSERT_TRUE(r);
  expect_corners_near(*r, cv::Rect(40, 40, 120, 36), 4);
  EXPECT_FALSE(refine_colour(cb, cv::Rect(164, 30, 36, 40), {}, cr)) << "the obstacle alone";
  EXPECT_TRUE(refine_colour(cb, cv::Rect(164, 30, 36, 40)));
  // Blue goals are above neutral in Cb: Cr is not asked.
  const cv::Mat blue = 256 - cb;
  EXPECT_TRUE(refine_colour(blue, cv::Rect(164, 30, 36, 40), {}, cr));
}

// A goal's post (the window on it), and in its rows a flat region of its
// colour inside a robot's box (the robot's marker seen from the side,
// ringed by the wall as much as by the dark top face): given the robots'
// boxes, the marker joins no goal's box; a tall part of the goal's colour
// inside the box (the goal seen between robots) still does.
TEST(RefineColour, AFlatRegionInARobotsBoxIsItsMarkerNotAPartOfTheGoal) {
  cv::Mat cb(120, 200, CV_8UC1, cv::Scalar(128));  // wall
  cb.rowRange(92, 120).setTo(100);                 // carpet
  cb(cv::Rect(8, 28, 16, 64)).setTo(55);           // the post
  cb(cv::Rect(120, 40, 48, 8)).setTo(55);          // the marker
  const cv::Rect window(0, 20, 40, 80), robot(112, 36, 64, 56);
  FrameChannels planes = FrameChannels::of_planes({}, {}, cb);
  const auto blind = refine_colour(planes, Channel::kCb, window, false, false);
  ASSERT_TRUE(blind);
  EXPECT_GT(blind->br().x, 160) << "without the robots the marker joins";
  const auto r = refine_colour(planes, Channel::kCb, window, false, false, {robot});
  ASSERT_TRUE(r);
  expect_corners_near(*r, cv::Rect(8, 28, 16, 64), 4);
  cb(cv::Rect(120, 40, 48, 8)).setTo(128);
  cb(cv::Rect(128, 40, 24, 48)).setTo(55);  // a part of the goal, twice as tall as wide
  planes = FrameChannels::of_planes({}, {}, cb);
  const auto tall = refine_colour(planes, Channel::kCb, window, false, false, {robot});
  ASSERT_TRUE(tall);
  EXPECT_GT(tall->br().x, 148) << "a tall part joins";
}

TEST(RefineColour, CarpetWithALittleYellowInItIsNoGoal) {
  // Carpet (28 below neutral) and a small patch of a marker's yellow: the
  // part below neutral averages 32 off, a colour above neutral but not
  // below it, where the carpet lies.
  cv::Mat cb(120, 200, CV_8UC1, cv::Scalar(128));
  cb.rowRange(50, 120).setTo(100);
  cb(cv::Rect(40, 80, 30, 20)).setTo(55);
  EXPECT_FALSE(refine_colour(cb, cv::Rect(0, 20, 120, 80)));  // wall, carpet and the patch: Otsu parts the wall off
  cv::Mat blue = 256 - cb;  // the same, mirrored above neutral: 32 off is a colour there
  EXPECT_TRUE(refine_colour(blue, cv::Rect(0, 20, 120, 80)));
}

TEST(RefineColour, AWindowWithoutAStrongColourIsDropped) {
  const cv::Mat cb = goal_scene();
  EXPECT_FALSE(refine_colour(cb, cv::Rect(0, 60, 40, 60)));  // wall over carpet: 28 off neutral
  EXPECT_FALSE(refine_colour(cb, cv::Rect(160, 0, 40, 60)));  // the wall alone
  EXPECT_EQ(parse_refine("colour"), Refine::kColour);
}

// The manifest keys of this file's features: read, defaulted, refused.
TEST(ModelManifest, RefinementOnePerTeamSizeSpreadAndMarkerShareAreReadOrRefusedByName) {
  const ModelInfo m = parse_model_info("class: goal\nrefine: colour\none_per_team: true\nsize_spread: 0.18\n", "g.yaml");
  EXPECT_EQ(m.refine, Refine::kColour);
  EXPECT_TRUE(m.one_per_team);
  EXPECT_DOUBLE_EQ(m.size_spread, 0.18);
  EXPECT_DOUBLE_EQ(parse_model_info("class: robot\nmarker_share: 0.55\n", "r.yaml").marker_share, 0.55);
  const ModelInfo d = parse_model_info("class: ball\n", "b.yaml");
  EXPECT_EQ(d.refine, Refine::kNone);
  EXPECT_FALSE(d.one_per_team);
  EXPECT_DOUBLE_EQ(d.size_spread, 0);
  EXPECT_DOUBLE_EQ(d.marker_share, 0);
  for (const char* bad : {"class: goal\nrefine: sharpen\n", "class: goal\none_per_team: maybe\n", "class: goal\nsize_spread: 3\n",
                          "class: robot\nmarker_share: 1.5\n", "class: robot\nmarker_share: wide\n"}) {
    try {
      parse_model_info(bad, "bad.yaml");
      ADD_FAILURE() << bad;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("bad.yaml"), std::string::npos) << e.what();
    }
  }
}

TEST(MergePerTeam, OneDetectionPerTeamTheUnionOfItsParts) {
  std::vector<Detection> d(4);
  d[0].cls = "ball";  // another model's, before `first`: untouched
  d[0].box = {0, 0, 5, 5};
  d[1].team = "yellow";
  d[1].box = {10, 10, 20, 10};
  d[1].confidence = 0.6;
  d[2].team = "blue";
  d[2].box = {100, 10, 20, 10};
  d[3].team = "yellow";
  d[3].box = {40, 12, 20, 12};
  d[3].confidence = 0.9;
  merge_per_team(d, 1);
  ASSERT_EQ(d.size(), 3u);
  EXPECT_EQ(d[0].box, cv::Rect(0, 0, 5, 5));
  EXPECT_EQ(d[1].box, cv::Rect(10, 10, 50, 14));
  EXPECT_DOUBLE_EQ(d[1].confidence, 0.9);
  EXPECT_DOUBLE_EQ(d[1].centroid.x, 35);
  EXPECT_EQ(d[2].team, "blue");
}

// A detection of class `cls` with box `box`.
Detection det(const std::string& cls, const cv::Rect& box, double confidence = 0) {
  Detection d;
  d.cls = cls;
  d.box = box;
  d.confidence = confidence;
  return d;
}

TEST(KeepOneClassPerObject, OfTwoModelsOnOneObjectTheSurerStays) {
  std::vector<Detection> d{
      det("ball", {600, 100, 40, 40}, 0.9),
      det("goal", {602, 98, 38, 44}, 0.7),  // on the same ball, less sure: goes
      det("goal", {300, 50, 200, 60}),      // a goal behind a ball, overlapping it little: stays
      det("ball", {320, 60, 30, 30}),
      det("ball", {322, 60, 30, 30}),       // two of one model: not this rule's to decide
  };
  keep_one_class_per_object(d);
  ASSERT_EQ(d.size(), 4u);
  EXPECT_EQ(d[0].cls, "ball");
  EXPECT_EQ(d[1].box, cv::Rect(300, 50, 200, 60));
  EXPECT_EQ(d[3].box, cv::Rect(322, 60, 30, 30));
  d[0].confidence = 0.5;  // now the goal is surer
  d.push_back(d[0]);
  d.back().cls = "goal";
  d.back().confidence = 0.6;
  keep_one_class_per_object(d);
  EXPECT_EQ(std::count_if(d.begin(), d.end(), [](const Detection& x) { return x.box == cv::Rect(600, 100, 40, 40); }), 1);
  EXPECT_EQ(std::find_if(d.begin(), d.end(), [](const Detection& x) { return x.box == cv::Rect(600, 100, 40, 40); })->cls, "goal");
}

TEST(DropGoalsOnRobots, AGoalMostlyInsideARobotsBoxGoes) {
  std::vector<Detection> d{
      det("robot", {100, 50, 200, 200}),
      det("goal", {150, 60, 100, 30}),    // the marker on its top: inside
      det("goal", {250, 30, 200, 60}),    // a goal seen behind it, reaching past it: half out
      det("goal", {400, 200, 150, 50}),   // a goal clear of every robot
      det("ball", {150, 200, 30, 30}),    // a ball in front of the robot is not this rule's
  };
  drop_goals_on_robots(d);
  ASSERT_EQ(d.size(), 4u);
  EXPECT_EQ(d[0].cls, "robot");
  EXPECT_EQ(d[1].box, cv::Rect(250, 30, 200, 60));
  EXPECT_EQ(d[2].box, cv::Rect(400, 200, 150, 50));
  EXPECT_EQ(d[3].cls, "ball");
  // Just under kInsideRobot inside: stays.
  std::vector<Detection> e{det("robot", {0, 0, 100, 100}),
                           det("goal", {100 - static_cast<int>(kInsideRobot * 100) + 1, 10, 100, 20})};
  drop_goals_on_robots(e);
  EXPECT_EQ(e.size(), 2u);
  e[1].box.x -= 1;
  drop_goals_on_robots(e);
  EXPECT_EQ(e.size(), 1u);
  // Two robots' markers merged into one goal box from one robot to the
  // other: 76 % of it inside one robot's box or the other's, goes; with
  // the robots farther apart (20 %), stays.
  std::vector<Detection> two{det("robot", {0, 0, 220, 200}), det("robot", {280, 0, 220, 200}), det("goal", {100, 10, 250, 20})};
  drop_goals_on_robots(two);
  EXPECT_EQ(two.size(), 2u);
  std::vector<Detection> apart{det("robot", {0, 0, 150, 200}), det("robot", {350, 0, 200, 200}), det("goal", {100, 10, 250, 20})};
  drop_goals_on_robots(apart);
  EXPECT_EQ(apart.size(), 3u);
}

TEST(DropRobotsInsideFront, ARobotsBoxInsideTheBoxOfOneInFrontIsAPartOfIt) {
  std::vector<Detection> d{
      det("ball", {460, 100, 30, 30}),     // before `first`: not this model's
      det("robot", {450, 0, 190, 390}),    // seen close, cut by the top
      det("robot", {450, 0, 190, 150}),    // its upper part: inside, ending higher
      det("robot", {300, 0, 180, 120}),    // a robot behind, beside it: a sixth inside
      det("robot", {470, 300, 100, 100}),  // a robot in front of it, lower: stays
  };
  drop_robots_inside_front(d, 1);
  ASSERT_EQ(d.size(), 4u);
  EXPECT_EQ(d[0].cls, "ball");
  EXPECT_EQ(d[1].box, cv::Rect(450, 0, 190, 390));
  EXPECT_EQ(d[2].box, cv::Rect(300, 0, 180, 120));
  EXPECT_EQ(d[3].box, cv::Rect(470, 300, 100, 100));
  // Just under kInsideFront inside: stays; at it, goes.
  const int in = static_cast<int>(kInsideFront * 100);
  std::vector<Detection> e{det("robot", {0, 0, 100, 200}), det("robot", {100 - in + 1, 10, 100, 50})};
  drop_robots_inside_front(e, 0);
  EXPECT_EQ(e.size(), 2u);
  e[1].box.x -= 1;
  drop_robots_inside_front(e, 0);
  EXPECT_EQ(e.size(), 1u);
}

}  // namespace
}  // namespace percept::vision
