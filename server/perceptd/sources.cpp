#include "perceptd/sources.hpp"

#include <spdlog/spdlog.h>

#include "capture/video_capture_source.hpp"
#include "net/server.hpp"

namespace percept::perceptd {

Sources::Sources(const Config& config)
    : config_(config),
      intrinsics_(config.camera.resized(static_cast<int>(config.capture_width_px),
                                        static_cast<int>(config.capture_height_px))),
      link_config_(config.link) {
  if (config.capture_source == "sim") {
    sim_robot_ = std::make_unique<sim::SimRobot>(config.sim, intrinsics_, config.head);
    link_config_.port = sim_robot_->port();
    camera_ = &sim_robot_->camera();
  } else if (!config.capture_source.empty()) {
    external_ = capture::open_video_capture(config.capture_source, intrinsics_.width_px, intrinsics_.height_px);
    camera_ = external_.get();
  }
  if (!link_config_.port.empty()) {
    firmware_ = std::make_unique<link::Link>(link_config_);
    firmware_->on_sample([this](const link::IrSample& s) { history_.add(s); });
    firmware_->start();
  }
  if (sim_robot_) {
    sim_robot_->camera().set_head_source([this]() -> std::optional<std::pair<double, double>> {
      const auto h = head_now();
      if (!h) return std::nullopt;
      return std::pair{h->pan_deg, h->tilt_deg};
    });
  }
}

Sources::~Sources() {
  if (firmware_) firmware_->stop();
  firmware_.reset();
  sim_robot_.reset();
}

namespace {

// The head pose that a report's servo pulses stand for.
pipeline::HeadPoseDeg head_of(const link::FirmwareSettings& fw, double pan_pulse_us, double tilt_pulse_us) {
  return {fw.pulse_to_deg(pan_pulse_us), fw.pulse_to_deg(tilt_pulse_us)};
}

}  // namespace

void Sources::fill(pipeline::FrameContext& c) const {
  c.field_pose = c.camera.field_pose;
  if (config_.pose_fixed) c.field_pose = capture::FieldPose{config_.pose_x_cm, config_.pose_y_cm, config_.pose_heading_deg};
  if (!firmware_) {
    if (config_.head_fixed) c.head = pipeline::HeadPoseDeg{config_.head_fixed_pan_deg, config_.head_fixed_tilt_deg};
    return;
  }
  const auto s = history_.at(c.camera.t_capture_us);
  if (!s) return;
  c.head = head_of(link_config_.firmware, s->pan_pulse_us, s->tilt_pulse_us);
  std::array<pipeline::IrRangeAt, 5> ir{};
  for (std::size_t i = 0; i < ir.size(); ++i) ir[i] = {s->ir[i].range_cm, s->ir[i].valid};
  c.ir = ir;
}

std::optional<pipeline::HeadPoseDeg> Sources::head_now() const {
  if (!firmware_) {
    if (!config_.head_fixed) return std::nullopt;
    return pipeline::HeadPoseDeg{config_.head_fixed_pan_deg, config_.head_fixed_tilt_deg};
  }
  const auto s = firmware_->latest();
  if (!s) return std::nullopt;
  return head_of(link_config_.firmware, s->pan_pulse_us, s->tilt_pulse_us);
}

std::string_view Sources::move_head(double pan_deg, double tilt_deg) {
  if (!firmware_) return net::kErrNoLink;
  client_head_until_us_ = monotonic_now_us() + static_cast<Micros>(config_.net.head_lease_s * 1e6);
  firmware_->set_head(pan_deg, tilt_deg);
  return {};
}

void Sources::follow_scenario() {
  if (!sim_robot_ || !firmware_ || monotonic_now_us() < client_head_until_us_) return;
  const auto [pan, tilt] = sim_robot_->camera().scripted_head();
  firmware_->set_head(pan, tilt);
}

}  // namespace percept::perceptd
