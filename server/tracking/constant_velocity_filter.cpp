#include "tracking/constant_velocity_filter.hpp"

#include <Eigen/Dense>

namespace percept::tracking {

ConstantVelocityFilter::ConstantVelocityFilter(const Eigen::Vector2d& position, const Eigen::Matrix2d& position_cov,
                                               double speed_sigma) {
  x_ << position, 0, 0;
  p_.setZero();
  p_.topLeftCorner<2, 2>() = position_cov;
  p_.bottomRightCorner<2, 2>() = Eigen::Matrix2d::Identity() * speed_sigma * speed_sigma;
}

void ConstantVelocityFilter::predict(double dt, double accel_sigma) {
  Matrix4 f = Matrix4::Identity();
  f(0, 2) = f(1, 3) = dt;
  // Q = q * [dt^3/3 dt^2/2; dt^2/2 dt] per axis (continuous white acceleration).
  const double q = accel_sigma * accel_sigma;
  Matrix4 noise = Matrix4::Zero();
  for (int a = 0; a < 2; ++a) {
    noise(a, a) = q * dt * dt * dt / 3;
    noise(a, a + 2) = noise(a + 2, a) = q * dt * dt / 2;
    noise(a + 2, a + 2) = q * dt;
  }
  x_ = f * x_;
  p_ = f * p_ * f.transpose() + noise;
}

double ConstantVelocityFilter::distance2(const Eigen::Vector2d& z, const Eigen::Matrix2d& r) const {
  const Eigen::Vector2d innovation = z - x_.head<2>();
  const Eigen::Matrix2d s = p_.topLeftCorner<2, 2>() + r;
  return innovation.dot(s.ldlt().solve(innovation));
}

void ConstantVelocityFilter::update(const Eigen::Vector2d& z, const Eigen::Matrix2d& r) {
  const Eigen::Matrix2d s = p_.topLeftCorner<2, 2>() + r;
  const Eigen::Matrix<double, 4, 2> pht = p_.leftCols<2>();
  const Eigen::Matrix<double, 4, 2> gain = pht * s.inverse();
  x_ += gain * (z - x_.head<2>());
  Matrix4 ikh = Matrix4::Identity();
  ikh.leftCols<2>() -= gain;
  p_ = ikh * p_ * ikh.transpose() + gain * r * gain.transpose();
}

void ConstantVelocityFilter::transform(const Eigen::Matrix2d& rotation, const Eigen::Vector2d& translation) {
  Matrix4 t = Matrix4::Zero();
  t.topLeftCorner<2, 2>() = rotation;
  t.bottomRightCorner<2, 2>() = rotation;
  x_ = t * x_;
  x_.head<2>() += translation;
  p_ = t * p_ * t.transpose();
}

}  // namespace percept::tracking
