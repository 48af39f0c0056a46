#pragma once
// The four fuzzy sets over distance of seed 000's TS fusion (Fig. 9, not in
// the text): SHADOW, VERYCLOSE, CLOSE, FAR. They form a partition of unity
// (neighbours cross over linearly, memberships sum to 1), so six
// breakpoints define them; docs/fusion.md gives the reasons for each
// default. Distances are cm from the robot's mass centre.

#include <array>
#include <string>

#include "settings/registry.hpp"

namespace percept::fusion {

enum class Set { shadow = 0, veryclose, close, far };
inline constexpr std::size_t kSets = 4;

struct DistanceSets {
  double veryclose_from_cm = 17;  // SHADOW starts to fall, VERYCLOSE to rise
  double shadow_to_cm = 21;       // SHADOW is 0 from here, VERYCLOSE 1
  double close_from_cm = 25;      // VERYCLOSE starts to fall, CLOSE to rise
  double veryclose_to_cm = 35;    // VERYCLOSE is 0 from here, CLOSE 1
  double far_from_cm = 45;        // CLOSE starts to fall, FAR to rise
  double close_to_cm = 60;        // CLOSE is 0 from here, FAR 1

  // Memberships of `distance_cm` in SHADOW, VERYCLOSE, CLOSE, FAR; all 0
  // for a distance that is not finite.
  std::array<double, kSets> memberships(double distance_cm) const noexcept;
  // Throws std::invalid_argument unless each crossover rises (from < to)
  // and the crossovers come in order without overlapping.
  void validate() const;
  void register_all(settings::Registry& registry, const std::string& prefix);
};

}  // namespace percept::fusion
