#include "avrsim/harness.hpp"

#include <fcntl.h>
#include <poll.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdarg>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>

#include <avr_adc.h>
#include <avr_ioport.h>
#include <avr_timer.h>
#include <avr_uart.h>
#include <sim_avr.h>
#include <sim_cycle_timers.h>
#include <sim_elf.h>
#include <sim_io.h>
#include <sim_irq.h>

#include <spdlog/spdlog.h>

namespace percept::sim {
namespace {

constexpr std::uint32_t kHz = 16'000'000;
constexpr avr_cycle_count_t kServicePeriodCycles = kHz / 10'000;  // 100 us

std::int64_t wall_us() {
  return std::chrono::duration_cast<std::chrono::microseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

Harness* self(void* p) { return static_cast<Harness*>(p); }

void uart_out_cb(avr_irq_t*, uint32_t value, void* p) { self(p)->on_uart_output(static_cast<std::uint8_t>(value)); }
void uart_xon_cb(avr_irq_t*, uint32_t, void* p) { self(p)->on_uart_xon(true); }
void uart_xoff_cb(avr_irq_t*, uint32_t, void* p) { self(p)->on_uart_xon(false); }
void adc_trigger_cb(avr_irq_t*, uint32_t value, void* p) { self(p)->on_adc_trigger(value); }
void pan_cb(avr_irq_t*, uint32_t value, void* p) { self(p)->on_compare_output(0, value); }
void tilt_cb(avr_irq_t*, uint32_t value, void* p) { self(p)->on_compare_output(1, value); }
avr_cycle_count_t service_cb(avr_t*, avr_cycle_count_t when, void* p) {
  self(p)->service();
  return when + kServicePeriodCycles;
}
// Pacing happens in service(); simavr's own sleep callback would usleep.
void no_sleep(avr_t*, avr_cycle_count_t) {}
// simavr's messages, on our log (stderr: stdout carries our events only):
// its errors at warn; its warnings at debug, as they are notes on what it
// does not model, such as timer1_init writing the compare registers before
// the timer's mode (on purpose: see timer1.c); its trace and debug levels
// nowhere. A message may come in pieces: lines are logged whole.
void log_simavr(avr_t*, const int level, const char* format, va_list ap) {
  static std::string pending;
  static int pending_level = LOG_DEBUG;
  if (level > LOG_WARNING || (level == LOG_WARNING && !spdlog::should_log(spdlog::level::debug))) return;
  char piece[512];
  std::vsnprintf(piece, sizeof piece, format, ap);
  pending += piece;
  pending_level = std::min(pending_level, level);
  for (std::size_t end; (end = pending.find('\n')) != std::string::npos;) {
    std::string line = pending.substr(0, end);
    pending.erase(0, end + 1);
    std::replace(line.begin(), line.end(), '"', '\'');
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    if (pending_level <= LOG_ERROR) {
      spdlog::warn("simavr message=\"{}\"", line);
    } else {
      spdlog::debug("simavr message=\"{}\"", line);
    }
    if (pending.empty()) pending_level = LOG_DEBUG;
  }
}

LineFaults* pick(const std::string& dir, LineFaults& up, LineFaults& down) {
  if (dir == "up") return &up;
  if (dir == "down") return &down;
  return nullptr;
}

}  // namespace

Harness::Harness(HarnessOptions options)
    : opt_(std::move(options)), pty_(opt_.link_path), up_(opt_.seed * 3 + 1), down_(opt_.seed * 3 + 2) {
  if (!opt_.scenario.empty()) scenario_ = IrScenario::load(opt_.scenario);
  for (int i = 0; i < IrScenario::kSensors; ++i) {
    sensors_.emplace_back(SharpParams{}, opt_.seed * 10 + static_cast<std::uint64_t>(i));
    sensors_.back().set_noise(opt_.noise);
  }

  avr_global_logger_set(log_simavr);
  firmware_ = std::make_unique<elf_firmware_t>();
  elf_firmware_t& fw = *firmware_;
  if (elf_read_firmware(opt_.firmware.c_str(), &fw) != 0) {
    throw std::runtime_error(opt_.firmware + ": cannot read the firmware ELF");
  }
  avr_ = avr_make_mcu_by_name("atmega328p");
  if (!avr_) throw std::runtime_error("simavr has no atmega328p");
  avr_init(avr_);
  fw.frequency = kHz;
  avr_load_firmware(avr_, &fw);
  avr_->frequency = kHz;
  avr_->vcc = avr_->avcc = avr_->aref = 5000;
  avr_->sleep = no_sleep;
  avr_->log = 1;  // errors only

  uart_in_ = avr_io_getirq(avr_, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_INPUT);
  avr_irq_register_notify(avr_io_getirq(avr_, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_OUTPUT), uart_out_cb, this);
  avr_irq_register_notify(avr_io_getirq(avr_, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_OUT_XON), uart_xon_cb, this);
  avr_irq_register_notify(avr_io_getirq(avr_, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_OUT_XOFF), uart_xoff_cb, this);
  // No console echo of the firmware output, no usleep when it polls.
  std::uint32_t flags = 0;
  avr_ioctl(avr_, AVR_IOCTL_UART_GET_FLAGS('0'), &flags);
  flags &= ~(AVR_UART_FLAG_STDIO | AVR_UART_FLAG_POLL_SLEEP);
  avr_ioctl(avr_, AVR_IOCTL_UART_SET_FLAGS('0'), &flags);

  for (int i = 0; i < IrScenario::kSensors; ++i) {
    adc_in_[static_cast<std::size_t>(i)] = avr_io_getirq(avr_, AVR_IOCTL_ADC_GETIRQ, ADC_IRQ_ADC0 + i);
  }
  avr_irq_register_notify(avr_io_getirq(avr_, AVR_IOCTL_ADC_GETIRQ, ADC_IRQ_OUT_TRIGGER), adc_trigger_cb, this);
  avr_irq_register_notify(avr_io_getirq(avr_, AVR_IOCTL_TIMER_GETIRQ('1'), TIMER_IRQ_OUT_COMP + 0), pan_cb, this);
  avr_irq_register_notify(avr_io_getirq(avr_, AVR_IOCTL_TIMER_GETIRQ('1'), TIMER_IRQ_OUT_COMP + 1), tilt_cb, this);

  pl_decoder_init(&host_frames_);
  pty_.open();
  stdin_flags_ = ::fcntl(0, F_GETFL);
  ::fcntl(0, F_SETFL, stdin_flags_ | O_NONBLOCK);
}

Harness::~Harness() {
  if (stdin_flags_ >= 0) ::fcntl(0, F_SETFL, stdin_flags_);  // stdin may be the caller's terminal
  if (avr_) avr_terminate(avr_);
  // What elf_read_firmware allocated (simavr 1.6 has no function to free it).
  if (firmware_) {
    std::free(firmware_->flash);
    std::free(firmware_->eeprom);
    std::free(firmware_->fuse);
    std::free(firmware_->lockbits);
    for (std::uint32_t i = 0; i < firmware_->symbolcount; ++i) std::free(firmware_->symbol[i]);
    std::free(firmware_->symbol);
  }
}

std::int64_t Harness::sim_us() const { return static_cast<std::int64_t>(avr_->cycle / (kHz / 1'000'000)); }

void Harness::emit(const std::string& line) {
  std::fputs(line.c_str(), stdout);
  std::fputc('\n', stdout);
  std::fflush(stdout);
}

void Harness::on_uart_output(std::uint8_t byte) {
  if (!pty_.is_open()) return;
  scratch_.clear();
  up_.pass(byte, scratch_);
  pty_.write(scratch_.data(), scratch_.size());
}

void Harness::on_adc_trigger(std::uint32_t value) {
  union {
    avr_adc_mux_t mux;
    std::uint32_t v;
  } e{};
  e.v = value;
  if (e.mux.kind != ADC_MUX_SINGLE || e.mux.src >= IrScenario::kSensors) return;
  const int ch = static_cast<int>(e.mux.src);
  const auto d = scenario_.at(sim_us());
  const double v = sensors_[static_cast<std::size_t>(ch)].read_volts(sim_us(), d[static_cast<std::size_t>(ch)]);
  avr_raise_irq(adc_in_[static_cast<std::size_t>(ch)], static_cast<std::uint32_t>(std::lround(v * 1000.0)));
}

// The pulse of each servo period, read at the period's start (BOTTOM, the
// compare output's rising edge) from OCR1x, which is where the ATmega328P
// latches its double-buffered compare registers in fast PWM. (simavr 1.6
// keeps the compare time it computed when the timer was configured, so the
// simulated pin's falling edge ignores later OCR1x writes; the register is
// what the hardware would use.) Printed with the time the pulse ends.
void Harness::on_compare_output(int servo, std::uint32_t level) {
  if (!level) return;
  constexpr avr_io_addr_t kTccr1b = 0x81, kOcr1a = 0x88, kOcr1b = 0x8A;
  static constexpr int kPrescale[8] = {0, 1, 8, 64, 256, 1024, 0, 0};
  const int prescale = kPrescale[avr_->data[kTccr1b] & 0x07];
  if (prescale == 0) return;
  const avr_io_addr_t reg = servo == 0 ? kOcr1a : kOcr1b;
  const unsigned ocr = avr_->data[reg] | (avr_->data[reg + 1] << 8);
  const double width = (ocr + 1) * prescale / (kHz / 1e6);  // the pin stays high through count OCR1x
  const auto s = static_cast<std::size_t>(servo);
  if (std::fabs(width - last_pulse_us_[s]) < 0.01) return;
  last_pulse_us_[s] = width;
  char line[96];
  std::snprintf(line, sizeof line, "pulse %lld %s %.2f", static_cast<long long>(sim_us() + std::llround(width)),
                servo == 0 ? "pan" : "tilt", width);
  emit(line);
}

void Harness::feed_uart() {
  while (xon_ && !to_firmware_.empty()) {
    const std::uint8_t b = to_firmware_.front();
    to_firmware_.pop_front();
    pl_frame f;
    if (pl_decoder_push(&host_frames_, b, &f)) {
      ++frames_to_firmware_;
      std::string line = "host_frame " + std::to_string(sim_us()) + " " + std::to_string(f.type) + " " +
                         std::to_string(f.seq) + " ";
      static const char* hex = "0123456789abcdef";
      for (std::uint8_t i = 0; i < f.len; ++i) {
        line.push_back(hex[f.payload[i] >> 4]);
        line.push_back(hex[f.payload[i] & 15]);
      }
      if (f.len == 0) line.push_back('-');
      emit(line);
    }
    avr_raise_irq(uart_in_, b);
  }
}

void Harness::pace() {
  const double sim_elapsed = static_cast<double>(avr_->cycle - cycle_start_) / kHz * 1e6;
  const double wall_target = sim_elapsed / opt_.speed;
  const double ahead = wall_target - static_cast<double>(wall_us() - wall_start_us_);
  if (ahead > 1000) std::this_thread::sleep_for(std::chrono::microseconds(static_cast<std::int64_t>(ahead)));
}

void Harness::read_commands() {
  char buf[512];
  for (;;) {
    const ssize_t n = ::read(0, buf, sizeof buf);
    if (n == 0) {
      quit_ = true;  // stdin closed
      return;
    }
    if (n < 0) return;  // EAGAIN
    command_buf_.append(buf, static_cast<std::size_t>(n));
    for (auto nl = command_buf_.find('\n'); nl != std::string::npos; nl = command_buf_.find('\n')) {
      handle_command(command_buf_.substr(0, nl));
      command_buf_.erase(0, nl + 1);
    }
  }
}

void Harness::handle_command(const std::string& line) {
  std::istringstream in(line);
  std::string cmd, a;
  in >> cmd;
  if (cmd.empty()) return;
  if (cmd == "quit") {
    quit_ = true;
  } else if (cmd == "ir") {
    double cm = 0;
    if (!(in >> a >> cm) || cm < 0) return emit("error usage: ir <1..5|all> <cm>");
    for (int i = 0; i < IrScenario::kSensors; ++i) {
      if (a == "all" || a == std::to_string(i + 1)) scenario_.override_sensor(i, cm);
    }
  } else if (cmd == "noise") {
    in >> a;
    for (auto& s : sensors_) s.set_noise(a == "on");
  } else if (cmd == "flip" || cmd == "drop") {
    double p = 0;
    if (!(in >> a >> p) || p < 0 || p > 1) return emit("error usage: " + cmd + " <up|down|both> <p>");
    for (LineFaults* f : {pick(a, up_, down_), a == "both" ? &up_ : nullptr, a == "both" ? &down_ : nullptr}) {
      if (!f) continue;
      if (cmd == "flip") f->set_flip_rate(p); else f->set_drop_rate(p);
    }
  } else if (cmd == "garbage") {
    int n = 0;
    LineFaults* f = nullptr;
    if (!(in >> a >> n) || !(f = pick(a, up_, down_))) return emit("error usage: garbage <up|down> <n>");
    f->add_garbage(n);
  } else if (cmd == "disconnect") {
    double ms = 0;
    if (!(in >> ms) || ms < 0) return emit("error usage: disconnect <ms>");
    pty_.close();
    to_firmware_.clear();
    reconnect_at_us_ = sim_us() + static_cast<std::int64_t>(ms * 1000);
    emit("disconnect " + std::to_string(sim_us()));
  } else if (cmd == "reset") {
    reset_requested_ = true;
  } else if (cmd == "stats") {
    std::ostringstream s;
    s << "stats " << sim_us() << " frames_to_firmware=" << frames_to_firmware_
      << " flipped_up=" << up_.flipped() << " flipped_down=" << down_.flipped()
      << " dropped_up=" << up_.dropped() << " dropped_down=" << down_.dropped()
      << " garbage_up=" << up_.garbage_sent() << " garbage_down=" << down_.garbage_sent()
      << " pty_dropped=" << pty_.dropped_bytes();
    emit(s.str());
  } else {
    emit("error unknown command '" + cmd + "'");
  }
}

void Harness::service() {
  pace();
  read_commands();
  if (reconnect_at_us_ >= 0 && sim_us() >= reconnect_at_us_) {
    reconnect_at_us_ = -1;
    pty_.open();
    emit("pty " + pty_.host_path());
  }
  std::uint8_t buf[256];
  for (std::size_t n; (n = pty_.read(buf, sizeof buf)) > 0;) {
    scratch_.clear();
    for (std::size_t i = 0; i < n; ++i) down_.pass(buf[i], scratch_);
    to_firmware_.insert(to_firmware_.end(), scratch_.begin(), scratch_.end());
  }
  scratch_.clear();
  down_.drain_garbage(scratch_);
  to_firmware_.insert(to_firmware_.end(), scratch_.begin(), scratch_.end());
  scratch_.clear();
  up_.drain_garbage(scratch_);
  if (pty_.is_open()) pty_.write(scratch_.data(), scratch_.size());
  feed_uart();
  pty_.flush();
}

void Harness::arm_service() {
  if (avr_cycle_timer_status(avr_, service_cb, this) == 0) {
    avr_cycle_timer_register(avr_, kServicePeriodCycles, service_cb, this);
  }
}

int Harness::run() {
  wall_start_us_ = wall_us();
  cycle_start_ = avr_->cycle;
  emit("pty " + pty_.host_path());
  const auto end_cycle = static_cast<avr_cycle_count_t>(opt_.duration_s * kHz);
  arm_service();
  while (!quit_) {
    const int state = avr_run(avr_);
    if (state == cpu_Done || state == cpu_Crashed) {
      emit("error firmware stopped (state " + std::to_string(state) + ") at " + std::to_string(sim_us()));
      return 1;
    }
    if (reset_requested_) {
      reset_requested_ = false;
      avr_reset(avr_);
      emit("reset " + std::to_string(sim_us()));
    }
    arm_service();  // a reset (ours or the watchdog's) clears the cycle timers
    if (end_cycle > 0 && avr_->cycle - cycle_start_ >= end_cycle) break;
  }
  return 0;
}

}  // namespace percept::sim
