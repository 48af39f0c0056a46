#pragma once
// The motion free space suggests (seed 001, 3.4, eq. 4-5) and the voting
// filter over consecutive frames (3.9). The largest free region in view is
// the column with the tallest run of free cells up from the bottom row: its
// height y (cells) sets the top speed (eq. 4) and its offset x from the
// image's centre column takes speed off (eq. 5); the heading is that
// column's direction on the floor.

#include <cstdint>
#include <deque>
#include <functional>
#include <optional>
#include <vector>

#include "freespace/classify.hpp"

namespace percept::freespace {

struct Motion {
  double speed_cm_s = 0;
  double heading_deg = 0;  // robot frame, positive left
  int column = -1;         // the chosen column; -1: nothing free, stop
  int free_rows = 0;
};

// `heading_of(column)` gives the column's direction in degrees.
Motion motion_from_cells(const std::vector<Cell>& cells, int rows, int cols, double max_speed_cm_s,
                         const std::function<double(int)>& heading_of);

struct VotingSettings {
  std::uint32_t frames = 5;  // the window; 1 turns the filter off
  double sector_deg = 15;    // headings in one sector vote alike
};

// Each frame's motion votes for its (heading sector, moving or not); the
// output changes to a new vote only when that vote has the most of the
// window, so one noisy frame cannot start or stop the robot.
class VotingFilter {
 public:
  explicit VotingFilter(VotingSettings settings) : settings_(settings) {}
  Motion push(const Motion& m);
  void reset() { window_.clear(); out_.reset(); }

 private:
  struct Vote {
    long sector;
    bool moving;
    bool operator==(const Vote& o) const { return sector == o.sector && moving == o.moving; }
  };
  Vote vote_of(const Motion& m) const;

  VotingSettings settings_;
  std::deque<std::pair<Vote, Motion>> window_;
  std::optional<std::pair<Vote, Motion>> out_;
};

}  // namespace percept::freespace
