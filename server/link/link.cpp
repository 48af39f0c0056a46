#include "link/link.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>

namespace percept::link {
namespace {

std::int16_t centidegrees(double deg) {
  return static_cast<std::int16_t>(std::clamp(std::lround(deg * 100.0), -32768L, 32767L));
}

}  // namespace

Link::Link(LinkConfig config)
    : Link(config, [config] { return make_transport(config.port, config.transport, static_cast<int>(config.baud)); }) {}

Link::Link(LinkConfig config, TransportFactory factory)
    : config_(std::move(config)), fw_config_(config_.firmware.to_config()), factory_(std::move(factory)) {
  pl_decoder_init(&decoder_);
}

Link::~Link() { stop(); }

void Link::start() {
  if (running_.exchange(true)) return;
  thread_ = std::thread([this] { run(); });
}

void Link::stop() {
  if (!running_.exchange(false)) return;
  if (thread_.joinable()) thread_.join();
  std::lock_guard lock(write_mutex_);
  if (transport_) transport_->close();
}

void Link::set_head(double pan_deg, double tilt_deg) {
  pl_set_head h{centidegrees(pan_deg), centidegrees(tilt_deg)};
  {
    std::lock_guard lock(mutex_);
    setpoint_ = h;
  }
  std::uint8_t wire[PL_MAX_WIRE];
  std::size_t n;
  {
    std::lock_guard lock(write_mutex_);
    n = pl_encode_set_head(&h, next_seq(), wire);
  }
  send(wire, n);
}

LinkStats Link::stats() const {
  std::lock_guard lock(mutex_);
  LinkStats s = stats_;
  return s;
}

std::optional<IrSample> Link::latest() const {
  std::lock_guard lock(mutex_);
  return latest_;
}

void Link::send(const std::uint8_t* wire, std::size_t n) {
  if (!transmit_) return;
  std::lock_guard lock(write_mutex_);
  if (!transport_ || !transport_->is_open()) return;
  try {
    transport_->write(wire, n);
    std::lock_guard s(mutex_);
    stats_.bytes_out += n;
  } catch (const LinkError& e) {
    // Only the link thread closes and reopens the port (it may be reading).
    if (!write_failed_.exchange(true)) spdlog::warn("link write_error port={} error=\"{}\"", config_.port, e.what());
  }
}

bool Link::open_port() {
  std::unique_ptr<Transport> t;
  try {
    t = factory_();
    t->open();
  } catch (const LinkError& e) {
    std::lock_guard s(mutex_);
    if (stats_.open_failures++ == 0) spdlog::warn("link open_failed error=\"{}\"", e.what());
    return false;
  }
  {
    std::lock_guard lock(write_mutex_);
    transport_ = std::move(t);
  }
  pl_decoder_init(&decoder_);
  last_rx_seq_.reset();
  last_device_raw_.reset();
  const Micros now = monotonic_now_us();
  next_config_ = next_heartbeat_ = next_ping_ = now;
  {
    std::lock_guard s(mutex_);
    ++stats_.opens;
    stats_.open_failures = 0;
    stats_.connected = true;
    stats_.configured = false;
  }
  spdlog::info("link open port={}", transport_->describe());
  return true;
}

void Link::close_port(const char* why) {
  {
    std::lock_guard lock(write_mutex_);
    if (transport_) transport_->close();
  }
  std::lock_guard s(mutex_);
  if (stats_.connected) {
    ++stats_.disconnects;
    spdlog::warn("link lost port={} reason=\"{}\"", config_.port, why);
  }
  stats_.connected = false;
}

void Link::send_periodic(Micros now) {
  std::uint8_t wire[PL_MAX_WIRE];
  bool configured;
  std::optional<pl_set_head> sp;
  {
    std::lock_guard s(mutex_);
    configured = stats_.configured;
    sp = setpoint_;
  }
  if (!configured && now >= next_config_) {
    next_config_ = now + config_.config_retry_ms * 1000LL;
    std::size_t n;
    {
      std::lock_guard lock(write_mutex_);
      n = pl_encode_config(&fw_config_, next_seq(), wire);
    }
    send(wire, n);
  }
  if (now >= next_heartbeat_) {
    next_heartbeat_ = now + config_.heartbeat_ms * 1000LL;
    std::size_t n;
    {
      std::lock_guard lock(write_mutex_);
      n = sp ? pl_encode_set_head(&*sp, next_seq(), wire) : pl_encode_heartbeat(next_seq(), wire);
    }
    send(wire, n);
  }
  if (now >= next_ping_) {
    next_ping_ = now + config_.ping_interval_ms * 1000LL;
    const pl_ping p{++ping_nonce_};
    std::size_t n;
    {
      std::lock_guard lock(write_mutex_);
      n = pl_encode_ping(&p, next_seq(), wire);
    }
    pings_[p.nonce % pings_.size()] = {p.nonce, monotonic_now_us()};
    send(wire, n);
  }
}

void Link::handle_sensors(const pl_frame& f, Micros now) {
  pl_sensors m;
  if (!pl_decode_sensors(&f, &m)) return;
  // A restart whose HELLO was lost shows as the device clock going back
  // by more than a second.
  if (last_device_raw_ && static_cast<std::int32_t>(m.t_device_us - *last_device_raw_) < -1'000'000) {
    device_restarted(now, "device_time");
  }
  last_device_raw_ = m.t_device_us;
  IrSample s;
  s.t_device_us = clock_.unwrap(m.t_device_us);
  // Until the first PONG, assume the report took ~2 ms to arrive (its
  // transmission time at 115200 baud plus the round's end).
  clock_.seed(s.t_device_us, now - 2000);
  s.t_host_us = clock_.to_host(s.t_device_us);
  s.t_received_us = now;
  for (std::size_t i = 0; i < PL_IR_CHANNELS; ++i) {
    s.adc[i] = m.adc[i];
    s.ir[i] = config_.ir.convert(static_cast<int>(i), m.adc[i]);
  }
  s.pan_pulse_us = m.pan_pulse_us;
  s.tilt_pulse_us = m.tilt_pulse_us;
  s.failsafe = (m.flags & PL_FLAG_FAILSAFE) != 0;
  {
    std::lock_guard lock(mutex_);
    ++stats_.sensors;
    latest_ = s;
  }
  if (handler_) handler_(s);
}

void Link::device_restarted(Micros now, const char* how) {
  clock_.reset();
  last_rx_seq_.reset();
  next_config_ = now;
  next_heartbeat_ = now;  // the setpoint again, at once
  std::lock_guard lock(mutex_);
  stats_.configured = false;
  stats_.clock_synced = false;
  ++stats_.restarts;
  spdlog::info("link device_restart detected_by={}", how);
}

void Link::handle(const pl_frame& f, Micros now) {
  if (f.type == PL_HELLO) last_rx_seq_.reset();  // a new run numbers from 0
  if (last_rx_seq_) {
    const auto gap = static_cast<std::uint8_t>(f.seq - *last_rx_seq_ - 1u);
    std::lock_guard lock(mutex_);
    stats_.seq_gaps += gap;
  }
  last_rx_seq_ = f.seq;
  switch (f.type) {
    case PL_SENSORS:
      handle_sensors(f, now);
      return;
    case PL_HELLO: {
      pl_hello h;
      if (!pl_decode_hello(&f, &h)) return;
      device_restarted(now, "hello");
      std::lock_guard lock(mutex_);
      ++stats_.hellos;
      stats_.hello = h;
      spdlog::info("link hello protocol={} firmware={}.{}.{} reset_cause=0x{:02x}", h.protocol_version,
                   h.fw_major, h.fw_minor, h.fw_patch, h.reset_cause);
      if (h.protocol_version != PL_PROTOCOL_VERSION) {
        spdlog::error("link protocol_mismatch device={} host={}", h.protocol_version, PL_PROTOCOL_VERSION);
      }
      return;
    }
    case PL_STATUS: {
      pl_status st;
      if (!pl_decode_status(&f, &st)) return;
      std::lock_guard lock(mutex_);
      ++stats_.statuses;
      if (stats_.device_status && st.failsafe != stats_.device_status->failsafe) {
        spdlog::info("link failsafe engaged={}", st.failsafe != 0);
      }
      stats_.device_status = st;
      return;
    }
    case PL_PONG: {
      pl_pong p;
      if (!pl_decode_pong(&f, &p)) return;
      const auto& sent = pings_[p.nonce % pings_.size()];
      if (sent.first != p.nonce) return;  // too old
      clock_.add_exchange(sent.second, clock_.unwrap(p.t_device_us), now);
      std::lock_guard lock(mutex_);
      ++stats_.pongs;
      stats_.clock_synced = clock_.synced();
      stats_.drift_ppm = clock_.drift_ppm();
      stats_.best_rtt_us = clock_.best_rtt_us();
      return;
    }
    case PL_ACK:
    case PL_NACK: {
      pl_ack a;
      if (!pl_decode_ack(&f, &a)) return;
      std::lock_guard lock(mutex_);
      if (f.type == PL_ACK) {
        ++stats_.acks;
        if (a.type == PL_CONFIG) stats_.configured = true;
      } else {
        ++stats_.nacks;
        spdlog::error("link nack type=0x{:02x} reason={}", a.type, a.reason);
        if (a.type == PL_CONFIG) {
          stats_.configured = true;  // do not resend a refused CONFIG
          spdlog::error("link config_refused: check the firmware.* settings");
        }
      }
      return;
    }
    default:
      return;  // host -> device types echoed back: ignored (counted as frames)
  }
}

void Link::run() {
  std::uint32_t backoff_ms = config_.reconnect_min_ms;
  std::uint8_t buf[512];
  while (running_) {
    if (write_failed_.exchange(false) && transport_ && transport_->is_open()) close_port("write failed");
    if (!transport_ || !transport_->is_open()) {
      if (!open_port()) {
        for (std::uint32_t waited = 0; running_ && waited < backoff_ms; waited += 10) {
          std::this_thread::sleep_for(std::chrono::milliseconds(10));
        }
        backoff_ms = std::min(backoff_ms * 2, config_.reconnect_max_ms);
        continue;
      }
      backoff_ms = config_.reconnect_min_ms;
    }
    Micros now = monotonic_now_us();
    send_periodic(now);
    std::size_t n = 0;
    try {
      n = transport_->read(buf, sizeof buf, std::chrono::milliseconds(10));
    } catch (const LinkError& e) {
      close_port(e.what());
      continue;
    }
    if (n == 0) continue;
    now = monotonic_now_us();
    {
      std::lock_guard lock(mutex_);
      stats_.bytes_in += n;
    }
    for (std::size_t i = 0; i < n; ++i) {
      pl_frame f;
      if (pl_decoder_push(&decoder_, buf[i], &f)) handle(f, now);
    }
    std::lock_guard lock(mutex_);
    const pl_counters& c = decoder_.counters;
    // The C counters are 16-bit; accumulate so ours never wrap.
    stats_.frames += c.frames;
    stats_.bad_crc += c.bad_crc;
    stats_.bad_length += c.bad_length;
    stats_.unknown_type += c.unknown_type;
    stats_.overflow += c.overflow;
    stats_.bad_cobs += c.bad_cobs;
    decoder_.counters = pl_counters{};
  }
}

}  // namespace percept::link
