#include "vision/detector/detect_settings.hpp"

#include <stdexcept>

namespace percept::vision {

DetectSettings::DetectSettings() {
  const DetectOptions d;
  min_size_px = static_cast<std::uint32_t>(d.scan.min_size.width);
  scale_factor = d.scan.scale_factor;
  min_neighbors = static_cast<std::uint32_t>(d.scan.min_neighbors);
  ground_prior = d.ground_prior;
  edge_regions = d.edge_regions;
  prior_tolerance = d.prior_tolerance;
  min_confidence = d.min_confidence;
}

void DetectSettings::register_all(settings::Registry& r, const std::string& p) {
  prefix_ = p;
  r.add(p + "min_size_px", &min_size_px, "smallest window searched, pixels (below the cascade's: upsampled)");
  r.add(p + "scale_factor", &scale_factor, "step between window sizes (over 1)");
  r.add(p + "min_neighbors", &min_neighbors, "accepted windows a detection needs");
  r.add(p + "ground_prior", &ground_prior, "search each window size only where an object on the floor has that size");
  r.add(p + "edge_regions", &edge_regions,
        "models refined by colour (goals) also give their SVM stage the large regions of their colour at the image's "
        "edge (goals seen close, which no window of the cascade's shape holds), models refined as a dark blob (robots) "
        "the dark grey regions there (robots cut by the edge, which the ground prior gives no window)");
  r.add(p + "prior_tolerance", &prior_tolerance,
        "box heights allowed off the ground prior (fraction); 0: each model's own, its training objects' size spread "
        "plus half a scale step");
  r.add(p + "min_confidence", &min_confidence,
        "report only detections at least this sure (0..1; the SVM stage's own threshold is 0.5, so up to 0.5 nothing "
        "changes): fewer false alarms, fewer objects found (percept-eval --confidences shows both)");
}

DetectOptions DetectSettings::options() const {
  const std::string& p = prefix_;
  if (!(scale_factor > 1)) throw std::invalid_argument(p + "scale_factor must be over 1, not " + std::to_string(scale_factor));
  if (!(prior_tolerance >= 0)) {
    throw std::invalid_argument(p + "prior_tolerance must not be negative, not " + std::to_string(prior_tolerance));
  }
  if (!(min_confidence >= 0 && min_confidence <= 1)) {
    throw std::invalid_argument(p + "min_confidence must be in 0..1, not " + std::to_string(min_confidence));
  }
  DetectOptions o;
  o.scan.min_size = {static_cast<int>(min_size_px), static_cast<int>(min_size_px)};
  o.scan.scale_factor = scale_factor;
  o.scan.min_neighbors = static_cast<int>(min_neighbors);
  o.ground_prior = ground_prior;
  o.edge_regions = edge_regions;
  o.prior_tolerance = prior_tolerance;
  o.min_confidence = min_confidence;
  return o;
}

}  // namespace percept::vision
