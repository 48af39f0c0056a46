#pragma once
// FrameContext: what the pipeline's stages share for one camera image: the
// image and its capture time, the head pose and the IR state at that time,
// and the outgoing frame each stage adds to. A stage reads what earlier
// stages provided and writes its own part; it never reaches into another.

#include <array>
#include <optional>

#include "frame_source/frame_source.hpp"
#include "percept.pb.h"

namespace percept::pipeline {

struct HeadPoseDeg {
  double pan_deg = 0, tilt_deg = 0;
};

// One IR sensor's range at the capture time.
struct IrRangeAt {
  double range_cm = 0;
  bool valid = false;
};

struct FrameContext {
  capture::CameraFrame camera;          // image, number, t_capture_us
  std::optional<HeadPoseDeg> head;      // at t_capture_us; none without a link or head.fixed
  std::optional<std::array<IrRangeAt, 5>> ir;  // S1..S5 at t_capture_us; none without samples around it
  std::optional<capture::FieldPose> field_pose;  // the robot on the field, when known
  v1::Frame out;
};

}  // namespace percept::pipeline
