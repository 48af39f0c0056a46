#pragma once
// The built-in scenario of percept-eval tracks, drawn from a seed: our
// robot drives slowly and turns; the ball runs a figure of eight in front
// of it (scripted, so its velocity is known exactly); the head pans after
// the ball with a lag; two robots cross the view, one between us and the
// ball, one behind it.

#include <cstdint>
#include <optional>

#include <Eigen/Core>

#include "world/scenario.hpp"

namespace percept::eval {

// A figure of eight on the floor: centre + (ax sin 2wt', ay sin wt'), t' = t + phase.
struct BallPath {
  Eigen::Vector2d centre_cm{0, 0}, amplitude_cm{0, 0};
  double period_s = 8, phase_s = 0;

  Eigen::Vector2d position(double t_s) const;
  Eigen::Vector2d velocity(double t_s) const;
};

struct TrackScenario {
  sim::Scenario scenario;
  std::optional<BallPath> ball;  // none: the scenario's own ball rolls
};

TrackScenario tracking_scenario(std::uint64_t seed, double duration_s);

}  // namespace percept::eval
