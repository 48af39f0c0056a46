#pragma once
// GroundPrior: an object standing on the floor, seen by a camera of known
// pose, has a known height in the image at each image row (seed 000's
// camera looks down at a flat field). The detector uses it to search each
// window size only on the rows where an object of that size can stand,
// instead of over the whole image (issue 5: "each row needs only a few
// scales").

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "camera/camera_model.hpp"

namespace percept::vision {

// How an object's box follows from where it stands: a box profile (a
// square `size_cm` high and deep seen from the side: the box bottom is its
// front edge on the floor, the box top its back top edge; robots, goals) or
// a sphere of diameter `size_cm` resting on the floor (the box is its
// silhouette, which seen from above is taller than a box's front-to-back
// line: the ball).
enum class Shape { kBox, kSphere };
Shape parse_shape(const std::string& name);  // box | sphere; throws std::invalid_argument

struct Profile {
  Shape shape = Shape::kBox;
  double size_cm = 0;
};

// The floor points a GroundPrior is read off, for one camera pose: those
// seen along the image's left, middle and right columns at every 8th row
// (heights change slowly with the row), from half an image above it to
// half an image below the prior's table, nullopt where the ray does not
// reach the floor. They are the same for every model's prior, so a
// detector makes them once a pose: finding the floor point of a pixel is
// half of a prior's cost (undistortion by iteration). The points are in
// the robot's frame, so they hold for this pose only (its pan included).
class FloorSamples {
 public:
  FloorSamples(const camera::CameraModel& camera, const Eigen::Isometry3d& robot_T_camera);
  // Per column, the floor points from the top row down.
  using Column = std::vector<std::optional<Eigen::Vector3d>>;
  const std::vector<Column>& columns() const { return columns_; }
  const Eigen::Isometry3d& pose() const { return pose_; }

 private:
  Eigen::Isometry3d pose_;
  std::vector<Column> columns_;
};

class GroundPrior {
 public:
  GroundPrior(const camera::CameraModel& camera, const Eigen::Isometry3d& robot_T_camera, const Profile& profile);
  // The same for the pose `floor` was made for, from its samples.
  GroundPrior(const camera::CameraModel& camera, const Profile& profile, const FloorSamples& floor);

  // Smallest and largest box height (px), over the image's columns, of an
  // object whose box bottom is on image row `bottom_row`; nullopt when that
  // row is at or above the horizon.
  std::optional<std::pair<double, double>> height_range(double bottom_row) const;

  // Ranges [first, last] of window top rows at which a square window of
  // `window_px` holding an object `object_px` tall at its centre fits the
  // floor, allowing box heights `tolerance` (a fraction) off the model;
  // windows may pass the image's top and bottom by `reach_px`.
  std::vector<std::pair<int, int>> window_rows(double window_px, double object_px, double tolerance, int reach_px = 0) const;

  // The size (of `shape`) that explains an object's box, its bottom on the
  // floor; nullopt if the box does not stand on the floor. percept-train
  // estimates a model's size from these.
  static std::optional<double> fit_size(Shape shape, const camera::CameraModel& camera,
                                        const Eigen::Isometry3d& robot_T_camera, const cv::Rect& box);

 private:
  int image_rows_ = 0;
  std::vector<double> lo_, hi_;  // per bottom row, to half an image below it; lo_ < 0: above the horizon
};

}  // namespace percept::vision
