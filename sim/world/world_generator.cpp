#include "world/world_generator.hpp"

#include <algorithm>
#include <cmath>
#include <random>

namespace percept::sim {
namespace {

void add_off_field_things(World& w, std::mt19937_64& rng, int n) {
  std::uniform_real_distribution<double> u(0, 1);
  const double X = w.field.length_cm / 2 + w.field.border_cm, Y = w.field.width_cm / 2 + w.field.border_cm;
  for (int i = 0; i < n; ++i) {
    DistractorSpec d;
    // Beyond a wall, 10..120 cm out.
    const int side = static_cast<int>(u(rng) * 4);
    const double out = 12 + u(rng) * 110, along = (u(rng) * 2 - 1);
    if (side < 2) {
      d.centre_cm = {(side ? 1 : -1) * (X + out), along * Y, 0};
    } else {
      d.centre_cm = {along * X, (side == 2 ? 1 : -1) * (Y + out), 0};
    }
    const double kind = u(rng);
    if (kind < 0.35) {  // orange-ish: a bucket, a cone, a ball of another size
      d.shape = u(rng) < 0.5 ? DistractorSpec::Shape::kSphere : DistractorSpec::Shape::kCylinder;
      d.radius_cm = 3 + u(rng) * 10;
      d.height_cm = 10 + u(rng) * 25;
      if (d.shape == DistractorSpec::Shape::kSphere) d.centre_cm.z() = d.radius_cm + u(rng) * 40;
      d.colour = {static_cast<float>(0.75 + 0.2 * u(rng)), static_cast<float>(0.25 + 0.25 * u(rng)),
                  static_cast<float>(0.05 + 0.1 * u(rng))};
    } else if (kind < 0.7) {  // people's feet and legs: dark, tall
      d.radius_cm = 5 + u(rng) * 3;
      d.height_cm = 60 + u(rng) * 40;
      const float g = static_cast<float>(0.08 + 0.2 * u(rng));
      d.colour = {g, g, static_cast<float>(g * (1 + 0.5 * u(rng)))};
    } else {  // robot-like boxes and bins
      d.radius_cm = 8 + u(rng) * 6;
      d.height_cm = 12 + u(rng) * 15;
      const float g = static_cast<float>(0.05 + 0.15 * u(rng));
      d.colour = {g, g, g};
    }
    w.distractors.push_back(d);
  }
}

}  // namespace

World demo_world(const FieldSpec& field) {
  World w;
  w.field = field;
  w.self.pose = {-90, -10, 5};
  w.self.pan_deg = 0;
  w.self.tilt_deg = 18;
  w.ball.pos_cm = {-40, -2};
  w.robots.push_back({Team::kYellow, 2, {-20, 35, 0}, {}});
  w.robots.push_back({Team::kYellow, 3, {-140, -90, 0}, {}});
  w.robots.push_back({Team::kBlue, 1, {10, -30, 0}, {}});
  w.robots.push_back({Team::kBlue, 4, {60, 20, 0}, {}});
  w.robots.push_back({Team::kBlue, 0, {170, 0, 0}, {}});
  w.obstacles.push_back({{-10, -80}, 10, 25, {0.35f, 0.35f, 0.38f}});
  DistractorSpec bucket;
  bucket.centre_cm = {260, 60, 0};
  bucket.radius_cm = 12;
  bucket.height_cm = 30;
  bucket.colour = {0.85f, 0.38f, 0.08f};
  w.distractors.push_back(bucket);
  DistractorSpec feet;
  feet.centre_cm = {250, -40, 0};
  feet.radius_cm = 6;
  feet.height_cm = 90;
  feet.colour = {0.12f, 0.10f, 0.16f};
  w.distractors.push_back(feet);
  feet.centre_cm = {255, -60, 0};
  w.distractors.push_back(feet);
  return w;
}

World random_world(std::uint64_t seed, const RandomWorldOptions& o, const FieldSpec& field) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  World w;
  w.field = field;
  const double L = w.field.length_cm / 2, W = w.field.width_cm / 2;
  w.self.pose = {(u(rng) * 2 - 1) * (L - 40), (u(rng) * 2 - 1) * (W - 40), u(rng) * 360 - 180};
  w.self.team = u(rng) < 0.5 ? Team::kYellow : Team::kBlue;
  w.self.pan_deg = (u(rng) * 2 - 1) * 30;
  w.self.tilt_deg = 12 + u(rng) * 43;  // 12..55 degrees
  if (o.goal_view_probability > 0 && u(rng) < o.goal_view_probability) {
    const double goal_x = (u(rng) < 0.5 ? -1 : 1) * L;
    const double to_goal = std::atan2(-w.self.pose.y_cm, goal_x - w.self.pose.x_cm) * 180 / M_PI;
    w.self.pose.heading_deg = to_goal - w.self.pan_deg + (u(rng) * 2 - 1) * 15;
  }
  const double a0 = (w.self.pose.heading_deg + w.self.pan_deg) * M_PI / 180;
  // Something in view: along the camera's direction, 15..200 cm out.
  const auto in_view = [&](double spread_deg, double near, double far) {
    const double a = a0 + (u(rng) * 2 - 1) * spread_deg * M_PI / 180;
    const double d = near + u(rng) * (far - near);
    // Inside the walls, clear of them.
    const double X = L + w.field.border_cm - 15, Y = W + w.field.border_cm - 15;
    return Eigen::Vector2d(std::clamp(w.self.pose.x_cm + d * std::cos(a), -X, X),
                           std::clamp(w.self.pose.y_cm + d * std::sin(a), -Y, Y));
  };
  // The floor the camera sees: from its height (~26 cm) and its vertical
  // half field of view (~22 degrees, kept a little inside).
  const double deg = M_PI / 180, cam_z = 26, half = 20;
  const double near = 6 + cam_z / std::tan(std::min(w.self.tilt_deg + half, 85.0) * deg);
  const double far = w.self.tilt_deg > half + 3 ? cam_z / std::tan((w.self.tilt_deg - half) * deg) : 250.0;
  w.ball.pos_cm = in_view(28, near, far);
  if (u(rng) < o.ball_moving_probability) {
    const double a = u(rng) * 2 * M_PI, v = 50 + u(rng) * 250;
    w.ball.vel_cm_s = {v * std::cos(a), v * std::sin(a)};
  }
  const int robots = o.robots_min + static_cast<int>(u(rng) * (o.robots_max - o.robots_min + 1));
  for (int i = 0; i < robots; ++i) {
    RobotSpec r;
    r.team = u(rng) < 0.5 ? Team::kYellow : Team::kBlue;
    r.id = static_cast<int>(u(rng) * 6);
    const Eigen::Vector2d p = in_view(35, near + 10, far + 80);
    r.pose = {p.x(), p.y(), u(rng) * 360};
    // Keep robots apart from each other, the ball and us.
    bool clear = (p - w.ball.pos_cm).norm() > 14 &&
                 (p - Eigen::Vector2d(w.self.pose.x_cm, w.self.pose.y_cm)).norm() > 25;
    for (const auto& other : w.robots) clear = clear && (p - Eigen::Vector2d(other.pose.x_cm, other.pose.y_cm)).norm() > 20;
    if (clear) w.robots.push_back(r);
  }
  const int obstacles = static_cast<int>(u(rng) * (o.obstacles_max + 1));
  for (int i = 0; i < obstacles; ++i) {
    const Eigen::Vector2d p = in_view(40, far, far + 150);
    const double radius = 8 + u(rng) * 6;
    bool clear = (p - w.ball.pos_cm).norm() > radius + 5;
    for (const auto& r : w.robots) clear = clear && (p - Eigen::Vector2d(r.pose.x_cm, r.pose.y_cm)).norm() > radius + 11;
    if (clear) w.obstacles.push_back({p, radius, 20 + u(rng) * 15, {0.35f, 0.35f, 0.38f}});
  }
  add_off_field_things(w, rng, static_cast<int>(u(rng) * (o.distractors_max + 1)));
  return w;
}

World clear_floor_world(std::uint64_t seed, double tilt_deg, const FieldSpec& field) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  World w;
  w.field = field;
  w.self.tilt_deg = tilt_deg;
  // Anywhere on the field, facing where the floor runs on for 260 cm across
  // the whole view (+-32 degrees) before a wall.
  const double X = field.length_cm / 2 + field.border_cm - 5, Y = field.width_cm / 2 + field.border_cm - 5;
  const double deg = M_PI / 180;
  for (int tries = 0; tries < 10000; ++tries) {
    w.self.pose = {(u(rng) * 2 - 1) * field.length_cm / 2, (u(rng) * 2 - 1) * field.width_cm / 2, u(rng) * 360 - 180};
    bool open = true;
    for (double a : {-32.0, 0.0, 32.0}) {
      const double h = (w.self.pose.heading_deg + a) * deg;
      open = open && std::fabs(w.self.pose.x_cm + 260 * std::cos(h)) < X && std::fabs(w.self.pose.y_cm + 260 * std::sin(h)) < Y;
    }
    if (open) break;
  }
  const double back = (w.self.pose.heading_deg + 180) * deg;  // the ball behind the robot
  w.ball.pos_cm = {w.self.pose.x_cm + 25 * std::cos(back), w.self.pose.y_cm + 25 * std::sin(back)};
  return w;
}

}  // namespace percept::sim
