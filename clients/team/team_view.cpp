#include "team/team_view.hpp"

namespace percept::team {

namespace {

FieldPose pose_of(const v1::FieldPose& p) { return {p.x_cm(), p.y_cm(), p.heading_deg()}; }

RobotRow row_of(const v1::Frame& frame, Micros now_us, double max_age_ms) {
  RobotRow row;
  row.robot_id = frame.robot_id();
  row.frame_number = frame.frame_number();
  if (frame.t_capture_us() != 0) {
    row.age_ms = static_cast<double>(now_us - frame.t_capture_us()) / 1e3;
    row.stale = max_age_ms > 0 && *row.age_ms > max_age_ms;
  }
  if (frame.has_field_pose()) row.pose = pose_of(frame.field_pose());
  for (const auto& o : frame.objects()) {
    const Seen s{o.kind(), o.bearing_deg(), o.range_cm()};
    row.objects.push_back(s);
    if (s.kind == v1::BALL && s.placed() && (!row.ball || s.range_cm < row.ball->range_cm)) row.ball = s;
  }
  return row;
}

std::optional<std::uint32_t> identity(const Fused& f, const std::vector<RobotRow>& rows, double gate_cm) {
  std::optional<std::uint32_t> best;
  double best_d = gate_cm;
  for (const auto& r : rows) {
    if (!r.pose || r.stale) continue;
    const double d = distance_cm(f.at, {r.pose->x_cm, r.pose->y_cm});
    if (d <= best_d) {
      best = r.robot_id;
      best_d = d;
    }
  }
  return best;
}

}  // namespace

std::vector<Observation> observations(const v1::Frame& frame, const FuseSettings& settings) {
  std::vector<Observation> out;
  if (!frame.has_field_pose()) return out;
  const FieldPose pose = pose_of(frame.field_pose());
  for (const auto& o : frame.objects()) {
    const auto thing = thing_of(o.kind());
    if (!thing || o.range_cm() <= 0) continue;  // no range: no point on the field
    const double to_centre_cm = *thing == Thing::kRobot ? settings.robot_radius_cm : 0.0;
    out.push_back({frame.robot_id(), *thing, o.kind(), to_field(pose, o.bearing_deg(), o.range_cm() + to_centre_cm),
                   o.range_cm()});
  }
  return out;
}

TeamView make_view(const std::map<std::uint32_t, v1::Frame>& latest, Micros now_us, const ViewSettings& settings) {
  TeamView view;
  std::vector<Observation> all;
  double nearest = 0;
  for (const auto& [id, frame] : latest) {
    view.robots.push_back(row_of(frame, now_us, settings.max_age_ms));
    const RobotRow& row = view.robots.back();
    if (row.stale) continue;
    if (row.ball && (!view.nearest_to_ball || row.ball->range_cm < nearest)) {
      view.nearest_to_ball = row.robot_id;
      nearest = row.ball->range_cm;
    }
    const auto seen = observations(frame, settings.fuse);
    all.insert(all.end(), seen.begin(), seen.end());
  }
  view.fused = fuse(all, settings.fuse);
  for (const auto& f : view.fused) {
    view.fused_identity.push_back(f.thing == Thing::kRobot ? identity(f, view.robots, settings.fuse.robot_gate_cm)
                                                           : std::nullopt);
  }
  return view;
}

}  // namespace percept::team
