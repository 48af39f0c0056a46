// The host link against the mocked serial device on a pty: every fault
// class of the firmware-in-the-loop tests, without simavr.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>
#include <mutex>
#include <random>
#include <thread>

#include "ir/sharp_gp2y0a21.hpp"
#include "link/link.hpp"
#include "support/link_samples.hpp"
#include "support/mock_device.hpp"
#include "time/monotonic.hpp"

namespace percept {
namespace {

using namespace std::chrono_literals;
using testing::MockDevice;
using testing::wait_until;
using Collector = testing::SampleCollector;

std::string temp_link(const char* name) {
  return (std::filesystem::temp_directory_path() /
          ("percept-" + std::string(name) + "-" + std::to_string(::getpid())))
      .string();
}

link::LinkConfig config_for(const std::string& port) {
  link::LinkConfig c;
  c.port = port;
  return c;
}

std::uint16_t adc_for_cm(double cm) {
  return static_cast<std::uint16_t>(std::lround(sim::SharpGp2y0a21().ideal_volts(cm) * 1024.0 / 5.0));
}

TEST(LinkWithMockDevice, DeliversSamplesInCentimetresOnTheHostClock) {
  MockDevice dev(temp_link("samples"));
  dev.set_clock(-123'456'789, 80.0);
  link::Link link(config_for(dev.path()));
  Collector got;
  link.on_sample(std::ref(got));
  link.start();
  const std::array<double, 5> cm{15, 30, 45, 60, 75};
  std::array<std::uint16_t, 5> adc{};
  for (int i = 0; i < 5; ++i) adc[i] = adc_for_cm(cm[i]);
  dev.stream(adc, 50);
  ASSERT_TRUE(wait_until([&] { return link.stats().clock_synced && got.size() > 60; }, 5s));
  const auto samples = got.all();
  std::vector<double> lag;
  for (std::size_t k = samples.size() - 20; k < samples.size(); ++k) {
    const auto& s = samples[k];
    for (int i = 0; i < 5; ++i) {
      EXPECT_TRUE(s.ir[i].valid);
      EXPECT_NEAR(s.ir[i].range_cm, cm[i], 0.0049 * cm[i] * cm[i] / 21.0 + 0.01) << "sensor " << i + 1;
    }
    lag.push_back(static_cast<double>(s.t_received_us - s.t_host_us));
  }
  // The mock stamps a report when it writes it, so the mapped time is the
  // write time: the typical lag is the pty's delivery (well under 2 ms; a
  // loaded machine can delay single reports, hence the median). A wrong
  // offset or drift would be off by the mock's 123 s offset or by ms per s.
  std::sort(lag.begin(), lag.end());
  EXPECT_NEAR(lag[lag.size() / 2], 0.0, 2000.0);
  EXPECT_GT(lag.front(), -2000.0);
  EXPECT_LT(lag.back(), 50'000.0);
  const auto st = link.stats();
  EXPECT_EQ(st.bad_crc + st.bad_length + st.unknown_type + st.overflow + st.bad_cobs, 0u);
  EXPECT_EQ(st.seq_gaps, 0u);
}

TEST(LinkWithMockDevice, KeepsTheFirmwareConfiguredAndTheSetpointFresh) {
  MockDevice dev(temp_link("config"));
  auto cfg = config_for(dev.path());
  cfg.firmware.report_hz = 40;
  cfg.firmware.slew_deg_s = 90;
  link::Link link(cfg);
  link.start();
  ASSERT_TRUE(wait_until([&] { return link.stats().configured; }, 3s));
  bool saw_config = false;
  for (const auto& f : dev.received()) {
    pl_config c{};
    if (pl_decode_config(&f, &c)) {
      saw_config = true;
      EXPECT_EQ(c.report_hz, 40);
      EXPECT_EQ(c.slew_cdeg_per_s, 9000);
      EXPECT_EQ(c.failsafe_timeout_ms, 500);
    }
  }
  EXPECT_TRUE(saw_config);

  link.set_head(12.5, -3.0);
  dev.clear_received();
  std::this_thread::sleep_for(1s);
  int heads = 0;
  for (const auto& f : dev.received()) {
    pl_set_head h{};
    if (!pl_decode_set_head(&f, &h)) continue;
    ++heads;
    EXPECT_EQ(h.pan_cdeg, 1250);
    EXPECT_EQ(h.tilt_cdeg, -300);
  }
  EXPECT_GE(heads, 8) << "the setpoint is the heartbeat: every 100 ms";
  EXPECT_LE(heads, 12);
  EXPECT_GE(dev.count(PL_PING), 3);
  EXPECT_EQ(link.stats().configured, true);
}

// Each report carries a pattern derived from its number, so a delivered
// report with any wrong byte is caught.
std::array<std::uint16_t, 5> pattern(std::uint32_t i) {
  std::array<std::uint16_t, 5> a{};
  for (std::uint32_t k = 0; k < 5; ++k) a[k] = static_cast<std::uint16_t>((i * 2654435761u >> (k * 5)) & 0x3FF);
  return a;
}

TEST(LinkWithMockDevice, CorruptedFramesAreRejectedAndNoneIsDeliveredWrong) {
  MockDevice dev(temp_link("corrupt"));
  dev.set_auto_reply(false);  // only our frames on the line
  link::Link link(config_for(dev.path()));
  Collector got;
  link.on_sample(std::ref(got));
  link.start();
  ASSERT_TRUE(wait_until([&] { return link.stats().connected; }, 2s));
  std::mt19937 rng(17);
  const std::uint32_t base = 1'000'000;
  const int n = 3000;
  int corrupted = 0;
  for (int i = 0; i < n; ++i) {
    pl_sensors s = dev.sensors(pattern(static_cast<std::uint32_t>(i)));
    s.t_device_us = base + static_cast<std::uint32_t>(i) * 20000u;
    auto wire = dev.wire_of(s);
    bool bad = false;
    for (auto& b : wire) {
      if (rng() % 100 == 0) {  // 1% of bytes get a bit flipped
        b ^= static_cast<std::uint8_t>(1u << (rng() % 8));
        bad = true;
      }
    }
    if (i % 100 == 50) {  // a burst of garbage
      std::vector<std::uint8_t> garbage(20 + rng() % 80);
      for (auto& g : garbage) g = static_cast<std::uint8_t>(rng());
      dev.send_raw(garbage);
    }
    corrupted += bad;
    dev.send_raw(wire);
    if (i % 50 == 0) std::this_thread::sleep_for(1ms);  // let the pty drain
  }
  // Then clean traffic: each of these must arrive.
  for (int i = n; i < n + 5; ++i) {
    pl_sensors s = dev.sensors(pattern(static_cast<std::uint32_t>(i)));
    s.t_device_us = base + static_cast<std::uint32_t>(i) * 20000u;
    dev.send_sensors(s);
  }
  ASSERT_TRUE(wait_until([&] {
    const auto v = got.all();
    return !v.empty() && v.back().t_device_us == base + (n + 4) * 20000LL;
  }, 5s));
  const auto samples = got.all();
  for (const auto& s : samples) {
    const auto i = static_cast<std::uint32_t>((s.t_device_us - base) / 20000);
    ASSERT_EQ((s.t_device_us - base) % 20000, 0) << "time corrupted";
    const auto want = pattern(i);
    for (int k = 0; k < 5; ++k) ASSERT_EQ(s.adc[k], want[k]) << "report " << i << " delivered with wrong data";
  }
  const auto last = std::vector<link::IrSample>(samples.end() - 5, samples.end());
  for (int k = 0; k < 5; ++k) EXPECT_EQ(last[k].t_device_us, base + (n + k) * 20000LL) << "valid traffic resumes at once";
  const auto st = link.stats();
  const auto rejected = st.bad_crc + st.bad_length + st.unknown_type + st.overflow + st.bad_cobs;
  EXPECT_GE(static_cast<int>(samples.size()), n - corrupted - 2 * (n / 100));
  EXPECT_GT(rejected, static_cast<std::uint64_t>(corrupted) / 2);
  RecordProperty("corrupted_frames", corrupted);
  RecordProperty("rejected_frames", static_cast<int>(rejected));
  std::printf("sent %d reports, %d corrupted; delivered %zu, rejected %llu (crc %llu, length %llu, "
              "type %llu, overflow %llu, cobs %llu)\n",
              n + 5, corrupted, samples.size(), static_cast<unsigned long long>(rejected),
              static_cast<unsigned long long>(st.bad_crc), static_cast<unsigned long long>(st.bad_length),
              static_cast<unsigned long long>(st.unknown_type), static_cast<unsigned long long>(st.overflow),
              static_cast<unsigned long long>(st.bad_cobs));
}

TEST(LinkWithMockDevice, RecoversFromAHangUpWithinASecond) {
  MockDevice dev(temp_link("hangup"));
  link::Link link(config_for(dev.path()));
  Collector got;
  link.on_sample(std::ref(got));
  link.start();
  dev.stream({500, 500, 500, 500, 500}, 50);
  ASSERT_TRUE(wait_until([&] { return got.size() > 10; }, 3s));
  dev.hang_up();
  ASSERT_TRUE(wait_until([&] { return !link.stats().connected; }, 1s)) << "the host notices the port went away";
  std::this_thread::sleep_for(300ms);
  const std::size_t before = got.size();
  dev.reopen();
  const Micros t0 = monotonic_now_us();
  ASSERT_TRUE(wait_until([&] { return got.size() > before + 2; }, 2s));
  const Micros took = monotonic_now_us() - t0;
  EXPECT_LT(took, 1'000'000) << "recovered in " << took << " us";
  const auto st = link.stats();
  EXPECT_EQ(st.disconnects, 1u);
  EXPECT_GE(st.opens, 2u);
}

TEST(LinkWithMockDevice, AFirmwareResetGetsTheConfigAndSetpointAgain) {
  MockDevice dev(temp_link("reset"));
  link::Link link(config_for(dev.path()));
  link.start();
  link.set_head(-20, 10);
  ASSERT_TRUE(wait_until([&] { return link.stats().configured; }, 3s));
  dev.clear_received();
  dev.send_hello(PL_RESET_WATCHDOG);
  ASSERT_TRUE(wait_until([&] { return dev.count(PL_CONFIG) > 0 && dev.count(PL_SET_HEAD) > 0; }, 1s));
  ASSERT_TRUE(wait_until([&] { return link.stats().configured; }, 1s));
  const auto st = link.stats();
  EXPECT_EQ(st.hellos, 1u);
  ASSERT_TRUE(st.hello.has_value());
  EXPECT_EQ(st.hello->reset_cause, PL_RESET_WATCHDOG);
}

TEST(LinkWithMockDevice, ARestartWhoseHelloWasLostIsSeenFromTheDeviceClock) {
  MockDevice dev(temp_link("lost-hello"));
  link::Link link(config_for(dev.path()));
  Collector got;
  link.on_sample(std::ref(got));
  link.start();
  ASSERT_TRUE(wait_until([&] { return link.stats().configured; }, 3s));
  pl_sensors s = dev.sensors({1, 2, 3, 4, 5});
  s.t_device_us = 50'000'000;
  dev.send_sensors(s);
  ASSERT_TRUE(wait_until([&] { return got.size() == 1; }, 1s));
  dev.clear_received();
  s.t_device_us = 20'000;  // 20 ms after a reset, no HELLO seen
  dev.send_sensors(s);
  ASSERT_TRUE(wait_until([&] { return link.stats().restarts == 1 && dev.count(PL_CONFIG) > 0; }, 1s));
  EXPECT_EQ(link.stats().hellos, 0u);
}

TEST(LinkWithMockDevice, RefusedConfigIsReportedAndNotResentForever) {
  MockDevice dev(temp_link("nack"));
  dev.set_auto_reply(false);
  link::Link link(config_for(dev.path()));
  link.start();
  ASSERT_TRUE(wait_until([&] { return dev.count(PL_CONFIG) > 0; }, 2s));
  const auto frames = dev.received();
  const auto cfg = std::find_if(frames.begin(), frames.end(), [](const pl_frame& f) { return f.type == PL_CONFIG; });
  const pl_ack nack{PL_CONFIG, cfg->seq, PL_NACK_BAD_VALUE};
  std::vector<std::uint8_t> wire(PL_MAX_WIRE);
  wire.resize(pl_encode_nack(&nack, 0, wire.data()));
  dev.send_raw(wire);
  ASSERT_TRUE(wait_until([&] { return link.stats().nacks == 1; }, 1s));
  const int configs = dev.count(PL_CONFIG);
  std::this_thread::sleep_for(600ms);
  EXPECT_EQ(dev.count(PL_CONFIG), configs);
}

TEST(LinkTransport, ClearErrorsForPortsThatCannotBeOpened) {
  auto t = link::make_transport("/dev/ttyPERCEPT-none", "serialport", 115200);
  try {
    t->open();
    FAIL() << "opened a port that does not exist";
  } catch (const link::LinkError& e) {
    EXPECT_NE(std::string(e.what()).find("/dev/ttyPERCEPT-none"), std::string::npos) << e.what();
  }
  EXPECT_THROW(link::make_transport("/tmp/x", "usb", 115200), link::LinkError);
  EXPECT_THROW(link::make_transport("/tmp/x", "termios", 12345)->open(), link::LinkError);
  auto tt = link::make_transport("/tmp/percept-no-such-pty", "auto", 115200);
  EXPECT_NE(tt->describe().find("termios"), std::string::npos);
  EXPECT_THROW(tt->open(), link::LinkError);
}

}  // namespace
}  // namespace percept
