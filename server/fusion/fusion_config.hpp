#pragma once
// Settings of the fusion stage (fusion.*): the fuzzy sets, and how an
// object seen by the camera is paired with an IR beam.

#include <string>

#include "fusion/distance_sets.hpp"
#include "settings/registry.hpp"

namespace percept::fusion {

struct FusionConfig {
  bool enabled = true;
  DistanceSets sets;  // fusion.sets.*
  // The camera's object is in a beam when its floor point lies within this
  // of the beam's axis: half the beam (1.5 cm) plus half a typical object.
  double beam_lateral_cm = 6.0;
  // The beam's range belongs to the object when it agrees with the camera's
  // within max(agree_cm, agree_fraction * camera range); else the beam sees
  // something else and the object is fused without IR.
  double agree_cm = 8.0;
  double agree_fraction = 0.2;
  // A valid beam that no camera object explains is reported as an OBSTACLE.
  bool ir_obstacles = true;

  // Throws std::invalid_argument naming the bad setting.
  void validate() const;
  void register_all(settings::Registry& registry, const std::string& prefix);
};

}  // namespace percept::fusion
