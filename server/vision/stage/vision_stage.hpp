#pragma once
// VisionStage: the pipeline's "detect" stage, the detector on each image. It loads the model
// folder (vision.models_dir), runs the cascade + SVM detector with the
// ground prior for the current head pose, and turns each detection into a
// Frame object: kind (a robot is a teammate when its marker is our team's
// colour), pixel box and centroid and confidence. Bearing and range come
// after, from the calibrate stage (server/calibration/).

#include <atomic>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>

#include "camera/head_geometry.hpp"
#include "frame_source/frame_source.hpp"
#include "pipeline/stage.hpp"
#include "percept.pb.h"
#include "settings/registry.hpp"
#include "vision/detector/detect_settings.hpp"
#include "vision/detector/detector.hpp"

namespace percept::vision {

struct VisionConfig {
  bool enabled = true;
  std::string models_dir = "models";
  std::string models = "ball,robot,goal";
  std::string team = "yellow";  // our marker colour
  vision::DetectSettings detect;  // vision.min_size_px and the rest

  void register_all(settings::Registry& registry);
};

class VisionStage final : public pipeline::Stage {
 public:
  // Throws std::runtime_error naming a missing or wrong model file.
  VisionStage(const VisionConfig& config, const camera::Intrinsics& intrinsics, const camera::HeadGeometry& head);

  // `head`: (pan, tilt) in degrees, when known. A frame the detector fails
  // on (it throws) comes back without objects: the failure is counted
  // (errors) and logged when its reason is new, and the next frame goes on
  // as ever.
  v1::Frame detect(const capture::CameraFrame& frame, std::optional<std::pair<double, double>> head) const;
  std::uint64_t errors() const { return errors_; }
  const std::string& models_dir() const { return models_dir_; }

  std::string name() const override { return "detect"; }
  // detect() on the context's image at its head pose; the objects and the
  // per-model timings go into the context's frame.
  void process(pipeline::FrameContext& context) override;

 private:
  VisionConfig config_;
  camera::CameraModel camera_;
  camera::HeadGeometry head_;
  std::string models_dir_;  // vision.models_dir as found
  vision::Detector detector_;
  vision::DetectOptions options_;
  mutable std::atomic<std::uint64_t> errors_{0};
  mutable std::string last_error_;  // of the camera thread, the one caller of process
};

// Where vision.models_dir is (locate::find_data: the working folder, the
// installed data folder, the source tree); throws naming every place tried.
std::string find_models_dir(const std::string& configured);

// One line for the status log: "ball@-12.3deg/45cm teammate@..." (the kind
// alone for an object without a bearing: no head pose).
std::string describe_objects(const v1::Frame& frame);

}  // namespace percept::vision
