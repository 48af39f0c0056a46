#include "team/field.hpp"

#include <cmath>
#include <numbers>

namespace percept::team {

FieldPoint to_field(const FieldPose& pose, double bearing_deg, double range_cm) {
  const double a = (pose.heading_deg + bearing_deg) * std::numbers::pi / 180.0;
  return {pose.x_cm + range_cm * std::cos(a), pose.y_cm + range_cm * std::sin(a)};
}

double distance_cm(const FieldPoint& a, const FieldPoint& b) { return std::hypot(a.x_cm - b.x_cm, a.y_cm - b.y_cm); }

}  // namespace percept::team
