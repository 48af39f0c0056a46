#include "camera/camera_model.hpp"

#include <cmath>

namespace percept::camera {

Intrinsics Intrinsics::resized(int w, int h) const {
  Intrinsics out = *this;
  const double sx = static_cast<double>(w) / width_px, sy = static_cast<double>(h) / height_px;
  out.width_px = w;
  out.height_px = h;
  out.fx_px = fx_px * sx;
  out.fy_px = fy_px * sy;
  out.cx_px = (cx_px + 0.5) * sx - 0.5;
  out.cy_px = (cy_px + 0.5) * sy - 0.5;
  return out;
}

void Intrinsics::register_all(settings::Registry& r, const std::string& p) {
  r.add(p + "fx_px", &fx_px, "focal length along x, pixels (at width_px)");
  r.add(p + "fy_px", &fy_px, "focal length along y, pixels (at height_px)");
  r.add(p + "cx_px", &cx_px, "principal point x, pixels");
  r.add(p + "cy_px", &cy_px, "principal point y, pixels");
  r.add(p + "k1", &k1, "radial distortion, r^2 term (negative: barrel)");
  r.add(p + "k2", &k2, "radial distortion, r^4 term");
}

CameraModel::CameraModel(const Intrinsics& intrinsics) : k_(intrinsics) {}

Eigen::Vector2d CameraModel::distort(const Eigen::Vector2d& xy) const {
  const double r2 = xy.squaredNorm();
  return xy * (1.0 + k_.k1 * r2 + k_.k2 * r2 * r2);
}

Eigen::Vector2d CameraModel::undistort(const Eigen::Vector2d& xyd) const {
  // Fixed-point iteration, as OpenCV's undistortPoints; converges in a few
  // steps for the mild distortion of a small lens.
  Eigen::Vector2d xy = xyd;
  for (int i = 0; i < 20; ++i) {
    const double r2 = xy.squaredNorm();
    const Eigen::Vector2d next = xyd / (1.0 + k_.k1 * r2 + k_.k2 * r2 * r2);
    if ((next - xy).squaredNorm() < 1e-24) return next;
    xy = next;
  }
  return xy;
}

std::optional<Eigen::Vector2d> CameraModel::project(const Eigen::Vector3d& p) const {
  if (p.z() <= 1e-9) return std::nullopt;
  const Eigen::Vector2d d = distort(Eigen::Vector2d(p.x() / p.z(), p.y() / p.z()));
  return Eigen::Vector2d(k_.fx_px * d.x() + k_.cx_px, k_.fy_px * d.y() + k_.cy_px);
}

Eigen::Vector3d CameraModel::ray(const Eigen::Vector2d& px) const {
  const Eigen::Vector2d xyd((px.x() - k_.cx_px) / k_.fx_px, (px.y() - k_.cy_px) / k_.fy_px);
  const Eigen::Vector2d xy = undistort(xyd);
  return Eigen::Vector3d(xy.x(), xy.y(), 1.0).normalized();
}

}  // namespace percept::camera
