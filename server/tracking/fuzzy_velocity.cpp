#include "tracking/fuzzy_velocity.hpp"

#include <algorithm>
#include <cmath>

namespace percept::tracking {
namespace {

// 0 at `from`, 1 at `to`, linear between, clamped outside.
double ramp(double x, double from, double to) { return std::clamp((x - from) / (to - from), 0.0, 1.0); }

}  // namespace

void check(const FuzzySets& s) {
  if (!(s.low_full >= 0 && s.low_full < s.medium_peak && s.medium_peak < s.high_full && s.high_full <= 1)) {
    throw std::invalid_argument(
        "tracking.fuzzy: need 0 <= low_full < medium_peak < high_full <= 1 (fractions of the image diagonal)");
  }
}

Memberships memberships(const FuzzySets& s, double dif) {
  if (!(dif > 0)) dif = 0;  // also NaN
  Memberships m;
  m.low = 1 - ramp(dif, s.low_full, s.medium_peak);
  m.high = ramp(dif, s.medium_peak, s.high_full);
  m.medium = dif < s.medium_peak ? 1 - m.low : 1 - m.high;
  return m;
}

}  // namespace percept::tracking
