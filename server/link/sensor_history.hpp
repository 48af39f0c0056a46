#pragma once
// SensorHistory: the firmware's recent reports on the host clock, so that a
// camera image can be given the IR ranges and the head's servo pulses at its
// own capture time (seed 000's "timing line"), interpolated between the two
// reports around it. Written by the link's thread, read by the pipeline's.

#include <cstddef>
#include <deque>
#include <mutex>
#include <optional>

#include "link/link.hpp"

namespace percept::link {

// The firmware's state at one instant.
struct SensorState {
  Micros t_host_us = 0;
  std::array<calibration::IrReading, PL_IR_CHANNELS> ir{};
  double pan_pulse_us = 0, tilt_pulse_us = 0;
  bool failsafe = false;
};

class SensorHistory {
 public:
  // Keeps reports for `span_us` back from the newest (2 s: 100 reports at 50 Hz).
  explicit SensorHistory(Micros span_us = 2'000'000) : span_us_(span_us) {}

  // Reports must come in time order; one older than the newest is ignored.
  void add(const IrSample& sample);
  // The state at `t_us`: interpolated between the reports around it; the
  // newest one when `t_us` is up to `max_extrapolate_us` past it; nullopt
  // before the oldest kept or further past the newest. A sensor is valid
  // only where both reports around `t_us` are (a range next to an invalid
  // one is no range to interpolate); the failsafe flag is the nearer one's.
  std::optional<SensorState> at(Micros t_us, Micros max_extrapolate_us = 100'000) const;
  std::size_t size() const;
  void clear();

 private:
  Micros span_us_;
  mutable std::mutex mutex_;
  std::deque<IrSample> samples_;
};

}  // namespace percept::link
