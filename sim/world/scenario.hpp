#pragma once
// A scenario: a world and how it moves, from YAML (docs/simulator.md):
//
//   duration_s: 10
//   lux: 780
//   self: {x: -90, y: 0, heading: 0, pan: 0, tilt: 35,
//          path: [[t, x, y, heading], ...], head: [[t, pan, tilt], ...]}
//   ball: {x: -40, y: 0, vx: 0, vy: 0}
//   robots: [{team: blue, id: 1, x: 10, y: -30, heading: 0, path: [[t, x, y, heading], ...]}]
//   obstacles: [{x: -10, y: -80, radius: 10, height: 25}]
//
// Every key is optional; what is left out keeps the demo world's value.

#include <optional>
#include <string>
#include <vector>

#include "world/world.hpp"

namespace percept::sim {

struct HeadKey {
  double t_s, pan_deg, tilt_deg;
};

struct Scenario {
  World world;
  double duration_s = 10;
  std::optional<double> lux;  // the scenario's illumination; none: the render setting's
  std::vector<HeadKey> head;  // scripted head pose (when no firmware drives it)

  // Head pose at time t from the keyframes (the world's if there are none).
  std::pair<double, double> head_at(double t_s) const;

  // Throws std::runtime_error naming the file and what is wrong.
  static Scenario load(const std::string& path);
  static Scenario from_yaml(const std::string& yaml, const std::string& origin);
  // The built-in scenario: the ball rolls across in front of us while the
  // head follows it, robots cross behind.
  static Scenario demo();
};

}  // namespace percept::sim
