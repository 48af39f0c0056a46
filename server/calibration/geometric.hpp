#pragma once
// The geometric model of the pan-tilt head: the ray through the bottom
// centre of an object's box (its front contact with the floor) meets the
// floor; its bearing and range from the mass centre are the object's place.
// No training; it is as good as the intrinsics and head geometry settings.

#include <optional>

#include "calibration/observation.hpp"
#include "camera/head_geometry.hpp"

namespace percept::calibration {

class GeometricModel {
 public:
  GeometricModel(const camera::Intrinsics& intrinsics, const camera::HeadGeometry& head)
      : camera_(intrinsics), head_(head) {}
  // nullopt when the ray does not reach the floor (the box's bottom is
  // above the horizon).
  std::optional<Place> locate(const Observation& o) const;

 private:
  camera::CameraModel camera_;
  camera::HeadGeometry head_;
};

}  // namespace percept::calibration
