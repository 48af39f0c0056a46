#include "link/sensor_history.hpp"

#include <algorithm>

namespace percept::link {

namespace {

SensorState state_of(const IrSample& s) {
  SensorState out;
  out.t_host_us = s.t_host_us;
  out.ir = s.ir;
  out.pan_pulse_us = s.pan_pulse_us;
  out.tilt_pulse_us = s.tilt_pulse_us;
  out.failsafe = s.failsafe;
  return out;
}

SensorState between(const IrSample& a, const IrSample& b, Micros t) {
  const double w = b.t_host_us > a.t_host_us
                       ? static_cast<double>(t - a.t_host_us) / static_cast<double>(b.t_host_us - a.t_host_us)
                       : 0.0;
  const auto mix = [w](double x, double y) { return x + (y - x) * w; };
  SensorState out = state_of(w < 0.5 ? a : b);
  out.t_host_us = t;
  for (std::size_t i = 0; i < out.ir.size(); ++i) {
    out.ir[i].valid = a.ir[i].valid && b.ir[i].valid;
    out.ir[i].range_cm = out.ir[i].valid ? static_cast<float>(mix(a.ir[i].range_cm, b.ir[i].range_cm)) : 0.0f;
  }
  out.pan_pulse_us = mix(a.pan_pulse_us, b.pan_pulse_us);
  out.tilt_pulse_us = mix(a.tilt_pulse_us, b.tilt_pulse_us);
  return out;
}

}  // namespace

void SensorHistory::add(const IrSample& sample) {
  const std::lock_guard lock(mutex_);
  if (!samples_.empty() && sample.t_host_us < samples_.back().t_host_us) return;
  samples_.push_back(sample);
  while (samples_.size() > 2 && samples_.back().t_host_us - samples_.front().t_host_us > span_us_) {
    samples_.pop_front();
  }
}

std::optional<SensorState> SensorHistory::at(Micros t, Micros max_extrapolate_us) const {
  const std::lock_guard lock(mutex_);
  if (samples_.empty() || t < samples_.front().t_host_us) return std::nullopt;
  const IrSample& newest = samples_.back();
  if (t >= newest.t_host_us) {
    if (t - newest.t_host_us > max_extrapolate_us) return std::nullopt;
    SensorState s = state_of(newest);
    s.t_host_us = t;
    return s;
  }
  const auto after = std::upper_bound(samples_.begin(), samples_.end(), t,
                                      [](Micros v, const IrSample& s) { return v < s.t_host_us; });
  return between(*(after - 1), *after, t);
}

std::size_t SensorHistory::size() const {
  const std::lock_guard lock(mutex_);
  return samples_.size();
}

void SensorHistory::clear() {
  const std::lock_guard lock(mutex_);
  samples_.clear();
}

}  // namespace percept::link
