#pragma once
// percept-eval fusion: how well the camera, the IR sensors and their TS
// fusion locate objects in simulated scenes whose truth is known. Each scene
// is a random world (sim/world) with the ball put in a random IR beam at a
// random distance; the renderer makes the camera image, the IR beams' true
// distances go through the Sharp sensor model (sim/ir), the 10-bit ADC and
// the link's ADC -> cm curve. The image runs through the camera stages
// (detect, calibrate) and then the fuse stage; each truth object is
// matched to its detection by box overlap, and to its beam by geometry.
// Truth distance is the mass centre's to the object's near surface along its
// bearing (what both sensors measure); truth bearing is its centre's.

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "calibration/calibration_stage.hpp"
#include "camera/head_geometry.hpp"
#include "fusion/fusion_config.hpp"
#include "pipeline/stage.hpp"
#include "robot/ir_mounts.hpp"
#include "vision/stage/vision_stage.hpp"

namespace percept::eval {

// The stages an image goes through: the camera's (detect, calibrate), then
// the fusion.
struct FusionStages {
  std::vector<std::unique_ptr<pipeline::Stage>> camera;
  std::unique_ptr<pipeline::Stage> fuse;
};
FusionStages make_fusion_stages(const vision::VisionConfig& vision, const camera::Intrinsics& intrinsics,
                                const camera::HeadGeometry& head, const fusion::FusionConfig& fusion,
                                const robot::IrGeometry& mounts, const calibration::CalibrationConfig& calibration = {});

struct ErrorStats {
  long n = 0;
  double sum_abs = 0, sum_sq = 0;
  void add(double error);
  double mean_abs() const;
  double rms() const;
};

enum Sensor { kCamera = 0, kIr = 1, kFused = 2 };

// One band of truth distance: errors of each sensor on the same objects.
struct BandRow {
  std::string band;
  std::array<ErrorStats, 3> range, bearing;  // by Sensor
};

struct FusionEvalOptions {
  std::uint64_t seed = 1;
  int scenes = 300;
  double lux = 780;
};

struct FusionEvalResult {
  std::vector<BandRow> rows;  // <20, 20-40, 40-80, >80 (camera and IR), shadow (IR only), all
  long truths = 0, camera_matched = 0, ir_matched = 0, shadow = 0, camera_only = 0;
};

// `progress(done, total)` is called after each scene.
FusionEvalResult run_fusion_eval(const FusionEvalOptions& options, FusionStages& stages,
                                 const camera::Intrinsics& intrinsics, const camera::HeadGeometry& head,
                                 const robot::IrGeometry& mounts, const std::function<void(int, int)>& progress);

std::string fusion_table(const FusionEvalResult& result);
std::string fusion_json(const FusionEvalResult& result, const FusionEvalOptions& options);

}  // namespace percept::eval
