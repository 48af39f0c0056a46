#pragma once
// The five IR distance sensors S1..S5 on our robot's front arc (Fig. 8 of
// seed 000): where each is mounted, and the distance each beam measures in
// a world: a beam is about 3 cm wide, so three parallel rays are cast and
// the nearest hit counts. Only solids that reach the beam's height are seen.

#include <array>
#include <string>

#include "robot/ir_mounts.hpp"
#include "settings/registry.hpp"
#include "world/world.hpp"

namespace percept::sim {

using robot::IrMount;

// The mounts and beam width (robot::IrGeometry, shared with the service),
// plus what only the simulated world needs.
struct IrSensorsSpec : robot::IrGeometry {
  double height_cm = 3.0;
  double max_range_cm = 150.0;  // nothing nearer: reads as this

  void register_all(settings::Registry& registry, const std::string& prefix);
};

// True distance from each sensor to what its beam hits (max_range_cm if nothing).
std::array<double, 5> ir_distances(const World& world, const Scene& scene, const IrSensorsSpec& spec);

}  // namespace percept::sim
