#pragma once
// Settings of the track stage (tracking.*), with their defaults; the reasons
// for each default are in docs/tracking.md.

#include <cstdint>

#include "settings/registry.hpp"

namespace percept::tracking {

// The fuzzy velocity's three sets (seed 000, eq. 5) over difP, the centroid's
// displacement per frame as a fraction of the image diagonal. A Ruspini
// partition: low is 1 up to low_full and falls to 0 at medium_peak; medium
// rises from low_full to 1 at medium_peak and falls to 0 at high_full; high
// rises from medium_peak to 1 at high_full. The three always sum to 1.
struct FuzzySets {
  double low_full = 0.005;    // 4 px of a 640x480 image (800 px diagonal): detector jitter
  double medium_peak = 0.02;  // 16 px
  double high_full = 0.06;    // 48 px
};

struct TrackingConfig {
  bool enabled = true;
  // Measurement noise of a camera position, in polar form.
  double bearing_sigma_deg = 1.0;
  double range_sigma_cm = 2.0;     // plus range_sigma_frac of the range
  double range_sigma_frac = 0.06;
  // Process noise: white acceleration of the constant-velocity model.
  double accel_sigma_cm_s2 = 150.0;
  double init_speed_sigma_cm_s = 100.0;  // a new track's velocity uncertainty
  // A detection may join a track when its squared Mahalanobis distance to
  // the track's prediction is below this (chi-square, 2 degrees of freedom:
  // 9.21 is the 99% point).
  double gate_chi2 = 9.21;
  std::uint32_t confirm_hits = 3;          // hits for a tentative track to be confirmed
  std::uint32_t end_misses = 10;           // misses in a row that end a confirmed track
  std::uint32_t tentative_end_misses = 2;  // ... a tentative one
  double max_coast_s = 1.0;                // a track unseen this long ends whatever its misses
  bool coast_out_of_view = true;           // a track predicted out of the image takes no misses
  FuzzySets fuzzy;

  void register_all(settings::Registry& registry);
};

}  // namespace percept::tracking
