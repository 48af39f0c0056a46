#pragma once
// Link: the host side of the serial link. A reader thread opens the port
// (reopening with backoff when it disappears), decodes frames with the
// shared C decoder, keeps the device clock mapped to the host clock, turns
// each SENSORS report into an IrSample in centimetres on the host clock,
// keeps the firmware configured (CONFIG on connect and after a reset) and
// the head setpoint fresh (resent as the heartbeat). Everything is counted.

#include <array>
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include "link/clock_sync.hpp"
#include "link/link_config.hpp"
#include "link/transport.hpp"
#include "link_protocol.h"

namespace percept::link {

struct IrSample {
  Micros t_host_us = 0;            // when the sampling round ended, host clock
  std::int64_t t_device_us = 0;    // the same on the device clock (unwrapped)
  Micros t_received_us = 0;        // when the report arrived
  std::array<std::uint16_t, PL_IR_CHANNELS> adc{};
  std::array<calibration::IrReading, PL_IR_CHANNELS> ir{};
  std::uint16_t pan_pulse_us = 0, tilt_pulse_us = 0;
  bool failsafe = false;
};

struct LinkStats {
  bool connected = false;
  bool configured = false;  // CONFIG acknowledged since the last (re)start
  bool clock_synced = false;
  double drift_ppm = 0;
  Micros best_rtt_us = 0;
  std::uint64_t bytes_in = 0, bytes_out = 0;
  std::uint64_t frames = 0, bad_crc = 0, bad_length = 0, unknown_type = 0, overflow = 0, bad_cobs = 0;
  std::uint64_t seq_gaps = 0;  // frames missing by sequence number
  std::uint64_t sensors = 0, statuses = 0, hellos = 0, pongs = 0, acks = 0, nacks = 0;
  std::uint64_t opens = 0, open_failures = 0, disconnects = 0;
  std::uint64_t restarts = 0;  // firmware restarts seen (HELLO, or its clock going back)
  std::optional<pl_hello> hello;
  std::optional<pl_status> device_status;
};

class Link {
 public:
  using TransportFactory = std::function<std::unique_ptr<Transport>()>;
  using SampleHandler = std::function<void(const IrSample&)>;

  // Uses make_transport(config.port, config.transport, config.baud).
  explicit Link(LinkConfig config);
  Link(LinkConfig config, TransportFactory factory);
  ~Link();
  Link(const Link&) = delete;
  Link& operator=(const Link&) = delete;

  // Called on the link's thread for every report; keep it short.
  void on_sample(SampleHandler handler) { handler_ = std::move(handler); }
  void start();
  void stop();

  // Absolute head setpoint (idempotent; sent now and with every heartbeat).
  void set_head(double pan_deg, double tilt_deg);
  // For tests of the failsafe: stop (false) or resume sending to the device.
  void set_transmit(bool on) { transmit_ = on; }

  LinkStats stats() const;
  std::optional<IrSample> latest() const;

 private:
  void run();
  bool open_port();
  void close_port(const char* why);
  void send(const std::uint8_t* wire, std::size_t n);
  void send_periodic(Micros now);
  void handle(const pl_frame& f, Micros now);
  void handle_sensors(const pl_frame& f, Micros now);
  void device_restarted(Micros now, const char* how);
  std::uint8_t next_seq() { return tx_seq_++; }

  LinkConfig config_;
  pl_config fw_config_{};
  TransportFactory factory_;
  SampleHandler handler_;
  std::unique_ptr<Transport> transport_;
  std::mutex write_mutex_;  // transport writes and open/close
  std::thread thread_;
  std::atomic<bool> running_{false};
  std::atomic<bool> transmit_{true};
  std::atomic<bool> write_failed_{false};

  // The link thread's own state.
  pl_decoder decoder_{};
  ClockSync clock_;
  std::uint8_t tx_seq_ = 0;
  std::optional<std::uint8_t> last_rx_seq_;
  std::optional<std::uint32_t> last_device_raw_;
  Micros next_heartbeat_ = 0, next_ping_ = 0, next_config_ = 0;
  std::uint32_t ping_nonce_ = 0;
  std::array<std::pair<std::uint32_t, Micros>, 8> pings_{};  // nonce, send time

  mutable std::mutex mutex_;  // guards what follows
  std::optional<pl_set_head> setpoint_;
  LinkStats stats_;
  std::optional<IrSample> latest_;
};

}  // namespace percept::link
