#pragma once
// Ray intersection with the simulator's solids: spheres, vertical cylinders
// (with a top cap) and axis-aligned boxes. World frame: x along the field,
// y left, z up, centimetres.

#include <optional>

#include <Eigen/Core>

namespace percept::sim {

struct Ray {
  Eigen::Vector3d origin;
  Eigen::Vector3d dir;  // unit
};

struct Hit {
  double t;                // distance along the ray
  Eigen::Vector3d normal;  // unit, outward
};

struct Sphere {
  Eigen::Vector3d centre;
  double radius;
  std::optional<Hit> intersect(const Ray& r) const;
};

// Vertical cylinder standing on z = base_z.
struct Cylinder {
  Eigen::Vector2d axis_xy;
  double radius;
  double base_z;
  double height;
  std::optional<Hit> intersect(const Ray& r) const;
};

struct Box {
  Eigen::Vector3d lo, hi;
  std::optional<Hit> intersect(const Ray& r) const;
};

// 2D: distance along a floor-plane ray (unit dir) to a circle or a box
// outline, or nullopt.
std::optional<double> ray_circle_2d(const Eigen::Vector2d& o, const Eigen::Vector2d& d, const Eigen::Vector2d& c,
                                    double radius);
std::optional<double> ray_box_2d(const Eigen::Vector2d& o, const Eigen::Vector2d& d, const Eigen::Vector2d& lo,
                                 const Eigen::Vector2d& hi);

}  // namespace percept::sim
