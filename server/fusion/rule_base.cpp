#include "fusion/rule_base.hpp"

#include <cmath>

namespace percept::fusion {

namespace {

// Values beyond this are nonsense (10^4 km) and could overflow the sums.
constexpr double kLargest = 1e9;

bool usable(const Reading& r) noexcept {
  return r.present && std::fabs(r.bearing_deg) <= kLargest && std::fabs(r.range_cm) <= kLargest;
}

// Sums of eq. 4 for one output, and how much of it each sensor carried.
struct Sums {
  double num = 0, den = 0, camera = 0, ir = 0;
};

FusedValue finish(const Sums& s, bool camera_ok, bool ir_ok, double camera_value, double ir_value) noexcept {
  if (s.den > 0) {
    const Origin o = s.ir == 0 ? Origin::camera : s.camera == 0 ? Origin::ir : Origin::fused;
    return {s.num / s.den, o, true};
  }
  if (camera_ok) return {camera_value, Origin::camera, false};
  if (ir_ok) return {ir_value, Origin::ir, false};
  return {};
}

}  // namespace

Fused RuleBase::evaluate(const RuleInputs& in) const noexcept {
  const bool cam = usable(in.camera), ir = usable(in.ir);
  const std::array<double, kSets> mu = sets_.memberships(in.distance_cm);
  Sums angle, dist;
  for (const Rule& r : kRules) {
    const double psi = mu[static_cast<std::size_t>(r.set)];
    if (psi <= 0 || (r.camera_weight != 0 && !cam) || (r.ir_weight != 0 && !ir)) continue;  // drops out
    Sums& s = r.angle ? angle : dist;
    const double c = r.camera_weight * (cam ? (r.angle ? in.camera.bearing_deg : in.camera.range_cm) : 0.0);
    const double i = r.ir_weight * (ir ? (r.angle ? in.ir.bearing_deg : in.ir.range_cm) : 0.0);
    s.num += psi * (c + i);
    s.den += psi;
    s.camera += psi * r.camera_weight;
    s.ir += psi * r.ir_weight;
  }
  return {finish(angle, cam, ir, in.camera.bearing_deg, in.ir.bearing_deg),
          finish(dist, cam, ir, in.camera.range_cm, in.ir.range_cm)};
}

}  // namespace percept::fusion
