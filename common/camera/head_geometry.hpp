#pragma once
// HeadGeometry: where the camera is on the robot for a given pan and tilt.
// Robot frame (ROS REP 103): origin at the robot's mass centre on the floor,
// x forward, y left, z up, centimetres. The pan axis is vertical through
// (pan_x, pan_y) at height pan_z; the tilt axis is horizontal, tilt_forward
// ahead of and tilt_up above the pan joint (turning with the pan); the
// camera's optical centre sits camera_forward ahead of and camera_up above
// the tilt axis (turning with both). Pan is positive to the left, tilt
// positive down; at (0, 0) the camera looks straight ahead, level.

#include <optional>
#include <string>

#include <Eigen/Geometry>

#include "camera/camera_model.hpp"
#include "settings/registry.hpp"

namespace percept::camera {

struct HeadGeometry {
  double pan_x_cm = 4.0;
  double pan_y_cm = 0.0;
  double pan_z_cm = 22.0;
  double tilt_forward_cm = 1.5;
  double tilt_up_cm = 3.0;
  double camera_forward_cm = 2.0;
  double camera_up_cm = 1.0;

  // Pose of the camera frame (OpenCV axes) in the robot frame.
  Eigen::Isometry3d camera_in_robot(double pan_deg, double tilt_deg) const;
  void register_all(settings::Registry& registry, const std::string& prefix);
};

// The point where the ray through `pixel` meets the plane z = height_cm
// (robot frame); nullopt if the ray does not go down to it.
std::optional<Eigen::Vector3d> pixel_to_plane(const CameraModel& camera, const Eigen::Isometry3d& robot_T_camera,
                                              const Eigen::Vector2d& pixel, double height_cm = 0.0);

// Pixel of a robot-frame point; nullopt behind the camera.
std::optional<Eigen::Vector2d> robot_to_pixel(const CameraModel& camera, const Eigen::Isometry3d& robot_T_camera,
                                              const Eigen::Vector3d& p_robot);

// Bearing (degrees, 0 ahead, positive left) and range (cm) of a robot-frame
// point from the robot's mass centre, measured on the floor.
struct Polar {
  double bearing_deg;
  double range_cm;
};
Polar polar_of(const Eigen::Vector3d& p_robot);

}  // namespace percept::camera
