#include "fusion/frame_fusion.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace percept::fusion {

namespace {

bool finite(double a, double b) { return std::isfinite(a) && std::isfinite(b); }

// Writes one fused value and its source into the object.
void write(v1::Object& o, const Fused& f) {
  if (f.bearing.origin != Origin::none) o.set_bearing_deg(static_cast<float>(f.bearing.value));
  if (f.range.origin != Origin::none) o.set_range_cm(static_cast<float>(f.range.value));
  o.set_bearing_source(to_proto(f.bearing.origin));
  o.set_range_source(to_proto(f.range.origin));
}

bool uses_ir(const Fused& f) {
  const auto ir = [](Origin o) { return o == Origin::ir || o == Origin::fused; };
  return ir(f.bearing.origin) || ir(f.range.origin);
}

}  // namespace

v1::Source to_proto(Origin origin) {
  switch (origin) {
    case Origin::camera: return v1::CAMERA;
    case Origin::ir: return v1::IR;
    case Origin::fused: return v1::FUSED;
    case Origin::none: break;
  }
  return v1::SOURCE_UNSPECIFIED;
}

double choose_rule_distance(const Reading& camera, const Reading& ir) {
  if (ir.present) return ir.range_cm;
  if (camera.present) return camera.range_cm;
  return std::numeric_limits<double>::quiet_NaN();  // no rule fires
}

FrameFusion::FrameFusion(const FusionConfig& config, const robot::IrGeometry& geometry)
    : config_(config), geometry_(geometry), rules_(config.sets) {
  config_.validate();
}

Reading FrameFusion::beam_reading(std::size_t i, const pipeline::IrRangeAt& range) const {
  if (!range.valid || !std::isfinite(range.range_cm) || range.range_cm < 0) return {};
  const robot::BeamPoint p = geometry_.beam_point(i, range.range_cm);
  return {p.bearing_deg, p.range_cm, true};
}

std::optional<std::size_t> FrameFusion::beam_of(double bearing_deg, double range_cm) const {
  std::optional<std::size_t> best;
  double best_off = config_.beam_lateral_cm;
  for (std::size_t i = 0; i < geometry_.mounts.size(); ++i) {
    const double off = std::fabs(geometry_.offset_from_beam_cm(i, bearing_deg, range_cm));
    if (off <= best_off) {
      best = i;
      best_off = off;
    }
  }
  return best;
}

bool FrameFusion::agrees(const Reading& camera, const Reading& ir) const {
  const double tolerance = std::max(config_.agree_cm, config_.agree_fraction * camera.range_cm);
  return std::fabs(ir.range_cm - camera.range_cm) <= tolerance;
}

void FrameFusion::fuse_object(v1::Object& o, const std::optional<IrRanges>& ir,
                              std::array<bool, robot::IrGeometry::kSensors>& used, FusionCounts& counts) const {
  o.set_ir_sensor(0);
  const bool has_bearing = o.bearing_source() != v1::SOURCE_UNSPECIFIED, has_range = o.range_source() != v1::SOURCE_UNSPECIFIED;
  if ((has_bearing || has_range) && !finite(has_bearing ? o.bearing_deg() : 0.0, has_range ? o.range_cm() : 0.0)) {
    ++counts.bad_inputs;  // counted, and no longer claimed to come from a sensor
    o.set_bearing_source(v1::SOURCE_UNSPECIFIED);
    o.set_range_source(v1::SOURCE_UNSPECIFIED);
    return;
  }
  if (!has_bearing || !has_range) return;  // no head pose: the camera gave no place, nor can a beam be chosen
  ++counts.objects;
  RuleInputs in{{o.bearing_deg(), o.range_cm(), true}, {}, 0};
  const auto beam = beam_of(in.camera.bearing_deg, in.camera.range_cm);
  if (beam && ir) {
    const Reading r = beam_reading(*beam, (*ir)[*beam]);
    if (r.present && agrees(in.camera, r)) {
      in.ir = r;
      used[*beam] = true;
      ++counts.with_ir;
    }
  }
  in.distance_cm = choose_rule_distance(in.camera, in.ir);
  const Fused f = rules_.evaluate(in);
  write(o, f);
  if (uses_ir(f)) o.set_ir_sensor(static_cast<std::uint32_t>(*beam + 1));
}

void FrameFusion::fuse(v1::Frame& frame, const std::optional<IrRanges>& ir, FusionCounts& counts) const {
  std::array<bool, robot::IrGeometry::kSensors> used{};
  for (auto& o : *frame.mutable_objects()) fuse_object(o, ir, used, counts);
  if (!ir || !config_.ir_obstacles) return;
  for (std::size_t i = 0; i < ir->size(); ++i) {
    if ((*ir)[i].valid && !std::isfinite((*ir)[i].range_cm)) ++counts.bad_inputs;
    const Reading r = beam_reading(i, (*ir)[i]);
    if (!r.present || used[i]) continue;
    const Fused f = rules_.evaluate({{}, r, choose_rule_distance({}, r)});
    v1::Object* o = frame.add_objects();
    o->set_kind(v1::OBSTACLE);
    write(*o, f);
    o->set_ir_sensor(static_cast<std::uint32_t>(i + 1));
    ++counts.ir_obstacles;
  }
}

}  // namespace percept::fusion
