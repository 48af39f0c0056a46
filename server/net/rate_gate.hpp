#pragma once
// RateGate: a subscription's maximum rate, over the frames' capture times.
// A frame passes when 0.9 of the period has gone since the last one passed,
// so a 30 fps camera's jitter does not halve a 15 Hz rate.

#include "time/monotonic.hpp"

namespace percept::net {

class RateGate {
 public:
  // `hz` <= 0: every frame passes.
  bool pass(Micros t_capture_us, double hz) {
    if (hz > 0 && seen_ && static_cast<double>(t_capture_us - last_us_) < 0.9e6 / hz) return false;
    seen_ = true;
    last_us_ = t_capture_us;
    return true;
  }
  void reset() { seen_ = false; }

 private:
  bool seen_ = false;
  Micros last_us_ = 0;
};

}  // namespace percept::net
