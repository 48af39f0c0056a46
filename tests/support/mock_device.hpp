#pragma once
// MockDevice: a scripted stand-in for the firmware on a pty, for host tests
// that need no simavr. It records every valid frame the host sends, answers
// PING with PONG and CONFIG with ACK (switchable), and sends whatever the
// test asks for: well-formed messages, raw bytes, a stream of SENSORS, a
// hang-up and a new port.

#include <array>
#include <atomic>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "link_protocol.h"
#include "pty/pty_bridge.hpp"

namespace percept::testing {

class MockDevice {
 public:
  // `link_path`: a symlink for the host to open, stable across reopen().
  explicit MockDevice(std::string link_path);
  ~MockDevice();
  MockDevice(const MockDevice&) = delete;
  MockDevice& operator=(const MockDevice&) = delete;

  const std::string& path() const { return link_path_; }

  // The device clock runs at host time + offset, scaled by (1 + drift).
  void set_clock(std::int64_t offset_us, double drift_ppm);
  std::uint32_t device_now_us() const;

  void send_hello(std::uint8_t reset_cause = PL_RESET_POWER_ON);
  pl_sensors sensors(const std::array<std::uint16_t, PL_IR_CHANNELS>& adc, std::uint16_t pan_us = 1500,
                     std::uint16_t tilt_us = 1500, std::uint8_t flags = 0) const;
  void send_sensors(const pl_sensors& s);
  std::vector<std::uint8_t> wire_of(const pl_sensors& s);
  void send_raw(const std::vector<std::uint8_t>& bytes);

  // From now on, SENSORS with these values every 1/hz seconds (0: stop).
  void stream(const std::array<std::uint16_t, PL_IR_CHANNELS>& adc, double hz);

  void hang_up();
  void reopen();

  void set_auto_reply(bool on) { auto_reply_ = on; }
  std::vector<pl_frame> received() const;
  int count(std::uint8_t type) const;
  void clear_received();

 private:
  void loop();
  void write(const std::uint8_t* data, std::size_t n);

  std::string link_path_;
  sim::PtyBridge pty_;
  mutable std::mutex mutex_;
  std::vector<pl_frame> received_;
  pl_decoder decoder_{};
  std::uint8_t seq_ = 0;
  std::int64_t offset_us_ = 0;
  double drift_ = 0;
  std::array<std::uint16_t, PL_IR_CHANNELS> stream_adc_{};
  double stream_hz_ = 0;
  std::int64_t next_stream_us_ = 0;
  std::atomic<bool> auto_reply_{true};
  std::atomic<bool> running_{true};
  std::thread thread_;
};

}  // namespace percept::testing
