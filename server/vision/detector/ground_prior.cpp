#include "vision/detector/ground_prior.hpp"

#include <algorithm>
#include <cmath>

#include "camera/head_geometry.hpp"

namespace percept::vision {

GroundPrior::GroundPrior(const camera::CameraModel& camera, const Eigen::Isometry3d& robot_T_camera, double size_cm) {
  const auto& k = camera.intrinsics();
  image_rows_ = k.height_px;
  // Rows below the image too: the bottoms of objects the image edge cuts.
  const int table = k.height_px + k.height_px / 2;
  lo_.assign(static_cast<std::size_t>(table), -1);
  hi_.assign(static_cast<std::size_t>(table), -1);
  const double columns[] = {0.0, k.cx_px, k.width_px - 1.0};
  for (int v = 0; v < table; ++v) {
    double lo = 1e9, hi = -1;
    for (double u : columns) {
      const auto floor = camera::pixel_to_plane(camera, robot_T_camera, {u, static_cast<double>(v)});
      if (!floor) continue;
      Eigen::Vector3d away(floor->x() - robot_T_camera.translation().x(), floor->y() - robot_T_camera.translation().y(), 0);
      if (away.norm() < 1e-9) continue;
      away.normalize();
      const auto top = camera::robot_to_pixel(camera, robot_T_camera, *floor + size_cm * away + Eigen::Vector3d(0, 0, size_cm));
      if (!top) continue;
      const double h = v - top->y();
      if (h <= 0) continue;
      lo = std::min(lo, h);
      hi = std::max(hi, h);
    }
    if (hi > 0) {
      lo_[static_cast<std::size_t>(v)] = lo;
      hi_[static_cast<std::size_t>(v)] = hi;
    }
  }
}

std::optional<std::pair<double, double>> GroundPrior::height_range(double bottom_row) const {
  const long v = std::lround(bottom_row);
  if (v < 0 || v >= static_cast<long>(lo_.size()) || lo_[static_cast<std::size_t>(v)] < 0) return std::nullopt;
  return std::make_pair(lo_[static_cast<std::size_t>(v)], hi_[static_cast<std::size_t>(v)]);
}

std::vector<std::pair<int, int>> GroundPrior::window_rows(double window_px, double object_px, double tolerance,
                                                         int reach_px) const {
  std::vector<std::pair<int, int>> out;
  const int last_top = image_rows_ + reach_px - static_cast<int>(std::ceil(window_px));
  for (int y = -reach_px; y <= last_top; ++y) {
    const auto r = height_range(y + (window_px + object_px) / 2 - 1);
    const bool fits = r && object_px >= r->first / (1 + tolerance) && object_px <= r->second * (1 + tolerance);
    if (!fits) continue;
    if (!out.empty() && out.back().second == y - 1) {
      out.back().second = y;
    } else {
      out.emplace_back(y, y);
    }
  }
  return out;
}

// The box bottom on the floor at horizontal distance r from the camera, its
// top edge at height s and distance r + s on the ray through the box top.
std::optional<double> GroundPrior::profile_size(const camera::CameraModel& cam, const Eigen::Isometry3d& pose, const cv::Rect& box) {
  const double u = box.x + box.width / 2.0;
  const auto floor = camera::pixel_to_plane(cam, pose, {u, box.y + box.height - 1.0});
  if (!floor) return std::nullopt;
  const Eigen::Vector3d o = pose.translation(), d = pose.linear() * cam.ray({u, static_cast<double>(box.y)});
  const double r = std::hypot(floor->x() - o.x(), floor->y() - o.y());
  const double dh = std::hypot(d.x(), d.y());
  // On the ray, horizontal distance t dh and height o.z + t d.z; want
  // t dh = r + s and o.z + t d.z = s.
  if (dh - d.z() <= 1e-9) return std::nullopt;
  const double t = (r + o.z()) / (dh - d.z());
  const double s = o.z() + t * d.z();
  if (t <= 0 || s <= 0) return std::nullopt;
  return s;
}

}  // namespace percept::vision
