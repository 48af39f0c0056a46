#pragma once
// FrameSource: where camera images come from (a V4L2 device, a video file
// or stream URL: server/capture; or the simulator: sim/live). One
// interface, so the vision pipeline does not care which.

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>

#include <opencv2/core.hpp>

#include "time/monotonic.hpp"

namespace percept::capture {

// Where the robot stood on the field (docs: Frame.field_pose).
struct FieldPose {
  double x_cm = 0, y_cm = 0, heading_deg = 0;
};

struct CameraFrame {
  std::uint64_t number = 0;
  Micros t_capture_us = 0;   // host monotonic clock: when the image was taken
  Micros t_received_us = 0;  // when the source handed it over (after readout, or rendering)
  cv::Mat image;            // 8-bit BGR, of the capture size
  std::optional<FieldPose> field_pose;  // when the source knows it (the simulator)
};

class FrameSource {
 public:
  virtual ~FrameSource() = default;
  // The next frame, waiting up to `timeout`; nullopt on timeout or at the
  // end of a file (then `finished()` is true).
  virtual std::optional<CameraFrame> next(std::chrono::milliseconds timeout) = 0;
  virtual bool finished() const { return false; }
  // A live source (a camera, the simulator) gives frames at its own pace and
  // loses those nobody takes in time; a file is read as fast as it is taken,
  // and no frame of it is skipped.
  virtual bool live() const { return true; }
  // Frames the camera gave that could not be used (for a real camera,
  // server/capture/conform_frame.hpp says which): each logged when its
  // reason is new, all counted here. Safe to read from another thread than
  // the one calling next().
  virtual std::uint64_t rejected() const { return 0; }
  virtual std::string describe() const = 0;
};

}  // namespace percept::capture
