#pragma once
// Where the five IR distance sensors S1..S5 sit on the robot (Fig. 8 of seed
// 000): each beam's origin and direction in the robot frame (REP 103: x
// forward, y left, cm from the mass centre; angles positive left), and the
// beam's width. The simulator casts its beams from here; the service turns
// an IR range into a bearing and a distance from the mass centre with it.

#include <array>
#include <cstddef>
#include <string>

#include "settings/registry.hpp"

namespace percept::robot {

struct IrMount {
  double angle_deg;   // beam direction, 0 ahead, positive left
  double x_cm, y_cm;  // beam origin, robot frame
};

// A point of a beam: `range_cm` along it from its mount, in polar form
// around the mass centre.
struct BeamPoint {
  double bearing_deg;
  double range_cm;
};

struct IrGeometry {
  static constexpr std::size_t kSensors = 5;
  // S1 (left) .. S5 (right), radial on a 9 cm arc.
  std::array<IrMount, kSensors> mounts{{{60, 4.5, 7.79}, {30, 7.79, 4.5}, {0, 9, 0}, {-30, 7.79, -4.5}, {-60, 4.5, -7.79}}};
  double beam_width_cm = 3.0;  // emitter to receiver: the beam is a 3 cm wide strip

  // The point `range_cm` along sensor `i`'s beam (0-based), from the mass centre.
  BeamPoint beam_point(std::size_t i, double range_cm) const;
  // Signed distance of the point at (bearing, range) around the mass centre
  // from sensor `i`'s beam axis (positive left of it); +inf behind the mount.
  double offset_from_beam_cm(std::size_t i, double bearing_deg, double range_cm) const;

  // sN.angle_deg, sN.x_cm, sN.y_cm for N = 1..5 and beam_width_cm.
  void register_all(settings::Registry& registry, const std::string& prefix);
};

}  // namespace percept::robot
