#pragma once
// A constant-velocity Kalman filter in the plane: state (x, y, vx, vy) in
// cm and cm/s, measurements of (x, y). Process noise is white acceleration
// (the discretised continuous white-noise acceleration model), so the
// uncertainty grows with the time step, and a dropped frame only means a
// longer step.

#include <Eigen/Core>

namespace percept::tracking {

using Vector4 = Eigen::Matrix<double, 4, 1>;
using Matrix4 = Eigen::Matrix<double, 4, 4>;

class ConstantVelocityFilter {
 public:
  // At rest at `position`, with covariance `position_cov` and an isotropic
  // velocity standard deviation `speed_sigma`.
  ConstantVelocityFilter(const Eigen::Vector2d& position, const Eigen::Matrix2d& position_cov, double speed_sigma);

  // Moves the state `dt_s` on (dt_s >= 0); `accel_sigma` in cm/s^2.
  void predict(double dt_s, double accel_sigma);
  // Squared Mahalanobis distance of a measurement from the prediction.
  double distance2(const Eigen::Vector2d& z, const Eigen::Matrix2d& r) const;
  // Joins a measurement (Joseph form, which keeps the covariance symmetric
  // and positive).
  void update(const Eigen::Vector2d& z, const Eigen::Matrix2d& r);
  // Expresses the state in another frame: p' = rotation * p + translation,
  // velocity rotated (it is over the floor, not relative to the robot).
  void transform(const Eigen::Matrix2d& rotation, const Eigen::Vector2d& translation);

  Eigen::Vector2d position() const { return x_.head<2>(); }
  Eigen::Vector2d velocity() const { return x_.tail<2>(); }
  const Matrix4& covariance() const { return p_; }

 private:
  Vector4 x_;
  Matrix4 p_;
};

}  // namespace percept::tracking
