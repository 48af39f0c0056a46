#pragma once
// percept-eval free-space: the free-space stage on simulated scenes against
// the simulator's per-cell truth (docs/free-space.md). The floor model is
// captured from clear-floor views of its own seed, never the test's; then
// each lighting condition renders fresh random scenes and every cell is
// scored. Also the normalisation's effect on clear floor (Fig. 3b-c) and
// the lighting adaptation on a slow ramp and a sudden step (Fig. 6).

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "camera/camera_model.hpp"
#include "camera/head_geometry.hpp"
#include "freespace/floor_model.hpp"
#include "freespace/free_space_config.hpp"
#include "vision/stage/vision_stage.hpp"

namespace percept::eval {

struct FreeSpaceEvalOptions {
  std::uint64_t seed = 1;           // the test scenes
  std::uint64_t capture_seed = 11;  // the clear-floor views of the model
  std::uint32_t images = 100;       // per lighting condition
  std::vector<double> lux{570, 660, 780, 800, 920, 970};
  bool uneven = true;               // also every lux level with uneven light
  std::vector<double> capture_tilts{12, 16, 20, 24, 28, 32, 36, 40, 44, 48, 52, 56};
  double capture_lux = 780;
  double min_clear = 0.99;          // a truth cell is free with this share of clear carpet and no footprint
  std::string model_path;           // a floor model file instead of capturing one
  freespace::FreeSpaceConfig config;
  vision::VisionConfig vision;      // the cascade detector run on the same scenes, for comparison
  bool compare_detector = true;
  camera::Intrinsics intrinsics;
  camera::HeadGeometry head;
};

struct CellCounts {
  // truth free / occupied x called free / occupied / unknown
  std::uint64_t ff = 0, fo = 0, fu = 0, of = 0, oo = 0, ou = 0;
  std::uint64_t frames = 0, footprint_frames = 0, footprint_free_frames = 0;  // frames with a footprint cell; ... called free
  std::uint64_t footprint_cells = 0, footprint_cells_free = 0;
  double stage_ms = 0;  // summed
  // The interest operator's peak (eq. 6): frames with a ball / goal in the
  // evaluated grid, peaks on it, and peaks on each kind of thing.
  std::uint64_t ball_frames = 0, ball_found = 0, goal_frames = 0, goal_found = 0;
  std::uint64_t peaks = 0, peaks_on_ball = 0, peaks_on_goal = 0, peaks_on_robot = 0, peaks_on_nothing = 0;
  // The reassurance's names for the peak (3.8): right (an object of that
  // kind within half a cell of the peak cell) or wrong.
  std::uint64_t named_ball = 0, named_ball_right = 0, named_goal = 0, named_goal_right = 0;
  // The cascade detector on the same scenes: the ball / goal found (IoU >= 0.5),
  // and balls and goals it reported where there was none.
  std::uint64_t detector_ball_found = 0, detector_goal_found = 0, detector_false = 0;

  void add(const CellCounts& o);
};

// Eq. 7-11 against the simulator's floor, per grid row (at the centre
// column and at the left edge), beside the pinhole head model with and
// without its lens distortion.
struct ScreenToFloorRow {
  double tilt_deg = 0;
  int row = 0;
  double true_ahead_cm = 0;
  double paper_centre_cm = 0, paper_edge_cm = 0;      // floor position error of eq. 10-11
  double pinhole_edge_cm = 0, undistorted_edge_cm = 0;  // the head model's, and without k1, k2
};

struct ConditionResult {
  std::string name;
  CellCounts counts;
};

struct LightingResult {
  std::string name;       // "ramp, adaptation on", ...
  double start_free = 0, end_free = 0;      // share of cells called free, first and last tenth of the run
  double start_n = 0, end_n = 0;            // mean normalised value D/E there (1: as captured)
  std::uint64_t held = 0;                   // frames whose change was not followed
};

struct FreeSpaceEvalResult {
  std::vector<ConditionResult> conditions;
  CellCounts all;
  // Clear floor, the pattern over the cells (robust spread over the median):
  // the paper's D against the row's template; D against the template brought
  // to each cell's clear-floor colour; the floor D over E.
  double before_cv = 0, cell_template_cv = 0, after_cv = 0;
  std::vector<LightingResult> lighting;
  std::vector<ScreenToFloorRow> screen_to_floor;
  std::size_t banks = 0;
};

using Progress = std::function<void(const std::string& what, std::uint32_t done, std::uint32_t all)>;

FreeSpaceEvalResult run_free_space_eval(const FreeSpaceEvalOptions& options, const Progress& progress);
// The floor model the evaluation captures (also `percept-train floor`'s
// recipe on simulated views).
freespace::FloorModel capture_sim_floor_model(const FreeSpaceEvalOptions& options, const Progress& progress);

std::string free_space_table(const FreeSpaceEvalResult& r, const FreeSpaceEvalOptions& o);
std::string free_space_json(const FreeSpaceEvalResult& r, const FreeSpaceEvalOptions& o);

}  // namespace percept::eval
