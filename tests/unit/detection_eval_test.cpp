#include <gtest/gtest.h>

#include "eval_tool/detection_eval.hpp"
#include "eval_tool/explain.hpp"

namespace percept::eval {
namespace {

vision::VocObject object(const std::string& name, cv::Rect box, const std::string& team = "", int marker_px = -1,
                         bool difficult = false) {
  vision::VocObject o;
  o.name = name;
  o.box = box;
  o.team = team;
  o.marker_px = marker_px;
  o.difficult = difficult;
  return o;
}

vision::Detection detection(const std::string& cls, cv::Rect box, const std::string& team = "") {
  vision::Detection d;
  d.cls = cls;
  d.box = box;
  d.team = team;
  return d;
}

vision::ModelInfo model(const std::string& cls, std::vector<std::string> voc_names) {
  vision::ModelInfo m;
  m.cls = cls;
  m.voc_names = std::move(voc_names);
  return m;
}

TEST(DetectionEval, MatchesByIoUAndIgnoresDifficultObjects) {
  const auto ball = model("ball", {"ball"});
  const std::vector<vision::VocObject> truth = {object("ball", {100, 100, 40, 40}),
                                                object("ball", {300, 100, 40, 40}, "", -1, true),
                                                object("ball", {500, 300, 20, 20})};
  // The first found (IoU 0.64), the difficult one found (neither way), the
  // third missed by a box too far off (IoU 1/3), and one false alarm.
  const std::vector<vision::Detection> dets = {detection("ball", {108, 100, 40, 40}), detection("ball", {300, 100, 40, 40}),
                                               detection("ball", {510, 300, 20, 20}), detection("ball", {10, 400, 30, 30}),
                                               detection("robot", {100, 100, 40, 40})};
  Tally t;
  score(ball, truth, dets, {}, t);
  EXPECT_EQ(t.images, 1);
  EXPECT_EQ(t.must, 2);
  EXPECT_EQ(t.found, 1);
  EXPECT_EQ(t.classified, 1);
  EXPECT_EQ(t.false_alarms, 2) << "the far-off box and the stray one; the robot is another model's";
  ASSERT_EQ(t.missed.size(), 1u);
  EXPECT_EQ(t.missed[0], cv::Rect(500, 300, 20, 20));
  EXPECT_EQ(t.false_alarms_on_hidden, 0);
}

TEST(DetectionEval, AFalseAlarmOnTheVisiblePartOfAHiddenObjectIsCountedApart) {
  const auto robot = model("robot", {"teammate"});
  // A robot mostly hidden (difficult): a box of its part in view (IoU
  // 0.25 with its whole box); a box half on it and half off; and one on
  // nothing.
  const std::vector<vision::VocObject> truth = {object("teammate", {100, 0, 100, 80}, "", -1, true)};
  const std::vector<vision::Detection> dets = {detection("robot", {100, 0, 50, 40}), detection("robot", {170, 0, 60, 40}),
                                               detection("robot", {400, 200, 50, 50})};
  Tally t;
  score(robot, truth, dets, {}, t);
  EXPECT_EQ(t.must, 0);
  EXPECT_EQ(t.false_alarms, 3);
  EXPECT_EQ(t.false_alarms_on_hidden, 1);
}

TEST(DetectionEval, ATeamIsNeededWhereTheMarkerShowsAndNeverWrong) {
  auto robot = model("robot", {"teammate", "opponent"});
  robot.teams = {"blue", "yellow"};
  const cv::Rect a(0, 0, 50, 50), b(100, 0, 50, 50), c(200, 0, 50, 50), d(300, 0, 50, 50), e(400, 0, 50, 50), f(500, 0, 50, 50);
  const std::vector<vision::VocObject> truth = {
      object("opponent", a, "blue", 100), object("opponent", b, "blue", 100), object("opponent", c, "blue", 100),
      object("teammate", d, "yellow", 0), object("teammate", e, "yellow", 0), object("teammate", f, "yellow", 0)};
  const std::vector<vision::Detection> dets = {
      detection("robot", a, "blue"), detection("robot", b, ""), detection("robot", c, "yellow"),     // marker in view
      detection("robot", d, ""), detection("robot", e, "yellow"), detection("robot", f, "blue")};  // out of view
  Tally t;
  score(robot, truth, dets, {}, t);
  EXPECT_EQ(t.must, 6);
  EXPECT_EQ(t.found, 6);
  EXPECT_EQ(t.classified, 3) << "a: its team; d: unknown; e: its team";
  EXPECT_EQ(t.must_marker_seen, 3);
  EXPECT_EQ(t.classified_marker_seen, 1);
  EXPECT_EQ(t.team_unknown, 2);
  EXPECT_EQ(t.wrong_team, (std::vector<cv::Rect>{b, c, f}));
  // Two false alarms, one of them with its team unknown (an OBSTACLE on
  // the wire).
  score(robot, truth, {detection("robot", {0, 300, 40, 40}, ""), detection("robot", {100, 300, 40, 40}, "blue")}, {}, t);
  EXPECT_EQ(t.false_alarms, 2);
  EXPECT_EQ(t.false_alarms_team_unknown, 1);
}


// percept-eval --explain's text: every labelled object, each candidate
// with its source, window, support, decision and fate, its refined box
// and the object it lies on, and the detections.
TEST(Explain, NamesEachObjectCandidateAndDetection) {
  const std::vector<vision::VocObject> truth{object("ball", {10, 10, 20, 20}),
                                             object("teammate", {100, 50, 40, 40}, "yellow", -1, true)};
  std::vector<vision::ClassModel> models(1);
  models[0].info = model("ball", {"ball"});
  vision::ModelStats stats;
  vision::Candidate taken;
  taken.window = {8, 8, 24, 24};
  taken.support = 5;
  taken.decision = 1.2;
  taken.kept = true;
  taken.box = cv::Rect(10, 10, 20, 20);
  vision::Candidate region;
  region.source = vision::Candidate::Source::kEdgeRegion;
  region.window = {300, 0, 30, 30};
  region.decision = -0.4;
  stats.candidates = {taken, region};
  auto found = detection("ball", {10, 10, 20, 20});
  found.confidence = 0.9;
  const std::string text = explain("img.png (800 lux)", truth, models, {stats}, {found});
  EXPECT_NE(text.find("img.png (800 lux)\n"), std::string::npos) << text;
  EXPECT_NE(text.find("object 1: teammate yellow 100,50 40x40  (difficult"), std::string::npos) << text;
  EXPECT_NE(text.find("ball: 2 candidates"), std::string::npos) << text;
  EXPECT_NE(text.find("support   5  decision +1.200  kept  box 10,10 20x20  on object 0 (IoU 1.00)\n"), std::string::npos) << text;
  EXPECT_NE(text.find("edge region window 300,0 30x30"), std::string::npos) << text;
  EXPECT_NE(text.find("decision -0.400  rejected by the SVM stage\n"), std::string::npos) << text << "on no object";
  EXPECT_NE(text.find("detection 10,10 20x20 confidence 0.90  on object 0 (IoU 1.00)"), std::string::npos) << text;
}

}  // namespace
}  // namespace percept::eval
