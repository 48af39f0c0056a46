#include "tracking/tracking_config.hpp"

namespace percept::tracking {

void TrackingConfig::register_all(settings::Registry& r) {
  r.add("tracking.enabled", &enabled, "track objects across frames: track ids, velocity in cm/s, fuzzy velocity");
  r.add("tracking.bearing_sigma_deg", &bearing_sigma_deg, "standard deviation of a detection's bearing, degrees");
  r.add("tracking.range_sigma_cm", &range_sigma_cm, "standard deviation of a detection's range, cm (constant part)");
  r.add("tracking.range_sigma_frac", &range_sigma_frac,
        "standard deviation of a detection's range, part proportional to the range (0.06: 6%)");
  r.add("tracking.accel_sigma_cm_s2", &accel_sigma_cm_s2,
        "process noise: standard deviation of an object's acceleration, cm/s^2 (constant-velocity model)");
  r.add("tracking.init_speed_sigma_cm_s", &init_speed_sigma_cm_s,
        "standard deviation of a new track's velocity (it starts at rest), cm/s");
  r.add("tracking.gate_chi2", &gate_chi2,
        "a detection may join a track below this squared Mahalanobis distance (chi-square, 2 dof; 9.21: 99%)");
  r.add("tracking.confirm_hits", &confirm_hits, "detections a new track needs to be confirmed");
  r.add("tracking.end_misses", &end_misses, "frames in a row without its object that end a confirmed track");
  r.add("tracking.tentative_end_misses", &tentative_end_misses,
        "frames in a row without its object that end a track not yet confirmed");
  r.add("tracking.max_coast_s", &max_coast_s, "a track unseen this many seconds ends, whatever its misses");
  r.add("tracking.coast_out_of_view", &coast_out_of_view,
        "a track whose predicted position is out of the image (the head looked away) takes no misses, so it "
        "ends only after max_coast_s");
  r.add("tracking.fuzzy.low_full", &fuzzy.low_full,
        "fuzzy velocity: difP (centroid displacement per frame over the image diagonal) up to which low is 1");
  r.add("tracking.fuzzy.medium_peak", &fuzzy.medium_peak,
        "fuzzy velocity: difP where medium is 1 (low and high reach 0)");
  r.add("tracking.fuzzy.high_full", &fuzzy.high_full, "fuzzy velocity: difP from which high is 1 (medium reaches 0)");
}

}  // namespace percept::tracking
