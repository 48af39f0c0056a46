#pragma once
// What a calibration turns into a place: an object's pixel box and centroid
// with the head pose the image was taken at, and the place it gives: bearing
// (degrees, positive left) and range (cm) from the robot's mass centre.

#include <opencv2/core/types.hpp>

namespace percept::calibration {

struct Observation {
  cv::Rect2d box;          // pixels
  cv::Point2d centroid;    // pixels
  double pan_deg = 0;      // head pan, positive left
  double tilt_deg = 0;     // head tilt, positive down
};

struct Place {
  double bearing_deg = 0;
  double range_cm = 0;
};

}  // namespace percept::calibration
