#include "camera/head_geometry.hpp"

#include <cmath>

namespace percept::camera {
namespace {
constexpr double kDeg = M_PI / 180.0;
}

Eigen::Isometry3d HeadGeometry::camera_in_robot(double pan_deg, double tilt_deg) const {
  const Eigen::Matrix3d pan = Eigen::AngleAxisd(pan_deg * kDeg, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  // About +y (left), a positive angle turns +x (forward) down: tilt positive down.
  const Eigen::Matrix3d tilt = Eigen::AngleAxisd(tilt_deg * kDeg, Eigen::Vector3d::UnitY()).toRotationMatrix();
  Eigen::Matrix3d optical;  // columns: camera x (right), y (down), z (forward) at pan = tilt = 0
  optical << 0, 0, 1,  //
      -1, 0, 0,        //
      0, -1, 0;
  const Eigen::Vector3d pan_joint(pan_x_cm, pan_y_cm, pan_z_cm);
  const Eigen::Vector3d tilt_joint = pan_joint + pan * Eigen::Vector3d(tilt_forward_cm, 0, tilt_up_cm);
  const Eigen::Vector3d centre = tilt_joint + pan * tilt * Eigen::Vector3d(camera_forward_cm, 0, camera_up_cm);
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = pan * tilt * optical;
  t.translation() = centre;
  return t;
}

void HeadGeometry::register_all(settings::Registry& r, const std::string& p) {
  r.add(p + "pan_x_cm", &pan_x_cm, "pan joint, ahead of the mass centre");
  r.add(p + "pan_y_cm", &pan_y_cm, "pan joint, left of the mass centre");
  r.add(p + "pan_z_cm", &pan_z_cm, "pan joint, above the floor");
  r.add(p + "tilt_forward_cm", &tilt_forward_cm, "tilt axis ahead of the pan joint");
  r.add(p + "tilt_up_cm", &tilt_up_cm, "tilt axis above the pan joint");
  r.add(p + "camera_forward_cm", &camera_forward_cm, "optical centre ahead of the tilt axis");
  r.add(p + "camera_up_cm", &camera_up_cm, "optical centre above the tilt axis");
}

std::optional<Eigen::Vector3d> pixel_to_plane(const CameraModel& camera, const Eigen::Isometry3d& robot_T_camera,
                                              const Eigen::Vector2d& pixel, double height_cm) {
  const Eigen::Vector3d dir = robot_T_camera.linear() * camera.ray(pixel);
  const Eigen::Vector3d origin = robot_T_camera.translation();
  if (dir.z() >= -1e-9) return std::nullopt;  // level or upwards
  const double s = (height_cm - origin.z()) / dir.z();
  if (s <= 0) return std::nullopt;
  return origin + s * dir;
}

std::optional<Eigen::Vector2d> robot_to_pixel(const CameraModel& camera, const Eigen::Isometry3d& robot_T_camera,
                                              const Eigen::Vector3d& p_robot) {
  return camera.project(robot_T_camera.inverse() * p_robot);
}

Polar polar_of(const Eigen::Vector3d& p) {
  return Polar{std::atan2(p.y(), p.x()) / kDeg, std::hypot(p.x(), p.y())};
}

}  // namespace percept::camera
