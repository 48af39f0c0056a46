#include "calibration/calibration_stage.hpp"

#include <filesystem>

#include <spdlog/spdlog.h>

namespace percept::calibration {

void CalibrationConfig::register_all(settings::Registry& r) {
  r.add("calibration.enabled", &enabled, "turn each seen object's pixels into bearing and range (the calibrate stage)");
  r.add_choice("calibration.method", &method, {"hybrid", "svr", "geometric"},
               "hybrid: the head's geometric model plus the learned correction of its error (the most accurate, "
               "docs/calibration.md); svr: the paper's two regression SVMs; geometric: the head model alone");
  r.add("calibration.model", &model,
        "calibration model folder inside vision.models_dir, or an absolute path (percept-train calibration writes "
        "it); objects of "
        "other classes than it was trained on get the geometric place");
  r.add("calibration.bias_correction", &bias_correction,
        "svr: add the mean angle error of the training's cross-validation (seed 000, section 5.1)");
}

std::string class_of(int kind) {
  switch (kind) {
    case v1::BALL: return "ball";
    case v1::GOAL: return "goal";
    default: return "robot";
  }
}

namespace {

std::optional<CalibrationModel> load_model(Method m, const std::string& dir) {
  if (m == Method::kGeometric) return std::nullopt;
  return CalibrationModel::load(dir);
}

cv::Size reference_size(const std::optional<CalibrationModel>& m, const camera::Intrinsics& k) {
  return m ? cv::Size(m->image_width_px, m->image_height_px) : cv::Size(k.width_px, k.height_px);
}

// The seen object, its pixels scaled by (sx, sy).
Observation observation_of(const v1::Object& o, double sx, double sy, const pipeline::HeadPoseDeg& head) {
  Observation seen;
  seen.box = {o.box().x_px() * sx, o.box().y_px() * sy, o.box().width_px() * sx, o.box().height_px() * sy};
  seen.centroid = {o.centroid().x_px() * sx, o.centroid().y_px() * sy};
  seen.pan_deg = head.pan_deg;
  seen.tilt_deg = head.tilt_deg;
  return seen;
}

}  // namespace

CalibrationStage::CalibrationStage(const CalibrationConfig& c, const camera::Intrinsics& intrinsics,
                                   const camera::HeadGeometry& head, const std::string& models_dir)
    : CalibrationStage(c, intrinsics, head,
                       load_model(parse_method(c.method), (std::filesystem::path(models_dir) / c.model).string())) {}

CalibrationStage::CalibrationStage(const CalibrationConfig& c, const camera::Intrinsics& intrinsics,
                                   const camera::HeadGeometry& head, std::optional<CalibrationModel> model)
    : method_(parse_method(c.method)),
      bias_correction_(c.bias_correction),
      reference_(reference_size(model, intrinsics)),
      calibrator_(GeometricModel(intrinsics.resized(reference_.width, reference_.height), head), std::move(model)) {
  spdlog::info("calibration method={} model=\"{}\" size={}x{}", method_name(method_),
               calibrator_.model() ? calibrator_.model()->object_class : "none", reference_.width, reference_.height);
}

void CalibrationStage::process(pipeline::FrameContext& context) {
  const cv::Mat& image = context.camera.image;
  if (!context.head || image.empty()) return;
  const double sx = static_cast<double>(reference_.width) / image.cols;
  const double sy = static_cast<double>(reference_.height) / image.rows;
  for (auto& o : *context.out.mutable_objects()) {
    if (!o.has_box()) continue;
    const auto place = calibrator_.locate(method_, observation_of(o, sx, sy, *context.head), class_of(o.kind()), bias_correction_);
    if (!place) {
      ++unplaced_;
      continue;
    }
    o.set_bearing_deg(static_cast<float>(place->bearing_deg));
    o.set_range_cm(static_cast<float>(place->range_cm));
    o.set_bearing_source(v1::CAMERA);
    o.set_range_source(v1::CAMERA);
  }
}

}  // namespace percept::calibration
