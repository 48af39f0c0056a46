#pragma once
// Calibrator: an object's place by the method a setting names: "svr" (the
// paper's), "geometric" (the head model alone) or "hybrid" (geometry plus
// the learned correction). The learned methods know the class they were
// trained on (the calibration map's ball); other objects, and every object
// when no model is loaded, get the geometric place.

#include <optional>
#include <string>

#include "calibration/geometric.hpp"
#include "calibration/model.hpp"

namespace percept::calibration {

enum class Method { kSvr, kGeometric, kHybrid };
// Throws std::invalid_argument for a name other than svr, geometric, hybrid.
Method parse_method(const std::string& name);
const char* method_name(Method m);

class Calibrator {
 public:
  Calibrator(GeometricModel geometric, std::optional<CalibrationModel> model)
      : geometric_(std::move(geometric)), model_(std::move(model)) {}

  // nullopt when the method cannot place it (the box's bottom above the
  // horizon for the geometric and hybrid methods).
  std::optional<Place> locate(Method m, const Observation& o, const std::string& object_class,
                              bool bias_correction = false) const;
  const std::optional<CalibrationModel>& model() const { return model_; }
  const GeometricModel& geometric() const { return geometric_; }

 private:
  GeometricModel geometric_;
  std::optional<CalibrationModel> model_;
};

}  // namespace percept::calibration
