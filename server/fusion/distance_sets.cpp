#include "fusion/distance_sets.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace percept::fusion {

namespace {

// 0 at or below `from`, 1 at or above `to`, linear between (from < to).
double rise(double x, double from, double to) noexcept {
  if (x <= from) return 0.0;
  if (x >= to) return 1.0;
  return (x - from) / (to - from);
}

}  // namespace

std::array<double, kSets> DistanceSets::memberships(double x) const noexcept {
  if (!std::isfinite(x)) return {0, 0, 0, 0};
  const double a = rise(x, veryclose_from_cm, shadow_to_cm);
  const double b = rise(x, close_from_cm, veryclose_to_cm);
  const double c = rise(x, far_from_cm, close_to_cm);
  return {1.0 - a, a - b, b - c, c};
}

void DistanceSets::validate() const {
  const double p[] = {veryclose_from_cm, shadow_to_cm, close_from_cm, veryclose_to_cm, far_from_cm, close_to_cm};
  for (int i = 0; i < 6; ++i) {
    if (!std::isfinite(p[i])) throw std::invalid_argument("fusion.sets: every breakpoint must be a finite number");
    if (i == 0) continue;
    const bool ok = (i % 2 == 1) ? p[i - 1] < p[i] : p[i - 1] <= p[i];
    if (!ok) {
      throw std::invalid_argument(fmt::format(
          "fusion.sets: breakpoints must rise in the order veryclose_from < shadow_to <= close_from < "
          "veryclose_to <= far_from < close_to (cm); got {} {} {} {} {} {}",
          p[0], p[1], p[2], p[3], p[4], p[5]));
    }
  }
}

void DistanceSets::register_all(settings::Registry& r, const std::string& p) {
  r.add(p + "veryclose_from_cm", &veryclose_from_cm,
        "SHADOW (too near for the IR) starts to fall and VERYCLOSE to rise, cm from the mass centre");
  r.add(p + "shadow_to_cm", &shadow_to_cm, "SHADOW is 0 and VERYCLOSE 1 from here, cm");
  r.add(p + "close_from_cm", &close_from_cm, "VERYCLOSE starts to fall and CLOSE to rise, cm");
  r.add(p + "veryclose_to_cm", &veryclose_to_cm, "VERYCLOSE is 0 and CLOSE 1 from here, cm");
  r.add(p + "far_from_cm", &far_from_cm, "CLOSE starts to fall and FAR to rise, cm");
  r.add(p + "close_to_cm", &close_to_cm, "CLOSE is 0 and FAR 1 from here, cm");
}

}  // namespace percept::fusion
