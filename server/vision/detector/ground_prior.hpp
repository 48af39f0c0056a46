#pragma once
// GroundPrior: an object standing on the floor, seen by a camera of known
// pose, has a known height in the image at each image row (seed 000's
// camera looks down at a flat field). The detector uses it to search each
// window size only on the rows where an object of that size can stand,
// instead of over the whole image (issue 5: "each row needs only a few
// scales").

#include <optional>
#include <utility>
#include <vector>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "camera/camera_model.hpp"

namespace percept::vision {

class GroundPrior {
 public:
  // The object is modelled by its side profile, a square `size_cm` high
  // and deep: its box bottom is the front edge on the floor, its box top
  // the back top edge (a ball, a robot or a goal seen from above looks
  // taller than its height alone, more so the steeper the view).
  GroundPrior(const camera::CameraModel& camera, const Eigen::Isometry3d& robot_T_camera, double size_cm);

  // Smallest and largest box height (px), over the image's columns, of an
  // object whose box bottom is on image row `bottom_row`; nullopt when that
  // row is at or above the horizon.
  std::optional<std::pair<double, double>> height_range(double bottom_row) const;

  // Ranges [first, last] of window top rows at which a square window of
  // `window_px` holding an object `object_px` tall at its centre fits the
  // floor, allowing box heights `tolerance` (a fraction) off the model;
  // windows may pass the image's top and bottom by `reach_px`.
  std::vector<std::pair<int, int>> window_rows(double window_px, double object_px, double tolerance, int reach_px = 0) const;

  // The profile size that explains an object's box (its bottom edge on the
  // floor, its top the back top edge); nullopt if the box does not stand on
  // the floor. percept-train estimates a model's size from these.
  static std::optional<double> profile_size(const camera::CameraModel& camera, const Eigen::Isometry3d& robot_T_camera,
                                            const cv::Rect& box);

 private:
  int image_rows_ = 0;
  std::vector<double> lo_, hi_;  // per bottom row, to half an image below it; lo_ < 0: above the horizon
};

}  // namespace percept::vision
