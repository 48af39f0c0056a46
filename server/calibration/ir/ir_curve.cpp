#include "calibration/ir/ir_curve.hpp"

namespace percept::calibration {

IrReading IrCalibration::convert(int sensor, std::uint16_t adc) const {
  const IrCurve& c = sensors.at(static_cast<std::size_t>(sensor));
  const double volts = static_cast<double>(adc) * adc_ref_v / 1024.0;  // ATmega328P datasheet, 24.7
  IrReading r;
  if (volts <= c.b_v) {
    r.range_cm = static_cast<float>(c.max_cm);
    return r;
  }
  const double d = c.a_v_cm / (volts - c.b_v);
  r.range_cm = static_cast<float>(d);
  r.valid = d >= c.min_cm && d <= c.max_cm;
  return r;
}

void IrCalibration::register_all(settings::Registry& r, const std::string& prefix) {
  r.add(prefix + "adc_ref_v", &adc_ref_v, "ADC reference voltage (AVCC) in volts");
  for (std::size_t i = 0; i < sensors.size(); ++i) {
    const std::string s = prefix + "s" + std::to_string(i + 1) + ".";
    r.add(s + "a_v_cm", &sensors[i].a_v_cm, "sensor curve d = a / (V - b): a in volt-cm");
    r.add(s + "b_v", &sensors[i].b_v, "sensor curve d = a / (V - b): b in volts");
    r.add(s + "min_cm", &sensors[i].min_cm, "nearest valid reading, cm");
    r.add(s + "max_cm", &sensors[i].max_cm, "farthest valid reading, cm");
  }
}

}  // namespace percept::calibration
