#pragma once
// FrameFusion: fuses one frame's objects with the IR ranges at its capture
// time. Each object the camera located is paired with the beam (S1..S5)
// its floor point lies in; the rule base (rule_base.hpp) then gives its
// bearing and range and their sources. A valid beam that no object
// explains becomes an OBSTACLE located by the IR alone (something too near
// for the camera, below its view, or outside its field of view).

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>

#include "fusion/fusion_config.hpp"
#include "fusion/rule_base.hpp"
#include "percept.pb.h"
#include "pipeline/frame_context.hpp"
#include "robot/ir_mounts.hpp"

namespace percept::fusion {

using IrRanges = std::array<pipeline::IrRangeAt, robot::IrGeometry::kSensors>;

struct FusionCounts {
  std::uint64_t objects = 0;       // camera objects fused
  std::uint64_t with_ir = 0;       // of them, with a beam's range that agreed
  std::uint64_t ir_obstacles = 0;  // added from the IR alone
  std::uint64_t bad_inputs = 0;    // objects or ranges with a value that is not finite
};

// The rule-base input: the beam's range when it belongs to the object (the
// finer measure of distance), else the camera's.
double choose_rule_distance(const Reading& camera, const Reading& ir);

class FrameFusion {
 public:
  // Throws std::invalid_argument for bad settings.
  FrameFusion(const FusionConfig& config, const robot::IrGeometry& geometry);

  // `ir`: none when the link is down or has no samples around the image.
  void fuse(v1::Frame& frame, const std::optional<IrRanges>& ir, FusionCounts& counts) const;

  // Beam `i`'s reading around the mass centre, absent when not valid.
  Reading beam_reading(std::size_t i, const pipeline::IrRangeAt& range) const;
  // The beam (0-based) whose axis the point at (bearing, range) lies nearest,
  // within beam_lateral_cm; none outside every beam.
  std::optional<std::size_t> beam_of(double bearing_deg, double range_cm) const;

 private:
  bool agrees(const Reading& camera, const Reading& ir) const;
  void fuse_object(v1::Object& o, const std::optional<IrRanges>& ir, std::array<bool, robot::IrGeometry::kSensors>& used,
                   FusionCounts& counts) const;

  FusionConfig config_;
  robot::IrGeometry geometry_;
  RuleBase rules_;
};

v1::Source to_proto(Origin origin);

}  // namespace percept::fusion
