#pragma once
// Field geometry for the team view: a robot's field pose and what it sees
// (bearing, range in its own frame, REP 103) as a point on the field.
// Field frame (proto/percept.proto FieldPose): origin at the centre spot,
// x toward the blue goal, y left, heading 0 along +x, positive left.

namespace percept::team {

struct FieldPose {
  double x_cm = 0, y_cm = 0, heading_deg = 0;
};

struct FieldPoint {
  double x_cm = 0, y_cm = 0;
};

// The field point at `bearing_deg` (positive left of straight ahead) and
// `range_cm` (from the robot's centre) of a robot standing at `pose`.
FieldPoint to_field(const FieldPose& pose, double bearing_deg, double range_cm);

double distance_cm(const FieldPoint& a, const FieldPoint& b);

}  // namespace percept::team
