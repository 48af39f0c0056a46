#include "vision/stage/vision_stage.hpp"

#include <chrono>
#include <stdexcept>
#include <string>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "frame_text/names.hpp"
#include "locate/locate.hpp"
#include "settings/list.hpp"

namespace percept::vision {

void VisionConfig::register_all(settings::Registry& r) {
  r.add("vision.enabled", &enabled, "run the detector on every camera frame");
  r.add("vision.models_dir", &models_dir,
        "model folder, one sub-folder per model (percept-train writes them); a relative one is looked for in the "
        "working folder, then in the installed data folder (share/percept/ beside the program's bin/), then, for a "
        "program run from its build folder, in the source tree");
  r.add("vision.models", &models, "comma-separated models to load from it");
  r.add_choice("vision.team", &team, {"yellow", "blue"}, "our robots' marker colour: robots of it are teammates");
  detect.register_all(r, "vision.");
}

std::string find_models_dir(const std::string& configured) {
  const auto l = locate::find_data(configured, true);
  if (!l.found) {
    throw std::runtime_error("vision.models_dir " + configured + ": no such folder (looked in " + l.tried_list() + ")");
  }
  return l.found->string();
}

VisionStage::VisionStage(const VisionConfig& c, const camera::Intrinsics& k, const camera::HeadGeometry& head)
    : config_(c),
      camera_(k),
      head_(head),
      models_dir_(find_models_dir(c.models_dir)),
      detector_(vision::Detector::load(models_dir_, settings::split_list(c.models))) {
  spdlog::info("vision models_dir=\"{}\"", models_dir_);
  detector_.set_camera(camera_);
  options_ = c.detect.options();
}

v1::Frame VisionStage::detect(const capture::CameraFrame& f, std::optional<std::pair<double, double>> head) const {
  v1::Frame out;
  out.set_frame_number(f.number);
  out.set_t_capture_us(f.t_capture_us);
  out.set_image_width_px(static_cast<std::uint32_t>(f.image.cols));
  out.set_image_height_px(static_cast<std::uint32_t>(f.image.rows));
  std::optional<Eigen::Isometry3d> pose;
  if (head) {
    out.mutable_head()->set_pan_deg(static_cast<float>(head->first));
    out.mutable_head()->set_tilt_deg(static_cast<float>(head->second));
    pose = head_.camera_in_robot(head->first, head->second);
  }
  std::vector<vision::ModelStats> stats;
  std::vector<vision::Detection> dets;
  try {
    dets = detector_.detect(f.image, options_, pose ? &*pose : nullptr, &stats);
  } catch (const std::exception& e) {
    ++errors_;
    std::string why = e.what();
    why.erase(why.find_last_not_of(" \n") + 1);  // cv::Exception's ends in a line break
    if (why != last_error_) spdlog::warn("vision detect_error frame={} reason=\"{}\"", f.number, why);
    last_error_ = why;
    return out;
  }
  for (const auto& s : stats) {
    auto* t = out.add_timings();
    t->set_stage("detect_" + s.cls);
    t->set_duration_us(static_cast<std::uint32_t>((s.cascade_ms + s.svm_ms) * 1000));
  }
  for (const auto& d : dets) {
    auto* o = out.add_objects();
    if (d.cls == "ball") {
      o->set_kind(v1::BALL);
    } else if (d.cls == "robot" && d.team.empty()) {
      o->set_kind(v1::OBSTACLE);  // a robot whose marker is out of view: a team would be a guess
    } else if (d.cls == "robot") {
      o->set_kind(d.team == config_.team ? v1::TEAMMATE : v1::OPPONENT);
    } else if (d.cls == "goal") {
      o->set_kind(v1::GOAL);
      o->set_id(d.team == config_.team ? 0 : 1);
    } else {
      o->set_kind(v1::OBSTACLE);
    }
    o->set_confidence(static_cast<float>(d.confidence));
    o->mutable_box()->set_x_px(d.box.x);
    o->mutable_box()->set_y_px(d.box.y);
    o->mutable_box()->set_width_px(d.box.width);
    o->mutable_box()->set_height_px(d.box.height);
    o->mutable_centroid()->set_x_px(static_cast<float>(d.centroid.x));
    o->mutable_centroid()->set_y_px(static_cast<float>(d.centroid.y));
    o->set_visible_fraction(1.0f);
  }
  return out;
}

void VisionStage::process(pipeline::FrameContext& context) {
  std::optional<std::pair<double, double>> head;
  if (context.head) head = std::pair{context.head->pan_deg, context.head->tilt_deg};
  v1::Frame found = detect(context.camera, head);
  for (auto& o : *found.mutable_objects()) *context.out.add_objects() = std::move(o);
  for (auto& t : *found.mutable_timings()) *context.out.add_timings() = std::move(t);
}

std::string describe_objects(const v1::Frame& frame) {
  std::string out;
  for (const auto& o : frame.objects()) {
    if (!out.empty()) out += ' ';
    out += frame_text::kind_name(o.kind());
    // No bearing without the head's pose (no firmware link): the kind alone.
    if (o.bearing_source() != v1::SOURCE_UNSPECIFIED) {
      out += fmt::format("@{:.1f}deg/{:.0f}cm", o.bearing_deg(), o.range_cm());
    }
  }
  return out.empty() ? "none" : out;
}

}  // namespace percept::vision
