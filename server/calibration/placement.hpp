#pragma once
// Placements: objects put at known places in front of the robot and what the
// camera saw of them; the data a calibration is trained and measured on.
// A CSV with a header naming its columns (any order, others ignored):
//   tilt_deg, angle_deg, dist_cm, box_x_px, box_y_px, box_w_px, box_h_px  required
//   pan_deg (0 when absent), centroid_x_px, centroid_y_px (the box's centre
//   when absent), image (a path relative to the CSV's folder; may be empty)
// percept-sim calibration-map writes this format; on a real field, measure
// the placements and write the same columns (docs/calibration.md).

#include <string>
#include <vector>

#include "calibration/observation.hpp"

namespace percept::calibration {

struct Placement {
  Observation seen;
  Place truth;        // angle_deg, dist_cm
  std::string image;  // as written in the CSV
};

// Throws std::runtime_error naming the file, line and column of what is wrong.
std::vector<Placement> read_placements(const std::string& csv_path);
std::vector<Placement> parse_placements(const std::string& csv_text, const std::string& origin);

}  // namespace percept::calibration
