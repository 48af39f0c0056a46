#include "freespace/screen_to_floor.hpp"

#include <cmath>

namespace percept::freespace {

ScreenToFloor::ScreenToFloor(const FloorDistances& d, cv::Size screen) : d_(d), screen_(screen) {
  alpha_ = std::atan(d.height_cm / d.blind_cm);                   // eq. 7
  theta_ = std::atan(d.height_cm / (d.blind_cm + d.length_cm));   // eq. 8
  beta_ = std::atan(d.half_width_cm / (d.blind_cm + d.length_cm));  // eq. 9, as the half-angle
}

std::optional<cv::Point2d> ScreenToFloor::floor_of(cv::Point2d p) const {
  if (!(p.x >= 0 && p.y >= 0 && p.x <= screen_.width && p.y <= screen_.height)) return std::nullopt;
  // eq. 10: pixel_y counts from the top, where the depression is theta.
  const double y = d_.height_cm / std::tan(theta_ + p.y * (alpha_ - theta_) / screen_.height);
  // eq. 11 (see the header): x grows to the left.
  const double x = std::tan(beta_ * (1 - 2 * p.x / screen_.width)) * y;
  return cv::Point2d(x, y + d_.robot_cm / 2);
}

FloorDistances measured_distances(double height_cm, cv::Point2d bottom_centre, cv::Point2d top_centre,
                                  cv::Point2d top_left) {
  FloorDistances d;
  d.height_cm = height_cm;
  d.blind_cm = bottom_centre.y;
  d.length_cm = top_centre.y - bottom_centre.y;
  d.half_width_cm = std::fabs(top_left.x);
  return d;
}

}  // namespace percept::freespace
