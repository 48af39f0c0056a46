#include "robot/ir_mounts.hpp"

#include <cmath>
#include <limits>

namespace percept::robot {

namespace {
constexpr double kRad = M_PI / 180.0;
}

BeamPoint IrGeometry::beam_point(std::size_t i, double range_cm) const {
  const IrMount& m = mounts[i];
  const double a = m.angle_deg * kRad;
  const double x = m.x_cm + range_cm * std::cos(a), y = m.y_cm + range_cm * std::sin(a);
  return {std::atan2(y, x) / kRad, std::hypot(x, y)};
}

double IrGeometry::offset_from_beam_cm(std::size_t i, double bearing_deg, double range_cm) const {
  const IrMount& m = mounts[i];
  const double a = m.angle_deg * kRad, b = bearing_deg * kRad;
  const double dx = range_cm * std::cos(b) - m.x_cm, dy = range_cm * std::sin(b) - m.y_cm;
  const double along = dx * std::cos(a) + dy * std::sin(a);
  if (along < 0) return std::numeric_limits<double>::infinity();
  return -dx * std::sin(a) + dy * std::cos(a);
}

void IrGeometry::register_all(settings::Registry& r, const std::string& p) {
  for (std::size_t i = 0; i < mounts.size(); ++i) {
    const std::string s = p + "s" + std::to_string(i + 1) + ".";
    r.add(s + "angle_deg", &mounts[i].angle_deg, "beam direction, 0 ahead, positive left");
    r.add(s + "x_cm", &mounts[i].x_cm, "mount ahead of the mass centre");
    r.add(s + "y_cm", &mounts[i].y_cm, "mount left of the mass centre");
  }
  r.add(p + "beam_width_cm", &beam_width_cm, "beam width (emitter to receiver)");
}

}  // namespace percept::robot
