#pragma once
// Random but plausible frames: every field of the schema set, values in their
// physical ranges (bearing within the camera's view, ranges 5..300 cm, ...).

#include <cstdint>

#include "percept.pb.h"

namespace percept::testing {

struct RandomFrameOptions {
  int objects = 5;
  bool free_space = true;  // a 12x16 grid
  bool extras = true;      // IR ranges, suggested motion, stage timings
};

// Same seed, same frame.
v1::Frame random_frame(std::uint64_t seed, const RandomFrameOptions& options = {});

}  // namespace percept::testing
