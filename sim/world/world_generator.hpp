#pragma once
// Worlds to render: a fixed demo scene, and seeded random scenes for
// datasets with objects placed where the camera can see them.

#include <cstdint>

#include "world/world.hpp"

namespace percept::sim {

// Our robot near its own half, the ball ahead, two teammates, three
// opponents, an obstacle, and things beyond the wall (an orange bucket, a
// robot-like box, a pair of feet).
World demo_world(const FieldSpec& field = {});

struct RandomWorldOptions {
  int robots_min = 1, robots_max = 5;
  int obstacles_max = 1;
  int distractors_max = 4;
  double ball_moving_probability = 0.3;  // the ball rolls (motion blur)
  // Share of worlds whose camera faces one of the goals (15 degrees either
  // side of its mouth centre): goals are otherwise in few images. At 0 the
  // worlds are those of earlier versions, seed for seed.
  double goal_view_probability = 0;
};

// Same seed, same world. The head pose is drawn too (pan -30..30, tilt
// 12..55 degrees); the ball and most robots land on the floor the camera sees.
World random_world(std::uint64_t seed, const RandomWorldOptions& options = {}, const FieldSpec& field = {});

// Nothing on the floor in view: our robot near one end looking down the
// field at `tilt_deg` (the ball behind it), for capturing the floor model.
World clear_floor_world(std::uint64_t seed, double tilt_deg, const FieldSpec& field = {});

// The seed of image `index` of `percept-sim dataset --set seed=N`: its
// world (random_world) and its frame's noise (Renderer::render) both take
// it, so any image of a dataset can be made again on its own.
constexpr std::uint64_t dataset_image_seed(std::uint64_t dataset_seed, std::uint64_t index) {
  return dataset_seed * 1'000'003ULL + index;
}

}  // namespace percept::sim
