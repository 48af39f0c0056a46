#include <gtest/gtest.h>

#include <random>

#include "link/clock_sync.hpp"

namespace percept::link {
namespace {

TEST(ClockSync, UnwrapsTheDevicesThirtyTwoBitClock) {
  ClockSync c;
  EXPECT_EQ(c.unwrap(0xFFFFFF00u), 0xFFFFFF00LL);
  EXPECT_EQ(c.unwrap(0x00000100u), 0x100000100LL);
  EXPECT_EQ(c.unwrap(0x000000F0u), 0x1000000F0LL) << "a small step back stays in the epoch";
  EXPECT_EQ(c.unwrap(0xFFFFFFF0u), 0xFFFFFFF0LL) << "and one back across the wrap returns to the last epoch";
  EXPECT_EQ(c.unwrap(0x00000200u), 0x100000200LL);
  c.reset();
  EXPECT_EQ(c.unwrap(5u), 5);
}

// A device clock with offset and drift; exchanges with random delays, some
// replies very late.
TEST(ClockSync, FindsOffsetAndDriftDespiteDelayedReplies) {
  std::mt19937 rng(3);
  const double drift = 150e-6;  // the device runs 150 ppm fast
  const std::int64_t offset = -5'000'000'000LL;
  auto device_at = [&](double host) { return static_cast<std::int64_t>((host - offset) * (1 + drift)); };
  ClockSync c;
  Micros host = 1'000'000'000;
  for (int i = 0; i < 64; ++i) {
    host += 250'000;
    const Micros up = 900 + static_cast<Micros>(rng() % 400);
    Micros down = 1000 + static_cast<Micros>(rng() % 400);
    if (i % 5 == 0) down += 30'000;  // a reply held up by 30 ms
    const std::int64_t dev = device_at(static_cast<double>(host + up));
    c.add_exchange(host, dev, host + up + down);
  }
  ASSERT_TRUE(c.synced());
  EXPECT_NEAR(c.drift_ppm(), -150.0, 10.0) << "offset(device) = host - device falls as the device gains";
  for (double h : {1.0e9 + 8e6, 1.0e9 + 16e6}) {
    const std::int64_t dev = device_at(h);
    EXPECT_NEAR(static_cast<double>(c.to_host(dev)), h, 300.0);
  }
}

TEST(ClockSync, SeedGivesARoughMappingUntilTheFirstExchange) {
  ClockSync c;
  EXPECT_FALSE(c.synced());
  c.seed(1000, 501000);
  EXPECT_EQ(c.to_host(2000), 502000);
  c.add_exchange(600000, 100000, 601000);  // device read at host 600500
  EXPECT_TRUE(c.synced());
  EXPECT_EQ(c.to_host(100000), 600500);
}

}  // namespace
}  // namespace percept::link
