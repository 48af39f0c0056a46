#pragma once
// Placements made with the head model itself: a ball-sized box whose bottom
// centre is the floor point at (angle, distance), as the default camera
// sees it at the given tilt. The geometric model places these exactly, so a
// test knows every method's answer.

#include <optional>
#include <vector>

#include "calibration/placement.hpp"
#include "camera/head_geometry.hpp"

namespace percept::calibration::testing {

inline std::optional<Placement> synthetic_placement(double angle_deg, double dist_cm, double tilt_deg,
                                                    const camera::Intrinsics& k = {}, const camera::HeadGeometry& head = {}) {
  const camera::CameraModel camera(k);
  const double a = angle_deg * M_PI / 180;
  const auto px = camera::robot_to_pixel(camera, head.camera_in_robot(0, tilt_deg), {dist_cm * std::cos(a), dist_cm * std::sin(a), 0});
  if (!px || px->x() < 20 || px->x() > k.width_px - 20 || px->y() < 30 || px->y() > k.height_px - 2) return std::nullopt;
  const double size = 1500.0 / dist_cm;  // a box that shrinks with distance
  Placement p;
  p.seen.tilt_deg = tilt_deg;
  p.seen.box = {px->x() - size / 2, px->y() + 1 - size, size, size};
  p.seen.centroid = {px->x(), px->y() + 1 - size / 2};
  p.truth = {angle_deg, dist_cm};
  return p;
}

// A grid of them over angles, distances and tilts, those the camera sees.
inline std::vector<Placement> synthetic_map(const std::vector<double>& angles, const std::vector<double>& dists,
                                            const std::vector<double>& tilts) {
  std::vector<Placement> out;
  for (double t : tilts) {
    for (double a : angles) {
      for (double d : dists) {
        if (auto p = synthetic_placement(a, d, t)) out.push_back(*p);
      }
    }
  }
  return out;
}

}  // namespace percept::calibration::testing
