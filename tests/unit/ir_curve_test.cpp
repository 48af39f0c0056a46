#include <gtest/gtest.h>

#include <cmath>

#include "ir/sharp_gp2y0a21.hpp"
#include "calibration/ir/ir_curve.hpp"

namespace percept {
namespace {

// The ADC value the firmware reads for a voltage (10 bits, 5 V reference).
std::uint16_t adc_of(double volts) { return static_cast<std::uint16_t>(std::lround(volts * 1024.0 / 5.0)); }

TEST(IrCalibration, InvertsTheSensorModelOverItsRange) {
  const sim::SharpGp2y0a21 model;
  const calibration::IrCalibration cal;
  for (double d = 10; d <= 80; d += 5) {
    const auto r = cal.convert(0, adc_of(model.ideal_volts(d)));
    EXPECT_TRUE(r.valid) << d;
    // One ADC step is 4.9 mV: 0.02 cm at 10 cm, 1.5 cm at 80 cm.
    const double step_cm = 0.0049 * d * d / 21.0;
    EXPECT_NEAR(r.range_cm, d, step_cm) << d;
  }
}

TEST(IrCalibration, OutsideTheRangeIsInvalid) {
  const sim::SharpGp2y0a21 model;
  const calibration::IrCalibration cal;
  EXPECT_FALSE(cal.convert(0, adc_of(model.ideal_volts(120))).valid);
  EXPECT_FALSE(cal.convert(0, adc_of(model.ideal_volts(8.5))).valid);
  EXPECT_FALSE(cal.convert(0, 0).valid);
  EXPECT_FALSE(cal.convert(0, 1023).valid) << "5 V: nearer than the sensor can see";
}

TEST(SharpModel, FoldsOverBelowItsPeakAndHoldsBetweenMeasurements) {
  sim::SharpGp2y0a21 model({}, 1);
  EXPECT_GT(model.ideal_volts(7), model.ideal_volts(10));
  EXPECT_LT(model.ideal_volts(3), model.ideal_volts(7)) << "fold-over";
  EXPECT_NEAR(model.ideal_volts(21), 1.2, 1e-9);
  model.set_noise(false);
  const double v0 = model.read_volts(0, 30);
  EXPECT_DOUBLE_EQ(model.read_volts(30'000, 60), v0) << "no new measurement within 38 ms";
  EXPECT_NEAR(model.read_volts(40'000, 60), model.ideal_volts(60), 1e-12);
}

TEST(SharpModel, NoiseAndPositiveSpikes) {
  sim::SharpParams p;
  p.spike_probability = 0.05;
  sim::SharpGp2y0a21 model(p, 9);
  int spikes = 0;
  double sum = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const double v = model.read_volts(i * 100, 40) - model.ideal_volts(40);
    if (v > 0.1) ++spikes;
    if (v < -0.1) ADD_FAILURE() << "negative spike " << v;
    sum += v;
  }
  EXPECT_NEAR(spikes / double(n), 0.05 * std::exp(-0.1 / 0.6), 0.01);
  EXPECT_GT(sum / n, 0.0) << "spikes are positive";
}

}  // namespace
}  // namespace percept
