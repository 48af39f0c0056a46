#pragma once
// The paper's fuzzy velocity (seed 000, eq. 5): memberships of difP, the
// object's centroid displacement between frames n-1 and n as a fraction of
// the image diagonal (the universe of discourse), in the sets low, medium
// and high (tracking_config.hpp: FuzzySets; docs/tracking.md: why).

#include <stdexcept>

#include "tracking/tracking_config.hpp"

namespace percept::tracking {

struct Memberships {
  double low = 0, medium = 0, high = 0;
};

// Throws std::invalid_argument unless 0 <= low_full < medium_peak < high_full <= 1.
void check(const FuzzySets& sets);

// Memberships of `dif` (a fraction of the diagonal; below 0 reads as 0).
Memberships memberships(const FuzzySets& sets, double dif);

}  // namespace percept::tracking
