// SensorHistory: the IR ranges and servo pulses at an image's capture time,
// interpolated between the firmware reports around it.
#include "link/sensor_history.hpp"

#include <gtest/gtest.h>

namespace percept::link {
namespace {

IrSample sample(Micros t, float cm, std::uint16_t pan_us, bool valid = true) {
  IrSample s;
  s.t_host_us = t;
  for (auto& r : s.ir) r = {cm, valid};
  s.pan_pulse_us = pan_us;
  s.tilt_pulse_us = 1500;
  return s;
}

TEST(SensorHistory, InterpolatesBetweenTheReportsAroundTheTime) {
  SensorHistory h;
  h.add(sample(1000, 20.0f, 1400));
  h.add(sample(21000, 40.0f, 1600));
  const auto s = h.at(6000);
  ASSERT_TRUE(s);
  EXPECT_FLOAT_EQ(s->ir[0].range_cm, 25.0f);
  EXPECT_TRUE(s->ir[2].valid);
  EXPECT_DOUBLE_EQ(s->pan_pulse_us, 1450.0);
  EXPECT_EQ(s->t_host_us, 6000);
}

TEST(SensorHistory, BeforeTheOldestOrLongAfterTheNewestThereIsNoState) {
  SensorHistory h;
  EXPECT_FALSE(h.at(0));
  h.add(sample(1000, 20.0f, 1500));
  EXPECT_FALSE(h.at(999));
  ASSERT_TRUE(h.at(1000 + 50'000));  // the newest report, within the extrapolation allowance
  EXPECT_FLOAT_EQ(h.at(51'000)->ir[1].range_cm, 20.0f);
  EXPECT_FALSE(h.at(1000 + 100'001));
}

TEST(SensorHistory, ARangeNextToAnInvalidOneIsInvalid) {
  SensorHistory h;
  h.add(sample(0, 20.0f, 1500));
  h.add(sample(20000, 0.0f, 1500, false));
  const auto s = h.at(5000);
  ASSERT_TRUE(s);
  EXPECT_FALSE(s->ir[0].valid);
  EXPECT_EQ(s->ir[0].range_cm, 0.0f);
}

TEST(SensorHistory, KeepsOnlyItsSpanAndIgnoresReportsOutOfOrder) {
  SensorHistory h(100'000);
  for (Micros t = 0; t <= 1'000'000; t += 20'000) h.add(sample(t, 30.0f, 1500));
  EXPECT_EQ(h.size(), 6u);  // 900..1000 ms
  EXPECT_FALSE(h.at(800'000));
  h.add(sample(500'000, 99.0f, 1500));
  EXPECT_EQ(h.size(), 6u);
  EXPECT_FLOAT_EQ(h.at(990'000)->ir[0].range_cm, 30.0f);
}

}  // namespace
}  // namespace percept::link
