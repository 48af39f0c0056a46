#include "calibration/calibrator.hpp"

#include <cmath>
#include <stdexcept>

namespace percept::calibration {

Method parse_method(const std::string& name) {
  if (name == "svr") return Method::kSvr;
  if (name == "geometric") return Method::kGeometric;
  if (name == "hybrid") return Method::kHybrid;
  throw std::invalid_argument("calibration method '" + name + "': svr, geometric or hybrid");
}

const char* method_name(Method m) {
  switch (m) {
    case Method::kSvr: return "svr";
    case Method::kGeometric: return "geometric";
    case Method::kHybrid: return "hybrid";
  }
  return "?";
}

namespace {

// A model file can hold anything that loads: what is not a number is no place.
std::optional<Place> finite(std::optional<Place> p) {
  if (p && (!std::isfinite(p->bearing_deg) || !std::isfinite(p->range_cm))) return std::nullopt;
  return p;
}

}  // namespace

std::optional<Place> Calibrator::locate(Method m, const Observation& o, const std::string& object_class,
                                        bool bias_correction) const {
  const bool learned = model_ && object_class == model_->object_class;
  if (m == Method::kSvr && learned) {
    const double angle = model_->svr_angle.predict(CalibrationModel::svr_angle_features(o));
    return finite(Place{angle + o.pan_deg + (bias_correction ? model_->angle_bias_deg : 0.0),
                        model_->svr_dist.predict(CalibrationModel::svr_dist_features(o))});
  }
  auto place = geometric_.locate(o);
  if (place && m == Method::kHybrid && learned) {
    const auto f = CalibrationModel::hybrid_features(o);
    place->bearing_deg += model_->hybrid_angle.predict(f);
    place->range_cm += model_->hybrid_dist.predict(f);
  }
  return finite(place);
}

}  // namespace percept::calibration
