#include "support/mock_device.hpp"

#include <chrono>
#include <cmath>

#include "time/monotonic.hpp"

namespace percept::testing {

MockDevice::MockDevice(std::string link_path) : link_path_(std::move(link_path)), pty_(link_path_) {
  pl_decoder_init(&decoder_);
  pty_.open();
  thread_ = std::thread([this] { loop(); });
}

MockDevice::~MockDevice() {
  running_ = false;
  thread_.join();
}

void MockDevice::set_clock(std::int64_t offset_us, double drift_ppm) {
  std::lock_guard lock(mutex_);
  offset_us_ = offset_us;
  drift_ = drift_ppm * 1e-6;
}

std::uint32_t MockDevice::device_now_us() const {
  const double host = static_cast<double>(monotonic_now_us());
  std::lock_guard lock(mutex_);
  return static_cast<std::uint32_t>(static_cast<std::int64_t>(std::llround(host * (1.0 + drift_))) + offset_us_);
}

void MockDevice::write(const std::uint8_t* data, std::size_t n) {
  std::lock_guard lock(mutex_);
  pty_.write(data, n);
  pty_.flush();
}

void MockDevice::send_hello(std::uint8_t reset_cause) {
  pl_hello h{PL_PROTOCOL_VERSION, 0, 1, 0, reset_cause};
  std::uint8_t wire[PL_MAX_WIRE];
  const std::size_t n = pl_encode_hello(&h, seq_++, wire);
  write(wire, n);
}

pl_sensors MockDevice::sensors(const std::array<std::uint16_t, PL_IR_CHANNELS>& adc, std::uint16_t pan_us,
                               std::uint16_t tilt_us, std::uint8_t flags) const {
  pl_sensors s{};
  s.t_device_us = device_now_us();
  for (std::size_t i = 0; i < PL_IR_CHANNELS; ++i) s.adc[i] = adc[i];
  s.pan_pulse_us = pan_us;
  s.tilt_pulse_us = tilt_us;
  s.flags = flags;
  return s;
}

std::vector<std::uint8_t> MockDevice::wire_of(const pl_sensors& s) {
  std::vector<std::uint8_t> wire(PL_MAX_WIRE);
  wire.resize(pl_encode_sensors(&s, seq_++, wire.data()));
  return wire;
}

void MockDevice::send_sensors(const pl_sensors& s) {
  const auto w = wire_of(s);
  write(w.data(), w.size());
}

void MockDevice::send_raw(const std::vector<std::uint8_t>& bytes) { write(bytes.data(), bytes.size()); }

void MockDevice::stream(const std::array<std::uint16_t, PL_IR_CHANNELS>& adc, double hz) {
  std::lock_guard lock(mutex_);
  stream_adc_ = adc;
  stream_hz_ = hz;
  next_stream_us_ = monotonic_now_us();
}

void MockDevice::hang_up() {
  std::lock_guard lock(mutex_);
  pty_.close();
}

void MockDevice::reopen() {
  std::lock_guard lock(mutex_);
  pty_.open();
  pl_decoder_init(&decoder_);
}

std::vector<pl_frame> MockDevice::received() const {
  std::lock_guard lock(mutex_);
  return received_;
}

int MockDevice::count(std::uint8_t type) const {
  std::lock_guard lock(mutex_);
  int n = 0;
  for (const auto& f : received_) n += f.type == type;
  return n;
}

void MockDevice::clear_received() {
  std::lock_guard lock(mutex_);
  received_.clear();
}

void MockDevice::loop() {
  std::uint8_t buf[256];
  while (running_) {
    std::vector<std::uint8_t> replies;
    bool stream_due = false;
    std::array<std::uint16_t, PL_IR_CHANNELS> adc{};
    {
      std::lock_guard lock(mutex_);
      for (std::size_t n; (n = pty_.read(buf, sizeof buf)) > 0;) {
        for (std::size_t i = 0; i < n; ++i) {
          pl_frame f;
          if (!pl_decoder_push(&decoder_, buf[i], &f)) continue;
          received_.push_back(f);
          if (!auto_reply_) continue;
          std::uint8_t wire[PL_MAX_WIRE];
          std::size_t w = 0;
          if (f.type == PL_PING) {
            pl_ping p;
            pl_decode_ping(&f, &p);
            const double host = static_cast<double>(monotonic_now_us());
            const pl_pong r{p.nonce, static_cast<std::uint32_t>(
                                         static_cast<std::int64_t>(std::llround(host * (1.0 + drift_))) + offset_us_)};
            w = pl_encode_pong(&r, seq_++, wire);
          } else if (f.type == PL_CONFIG) {
            const pl_ack a{f.type, f.seq, 0};
            w = pl_encode_ack(&a, seq_++, wire);
          }
          replies.insert(replies.end(), wire, wire + w);
        }
      }
      if (stream_hz_ > 0 && monotonic_now_us() >= next_stream_us_) {
        next_stream_us_ += static_cast<std::int64_t>(1e6 / stream_hz_);
        stream_due = true;
        adc = stream_adc_;
      }
    }
    if (!replies.empty()) write(replies.data(), replies.size());
    if (stream_due) send_sensors(sensors(adc));
    std::this_thread::sleep_for(std::chrono::microseconds(500));
  }
}

}  // namespace percept::testing
