#include "link/link_config.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace percept::link {
namespace {

template <class T>
T fit(double v, const char* what) {
  const double r = std::round(v);
  if (!(r >= static_cast<double>(std::numeric_limits<T>::min()) &&
        r <= static_cast<double>(std::numeric_limits<T>::max()))) {
    throw std::invalid_argument(std::string("firmware setting out of range: ") + what);
  }
  return static_cast<T>(r);
}

}  // namespace

pl_config FirmwareSettings::to_config() const {
  pl_config c{};
  c.report_hz = fit<std::uint8_t>(report_hz, "report_hz");
  c.status_period_ds = fit<std::uint8_t>(status_period_s * 10.0, "status_period_s");
  c.failsafe_timeout_ms = fit<std::uint16_t>(failsafe_timeout_ms, "failsafe_timeout_ms");
  c.slew_cdeg_per_s = fit<std::uint16_t>(slew_deg_s * 100.0, "slew_deg_s");
  c.pulse_min_us = fit<std::uint16_t>(pulse_min_us, "pulse_min_us");
  c.pulse_max_us = fit<std::uint16_t>(pulse_max_us, "pulse_max_us");
  c.pulse_center_us = fit<std::uint16_t>(pulse_center_us, "pulse_center_us");
  c.us_per_10deg = fit<std::uint16_t>(us_per_deg * 10.0, "us_per_deg");
  c.safe_pan_cdeg = fit<std::int16_t>(safe_pan_deg * 100.0, "safe_pan_deg");
  c.safe_tilt_cdeg = fit<std::int16_t>(safe_tilt_deg * 100.0, "safe_tilt_deg");
  return c;
}

void LinkConfig::register_all(settings::Registry& r) {
  r.add("link.port", &port, "serial port (or pty, or a symlink to one) of the firmware; empty: no link");
  r.add_choice("link.transport", &transport, {"auto", "termios", "serialport"},
               "how to open the port: auto = termios for ptys, libserialport otherwise");
  r.add("link.baud", &baud, "baud rate (the firmware uses 115200)");
  r.add("link.heartbeat_ms", &heartbeat_ms, "period of the head setpoint (or a heartbeat) sent to the firmware");
  r.add("link.ping_interval_ms", &ping_interval_ms, "period of clock-sync pings");
  r.add("link.config_retry_ms", &config_retry_ms, "CONFIG is resent this often until acknowledged");
  r.add("link.reconnect_min_ms", &reconnect_min_ms, "first wait before reopening a lost port");
  r.add("link.reconnect_max_ms", &reconnect_max_ms, "longest wait between reopening attempts (the wait doubles)");
  r.add("firmware.report_hz", &firmware.report_hz, "SENSORS reports per second (1..100)");
  r.add("firmware.status_period_s", &firmware.status_period_s, "seconds between STATUS reports (0.1..25.5)");
  r.add("firmware.failsafe_timeout_ms", &firmware.failsafe_timeout_ms,
        "the head goes to the safe pose after this long without a valid host frame; 0: never");
  r.add("firmware.slew_deg_s", &firmware.slew_deg_s, "servo slew limit in degrees per second; 0: none");
  r.add("firmware.pulse_min_us", &firmware.pulse_min_us, "shortest servo pulse");
  r.add("firmware.pulse_max_us", &firmware.pulse_max_us, "longest servo pulse");
  r.add("firmware.pulse_center_us", &firmware.pulse_center_us, "servo pulse at 0 degrees");
  r.add("firmware.us_per_deg", &firmware.us_per_deg, "servo pulse change per degree");
  r.add("firmware.safe_pan_deg", &firmware.safe_pan_deg, "failsafe head pan, degrees (positive left)");
  r.add("firmware.safe_tilt_deg", &firmware.safe_tilt_deg, "failsafe head tilt, degrees (positive down)");
  ir.register_all(r, "ir.");
}

}  // namespace percept::link
