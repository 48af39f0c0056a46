#pragma once
// ClockSync: maps the firmware's microsecond clock to the host monotonic
// clock. Each PING/PONG exchange gives (host send time t0, device time td,
// host receive time t1); the device read its clock about at the midpoint
// (t0 + t1) / 2. Over a window of recent exchanges, the ones with the
// shortest round trip are the least delayed; a least-squares line through
// those gives offset and drift, so a late reply does not move the mapping.

#include <cstddef>
#include <cstdint>
#include <deque>
#include <optional>

#include "time/monotonic.hpp"

namespace percept::link {

class ClockSync {
 public:
  explicit ClockSync(std::size_t window = 32) : window_(window) {}

  // Extends a wrapping 32-bit device time to 64 bits (valid while calls are
  // less than 35 minutes apart); the first value is taken as it is.
  std::int64_t unwrap(std::uint32_t device_us);

  void add_exchange(Micros t_send_us, std::int64_t device_us, Micros t_receive_us);

  // Before any exchange, a rough mapping from a device time seen at host time
  // `t_host_us` (used until the first PONG).
  void seed(std::int64_t device_us, Micros t_host_us);

  bool synced() const { return fit_.has_value(); }
  // Host time of a device time; requires synced() or a seed.
  Micros to_host(std::int64_t device_us) const;

  double drift_ppm() const { return fit_ ? fit_->drift * 1e6 : 0.0; }
  Micros best_rtt_us() const { return best_rtt_; }
  std::size_t exchanges() const { return samples_.size(); }

  // The device restarted: forget everything.
  void reset();

 private:
  struct Sample {
    std::int64_t device_us;
    double offset_us;  // host midpoint - device
    Micros rtt_us;
  };
  struct Fit {
    std::int64_t ref_device_us;
    double offset_at_ref;
    double drift;  // d(offset)/d(device)
  };
  void refit();

  std::size_t window_;
  std::deque<Sample> samples_;
  std::optional<Fit> fit_;
  std::optional<Fit> seed_;
  Micros best_rtt_ = 0;
  bool have_last_ = false;
  std::uint32_t last_raw_ = 0;
  std::int64_t last_ = 0;
};

}  // namespace percept::link
