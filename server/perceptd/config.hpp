#pragma once
// Every setting of perceptd, with its default. perceptd.yaml beside this file
// is `perceptd --print-config` (a test keeps the two equal).

#include <cstdint>
#include <string>

#include "camera/head_geometry.hpp"
#include "freespace/free_space_config.hpp"
#include "fusion/fusion_config.hpp"
#include "link/link_config.hpp"
#include "net/net_config.hpp"
#include "live/sim_robot.hpp"
#include "calibration/calibration_stage.hpp"
#include "robot/ir_mounts.hpp"
#include "tracking/tracking_config.hpp"
#include "vision/stage/vision_stage.hpp"
#include "settings/registry.hpp"

namespace percept::perceptd {

struct Config {
  std::uint32_t robot_id = 0;
  std::string log_level = "info";
  double status_interval_s = 1.0;
  link::LinkConfig link;  // link.*, firmware.*, ir.*
  // Where images come from: "" none, "sim" the simulated robot (--sim), or
  // a V4L2 device ("/dev/video0", "0"), a video file or a stream URL.
  std::string capture_source;
  std::uint32_t capture_width_px = 640, capture_height_px = 480;
  bool capture_stop_at_end = false;  // stop perceptd when a video file ends
  camera::Intrinsics camera;  // at 640x480; scaled to the capture size
  camera::HeadGeometry head;
  // Without a firmware link (a camera on a fixed mount, a recorded video),
  // bearings are reckoned at this head pose when head.fixed is on; else
  // objects have none.
  bool head_fixed = false;
  double head_fixed_pan_deg = 0, head_fixed_tilt_deg = 0;
  // The robot's place on the field, when set (a robot put at a known spot);
  // else the simulator's, or none.
  bool pose_fixed = false;
  double pose_x_cm = 0, pose_y_cm = 0, pose_heading_deg = 0;
  sim::SimRobotConfig sim;
  vision::VisionConfig vision;
  calibration::CalibrationConfig calibration;
  robot::IrGeometry ir_mounts;  // robot.ir_mount.*: this robot's IR sensors S1..S5
  fusion::FusionConfig fusion;  // fusion.*
  tracking::TrackingConfig tracking;
  freespace::FreeSpaceConfig free_space;  // free_space.*
  net::NetConfig net;  // net.*, commands.*

  // Registers every field; the registry keeps pointers into this object.
  void register_all(settings::Registry& registry);
};

}  // namespace percept::perceptd
