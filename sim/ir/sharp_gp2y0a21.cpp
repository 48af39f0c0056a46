#include "ir/sharp_gp2y0a21.hpp"

#include <algorithm>
#include <cmath>

namespace percept::sim {

SharpGp2y0a21::SharpGp2y0a21(SharpParams params, std::uint64_t seed) : p_(params), rng_(seed) {}

double SharpGp2y0a21::ideal_volts(double d) const {
  const double peak = p_.a_v_cm / p_.fold_cm + p_.b_v;
  if (d < p_.fold_cm) return std::max(0.0, peak * d / p_.fold_cm);  // fold-over: toward 0 V at contact
  const double v = p_.a_v_cm / d + p_.b_v;
  return std::max(v, p_.far_v);
}

double SharpGp2y0a21::distance_for_volts(double v) const {
  if (v <= p_.b_v) return p_.max_cm;
  return std::clamp(p_.a_v_cm / (v - p_.b_v), p_.min_cm, p_.max_cm);
}

double SharpGp2y0a21::read_volts(std::int64_t t_us, double distance_cm) {
  if (!have_measurement_ || t_us >= next_update_us_) {
    measured_v_ = ideal_volts(distance_cm);
    std::uniform_real_distribution<double> jitter(-p_.period_jitter_ms, p_.period_jitter_ms);
    const double period = noise_on_ ? p_.period_ms + jitter(rng_) : p_.period_ms;
    next_update_us_ = t_us + static_cast<std::int64_t>(period * 1000.0);
    have_measurement_ = true;
  }
  double v = measured_v_;
  if (noise_on_) {
    v += std::normal_distribution<double>(0.0, p_.noise_v)(rng_);
    if (std::uniform_real_distribution<double>(0.0, 1.0)(rng_) < p_.spike_probability) {
      v += std::exponential_distribution<double>(1.0 / p_.spike_v)(rng_);
    }
  }
  return std::clamp(v, 0.0, 5.0);
}

}  // namespace percept::sim
