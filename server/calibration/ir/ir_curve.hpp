#pragma once
// IR sensor calibration: raw ADC -> volts -> centimetres through the Sharp
// GP2Y0A21 law d = a / (V - b), per sensor; readings outside the sensor's
// usable range are marked invalid (they are ambiguous: the curve folds over
// below ~7 cm and flattens beyond ~80 cm).

#include <array>
#include <cstdint>

#include "settings/registry.hpp"

namespace percept::calibration {

struct IrCurve {
  double a_v_cm = 21.0;
  double b_v = 0.2;
  double min_cm = 10.0;
  double max_cm = 80.0;
};

struct IrReading {
  float range_cm = 0;
  bool valid = false;
};

struct IrCalibration {
  double adc_ref_v = 5.0;  // AVCC
  std::array<IrCurve, 5> sensors{};

  IrReading convert(int sensor, std::uint16_t adc) const;
  void register_all(settings::Registry& registry, const std::string& prefix);
};

}  // namespace percept::calibration
