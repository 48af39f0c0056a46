#include "link/clock_sync.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace percept::link {

std::int64_t ClockSync::unwrap(std::uint32_t raw) {
  // The signed 32-bit step from the last value: forward across a wrap, or a
  // small step back (a report of an earlier round after a PONG) within or
  // across one, both come out right.
  last_ = have_last_ ? last_ + static_cast<std::int32_t>(raw - last_raw_) : static_cast<std::int64_t>(raw);
  have_last_ = true;
  last_raw_ = raw;
  return last_;
}

void ClockSync::seed(std::int64_t device_us, Micros t_host_us) {
  if (!seed_) seed_ = Fit{device_us, static_cast<double>(t_host_us - device_us), 0.0};
}

void ClockSync::add_exchange(Micros t0, std::int64_t device_us, Micros t1) {
  if (t1 < t0) return;
  const double mid = static_cast<double>(t0) + static_cast<double>(t1 - t0) / 2.0;
  samples_.push_back(Sample{device_us, mid - static_cast<double>(device_us), t1 - t0});
  while (samples_.size() > window_) samples_.pop_front();
  refit();
}

void ClockSync::refit() {
  // The quarter of the window with the shortest round trips (at least 3, or all).
  std::vector<Sample> best(samples_.begin(), samples_.end());
  std::sort(best.begin(), best.end(), [](const Sample& a, const Sample& b) { return a.rtt_us < b.rtt_us; });
  best_rtt_ = best.front().rtt_us;
  const std::size_t keep = std::min(best.size(), std::max<std::size_t>(3, best.size() / 4));
  best.resize(keep);

  const std::int64_t ref = best.front().device_us;
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (const auto& s : best) {
    const double x = static_cast<double>(s.device_us - ref);
    sx += x;
    sy += s.offset_us;
    sxx += x * x;
    sxy += x * s.offset_us;
  }
  const double n = static_cast<double>(best.size());
  const double var = sxx - sx * sx / n;
  double drift = 0.0;
  // Drift only from a span of at least a second, and never beyond 1 %
  // (the Uno's ceramic resonator is within 0.5 %; more means a bad sample).
  double span = 0;
  for (const auto& s : best) span = std::max(span, std::fabs(static_cast<double>(s.device_us - ref)));
  if (best.size() >= 2 && span >= 1e6 && var > 0) drift = std::clamp((sxy - sx * sy / n) / var, -1e-2, 1e-2);
  const double offset = (sy - drift * sx) / n;
  fit_ = Fit{ref, offset, drift};
}

Micros ClockSync::to_host(std::int64_t device_us) const {
  const auto& f = fit_ ? fit_ : seed_;
  if (!f) return 0;
  const double x = static_cast<double>(device_us - f->ref_device_us);
  return static_cast<Micros>(std::llround(static_cast<double>(device_us) + f->offset_at_ref + f->drift * x));
}

void ClockSync::reset() {
  samples_.clear();
  fit_.reset();
  seed_.reset();
  best_rtt_ = 0;
  have_last_ = false;
  last_ = 0;
}

}  // namespace percept::link
