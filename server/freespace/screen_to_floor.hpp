#pragma once
// The paper's screen-to-floor transformation (seed 001, 3.6, eq. 7-11), from
// four distances measured on the floor with the camera fixed (Fig. 5): its
// height, the nearest floor it sees (blind_y), how much farther the top of
// the image reaches (length_y), and the half-width seen at that far edge
// (length_x). Eq. 11 as printed divides the angle by screen_x after
// multiplying by (1 - 2 pixel_x), which for any pixel but the first is far
// outside the lens; we read it as beta * (1 - 2 pixel_x / screen_x), the
// angle running from +beta at the left edge to -beta at the right, and beta
// as the half-angle the far edge's half-width subtends (eq. 9 as printed is
// its complement). Eq. 10 as printed adds blind_y to a distance that already
// reaches it at the image's bottom; we leave that out. The pinhole head model (camera/head_geometry.hpp) is the
// project's other answer; percept-eval free-space measures both.

#include <optional>

#include <opencv2/core/types.hpp>

namespace percept::freespace {

struct FloorDistances {
  double height_cm = 26;     // height_y: the camera above the floor
  double blind_cm = 20;      // blind_y: from the camera's foot to the nearest floor in view
  double length_cm = 150;    // length_y: from there to the farthest floor at the image's top
  double half_width_cm = 90; // length_x: half the floor's width seen at the far edge
  double robot_cm = 0;       // robot_y: the robot's length (eq. 10 adds half of it)
};

class ScreenToFloor {
 public:
  ScreenToFloor(const FloorDistances& d, cv::Size screen);
  // Floor point (x to the left, y ahead, cm) of a pixel; nullopt outside the screen.
  std::optional<cv::Point2d> floor_of(cv::Point2d pixel) const;

  double alpha() const { return alpha_; }  // eq. 7: the depression of the nearest floor
  double theta() const { return theta_; }  // eq. 8: ... of the farthest
  double beta() const { return beta_; }    // eq. 9 (read as the half-angle across)

 private:
  FloorDistances d_;
  cv::Size screen_;
  double alpha_, theta_, beta_;
};

// The four distances as a user would measure them with a tape: where the
// floor under the bottom-centre, top-centre and top-left pixels is, from
// the camera's foot (each a floor point x left, y ahead).
FloorDistances measured_distances(double height_cm, cv::Point2d bottom_centre, cv::Point2d top_centre,
                                  cv::Point2d top_left);

}  // namespace percept::freespace
