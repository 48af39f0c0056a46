#include "eval_tool/track_eval_scenario.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "world/world_generator.hpp"

namespace percept::eval {
namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;

sim::Pose lerp(const sim::Waypoint& a, const sim::Waypoint& b, double t) {
  const double f = std::clamp((t - a.t_s) / (b.t_s - a.t_s), 0.0, 1.0);
  return {a.x_cm + f * (b.x_cm - a.x_cm), a.y_cm + f * (b.y_cm - a.y_cm), a.heading_deg + f * (b.heading_deg - a.heading_deg)};
}

// A robot going to and fro between two points, `legs` times over `duration_s`.
std::vector<sim::Waypoint> shuttle(double x0, double y0, double x1, double y1, double heading, double duration_s, int legs) {
  std::vector<sim::Waypoint> path;
  for (int i = 0; i <= legs; ++i) {
    const bool there = i % 2 == 1;
    path.push_back({duration_s * i / legs, there ? x1 : x0, there ? y1 : y0, heading});
  }
  return path;
}

}  // namespace

Eigen::Vector2d BallPath::position(double t) const {
  const double w = kTwoPi / period_s, s = t + phase_s;
  return centre_cm + Eigen::Vector2d(amplitude_cm.x() * std::sin(2 * w * s), amplitude_cm.y() * std::sin(w * s));
}

Eigen::Vector2d BallPath::velocity(double t) const {
  const double w = kTwoPi / period_s, s = t + phase_s;
  return {2 * w * amplitude_cm.x() * std::cos(2 * w * s), w * amplitude_cm.y() * std::cos(w * s)};
}

TrackScenario tracking_scenario(std::uint64_t seed, double duration_s) {
  std::mt19937_64 rng(seed);
  const auto u = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  TrackScenario out;
  sim::Scenario& s = out.scenario;
  s.world = sim::demo_world();
  s.world.robots.clear();
  s.world.obstacles.clear();
  s.duration_s = duration_s;
  const sim::Waypoint from{0, -115, u(-10, 10), 0}, to{std::max(duration_s, 1.0), -95, u(-15, 15), u(-20, 20)};
  s.world.self.path = {from, to};
  s.world.self.pose = {from.x_cm, from.y_cm, from.heading_deg};
  s.world.self.tilt_deg = 28;
  BallPath ball{{u(-40, -30), u(-10, 10)}, {u(15, 25), u(40, 50)}, u(7, 10), u(0, 10)};
  s.world.ball.pos_cm = ball.position(0);
  out.ball = ball;
  // One robot crosses between us and the ball, one behind it.
  const double t1 = u(3, 5), t2 = u(3.5, 6);
  s.world.robots.push_back({sim::Team::kBlue, 1, {-65, -70, 90},
                            shuttle(-65, -70, -65, 70, 90, duration_s, std::max(1, static_cast<int>(duration_s / t1)))});
  s.world.robots.push_back({sim::Team::kYellow, 2, {15, 70, -90},
                            shuttle(15, 70, 15, -70, -90, duration_s, std::max(1, static_cast<int>(duration_s / t2)))});
  // The head pans after the ball's bearing 0.4 s ago, at 0.7 of it.
  for (double t = 0; t <= duration_s + 0.25; t += 0.25) {
    const sim::Pose self = lerp(from, to, t - 0.4);
    const Eigen::Vector2d b = ball.position(t - 0.4);
    const Eigen::Vector3d in_robot = sim::world_to_robot(self, {b.x(), b.y(), 0});
    const double bearing = std::atan2(in_robot.y(), in_robot.x()) * 180 / std::numbers::pi;
    s.head.push_back({t, 0.7 * bearing, 28});
  }
  return out;
}

}  // namespace percept::eval
