#pragma once
// Sources: what perceptd reads — the camera (simulated robot, V4L2, file or
// URL), the IR/pan-tilt firmware over the serial link, and the link's report
// history that gives each image its head pose and IR ranges at capture time.
// Opened in order and closed in the reverse: the link before the simulated
// firmware it talks to, so a clean stop logs no lost link.

#include <memory>
#include <optional>
#include <string_view>

#include "frame_source/frame_source.hpp"
#include "link/link.hpp"
#include "link/sensor_history.hpp"
#include "live/sim_robot.hpp"
#include "perceptd/config.hpp"
#include "pipeline/frame_context.hpp"

namespace percept::perceptd {

class Sources {
 public:
  // Throws std::runtime_error naming what could not be opened.
  explicit Sources(const Config& config);
  ~Sources();

  capture::FrameSource* camera() const { return camera_; }
  link::Link* firmware() const { return firmware_.get(); }
  const std::string& link_port() const { return link_config_.port; }
  camera::Intrinsics intrinsics() const { return intrinsics_; }

  // The head pose and IR ranges at the context's capture time (the link's
  // history; head.fixed without a link).
  void fill(pipeline::FrameContext& context) const;
  // The head's pose now, as the firmware last reported it.
  std::optional<pipeline::HeadPoseDeg> head_now() const;
  // A client's head command: empty, or an error code. In --sim it overrides
  // the scenario's head for net.head_lease_s.
  std::string_view move_head(double pan_deg, double tilt_deg);
  // Once a camera frame: in --sim, the scenario's head setpoint goes to the
  // firmware unless a client moved the head lately.
  void follow_scenario();

 private:
  const Config& config_;
  camera::Intrinsics intrinsics_;
  link::LinkConfig link_config_;
  std::unique_ptr<sim::SimRobot> sim_robot_;
  std::unique_ptr<capture::FrameSource> external_;
  capture::FrameSource* camera_ = nullptr;
  std::unique_ptr<link::Link> firmware_;
  link::SensorHistory history_;
  std::atomic<Micros> client_head_until_us_{0};
};

}  // namespace percept::perceptd
