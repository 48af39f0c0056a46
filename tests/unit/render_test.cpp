#include <gtest/gtest.h>

#include <cmath>

#include <opencv2/core.hpp>

#include "camera/head_geometry.hpp"
#include "render/camera_pipeline.hpp"
#include "render/renderer.hpp"
#include "world/world_generator.hpp"

namespace percept::sim {
namespace {

// A world with only the ball, seen from a robot at the origin.
World ball_world(double bx, double by, double pan = 0, double tilt = 30) {
  World w;
  w.self.pose = {0, 0, 0};
  w.self.pan_deg = pan;
  w.self.tilt_deg = tilt;
  w.ball.pos_cm = {bx, by};
  return w;
}

RenderOptions clean() {
  RenderOptions o;
  o.noise = false;
  o.vignetting = false;
  o.motion_blur = false;
  return o;
}

const ObjectTruth* find(const RenderedFrame& f, Kind k) {
  for (const auto& t : f.objects) {
    if (t.kind == k) return &t;
  }
  return nullptr;
}

TEST(Render, TheBallLandsWhereTheCameraModelPutsItsCentre) {
  for (const bool distorted : {false, true}) {
    camera::Intrinsics k;
    if (!distorted) k.k1 = k.k2 = 0;
    const Renderer r(k, {}, FieldSpec{});
    for (double pan : {-20.0, 0.0, 15.0}) {
      for (double tilt : {20.0, 35.0, 50.0}) {
        // Put the ball where the optical axis meets the floor, then a little off it.
        const camera::CameraModel cam(k);
        World w = ball_world(0, 0, pan, tilt);
        const auto t = r.head().camera_in_robot(pan, tilt);
        const auto floor = camera::pixel_to_plane(cam, t, {k.cx_px + 40, k.cy_px - 30}, w.field.ball_radius_cm);
        ASSERT_TRUE(floor);
        w.ball.pos_cm = {floor->x(), floor->y()};
        const auto f = r.render(w, clean(), 1);
        const ObjectTruth* b = find(f, Kind::kBall);
        ASSERT_NE(b, nullptr);
        ASSERT_TRUE(b->centre_px);
        EXPECT_NEAR(b->centroid.x, b->centre_px->x, 0.5) << "pan " << pan << " tilt " << tilt << " distorted " << distorted;
        EXPECT_NEAR(b->centroid.y, b->centre_px->y, 0.5) << "pan " << pan << " tilt " << tilt << " distorted " << distorted;
        EXPECT_NEAR(b->centre_px->x, k.cx_px + 40, 1e-6);
        EXPECT_NEAR(b->visible_fraction, 1.0, 0.02);
      }
    }
  }
}

TEST(Render, FloorPointsRoundTripThroughTheRenderersCamera) {
  const camera::Intrinsics k;
  const Renderer r(k, {}, FieldSpec{});
  World w;
  w.self.pose = {-50, 30, 40};
  w.self.pan_deg = -15;
  w.self.tilt_deg = 40;
  const Eigen::Isometry3d w_T_c = r.camera_in_world(w);
  for (double dx = 20; dx <= 80; dx += 15) {
    for (double dy = -20; dy <= 20; dy += 10) {
      const Eigen::Vector3d p = robot_to_world(w.self.pose, {dx, dy, 0});
      const auto px = r.camera().project(w_T_c.inverse() * p);
      if (!px || px->x() < 0 || px->y() < 0 || px->x() > 639 || px->y() > 479) continue;
      const auto back = camera::pixel_to_plane(r.camera(), w_T_c, *px);
      ASSERT_TRUE(back);
      EXPECT_NEAR((*back - p).norm(), 0.0, 1e-6);
    }
  }
}

TEST(Render, BoxesEncloseTheObjectsPixelsAndTruthMatchesTheWorld) {
  const Renderer r({}, {}, FieldSpec{});
  World w = ball_world(0, 0);
  w.self.pose = {-30, 20, 30};  // heading 30 degrees
  const Eigen::Vector3d ball = robot_to_world(w.self.pose, {50, 10, 0});
  w.ball.pos_cm = {ball.x(), ball.y()};
  const auto f = r.render(w, clean(), 1);
  const ObjectTruth* b = find(f, Kind::kBall);
  ASSERT_NE(b, nullptr);
  EXPECT_NEAR(b->bearing_deg, std::atan2(10, 50) * 180 / M_PI, 1e-9);
  EXPECT_NEAR(b->range_cm, std::hypot(50, 10), 1e-9);
  int inside = 0, outside = 0;
  for (int y = 0; y < f.ids.rows; ++y) {
    for (int x = 0; x < f.ids.cols; ++x) {
      if (f.ids.at<std::int16_t>(y, x) != b->object) continue;
      (b->box.contains({x, y}) ? inside : outside)++;
    }
  }
  EXPECT_EQ(outside, 0);
  EXPECT_EQ(inside, b->visible_pixels);
  // The box is tight: the ball's pixels reach each of its edges.
  const cv::Mat mask = f.ids(b->box) == b->object;
  EXPECT_GT(cv::countNonZero(mask.row(0)), 0);
  EXPECT_GT(cv::countNonZero(mask.row(mask.rows - 1)), 0);
  EXPECT_GT(cv::countNonZero(mask.col(0)), 0);
  EXPECT_GT(cv::countNonZero(mask.col(mask.cols - 1)), 0);
}

TEST(Render, VisibleFractionFollowsOcclusionAndTheImageBorder) {
  const Renderer r({}, {}, FieldSpec{});
  // Occlusion: a robot in front of the ball, shifted sideways step by step.
  World w = ball_world(70, 0, 0, 25);
  const auto alone = r.render(w, clean(), 1);
  const int full = find(alone, Kind::kBall)->visible_pixels;
  for (double y : {-12.0, -10.0, -8.0, -6.0}) {
    World o = w;
    o.robots.push_back({Team::kBlue, 1, {45, y, 0}, {}});
    const auto f = r.render(o, clean(), 1);
    const ObjectTruth* b = find(f, Kind::kBall);
    const double by_pixels = b ? static_cast<double>(b->visible_pixels) / full : 0.0;
    const double fraction = b ? b->visible_fraction : 0.0;
    EXPECT_NEAR(fraction, by_pixels, 0.05) << "robot at y " << y;
  }
  // The border: pan until the ball's centre sits on the image's left edge.
  World edge = ball_world(60, 0, 0, 25);
  const camera::CameraModel& cam = r.camera();
  for (double pan = -40; pan < 0; pan += 0.05) {
    edge.self.pan_deg = pan;
    const auto px = cam.project(r.camera_in_world(edge).inverse() * Eigen::Vector3d(60, 0, edge.field.ball_radius_cm));
    if (px && px->x() >= 0) break;
  }
  const auto f = r.render(edge, clean(), 1);
  const ObjectTruth* b = find(f, Kind::kBall);
  ASSERT_NE(b, nullptr);
  EXPECT_NEAR(b->visible_fraction, 0.5, 0.06);
}

TEST(Render, MarkerPixelsAreTheTeamColourOnTopAndNoneWhenTheTopIsOutOfView) {
  const Renderer r({}, {}, FieldSpec{});
  World w = ball_world(300, 100, 0, 30);
  w.robots.push_back({Team::kYellow, 1, {70, 0, 0}, {}});
  const auto f = r.render(w, clean(), 1);
  const ObjectTruth* robot = find(f, Kind::kTeammate);  // our own team is yellow
  ASSERT_NE(robot, nullptr);
  ASSERT_GT(robot->marker_pixels, 20);
  EXPECT_EQ(robot->marker_pixels, cv::countNonZero(f.marker(robot->box))) << "every marker pixel is the robot's";
  EXPECT_EQ(cv::countNonZero(f.marker), robot->marker_pixels);
  const cv::Scalar colour = cv::mean(f.image, f.marker);
  EXPECT_GT(colour[2], colour[0] + 60) << "yellow: red well above blue";
  EXPECT_GT(colour[1], colour[0] + 60) << "yellow: green well above blue";
  cv::Mat rows;
  cv::reduce(f.marker, rows, 1, cv::REDUCE_MAX);
  EXPECT_EQ(cv::countNonZero(rows.rowRange(robot->box.y + robot->box.height / 2, f.marker.rows)), 0) << "on top";
  // The head tilted down further: the robot's top is above the image, its
  // body shows, its marker does not.
  w.robots.back().pose = {40, 0, 0};
  w.self.tilt_deg = 50;
  const auto close = r.render(w, clean(), 1);
  const ObjectTruth* cut = find(close, Kind::kTeammate);
  ASSERT_NE(cut, nullptr);
  EXPECT_EQ(cut->box.y, 0);
  EXPECT_GT(cut->visible_pixels, 1000);
  EXPECT_EQ(cut->marker_pixels, 0);
}

TEST(Render, IrDistancesAgreeWithGeometry) {
  World w;
  w.self.pose = {0, 0, 0};
  w.obstacles.push_back({{60, 0}, 10, 25, {0.3f, 0.3f, 0.3f}});
  w.ball.pos_cm = {20 * std::cos(M_PI / 6) + 7.79, 20 * std::sin(M_PI / 6) + 4.5};  // 20 cm centre-to-centre from S2's mount on its beam
  const IrSensorsSpec spec;
  const auto d = ir_distances(w, w.scene(), spec);
  EXPECT_NEAR(d[2], 60 - 10 - 9, 0.05) << "S3 ahead to the obstacle";
  // The ball at beam height (3 cm) is a circle of radius sqrt(r^2 - (3 - r)^2).
  const double r = w.field.ball_radius_cm, rb = std::sqrt(r * r - (3 - r) * (3 - r));
  EXPECT_NEAR(d[1], 20 - rb, 0.3) << "S2 at 30 degrees to the ball (three-ray beam: within 0.3 cm)";
  // The wall ahead of S3 when nothing is between.
  World wall;
  const double X = wall.field.length_cm / 2 + wall.field.border_cm;
  wall.self.pose = {X - 50, 100, 0};  // beside the goal
  wall.ball.pos_cm = {-150, 100};
  EXPECT_NEAR(ir_distances(wall, wall.scene(), spec)[2], 50 - 9, 1e-6);
  // Nothing in range: the maximum.
  World open;
  open.self.pose = {0, 0, 90};
  open.ball.pos_cm = {100, 0};
  EXPECT_DOUBLE_EQ(ir_distances(open, open.scene(), spec)[0], spec.max_range_cm);
}

TEST(Render, SameSeedSameImageAndLabels) {
  const Renderer r({}, {}, FieldSpec{});
  const World w = random_world(42);
  RenderOptions o;
  o.jpeg_quality = 80;
  const auto a = r.render(w, o, 9), b = r.render(w, o, 9), c = r.render(w, o, 10);
  EXPECT_EQ(cv::norm(a.image, b.image, cv::NORM_INF), 0.0);
  EXPECT_GT(cv::norm(a.image, c.image, cv::NORM_L1), 0.0) << "another noise seed";
  ASSERT_EQ(a.objects.size(), b.objects.size());
  for (std::size_t i = 0; i < a.objects.size(); ++i) {
    EXPECT_EQ(a.objects[i].box, b.objects[i].box);
    EXPECT_EQ(a.objects[i].visible_fraction, b.objects[i].visible_fraction);
  }
  const World w2 = random_world(42);
  EXPECT_EQ(w2.ball.pos_cm, w.ball.pos_cm);
  EXPECT_EQ(w2.robots.size(), w.robots.size());
}

// --goal-views: the camera of such a world looks at a goal's mouth (within
// 15 degrees), and most of them show the goal; without it, few do.
TEST(Render, GoalViewsFaceTheCameraToAGoal) {
  const Renderer r({}, {}, FieldSpec{});
  RandomWorldOptions facing;
  facing.goal_view_probability = 1;
  int goals_facing = 0, goals_random = 0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    const World w = random_world(seed, facing);
    const double L = w.field.length_cm / 2;
    const double view = w.self.pose.heading_deg + w.self.pan_deg;
    double off = 180;
    for (double gx : {-L, L}) {
      const double to = std::atan2(-w.self.pose.y_cm, gx - w.self.pose.x_cm) * 180 / M_PI;
      off = std::min(off, std::abs(std::remainder(view - to, 360.0)));
    }
    EXPECT_LE(off, 15.0 + 1e-9) << "seed " << seed;
    RenderOptions o;
    o.threads = 1;
    const auto shows_goal = [&](const World& world) {
      for (const auto& t : r.render(world, o, seed).objects) {
        if (t.kind == Kind::kGoal && t.visible_fraction >= 0.5) return true;
      }
      return false;
    };
    goals_facing += shows_goal(w);
    goals_random += shows_goal(random_world(seed));
  }
  EXPECT_GE(goals_facing, 14);
  EXPECT_GT(goals_facing, 2 * goals_random);
}

TEST(Render, IlluminationSetsBrightnessNoiseAndColourBalance) {
  const Renderer r({}, {}, FieldSpec{});
  const World w = demo_world();
  double last_mean = 0, last_noise = 1e9, last_rb = 1e9;
  for (double lux : {570.0, 780.0, 970.0}) {
    RenderOptions o;
    o.lux = lux;
    o.vignetting = false;
    const auto a = r.render(w, o, 1), b = r.render(w, o, 2);
    const cv::Scalar mean = cv::mean(a.image);
    cv::Mat diff;
    cv::subtract(a.image, b.image, diff, cv::noArray(), CV_32F);
    cv::Scalar m, sd;
    cv::meanStdDev(diff.reshape(1), m, sd);
    const double noise = sd[0] / std::sqrt(2.0);
    const double brightness = (mean[0] + mean[1] + mean[2]) / 3;
    const double red_over_blue = mean[2] / mean[0];
    EXPECT_GT(brightness, last_mean) << lux << " lux";
    EXPECT_LT(noise, last_noise) << lux << " lux";
    EXPECT_LT(red_over_blue, last_rb) << lux << " lux: dimmer lamps are warmer";
    std::printf("%4.0f lux: brightness %.1f, noise %.2f (8-bit levels), red/blue %.3f\n", lux, brightness, noise,
                red_over_blue);
    last_mean = brightness;
    last_noise = noise;
    last_rb = red_over_blue;
  }
}

}  // namespace
}  // namespace percept::sim
