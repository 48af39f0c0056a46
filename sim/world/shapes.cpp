#include "world/shapes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace percept::sim {

std::optional<Hit> Sphere::intersect(const Ray& r) const {
  const Eigen::Vector3d oc = r.origin - centre;
  const double b = oc.dot(r.dir);
  const double c = oc.squaredNorm() - radius * radius;
  const double disc = b * b - c;
  if (disc < 0) return std::nullopt;
  const double s = std::sqrt(disc);
  double t = -b - s;
  if (t <= 1e-6) t = -b + s;
  if (t <= 1e-6) return std::nullopt;
  return Hit{t, (r.origin + t * r.dir - centre) / radius};
}

std::optional<Hit> Cylinder::intersect(const Ray& r) const {
  std::optional<Hit> best;
  const double top = base_z + height;
  // Side: |(o + t d)_xy - axis| = radius.
  const Eigen::Vector2d o(r.origin.x() - axis_xy.x(), r.origin.y() - axis_xy.y());
  const Eigen::Vector2d d(r.dir.x(), r.dir.y());
  const double a = d.squaredNorm();
  if (a > 1e-12) {
    const double b = o.dot(d);
    const double c = o.squaredNorm() - radius * radius;
    const double disc = b * b - a * c;
    if (disc >= 0) {
      const double s = std::sqrt(disc);
      for (double t : {(-b - s) / a, (-b + s) / a}) {
        if (t <= 1e-6) continue;
        const double z = r.origin.z() + t * r.dir.z();
        if (z < base_z || z > top) continue;
        const Eigen::Vector2d n = (o + t * d) / radius;
        best = Hit{t, Eigen::Vector3d(n.x(), n.y(), 0)};
        break;
      }
    }
  }
  // Top cap.
  if (std::fabs(r.dir.z()) > 1e-12) {
    const double t = (top - r.origin.z()) / r.dir.z();
    if (t > 1e-6 && (!best || t < best->t)) {
      const Eigen::Vector2d p = o + t * d;
      if (p.squaredNorm() <= radius * radius) best = Hit{t, Eigen::Vector3d::UnitZ()};
    }
  }
  return best;
}

std::optional<Hit> Box::intersect(const Ray& r) const {
  double t0 = -std::numeric_limits<double>::infinity(), t1 = std::numeric_limits<double>::infinity();
  int axis0 = 0;
  double sign0 = 1;
  for (int i = 0; i < 3; ++i) {
    if (std::fabs(r.dir[i]) < 1e-12) {
      if (r.origin[i] < lo[i] || r.origin[i] > hi[i]) return std::nullopt;
      continue;
    }
    double a = (lo[i] - r.origin[i]) / r.dir[i];
    double b = (hi[i] - r.origin[i]) / r.dir[i];
    double s = -1;  // entering through the lo face
    if (a > b) {
      std::swap(a, b);
      s = 1;
    }
    if (a > t0) {
      t0 = a;
      axis0 = i;
      sign0 = s;
    }
    t1 = std::min(t1, b);
    if (t0 > t1) return std::nullopt;
  }
  if (t0 <= 1e-6) return std::nullopt;  // inside or behind
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  n[axis0] = sign0;
  return Hit{t0, n};
}

std::optional<double> ray_circle_2d(const Eigen::Vector2d& o, const Eigen::Vector2d& d, const Eigen::Vector2d& c,
                                    double radius) {
  const Eigen::Vector2d oc = o - c;
  const double b = oc.dot(d);
  const double disc = b * b - (oc.squaredNorm() - radius * radius);
  if (disc < 0) return std::nullopt;
  const double s = std::sqrt(disc);
  if (-b - s > 0) return -b - s;
  if (-b + s > 0) return 0.0;  // starts inside
  return std::nullopt;
}

std::optional<double> ray_box_2d(const Eigen::Vector2d& o, const Eigen::Vector2d& d, const Eigen::Vector2d& lo,
                                 const Eigen::Vector2d& hi) {
  const Box b{{lo.x(), lo.y(), -1}, {hi.x(), hi.y(), 1}};
  const auto h = b.intersect(Ray{{o.x(), o.y(), 0}, {d.x(), d.y(), 0}});
  if (!h) return std::nullopt;
  return h->t;
}

}  // namespace percept::sim
