#include "perceptd/config.hpp"

#include "logging/logging.hpp"

namespace percept::perceptd {

void Config::register_all(settings::Registry& r) {
  r.add("robot.id", &robot_id, "number of this robot, sent in every frame");
  r.add_choice("log.level", &log_level, log_level_names(), "least severe log level shown");
  r.add("log.status_interval_s", &status_interval_s,
        "seconds between status lines in the log; 0 turns them off");
  link.register_all(r);
  r.add("capture.source", &capture_source,
        "images from: empty none, sim the simulated robot (--sim), a V4L2 device, a video file or a URL");
  r.add("capture.width_px", &capture_width_px, "image width");
  r.add("capture.height_px", &capture_height_px, "image height");
  r.add("capture.stop_at_end", &capture_stop_at_end,
        "stop perceptd when the camera ends (a video file played through); off: run on without a camera");
  camera.register_all(r, "camera.");
  head.register_all(r, "head.");
  r.add("head.fixed", &head_fixed,
        "without a firmware link (a camera on a fixed mount, a recorded video), reckon bearings at the pose "
        "below; off: objects have none");
  r.add("head.fixed_pan_deg", &head_fixed_pan_deg, "that pose's pan, degrees (positive left)");
  r.add("head.fixed_tilt_deg", &head_fixed_tilt_deg, "that pose's tilt, degrees (positive down)");
  r.add("robot.pose.fixed", &pose_fixed,
        "the robot stands at the pose below (sent as field_pose in every frame); off: the simulator's pose, or none");
  r.add("robot.pose.x_cm", &pose_x_cm, "that pose: x from the centre spot toward the blue goal, cm");
  r.add("robot.pose.y_cm", &pose_y_cm, "that pose: y, left of x, cm");
  r.add("robot.pose.heading_deg", &pose_heading_deg, "that pose: heading, 0 along x, positive left, degrees");
  sim.register_all(r, "sim.");
  vision.register_all(r);
  free_space.register_all(r);
  calibration.register_all(r);
  ir_mounts.register_all(r, "robot.ir_mount.");
  fusion.register_all(r, "fusion.");
  tracking.register_all(r);
  net.register_all(r);
}

}  // namespace percept::perceptd
