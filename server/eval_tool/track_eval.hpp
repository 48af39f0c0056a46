#pragma once
// percept-eval tracks: the track stage on a simulated run with ground truth.
// A ball runs a figure of eight in front of our robot, which drives slowly
// and turns while its head pans after the ball; two robots cross the view,
// one of them between us and the ball. Each frame is rendered, run through
// the stage list (detect, then track) and matched to the truth's objects;
// the figures: identity switches per 1000 frames, velocity error against
// the truth (cm/s RMS, over confirmed tracks), and whether the ball's track
// is kept through frames whose ball detection is withheld.

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "calibration/calibration_stage.hpp"
#include "camera/camera_model.hpp"
#include "camera/head_geometry.hpp"
#include "pipeline/pipeline.hpp"
#include "tracking/track_stage.hpp"
#include "vision/stage/vision_stage.hpp"

namespace percept::eval {

struct TrackEvalOptions {
  std::uint64_t seed = 1;        // the scenario's motion and the sensor noise
  std::uint32_t frames = 300;
  double fps = 30;
  std::uint32_t withheld_frames = 5;  // the ball's detections withheld once, half way
  std::string scenario;          // a scenario YAML instead of the built-in one (then the seed is the noise only)
  vision::VisionConfig vision;
  calibration::CalibrationConfig calibration;  // the calibrate stage between detect and track
  tracking::TrackingConfig tracking;
  camera::Intrinsics intrinsics;
  camera::HeadGeometry head;
};

// Per class of object (ball; robots and obstacles; goals are not scored).
struct ClassFigures {
  std::uint64_t matched = 0;        // detections matched to a truth object
  std::uint64_t id_switches = 0;    // a truth object's track id changed from its last
  std::uint64_t velocity_samples = 0;
  double velocity_rms_cm_s = 0;     // over confirmed tracks of at least kSettledFrames
};

struct TrackEvalResult {
  std::uint64_t seed = 0;
  std::uint32_t frames = 0;
  ClassFigures ball, robots;
  double id_switches_per_1000_frames = 0;  // both classes
  // The withheld ball detections: the frames, the ball's track id before
  // and after (0: none), and whether it was kept.
  std::uint64_t withheld_from = 0;
  std::uint32_t withheld = 0;
  std::uint32_t id_before = 0, id_after = 0;
  bool kept = false;
  tracking::TrackFigures track_figures;
  double ms_per_frame = 0;  // render excluded: the stages alone
};

inline constexpr std::uint32_t kSettledFrames = 15;

// The stages a frame goes through, in order: detect, `occlusion` (the
// eval's, which withholds detections), track; `track` is set to the track
// stage. (Calibrate and fuse go between occlusion and track.)
void add_stages(pipeline::Pipeline& stages, const TrackEvalOptions& options, std::unique_ptr<pipeline::Stage> occlusion,
                tracking::TrackStage*& track);

// Progress: frames done, of all.
using Progress = std::function<void(std::uint32_t, std::uint32_t)>;
TrackEvalResult run_track_eval(const TrackEvalOptions& options, const Progress& progress = {});

std::string table(const TrackEvalResult& r);
std::string json(const TrackEvalResult& r);

}  // namespace percept::eval
