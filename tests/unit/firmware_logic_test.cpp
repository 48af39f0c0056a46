#include <gtest/gtest.h>

#include <vector>

#include "failsafe.h"
#include "fw_app.h"
#include "median.h"
#include "fw_config.h"
#include "servo_math.h"

namespace {

TEST(FirmwareMedian, KillsPositiveSpikes) {
  std::vector<std::uint16_t> v{400, 1023, 402, 401, 399};
  EXPECT_EQ(fw_median(v.data(), 5), 401);
  std::vector<std::uint16_t> two_spikes{400, 1023, 990, 401, 399};
  EXPECT_EQ(fw_median(two_spikes.data(), 5), 401);
  std::vector<std::uint16_t> one{7};
  EXPECT_EQ(fw_median(one.data(), 1), 7);
  std::vector<std::uint16_t> even{4, 1, 3, 2};
  EXPECT_EQ(fw_median(even.data(), 4), 2) << "lower middle";
}

pl_config defaults() {
  pl_config c;
  fw_config_defaults(&c);
  return c;
}

TEST(FirmwareServoMath, AngleToPulseWithLimits) {
  const pl_config c = defaults();  // 1500 us at 0, 10 us per degree, 900..2100
  EXPECT_EQ(fw_servo_pulse_us(0, &c), 1500);
  EXPECT_EQ(fw_servo_pulse_us(2000, &c), 1700);
  EXPECT_EQ(fw_servo_pulse_us(-2000, &c), 1300);
  EXPECT_EQ(fw_servo_pulse_us(1234, &c), 1623);   // 12.34 deg -> 123.4 us, rounded
  EXPECT_EQ(fw_servo_pulse_us(-1235, &c), 1376);  // -123.5 rounds away from zero
  EXPECT_EQ(fw_servo_pulse_us(9000, &c), 2100);
  EXPECT_EQ(fw_servo_pulse_us(-32768, &c), 900);
}

TEST(FirmwareServoMath, SlewStepsAtTheSetRate) {
  pl_config c = defaults();
  c.slew_cdeg_per_s = 6000;  // 60 deg/s = 600 us/s = 12 us per 20 ms period
  const std::uint32_t step = fw_servo_max_step_q8(&c);
  EXPECT_EQ(step, 12u * 256u);
  std::uint32_t pos = 1500u << 8;
  for (int i = 0; i < 10; ++i) pos = fw_servo_step_q8(pos, 1800, step);
  EXPECT_EQ(pos >> 8, 1620u);
  for (int i = 0; i < 100; ++i) pos = fw_servo_step_q8(pos, 1800, step);
  EXPECT_EQ(pos, 1800u << 8) << "stops at the target";
  pos = fw_servo_step_q8(pos, 1000, step);
  EXPECT_EQ(pos >> 8, 1788u) << "and goes back down";
  c.slew_cdeg_per_s = 0;
  EXPECT_EQ(fw_servo_max_step_q8(&c), 0u);
  EXPECT_EQ(fw_servo_step_q8(pos, 1000, 0), 1000u << 8) << "no limit: jump";
  c.us_per_10deg = 300;
  c.slew_cdeg_per_s = 60000;  // 600 deg/s x 30 us/deg = 18000 us/s: no 32-bit overflow
  EXPECT_EQ(fw_servo_max_step_q8(&c), 360u * 256u);
  c = defaults();
  c.slew_cdeg_per_s = 1;  // 0.01 deg/s is less than one q8 step per period: still moves
  EXPECT_EQ(fw_servo_max_step_q8(&c), 1u);
}

TEST(FirmwareServoMath, ConfigValidation) {
  pl_config c = defaults();
  EXPECT_TRUE(fw_config_valid(&c));
  c.report_hz = 0;
  EXPECT_FALSE(fw_config_valid(&c));
  c = defaults();
  c.pulse_min_us = 2200;
  EXPECT_FALSE(fw_config_valid(&c));
  c = defaults();
  c.pulse_center_us = 2500;
  EXPECT_FALSE(fw_config_valid(&c));
}

TEST(FirmwareFailsafe, EngagesAfterTheTimeoutAndReleasesOnTheNextFrame) {
  fw_failsafe f;
  fw_failsafe_init(&f);
  EXPECT_TRUE(f.engaged) << "no host yet";
  EXPECT_TRUE(fw_failsafe_feed(&f, 1000));
  EXPECT_FALSE(f.engaged);
  EXPECT_FALSE(fw_failsafe_poll(&f, 1000 + 499'999, 500));
  EXPECT_TRUE(fw_failsafe_poll(&f, 1000 + 500'000, 500));
  EXPECT_TRUE(f.engaged);
  EXPECT_EQ(f.count, 1);
  EXPECT_FALSE(fw_failsafe_poll(&f, 2'000'000, 500)) << "engages once";
  EXPECT_TRUE(fw_failsafe_feed(&f, 2'000'000));
  EXPECT_FALSE(fw_failsafe_poll(&f, 2'000'000 + 400'000, 0)) << "timeout 0: never";
}

TEST(FirmwareFailsafe, SurvivesTheClockWrapping) {
  fw_failsafe f;
  fw_failsafe_init(&f);
  fw_failsafe_feed(&f, 0xFFFFFF00u);
  EXPECT_FALSE(fw_failsafe_poll(&f, 0x00000100u, 500)) << "512 us later, across the wrap";
  EXPECT_TRUE(fw_failsafe_poll(&f, 0xFFFFFF00u + 500'000u, 500));
}

// Feeds a host frame to the app the way main.c does.
std::size_t feed(fw_app& a, const std::vector<std::uint8_t>& wire, std::uint32_t now, std::uint8_t* out) {
  pl_decoder d;
  pl_decoder_init(&d);
  pl_frame f;
  for (auto b : wire) {
    if (pl_decoder_push(&d, b, &f)) return fw_app_handle(&a, &f, now, out);
  }
  ADD_FAILURE() << "no frame";
  return 0;
}

template <class Enc>
std::vector<std::uint8_t> wire(Enc enc) {
  std::vector<std::uint8_t> w(PL_MAX_WIRE);
  w.resize(enc(w.data()));
  return w;
}

pl_frame decode_one(const std::uint8_t* wire, std::size_t n) {
  pl_decoder d;
  pl_decoder_init(&d);
  pl_frame f{};
  for (std::size_t i = 0; i < n; ++i) {
    if (pl_decoder_push(&d, wire[i], &f)) return f;
  }
  ADD_FAILURE() << "reply did not decode";
  return f;
}

TEST(FirmwareApp, SetHeadMovesTheServosAtOnceWithoutSlew) {
  fw_app a;
  fw_app_init(&a);
  std::uint8_t out[PL_MAX_WIRE];
  const pl_set_head h{2000, -1000};
  EXPECT_EQ(feed(a, wire([&](auto* o) { return pl_encode_set_head(&h, 0, o); }), 1000, out), 0u) << "no reply";
  EXPECT_EQ(fw_app_pulse_us(&a, FW_PAN), 1700);
  EXPECT_EQ(fw_app_pulse_us(&a, FW_TILT), 1400);
  EXPECT_TRUE(a.apply_now);
}

TEST(FirmwareApp, ConfigIsAcknowledgedOrRefused) {
  fw_app a;
  fw_app_init(&a);
  std::uint8_t out[PL_MAX_WIRE];
  pl_config c = defaults();
  c.report_hz = 20;
  std::size_t n = feed(a, wire([&](auto* o) { return pl_encode_config(&c, 5, o); }), 0, out);
  pl_frame r = decode_one(out, n);
  EXPECT_EQ(r.type, PL_ACK);
  EXPECT_EQ(r.payload[0], PL_CONFIG);
  EXPECT_EQ(r.payload[1], 5);
  EXPECT_EQ(a.cfg.report_hz, 20);

  c.pulse_min_us = 3000;  // invalid
  n = feed(a, wire([&](auto* o) { return pl_encode_config(&c, 6, o); }), 0, out);
  r = decode_one(out, n);
  EXPECT_EQ(r.type, PL_NACK);
  EXPECT_EQ(r.payload[2], PL_NACK_BAD_VALUE);
  EXPECT_EQ(a.cfg.pulse_min_us, FW_DEFAULT_PULSE_MIN_US) << "refused config not applied";
}

TEST(FirmwareApp, PingIsAnsweredWithTheDeviceTime) {
  fw_app a;
  fw_app_init(&a);
  std::uint8_t out[PL_MAX_WIRE];
  const pl_ping p{0x1234};
  const std::size_t n = feed(a, wire([&](auto* o) { return pl_encode_ping(&p, 0, o); }), 987654, out);
  const pl_frame r = decode_one(out, n);
  pl_pong pong{};
  ASSERT_TRUE(pl_decode_pong(&r, &pong));
  EXPECT_EQ(pong.nonce, 0x1234u);
  EXPECT_EQ(pong.t_device_us, 987654u);
}

TEST(FirmwareApp, FailsafeGoesToTheSafePoseAndBack) {
  fw_app a;
  fw_app_init(&a);
  a.cfg.safe_tilt_cdeg = 3000;  // 30 deg down: 1800 us
  std::uint8_t out[PL_MAX_WIRE];
  const pl_set_head h{-2000, 0};
  feed(a, wire([&](auto* o) { return pl_encode_set_head(&h, 0, o); }), 0, out);
  EXPECT_EQ(fw_app_pulse_us(&a, FW_PAN), 1300);
  EXPECT_FALSE(fw_app_poll(&a, 499'000));
  EXPECT_TRUE(fw_app_poll(&a, 500'000));
  EXPECT_EQ(fw_app_pulse_us(&a, FW_PAN), 1500);
  EXPECT_EQ(fw_app_pulse_us(&a, FW_TILT), 1800);
  // Any valid host frame releases it, back to the last setpoint.
  feed(a, wire([&](auto* o) { return pl_encode_heartbeat(1, o); }), 600'000, out);
  EXPECT_FALSE(a.failsafe.engaged);
  EXPECT_EQ(fw_app_pulse_us(&a, FW_PAN), 1300);
  EXPECT_EQ(fw_app_pulse_us(&a, FW_TILT), 1500);
}

TEST(FirmwareApp, SlewLimitMovesOnePeriodAtATime) {
  fw_app a;
  fw_app_init(&a);
  std::uint8_t out[PL_MAX_WIRE];
  pl_config c = defaults();
  c.slew_cdeg_per_s = 6000;
  feed(a, wire([&](auto* o) { return pl_encode_config(&c, 0, o); }), 0, out);
  const pl_set_head h{3000, 0};  // pan 30 deg: 1800 us, 0.5 s at 60 deg/s
  feed(a, wire([&](auto* o) { return pl_encode_set_head(&h, 1, o); }), 0, out);
  EXPECT_EQ(fw_app_pulse_us(&a, FW_PAN), 1500) << "not at once";
  for (int i = 0; i < 10; ++i) fw_app_servo_period(&a);
  EXPECT_EQ(fw_app_pulse_us(&a, FW_PAN), 1620);
  for (int i = 0; i < 15; ++i) fw_app_servo_period(&a);
  EXPECT_EQ(fw_app_pulse_us(&a, FW_PAN), 1800);
}

TEST(FirmwareApp, DeviceMessagesSentToTheDeviceAreRefused) {
  fw_app a;
  fw_app_init(&a);
  std::uint8_t out[PL_MAX_WIRE];
  const pl_hello h{1, 0, 0, 0, 0};
  const std::size_t n = feed(a, wire([&](auto* o) { return pl_encode_hello(&h, 3, o); }), 0, out);
  const pl_frame r = decode_one(out, n);
  EXPECT_EQ(r.type, PL_NACK);
  EXPECT_EQ(r.payload[2], PL_NACK_UNSUPPORTED);
}

}  // namespace
