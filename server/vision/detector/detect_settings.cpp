#include "vision/detector/detect_settings.hpp"

#include <stdexcept>

namespace percept::vision {

void DetectSettings::register_all(settings::Registry& r, const std::string& p) {
  prefix_ = p;
  r.add(p + "min_size_px", &min_size_px_, "smallest window searched, pixels (below the cascade's: upsampled)");
  r.add(p + "scale_factor", &options_.scan.scale_factor, "step between window sizes (over 1)");
  r.add(p + "min_neighbors", &min_neighbors_, "accepted windows a detection needs");
  r.add(p + "ground_prior", &options_.ground_prior, "search each window size only where an object on the floor has that size");
  r.add(p + "edge_regions", &options_.edge_regions,
        "models refined by colour (goals) also give their SVM stage the large regions of their colour at the image's "
        "edge (goals seen close, which no window of the cascade's shape holds), models refined as a blob (the ball) or a "
        "dark blob (robots) their bright or dark grey regions there (objects cut by the edge, which the ground prior "
        "gives no window)");
  r.add(p + "prior_tolerance", &options_.prior_tolerance,
        "box heights allowed off the ground prior (fraction); 0: each model's own, its training objects' size spread "
        "plus half a scale step");
  r.add(p + "min_confidence", &options_.min_confidence,
        "report only detections at least this sure (0..1; the SVM stage's own threshold is 0.5, so up to 0.5 nothing "
        "changes): fewer false alarms, fewer objects found (percept-eval --confidences shows both)");
}

DetectOptions DetectSettings::options() const {
  const std::string& p = prefix_;
  DetectOptions o = options_;
  if (!(o.scan.scale_factor > 1)) {
    throw std::invalid_argument(p + "scale_factor must be over 1, not " + std::to_string(o.scan.scale_factor));
  }
  if (!(o.prior_tolerance >= 0)) {
    throw std::invalid_argument(p + "prior_tolerance must not be negative, not " + std::to_string(o.prior_tolerance));
  }
  if (!(o.min_confidence >= 0 && o.min_confidence <= 1)) {
    throw std::invalid_argument(p + "min_confidence must be in 0..1, not " + std::to_string(o.min_confidence));
  }
  o.scan.min_size = {static_cast<int>(min_size_px_), static_cast<int>(min_size_px_)};
  o.scan.min_neighbors = static_cast<int>(min_neighbors_);
  return o;
}

}  // namespace percept::vision
