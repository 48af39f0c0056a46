// percept-team's merging (clients/team): the field transform, association
// within the gates, the inverse-range-weighted mean, the view and its
// formats, against answers worked out by hand.

#include <gtest/gtest.h>

#include <google/protobuf/struct.pb.h>
#include <google/protobuf/util/json_util.h>

#include "team/field.hpp"
#include "team/fusion.hpp"
#include "team/team_view.hpp"
#include "team/view_format.hpp"

namespace percept::team {
namespace {

constexpr double kTol = 1e-3;

v1::Frame frame_at(std::uint32_t robot, FieldPose pose, Micros t_capture_us = 1'000'000) {
  v1::Frame f;
  f.set_robot_id(robot);
  f.set_frame_number(7);
  f.set_t_capture_us(t_capture_us);
  f.mutable_field_pose()->set_x_cm(static_cast<float>(pose.x_cm));
  f.mutable_field_pose()->set_y_cm(static_cast<float>(pose.y_cm));
  f.mutable_field_pose()->set_heading_deg(static_cast<float>(pose.heading_deg));
  return f;
}

void see(v1::Frame& f, v1::ObjectKind kind, double bearing_deg, double range_cm) {
  auto* o = f.add_objects();
  o->set_kind(kind);
  o->set_bearing_deg(static_cast<float>(bearing_deg));
  o->set_range_cm(static_cast<float>(range_cm));
}

Observation ball(std::uint32_t robot, double x, double y, double range) {
  return {robot, Thing::kBall, v1::BALL, {x, y}, range};
}

TEST(TeamField, BearingAndRangeBecomeAFieldPoint) {
  const FieldPoint a = to_field({0, 0, 0}, 30, 100);
  EXPECT_NEAR(a.x_cm, 86.6025, kTol);
  EXPECT_NEAR(a.y_cm, 50.0, kTol);
  const FieldPoint ahead = to_field({100, 50, 90}, 0, 40);  // facing +y
  EXPECT_NEAR(ahead.x_cm, 100, kTol);
  EXPECT_NEAR(ahead.y_cm, 90, kTol);
  const FieldPoint left = to_field({100, 50, 90}, 90, 40);  // its left is -x
  EXPECT_NEAR(left.x_cm, 60, kTol);
  EXPECT_NEAR(left.y_cm, 50, kTol);
  const FieldPoint right_back = to_field({-20, 10, 180}, -90, 30);  // facing -x, right is +y
  EXPECT_NEAR(right_back.x_cm, -20, kTol);
  EXPECT_NEAR(right_back.y_cm, 40, kTol);
}

TEST(TeamFusion, TwoRobotsAtKnownPosesSeeOneBall) {
  // The ball at (0, 0); robot 1 at (-100, 0) facing +x, robot 2 at (0, -50)
  // facing +y. Robot 1 reads 6 cm long, robot 2 3 cm long.
  v1::Frame a = frame_at(1, {-100, 0, 0});
  see(a, v1::BALL, 0, 106);
  v1::Frame b = frame_at(2, {0, -50, 90});
  see(b, v1::BALL, 0, 53);
  auto seen = observations(a, {});
  const auto seen_b = observations(b, {});
  ASSERT_EQ(seen.size(), 1u);
  ASSERT_EQ(seen_b.size(), 1u);
  EXPECT_NEAR(seen[0].at.x_cm, 6, kTol);
  EXPECT_NEAR(seen[0].at.y_cm, 0, kTol);
  EXPECT_NEAR(seen_b[0].at.x_cm, 0, kTol);
  EXPECT_NEAR(seen_b[0].at.y_cm, 3, kTol);
  seen.push_back(seen_b[0]);
  const auto fused = fuse(seen, {});
  ASSERT_EQ(fused.size(), 1u);
  // Weights 1/106 and 1/53 = 2/106: x = (6 + 0 * 2) / 3, y = (0 + 3 * 2) / 3.
  EXPECT_NEAR(fused[0].at.x_cm, 2, kTol);
  EXPECT_NEAR(fused[0].at.y_cm, 2, kTol);
  ASSERT_EQ(fused[0].seen.size(), 2u);
  EXPECT_EQ(fused[0].seen[0].robot_id, 1u);
  EXPECT_EQ(fused[0].seen[1].robot_id, 2u);
}

TEST(TeamView, ARobotsPointIsItsCentreBeyondTheSideSeen) {
  v1::Frame f = frame_at(4, {10, 20, 90});
  see(f, v1::OBSTACLE, 0, 100);
  see(f, v1::BALL, 0, 100);
  see(f, v1::GOAL, 0, 200);  // not merged
  FuseSettings s;
  s.robot_radius_cm = 9;
  const auto seen = observations(f, s);
  ASSERT_EQ(seen.size(), 2u);
  EXPECT_EQ(seen[0].thing, Thing::kRobot);
  EXPECT_NEAR(seen[0].at.x_cm, 10, kTol);
  EXPECT_NEAR(seen[0].at.y_cm, 129, kTol);
  EXPECT_NEAR(seen[0].range_cm, 100, kTol);  // the weight keeps the range measured
  EXPECT_NEAR(seen[1].at.y_cm, 120, kTol);
  f.clear_field_pose();
  EXPECT_TRUE(observations(f, s).empty());
}

TEST(TeamFusion, TheGateKeepsTwoBallsApart) {
  const std::vector<Observation> seen{ball(1, 0, 0, 100), ball(2, 50, 0, 60)};
  FuseSettings narrow;
  narrow.ball_gate_cm = 30;
  const auto apart = fuse(seen, narrow);
  ASSERT_EQ(apart.size(), 2u);
  EXPECT_EQ(apart[0].seen.size(), 1u);
  EXPECT_EQ(apart[1].seen.size(), 1u);
  // By nearest range: robot 2's ball (60 cm) first.
  EXPECT_NEAR(apart[0].at.x_cm, 50, kTol);
  EXPECT_NEAR(apart[1].at.x_cm, 0, kTol);
  FuseSettings wide;
  wide.ball_gate_cm = 60;
  const auto one = fuse(seen, wide);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_NEAR(one[0].at.x_cm, 50 * 100.0 / 160.0, kTol);  // weights 1/100 and 1/60
}

TEST(TeamFusion, OneRobotSeeingTwoBallsSeesTwoBalls) {
  const auto fused = fuse({ball(1, 0, 0, 80), ball(1, 10, 0, 90), ball(2, 9, 0, 40)}, {});
  ASSERT_EQ(fused.size(), 2u);
  // Robot 1's balls at 0 and 10 cannot merge; robot 2's at 9 is nearer the
  // one at 10, and then the one at 0 cannot join a group robot 1 is in.
  ASSERT_EQ(fused[0].seen.size(), 2u);
  EXPECT_NEAR(fused[0].at.x_cm, (9.0 / 40 + 10.0 / 90) / (1.0 / 40 + 1.0 / 90), kTol);
  ASSERT_EQ(fused[1].seen.size(), 1u);
  EXPECT_NEAR(fused[1].at.x_cm, 0, kTol);
}

TEST(TeamFusion, ACloseRangeWeighsAsTheMinimum) {
  EXPECT_DOUBLE_EQ(weight(2, 10), 0.1);
  EXPECT_DOUBLE_EQ(weight(40, 10), 0.025);
  const auto p = weighted_mean({ball(1, 0, 0, 2), ball(2, 30, 0, 10)}, 10);
  EXPECT_NEAR(p.x_cm, 15, kTol);  // both weigh 1/10
}

TEST(TeamFusion, BallsAndRobotsAreNotMerged) {
  const Observation robot{2, Thing::kRobot, v1::OBSTACLE, {0, 0}, 50};
  const auto fused = fuse({robot, ball(1, 1, 0, 50)}, {});
  ASSERT_EQ(fused.size(), 2u);
  EXPECT_EQ(fused[0].thing, Thing::kBall);
  EXPECT_EQ(fused[1].thing, Thing::kRobot);
  EXPECT_FALSE(thing_of(v1::GOAL).has_value());
}

TEST(TeamFusion, ARobotsKindIsWhatMoreOfItsObserversSay) {
  const auto robot = [](std::uint32_t by, v1::ObjectKind k) { return Observation{by, Thing::kRobot, k, {0, 0}, 50}; };
  EXPECT_EQ(fuse({robot(1, v1::OBSTACLE), robot(2, v1::OPPONENT)}, {})[0].kind, v1::OPPONENT);
  EXPECT_EQ(fuse({robot(1, v1::TEAMMATE), robot(2, v1::OPPONENT)}, {})[0].kind, v1::OBSTACLE);
  EXPECT_EQ(fuse({robot(1, v1::TEAMMATE), robot(2, v1::TEAMMATE), robot(3, v1::OPPONENT)}, {})[0].kind,
            v1::TEAMMATE);
}

// Robot 1 at (-100, 0) facing +x and robot 2 at (50, 0) facing -x see each
// other (the near side 141 cm ahead, the centre 150) and the ball between them.
std::map<std::uint32_t, v1::Frame> facing_pair() {
  std::map<std::uint32_t, v1::Frame> latest;
  latest[1] = frame_at(1, {-100, 0, 0}, 1'000'000);
  see(latest[1], v1::OBSTACLE, 0, 141);
  see(latest[1], v1::BALL, 0, 100);
  see(latest[1], v1::GOAL, 20, 300);
  latest[2] = frame_at(2, {50, 0, 180}, 1'020'000);
  see(latest[2], v1::TEAMMATE, 0, 141);
  see(latest[2], v1::BALL, 0, 50);
  return latest;
}

TEST(TeamView, RowsAgesTheNearestToTheBallAndWhoEachRobotIs) {
  const auto view = make_view(facing_pair(), 1'050'000, {});
  ASSERT_EQ(view.robots.size(), 2u);
  EXPECT_NEAR(*view.robots[0].age_ms, 50, kTol);
  EXPECT_NEAR(*view.robots[1].age_ms, 30, kTol);
  EXPECT_EQ(view.robots[0].objects.size(), 3u);
  EXPECT_NEAR(view.robots[0].ball->range_cm, 100, kTol);
  EXPECT_EQ(view.nearest_to_ball, 2u);
  ASSERT_EQ(view.fused.size(), 3u);  // the ball, then the two robots (no goal)
  EXPECT_EQ(view.fused[0].seen.size(), 2u);
  EXPECT_NEAR(view.fused[0].at.x_cm, 0, kTol);
  // Equal ranges: robot 1's observation (of robot 2, an obstacle to it) first.
  EXPECT_EQ(view.fused[1].thing, Thing::kRobot);
  EXPECT_EQ(view.fused[1].kind, v1::OBSTACLE);
  EXPECT_NEAR(view.fused[1].at.x_cm, 50, kTol);
  EXPECT_EQ(view.fused_identity[1], 2u);
  EXPECT_EQ(view.fused[2].kind, v1::TEAMMATE);
  EXPECT_NEAR(view.fused[2].at.x_cm, -100, kTol);
  EXPECT_EQ(view.fused_identity[2], 1u);
  EXPECT_FALSE(view.fused_identity[0].has_value());
}

TEST(TeamView, AStaleFrameIsShownButNotMergedAndAFrameWithoutPoseIsNotMerged) {
  auto latest = facing_pair();
  latest[2].clear_field_pose();
  ViewSettings s;
  s.max_age_ms = 40;
  const auto view = make_view(latest, 1'050'000, s);  // robot 1's frame is 50 ms old
  ASSERT_EQ(view.robots.size(), 2u);
  EXPECT_TRUE(view.robots[0].stale);
  EXPECT_FALSE(view.robots[1].stale);
  EXPECT_FALSE(view.robots[1].pose.has_value());
  EXPECT_TRUE(view.fused.empty());
  EXPECT_EQ(view.nearest_to_ball, 2u);  // it still sees the ball, without a pose
}

TEST(TeamView, AnObjectWithoutARangeIsShownButIsNobodysBall) {
  std::map<std::uint32_t, v1::Frame> latest;
  latest[5] = frame_at(5, {0, 0, 0});
  see(latest[5], v1::BALL, 0, 0);  // perceptd without the head's pose yet
  see(latest[5], v1::OBSTACLE, 0, 0);
  latest[6] = frame_at(6, {0, 0, 0});
  see(latest[6], v1::BALL, 10, 200);
  const auto view = make_view(latest, 1'000'000, {});
  EXPECT_FALSE(view.robots[0].ball.has_value());
  EXPECT_EQ(view.nearest_to_ball, 6u);
  ASSERT_EQ(view.fused.size(), 1u);
  EXPECT_EQ(view.fused[0].seen[0].robot_id, 6u);
  const std::string table = format_view(view, 1, ViewFormat::kTable);
  EXPECT_NE(table.find("-  ball - obstacle -\n"), std::string::npos) << table;
  EXPECT_NE(format_view(view, 1, ViewFormat::kJson).find(R"("objects":[{"kind":"ball"},{"kind":"obstacle"}])"),
            std::string::npos);
}

TEST(TeamFormat, JsonIsOneObjectWithTheViewsNumbers) {
  const auto view = make_view(facing_pair(), 1'050'000, {});
  const std::string line = format_view(view, 3, ViewFormat::kJson);
  EXPECT_EQ(line.find('\n'), std::string::npos);
  google::protobuf::Struct parsed;
  ASSERT_TRUE(google::protobuf::util::JsonStringToMessage(line, &parsed).ok()) << line;
  const auto& f = parsed.fields();
  EXPECT_EQ(f.at("view").number_value(), 3);
  EXPECT_EQ(f.at("nearest_to_ball").number_value(), 2);
  const auto& robot1 = f.at("robots").list_value().values(0).struct_value().fields();
  EXPECT_EQ(robot1.at("robot_id").number_value(), 1);
  EXPECT_EQ(robot1.at("field_pose").struct_value().fields().at("x_cm").number_value(), -100);
  EXPECT_EQ(robot1.at("ball").struct_value().fields().at("range_cm").number_value(), 100);
  const auto& merged_ball = f.at("merged").list_value().values(0).struct_value().fields();
  EXPECT_EQ(merged_ball.at("thing").string_value(), "ball");
  EXPECT_EQ(merged_ball.at("seen_by").list_value().values_size(), 2);
  const auto& merged_robot = f.at("merged").list_value().values(2).struct_value().fields();
  EXPECT_EQ(merged_robot.at("kind").string_value(), "teammate");
  EXPECT_EQ(merged_robot.at("robot_id").number_value(), 1);
}

TEST(TeamFormat, TheTableHasARowPerRobotAndPerMergedThing) {
  const auto view = make_view(facing_pair(), 1'050'000, {});
  const std::string table = format_view(view, 1, ViewFormat::kTable);
  EXPECT_EQ(table.rfind("view 1 robots=2 nearest_to_ball=2\n", 0), 0u) << table;
  EXPECT_NE(table.find("\n    1        7     50.0   -100.0     0.0    0.0   100.0    0.0  obstacle 0.0/141 ball 0.0/100"), std::string::npos)
      << table;
  EXPECT_NE(table.find("\nball   ball          0.0     0.0  1:100 2:50\n"), std::string::npos) << table;
  EXPECT_NE(table.find("obstacle     50.0     0.0  1:141  (robot 2)"), std::string::npos) << table;
  EXPECT_EQ(view_format_from_name("json"), ViewFormat::kJson);
  EXPECT_FALSE(view_format_from_name("csv").has_value());
}

}  // namespace
}  // namespace percept::team
