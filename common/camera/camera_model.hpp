#pragma once
// CameraModel: a pinhole camera with two-term radial distortion (OpenCV's
// model with k1, k2; no tangential terms). Camera frame as in OpenCV: x right,
// y down, z along the optical axis; pixels with (0, 0) at the centre of the
// top-left pixel.

#include <optional>
#include <string>

#include <Eigen/Core>

#include "settings/registry.hpp"

namespace percept::camera {

struct Intrinsics {
  int width_px = 640;
  int height_px = 480;
  double fx_px = 554.3;  // 60 degrees horizontal field of view at 640 px
  double fy_px = 554.3;
  double cx_px = 319.5;
  double cy_px = 239.5;
  double k1 = -0.08;     // barrel distortion of a small board lens
  double k2 = 0.01;

  // The same lens on a sensor of another size (focal lengths and centre
  // scale with the width and height).
  Intrinsics resized(int width_px, int height_px) const;
  void register_all(settings::Registry& registry, const std::string& prefix);
};

class CameraModel {
 public:
  explicit CameraModel(const Intrinsics& intrinsics = {});

  const Intrinsics& intrinsics() const { return k_; }

  // Pixel of a point in the camera frame; nullopt behind the camera.
  std::optional<Eigen::Vector2d> project(const Eigen::Vector3d& p_cam) const;
  // Unit ray in the camera frame through a pixel (distortion removed).
  Eigen::Vector3d ray(const Eigen::Vector2d& pixel) const;

  // Distortion of normalised image coordinates and its inverse.
  Eigen::Vector2d distort(const Eigen::Vector2d& xy) const;
  Eigen::Vector2d undistort(const Eigen::Vector2d& xy_distorted) const;

 private:
  Intrinsics k_;
};

}  // namespace percept::camera
