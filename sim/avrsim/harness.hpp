#pragma once
// Harness: the real firmware ELF running in simavr (ATmega328P, 16 MHz,
// AVCC = VCC = AREF = 5 V), paced to the wall clock, with its UART bridged
// to a pty, IR voltages injected into ADC0..4 at each conversion, the servo
// pulse widths measured on OC1A/OC1B, and faults injectable on the line.
//
// Commands (one per line on stdin):
//   ir <1..5|all> <cm>        distance in front of a sensor from now on
//   noise on|off              IR noise and spikes
//   flip <up|down|both> <p>   flip one bit of a byte with probability p
//   drop <up|down|both> <p>   drop a byte with probability p
//   garbage <up|down> <n>     insert n random bytes
//   disconnect <ms>           hang up the pty, open a new one after ms
//   reset                     reset the MCU (the firmware reboots)
//   quit
// ("up" is firmware -> host, "down" host -> firmware.)
// Events (one per line on stdout; t in simulated microseconds):
//   pty <path>                the port to open (again after a reconnect)
//   pulse <t> pan|tilt <us>   a servo pulse whose width changed (t: its end)
//   host_frame <t> <type> <seq> <payload hex|->  a valid frame the firmware received
//   reset <t> | disconnect <t> | stats ... | error <message>
// simavr's own messages go to spdlog's default logger (set it up to print
// on stderr): its errors at warn, its warnings at debug.

#include <array>
#include <cstdint>
#include <deque>
#include <memory>
#include <string>
#include <vector>

#include "avrsim/ir_scenario.hpp"
#include "avrsim/line_faults.hpp"
#include "pty/pty_bridge.hpp"
#include "ir/sharp_gp2y0a21.hpp"
#include "link_protocol.h"

struct avr_t;
struct avr_irq_t;
struct elf_firmware_t;

namespace percept::sim {

struct HarnessOptions {
  std::string firmware;   // ELF path
  std::string link_path;  // symlink to the pty ("" = none)
  std::string scenario;   // IR scenario file ("" = nothing in range)
  std::uint64_t seed = 1;
  bool noise = true;
  double speed = 1.0;     // simulated seconds per wall second
  double duration_s = 0;  // 0 = until quit or EOF on stdin
};

class Harness {
 public:
  explicit Harness(HarnessOptions options);
  ~Harness();
  Harness(const Harness&) = delete;
  Harness& operator=(const Harness&) = delete;

  // Runs until `quit`, end of stdin, the duration, or a crash (returns 1).
  int run();

  // Callbacks from simavr (public for the C trampolines).
  void on_uart_output(std::uint8_t byte);
  void on_uart_xon(bool on) { xon_ = on; }
  void on_adc_trigger(std::uint32_t mux);
  void on_compare_output(int servo, std::uint32_t level);
  void service();

 private:
  std::int64_t sim_us() const;
  void handle_command(const std::string& line);
  void read_commands();
  void feed_uart();
  void pace();
  void arm_service();
  void emit(const std::string& line);

  HarnessOptions opt_;
  std::unique_ptr<elf_firmware_t> firmware_;
  avr_t* avr_ = nullptr;
  avr_irq_t* uart_in_ = nullptr;
  std::array<avr_irq_t*, IrScenario::kSensors> adc_in_{};
  PtyBridge pty_;
  IrScenario scenario_;
  std::vector<SharpGp2y0a21> sensors_;
  LineFaults up_, down_;
  std::deque<std::uint8_t> to_firmware_;
  std::vector<std::uint8_t> scratch_;
  pl_decoder host_frames_{};
  bool xon_ = true;
  bool quit_ = false;
  bool reset_requested_ = false;
  std::int64_t reconnect_at_us_ = -1;
  std::string command_buf_;
  std::int64_t wall_start_us_ = 0;
  std::uint64_t cycle_start_ = 0;
  std::array<double, 2> last_pulse_us_{-1, -1};
  std::uint64_t frames_to_firmware_ = 0;
  int stdin_flags_ = -1;
};

}  // namespace percept::sim
