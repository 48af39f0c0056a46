#pragma once
// Our robot's three-wheel omnidirectional base: three omni wheels at 120
// degrees on a circle round the mass centre. Body velocity (forward, left,
// turn) <-> wheel rim speeds, and the pose a set of wheel speeds moves the
// robot to.

#include <array>

#include "world/world.hpp"

namespace percept::sim {

struct OmniBase {
  double wheel_radius_cm = 3.0;   // not needed for rim speeds; kept for wheel rpm
  double base_radius_cm = 7.5;    // mass centre to each wheel's contact point
  std::array<double, 3> wheel_angle_deg{60, 180, 300};  // where each wheel sits, from +x

  // Rim speed of each wheel (cm/s, positive counter-clockwise about the
  // centre) for a body velocity in the robot frame.
  std::array<double, 3> wheel_speeds(double forward_cm_s, double left_cm_s, double turn_deg_s) const;
  // The body velocity those rim speeds give (least squares; exact for three wheels).
  std::array<double, 3> body_velocity(const std::array<double, 3>& wheel_cm_s) const;
  // Moves `pose` for `dt_s` at the body velocity of the wheel speeds.
  Pose integrate(const Pose& pose, const std::array<double, 3>& wheel_cm_s, double dt_s) const;
};

}  // namespace percept::sim
