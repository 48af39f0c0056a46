#pragma once
// The team view: each robot's latest frame summarised (its objects, their
// age, its nearest ball), and, from the robots whose frames carry a field
// pose and are fresh, the ball and the robots merged on the field
// (fusion.hpp). Pure: the caller keeps the frames and says what time it is.

#include <cstdint>
#include <map>
#include <optional>
#include <vector>

#include "percept.pb.h"
#include "team/field.hpp"
#include "team/fusion.hpp"
#include "time/monotonic.hpp"

namespace percept::team {

struct ViewSettings {
  FuseSettings fuse;
  // A frame older than this (now - t_capture_us) is shown but left out of
  // the merge; 0: every frame is merged.
  double max_age_ms = 1000;
};

struct Seen {
  v1::ObjectKind kind = v1::OBJECT_KIND_UNSPECIFIED;
  double bearing_deg = 0, range_cm = 0;  // range 0: not known (perceptd had no head pose yet)
  bool placed() const { return range_cm > 0; }
};

struct RobotRow {
  std::uint32_t robot_id = 0;
  std::uint64_t frame_number = 0;
  std::optional<double> age_ms;  // none when the frame has no t_capture_us
  bool stale = false;            // older than max_age_ms
  std::optional<FieldPose> pose;
  std::vector<Seen> objects;
  std::optional<Seen> ball;  // the nearest ball it sees with a range
};

struct TeamView {
  std::vector<RobotRow> robots;  // by robot id
  // The robot that sees a ball nearest, of those not stale.
  std::optional<std::uint32_t> nearest_to_ball;
  std::vector<Fused> fused;  // balls, then robots (fusion.hpp)
  // For each fused robot (same index), the reporting robot whose own pose
  // is within the robot gate of it, nearest: which of us that robot is.
  std::vector<std::optional<std::uint32_t>> fused_identity;
};

// `latest`: each robot's latest frame by robot id; `now_us`: the host
// monotonic clock, the clock of the frames' t_capture_us.
TeamView make_view(const std::map<std::uint32_t, v1::Frame>& latest, Micros now_us, const ViewSettings& settings);

// The frame's objects that fusion merges, as field points (none without a
// field pose); a robot's point is its centre (FuseSettings::robot_radius_cm).
std::vector<Observation> observations(const v1::Frame& frame, const FuseSettings& settings);

}  // namespace percept::team
