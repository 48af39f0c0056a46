#include "calibration/geometric.hpp"

namespace percept::calibration {

std::optional<Place> GeometricModel::locate(const Observation& o) const {
  const Eigen::Isometry3d pose = head_.camera_in_robot(o.pan_deg, o.tilt_deg);
  const Eigen::Vector2d contact(o.box.x + o.box.width / 2.0, o.box.y + o.box.height - 1.0);
  const auto floor = camera::pixel_to_plane(camera_, pose, contact);
  if (!floor) return std::nullopt;
  const auto polar = camera::polar_of(*floor);
  return Place{polar.bearing_deg, polar.range_cm};
}

}  // namespace percept::calibration
