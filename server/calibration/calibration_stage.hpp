#pragma once
// CalibrationStage: the pipeline's "calibrate" stage. Every object the
// camera saw (box and centroid, from the detect stage) gets its bearing and
// range from the robot's mass centre by the method calibration.method names,
// at the head pose of the image's capture time; sources CAMERA. Pixels are
// scaled to the size the model was trained at (640x480 without a model), so
// one model serves every capture size. Without a head pose (no link and no
// head.fixed) objects keep no place.

#include <atomic>
#include <cstdint>
#include <string>

#include "calibration/calibrator.hpp"
#include "pipeline/stage.hpp"
#include "settings/registry.hpp"

namespace percept::calibration {

struct CalibrationConfig {
  bool enabled = true;
  std::string method = "hybrid";
  std::string model = "calibration";  // folder inside vision.models_dir
  bool bias_correction = false;

  void register_all(settings::Registry& registry);
};

// The object class a learned calibration is trained on, for a frame kind.
std::string class_of(int kind);

class CalibrationStage final : public pipeline::Stage {
 public:
  // `intrinsics`: the camera.* settings (at their own size, not scaled to the
  // capture's); `models_dir`: vision.models_dir as found. Throws
  // std::runtime_error when a learned method is set and its model folder is
  // missing or bad.
  CalibrationStage(const CalibrationConfig& config, const camera::Intrinsics& intrinsics,
                   const camera::HeadGeometry& head, const std::string& models_dir);
  // With the model given (none: geometric for all), for tests and tools.
  CalibrationStage(const CalibrationConfig& config, const camera::Intrinsics& intrinsics,
                   const camera::HeadGeometry& head, std::optional<CalibrationModel> model);

  std::string name() const override { return "calibrate"; }
  void process(pipeline::FrameContext& context) override;
  std::uint64_t unplaced() const { return unplaced_; }

 private:
  Method method_;
  bool bias_correction_;
  cv::Size reference_;  // the pixels' size the calibrator works in
  Calibrator calibrator_;
  std::atomic<std::uint64_t> unplaced_{0};  // objects with no place (above the horizon)
};

}  // namespace percept::calibration
