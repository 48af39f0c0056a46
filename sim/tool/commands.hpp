#pragma once
// The percept-sim commands.

#include <string>
#include <vector>

#include "tool/sim_settings.hpp"

namespace percept::sim {

struct CommandOptions {
  std::string out;
  std::uint32_t count = 600;
  std::vector<double> lux{570, 660, 780, 800, 920, 970};
  double goal_views = 0;  // dataset: share of images facing a goal
  std::vector<double> tilts{20, 35, 50, 65};
  std::string scenario;
  double fps = 30;
  double duration_s = 0;  // 0: the scenario's
  bool images = true;
  bool random = false;  // frame: a random world instead of the demo one
  std::string sequence;  // clear-floor: "", "ramp" or "step" of the light
};

int run_dataset(const SimSettings& s, const CommandOptions& o);
int run_calibration_map(const SimSettings& s, const CommandOptions& o);
int run_video(const SimSettings& s, const CommandOptions& o);
int run_frame(const SimSettings& s, const CommandOptions& o);
int run_clear_floor(const SimSettings& s, const CommandOptions& o);

}  // namespace percept::sim
