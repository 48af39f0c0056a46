#pragma once
// Settings of the host side of the serial link and of the firmware (sent to
// it in CONFIG on every connection and after every firmware reset).

#include <cstdint>
#include <string>

#include "calibration/ir/ir_curve.hpp"
#include "link_protocol.h"
#include "settings/registry.hpp"

namespace percept::link {

struct FirmwareSettings {
  std::uint32_t report_hz = 50;
  double status_period_s = 1.0;
  std::uint32_t failsafe_timeout_ms = 500;
  double slew_deg_s = 0.0;  // 0: no limit
  std::uint32_t pulse_min_us = 900;
  std::uint32_t pulse_max_us = 2100;
  std::uint32_t pulse_center_us = 1500;
  double us_per_deg = 10.0;
  double safe_pan_deg = 0.0;
  double safe_tilt_deg = 0.0;

  // The CONFIG payload; throws std::invalid_argument if a value does not fit.
  pl_config to_config() const;
  // The angle a servo pulse stands for (the firmware's law, inverted).
  // (A double: pulses interpolated between two reports.)
  double pulse_to_deg(double pulse_us) const { return (pulse_us - static_cast<double>(pulse_center_us)) / us_per_deg; }
};

struct LinkConfig {
  std::string port;               // "" = no link
  std::string transport = "auto";
  std::uint32_t baud = 115200;
  std::uint32_t heartbeat_ms = 100;
  std::uint32_t ping_interval_ms = 250;
  std::uint32_t config_retry_ms = 250;
  std::uint32_t reconnect_min_ms = 50;
  std::uint32_t reconnect_max_ms = 250;
  FirmwareSettings firmware;
  calibration::IrCalibration ir;

  // Registers under "link.", "firmware." and "ir.".
  void register_all(settings::Registry& registry);
};

}  // namespace percept::link
