#include "world/omni_base.hpp"

#include <cmath>

#include <Eigen/Dense>

namespace percept::sim {
namespace {
constexpr double kDeg = M_PI / 180.0;
}

std::array<double, 3> OmniBase::wheel_speeds(double vx, double vy, double w_deg) const {
  std::array<double, 3> out{};
  const double w = w_deg * kDeg;
  for (std::size_t i = 0; i < 3; ++i) {
    const double a = wheel_angle_deg[i] * kDeg;
    // Each wheel rolls tangentially to the base circle.
    out[i] = -std::sin(a) * vx + std::cos(a) * vy + base_radius_cm * w;
  }
  return out;
}

std::array<double, 3> OmniBase::body_velocity(const std::array<double, 3>& s) const {
  Eigen::Matrix3d m;
  for (int i = 0; i < 3; ++i) {
    const double a = wheel_angle_deg[static_cast<std::size_t>(i)] * kDeg;
    m.row(i) << -std::sin(a), std::cos(a), base_radius_cm;
  }
  const Eigen::Vector3d v = m.colPivHouseholderQr().solve(Eigen::Vector3d(s[0], s[1], s[2]));
  return {v.x(), v.y(), v.z() / kDeg};
}

Pose OmniBase::integrate(const Pose& p, const std::array<double, 3>& wheel_cm_s, double dt) const {
  const auto v = body_velocity(wheel_cm_s);
  // Exact for a constant body velocity: the arc the robot drives.
  const double h0 = p.heading_deg * kDeg, w = v[2] * kDeg;
  double dx, dy;
  if (std::fabs(w) < 1e-9) {
    dx = (v[0] * std::cos(h0) - v[1] * std::sin(h0)) * dt;
    dy = (v[0] * std::sin(h0) + v[1] * std::cos(h0)) * dt;
  } else {
    const double h1 = h0 + w * dt;
    dx = (v[0] * (std::sin(h1) - std::sin(h0)) + v[1] * (std::cos(h1) - std::cos(h0))) / w;
    dy = (v[0] * (std::cos(h0) - std::cos(h1)) + v[1] * (std::sin(h1) - std::sin(h0))) / w;
  }
  return {p.x_cm + dx, p.y_cm + dy, p.heading_deg + v[2] * dt};
}

}  // namespace percept::sim
