#pragma once
// Settings of the free-space stage (free_space.*), with their defaults; the
// reasons for each are in docs/free-space.md.

#include <cstdint>
#include <string>

#include "freespace/classify.hpp"
#include "freespace/floor_matcher.hpp"
#include "freespace/motion.hpp"
#include "settings/registry.hpp"

namespace percept::freespace {

struct FreeSpaceConfig {
  bool enabled = false;
  std::string model = "floor.percept";  // the floor templates; relative paths are in the models folder
  bool capture_at_start = false;        // capture the floor from the first images (and save the model)
  std::uint32_t rows = 7, cols = 8;     // the paper's 8 columns x 7 rows
  double tilt_tolerance_deg = 3;        // use a bank captured this close to the head's tilt, else unknown
  double max_range_cm = 250;            // a row whose floor is farther has no template
  std::uint32_t capture_frames = 10;    // images of clear floor a capture takes at one tilt
  std::uint32_t polynomial_degree = 2;  // of the fitted E; 0: each cell's own median
  std::uint32_t row_step = 2;           // a capture's cells are matched on every row_step-th row (kept in the model)
  ThresholdSettings threshold;
  LightingSettings lighting;
  double max_speed_cm_s = 50;           // eq. 4's max_speed
  double interest_min = 4;              // eq. 6's response a peak needs
  std::string reassurance_dir;          // LABEL_N.png templates matched at the peak; "" : none
  double reassurance_min_score = 0.6;   // the normalised correlation a label needs
  VotingSettings voting;

  void register_all(settings::Registry& registry);
};

}  // namespace percept::freespace
