#include <gtest/gtest.h>

#include <cmath>

#include "world/omni_base.hpp"
#include "world/scenario.hpp"
#include "world/world.hpp"

namespace percept::sim {
namespace {

TEST(OmniBase, WheelSpeedsAndBodyVelocityAreInverse) {
  const OmniBase b;
  for (const auto& v : {std::array<double, 3>{30, 0, 0}, {0, -20, 0}, {0, 0, 90}, {12, 7, -45}}) {
    const auto w = b.wheel_speeds(v[0], v[1], v[2]);
    const auto back = b.body_velocity(w);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(back[static_cast<std::size_t>(i)], v[static_cast<std::size_t>(i)], 1e-9);
  }
  const auto spin = b.wheel_speeds(0, 0, 90);
  EXPECT_NEAR(spin[0], b.base_radius_cm * M_PI / 2, 1e-12) << "turning: every wheel at r * omega";
  EXPECT_NEAR(spin[0], spin[2], 1e-12);
}

TEST(OmniBase, DrivesStraightAndInACircle) {
  const OmniBase b;
  Pose p{0, 0, 90};  // facing +y
  p = b.integrate(p, b.wheel_speeds(50, 0, 0), 2.0);
  EXPECT_NEAR(p.x_cm, 0, 1e-9);
  EXPECT_NEAR(p.y_cm, 100, 1e-9);
  // A full circle of radius 20 cm: 2 pi r at v = 40 cm/s, omega = v / r.
  Pose q{0, 0, 0};
  const double r = 20, v = 40, w_deg = v / r * 180 / M_PI;
  q = b.integrate(q, b.wheel_speeds(v, 0, w_deg), 2 * M_PI * r / v);
  EXPECT_NEAR(q.x_cm, 0, 1e-6);
  EXPECT_NEAR(q.y_cm, 0, 1e-6);
  EXPECT_NEAR(q.heading_deg, 360, 1e-6);
  // Half way round, it is 2r to the left.
  Pose h{0, 0, 0};
  h = b.integrate(h, b.wheel_speeds(v, 0, w_deg), M_PI * r / v);
  EXPECT_NEAR(h.y_cm, 2 * r, 1e-6);
}

TEST(World, TheBallRollsToAStopAndBouncesOffTheWall) {
  World w;
  w.robots.clear();
  w.self.pose = {-150, 100, 0};
  w.ball.pos_cm = {0, 0};
  w.ball.vel_cm_s = {50, 0};
  for (int i = 0; i < 300; ++i) w.step(0.01);  // 3 s at 25 cm/s^2: stops after 2 s, 50 cm on
  EXPECT_NEAR(w.ball.pos_cm.x(), 50.0, 0.5);
  EXPECT_EQ(w.ball.vel_cm_s.norm(), 0.0);
  World b;
  b.robots.clear();
  b.self.pose = {-150, 100, 0};
  const double wall = b.field.length_cm / 2 + b.field.border_cm - b.field.ball_radius_cm;
  b.ball.pos_cm = {wall - 5, -100};
  b.ball.vel_cm_s = {100, 0};
  for (int i = 0; i < 20; ++i) b.step(0.01);
  EXPECT_LT(b.ball.vel_cm_s.x(), 0) << "bounced";
  EXPECT_LE(b.ball.pos_cm.x(), wall);
}

TEST(World, ScriptedPathsInterpolateAndRobotFrameRoundTrips) {
  World w;
  w.robots = {{Team::kBlue, 1, {0, 0, 0}, {{0, 0, 0, 0}, {2, 100, 50, 90}}}};
  w.step(1.0);
  EXPECT_NEAR(w.robots[0].pose.x_cm, 50, 1e-9);
  EXPECT_NEAR(w.robots[0].pose.y_cm, 25, 1e-9);
  EXPECT_NEAR(w.robots[0].pose.heading_deg, 45, 1e-9);
  const Scene s = w.scene();
  bool found = false;
  for (const auto& o : s.objects) {
    if (o.kind == Kind::kOpponent) {
      found = true;
      EXPECT_NEAR(o.velocity_cm_s.x(), 50, 1e-6);
      EXPECT_NEAR(o.velocity_cm_s.y(), 25, 1e-6);
    }
  }
  EXPECT_TRUE(found);
  const Pose me{30, -20, 120};
  const Eigen::Vector3d p(5, 7, 3);
  EXPECT_TRUE(world_to_robot(me, robot_to_world(me, p)).isApprox(p));
}

// A head given as self's pan and tilt stays there when something else (the
// firmware's reported pose, in perceptd --sim) is written into self later.
TEST(Scenario, AFixedHeadIsASetpointThatSelfsPoseDoesNotMove) {
  Scenario s = Scenario::from_yaml("self: {x: 0, y: 0, pan: 12, tilt: 20}\n", "fixed.yaml");
  s.world.self.pan_deg = 0;
  s.world.self.tilt_deg = 0;
  EXPECT_EQ(s.head_at(3).first, 12);
  EXPECT_EQ(s.head_at(3).second, 20);
}

TEST(Scenario, LoadsYamlAndNamesTheFileOnErrors) {
  const Scenario s = Scenario::from_yaml(
      "duration_s: 5\nlux: 600\nself: {x: 10, y: 20, heading: 30, head: [[0, 10, 30], [2, -10, 40]]}\n"
      "ball: {x: 1, y: 2, vx: 3}\nrobots: [{team: yellow, id: 4, x: 50, y: 0}]\n",
      "s.yaml");
  EXPECT_EQ(s.duration_s, 5);
  EXPECT_EQ(s.lux, 600);
  EXPECT_FALSE(Scenario::from_yaml("duration_s: 2\n", "x.yaml").lux.has_value());
  EXPECT_EQ(s.world.self.pose.heading_deg, 30);
  ASSERT_EQ(s.world.robots.size(), 1u);
  EXPECT_EQ(s.world.robots[0].team, Team::kYellow);
  EXPECT_NEAR(s.head_at(1).first, 0, 1e-12);
  EXPECT_NEAR(s.head_at(1).second, 35, 1e-12);
  try {
    Scenario::from_yaml("robots: [{team: green}]\n", "bad.yaml");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.yaml"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("green"), std::string::npos);
  }
  EXPECT_THROW(Scenario::from_yaml("self: {path: [[0, 1]]}\n", "p.yaml"), std::runtime_error);
  EXPECT_THROW(Scenario::load("/nonexistent.yaml"), std::runtime_error);
}

}  // namespace
}  // namespace percept::sim
