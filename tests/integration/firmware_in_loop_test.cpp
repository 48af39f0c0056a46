// The host link against the real firmware ELF running in percept-avrsim.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <sstream>
#include <thread>

#include "link/link.hpp"
#include "support/link_samples.hpp"
#include "process/child_process.hpp"
#include "time/monotonic.hpp"

namespace percept {
namespace {

using namespace std::chrono_literals;
using process::ChildProcess;
using testing::wait_until;
using Collector = testing::SampleCollector;

struct Pulse {
  std::int64_t t_us;
  double width_us;
};

struct HostFrame {
  std::int64_t t_us;
  int type;
  std::string payload_hex;
};

// percept-avrsim with the real firmware, and a Link connected to it.
class FirmwareInTheLoop : public ::testing::Test {
 protected:
  void start(const std::function<void(link::LinkConfig&)>& tweak = {}) {
    static int n = 0;
    link_path_ = (std::filesystem::temp_directory_path() /
                  ("percept-fil-" + std::to_string(::getpid()) + "-" + std::to_string(++n)))
                     .string();
    sim_ = std::make_unique<ChildProcess>(std::vector<std::string>{
        PERCEPT_AVRSIM, "--set", "pty.link=" + link_path_, "--set", "seed=" + std::to_string(n)});
    ASSERT_TRUE(sim_->wait_for([](const std::string& l) { return l.rfind("pty ", 0) == 0; }, 5s))
        << "percept-avrsim did not start";
    link::LinkConfig cfg;
    cfg.port = link_path_;
    if (tweak) tweak(cfg);
    link_ = std::make_unique<link::Link>(cfg);
    link_->on_sample(std::ref(got_));
    link_->start();
    ASSERT_TRUE(wait_until([&] { return link_->stats().configured && got_.size() > 5; }, 5s))
        << "no configured link to the firmware";
  }

  void TearDown() override {
    if (link_) link_->stop();
    if (sim_) {
      sim_->send_line("quit");
      EXPECT_EQ(sim_->finish(), 0) << "percept-avrsim did not exit cleanly";
    }
    sim_.reset();
  }

  std::vector<Pulse> pulses(const std::string& servo) const {
    std::vector<Pulse> out;
    for (const auto& l : sim_->lines()) {
      std::istringstream in(l);
      std::string kind, which;
      Pulse p{};
      if (in >> kind >> p.t_us >> which >> p.width_us && kind == "pulse" && which == servo) out.push_back(p);
    }
    return out;
  }

  std::vector<HostFrame> host_frames() const {
    std::vector<HostFrame> out;
    for (const auto& l : sim_->lines()) {
      std::istringstream in(l);
      std::string kind;
      HostFrame f{};
      int seq = 0;
      if (in >> kind >> f.t_us >> f.type >> seq >> f.payload_hex && kind == "host_frame") out.push_back(f);
    }
    return out;
  }

  std::int64_t sim_now_us() {
    const std::size_t from = sim_->line_count();
    sim_->send_line("stats");
    auto line = sim_->wait_for([](const std::string& l) { return l.rfind("stats ", 0) == 0; }, 2s, from);
    if (!line) return -1;
    return std::stoll(line->substr(6));
  }

  std::string link_path_;
  std::unique_ptr<ChildProcess> sim_;
  std::unique_ptr<link::Link> link_;
  Collector got_;
};

// Little-endian hex of a SET_HEAD payload, as the harness prints it.
std::string set_head_hex(int pan_cdeg, int tilt_cdeg) {
  char buf[16];
  const auto p = static_cast<std::uint16_t>(pan_cdeg), t = static_cast<std::uint16_t>(tilt_cdeg);
  std::snprintf(buf, sizeof buf, "%02x%02x%02x%02x", p & 0xFF, p >> 8, t & 0xFF, t >> 8);
  return buf;
}

TEST_F(FirmwareInTheLoop, InjectedDistancesComeBackForEachSensor) {
  start();
  for (double base : {12.0, 25.0, 40.0, 55.0}) {
    for (int s = 1; s <= 5; ++s) sim_->send_line("ir " + std::to_string(s) + " " + std::to_string(base + 5 * (s - 1)));
    std::this_thread::sleep_for(150ms);  // a new sensor measurement (38 ms) and fresh medians
    const std::size_t from = got_.size();
    ASSERT_TRUE(wait_until([&] { return got_.size() >= from + 25; }, 3s));
    const auto samples = got_.since(from);
    for (int s = 0; s < 5; ++s) {
      const double want = base + 5 * s;
      double sum = 0, worst = 0;
      for (const auto& x : samples) {
        ASSERT_TRUE(x.ir[s].valid) << "sensor " << s + 1 << " at " << want << " cm";
        sum += x.ir[s].range_cm;
        worst = std::max(worst, std::fabs(x.ir[s].range_cm - want));
      }
      const double mean = sum / static_cast<double>(samples.size());
      // Stated tolerance: the mean of half a second within 3 %, every report within 8 %.
      EXPECT_NEAR(mean, want, 0.03 * want) << "sensor " << s + 1;
      EXPECT_LE(worst, 0.08 * want) << "sensor " << s + 1 << " at " << want << " cm";
      std::printf("sensor %d at %5.1f cm: mean %6.2f cm, worst report off by %5.2f cm\n", s + 1, want, mean, worst);
    }
  }
}

TEST_F(FirmwareInTheLoop, SetHeadChangesThePulseWithinOneServoPeriod) {
  start();
  link_->set_head(20.0, -10.0);  // 1700 us and 1400 us
  ASSERT_TRUE(wait_until([&] {
    const auto p = pulses("tilt");
    return !p.empty() && std::fabs(p.back().width_us - 1400) < 2;
  }, 2s));
  const auto frames = host_frames();
  const auto cmd = std::find_if(frames.begin(), frames.end(), [](const HostFrame& f) {
    return f.type == PL_SET_HEAD && f.payload_hex == set_head_hex(2000, -1000);
  });
  ASSERT_NE(cmd, frames.end()) << "the firmware never received the SET_HEAD";
  for (const auto& [servo, want] : {std::pair<std::string, double>{"pan", 1700}, {"tilt", 1400}}) {
    const auto p = pulses(servo);
    const auto first = std::find_if(p.begin(), p.end(), [&](const Pulse& x) {
      return x.t_us > cmd->t_us && std::fabs(x.width_us - want) <= 2.0;
    });
    ASSERT_NE(first, p.end()) << servo;
    // The pulse that begins next after the command has the new width; its
    // event is printed at its end, `want` us after it began.
    const double delay = static_cast<double>(first->t_us - cmd->t_us) - want;
    EXPECT_LE(delay, 20000.0) << servo << " took " << delay << " us";
    std::printf("%s: %.2f us (want %.0f) %.0f us after the frame arrived\n", servo.c_str(), first->width_us, want,
                delay);
  }
}

TEST_F(FirmwareInTheLoop, SlewLimitMovesTheServoAtTheSetRate) {
  start([](link::LinkConfig& c) { c.firmware.slew_deg_s = 60.0; });  // 600 us/s
  link_->set_head(30.0, 0.0);  // pan to 1800 us: 0.5 s
  ASSERT_TRUE(wait_until([&] {
    const auto p = pulses("pan");
    return !p.empty() && std::fabs(p.back().width_us - 1800) < 1;
  }, 3s));
  const auto p = pulses("pan");
  std::vector<Pulse> moving;
  for (const auto& x : p) {
    if (x.width_us > 1530 && x.width_us < 1770) moving.push_back(x);
  }
  ASSERT_GE(moving.size(), 10u);
  const double rate = (moving.back().width_us - moving.front().width_us) /
                      (static_cast<double>(moving.back().t_us - moving.front().t_us) / 1e6);
  EXPECT_NEAR(rate, 600.0, 600.0 * 0.03) << "us per second";
  std::printf("slew: %.1f us/s measured, 600 us/s set (60 deg/s at 10 us/deg)\n", rate);
}

TEST_F(FirmwareInTheLoop, FailsafeEngagesWhenTheHostGoesSilentAndReleasesWhenItReturns) {
  start();
  link_->set_head(20.0, 0.0);
  ASSERT_TRUE(wait_until([&] {
    const auto p = pulses("pan");
    return !p.empty() && std::fabs(p.back().width_us - 1700) < 2;
  }, 2s));
  const std::uint64_t statuses = link_->stats().statuses;
  link_->set_transmit(false);
  ASSERT_TRUE(wait_until([&] {
    const auto p = pulses("pan");
    return std::fabs(p.back().width_us - 1500) < 2;
  }, 2s)) << "no safe pose";
  const auto frames = host_frames();
  const auto p = pulses("pan");
  const auto safe = std::find_if(p.rbegin(), p.rend(), [](const Pulse& x) { return std::fabs(x.width_us - 1700) < 2; });
  ASSERT_NE(safe, p.rend());
  const std::int64_t t_safe_end = (safe.base())->t_us;  // the first safe pulse (its end)
  const double engaged_after = static_cast<double>(t_safe_end - frames.back().t_us - 1500);
  EXPECT_LE(engaged_after, 500'000.0 + 40'000.0);
  EXPECT_GE(engaged_after, 480'000.0);
  std::printf("failsafe: safe pulse %.1f ms after the last host frame (timeout 500 ms)\n", engaged_after / 1000);
  ASSERT_TRUE(wait_until([&] {
    const auto s = link_->stats();
    return s.statuses > statuses && s.device_status->failsafe == 1 && s.device_status->failsafe_count == 1;
  }, 1500ms)) << "STATUS says so";
  EXPECT_TRUE(wait_until([&] { return link_->latest()->failsafe; }, 100ms)) << "and SENSORS flags it";

  const std::size_t from = sim_->line_count();
  link_->set_transmit(true);
  ASSERT_TRUE(sim_->wait_for([](const std::string& l) {
    return l.rfind("pulse ", 0) == 0 && l.find(" pan 1700") != std::string::npos;
  }, 1s, from)) << "released when the host returns";
}

TEST_F(FirmwareInTheLoop, SurvivesBitFlipsAndGarbageAndRecoversAtOnce) {
  start();
  link_->set_head(0.0, 0.0);
  sim_->send_line("ir all 40");
  std::this_thread::sleep_for(200ms);
  const std::size_t from = got_.size();
  const auto before = link_->stats();
  sim_->send_line("flip both 0.01");
  for (int i = 0; i < 16; ++i) {  // 8 s
    sim_->send_line("garbage up 40");
    sim_->send_line("garbage down 40");
    std::this_thread::sleep_for(500ms);
  }
  sim_->send_line("flip both 0");
  const Micros t_clean = monotonic_now_us();
  const std::size_t at_clean = got_.size();
  ASSERT_TRUE(wait_until([&] { return got_.size() >= at_clean + 1; }, 1s));
  const Micros resumed = monotonic_now_us() - t_clean;
  std::this_thread::sleep_for(300ms);
  const auto samples = got_.since(from);
  const auto after = link_->stats();
  std::int64_t last_t = -1;
  for (const auto& s : samples) {
    // Nothing corrupted gets through: pulses, flags, times all as sent.
    ASSERT_EQ(s.pan_pulse_us, 1500);
    ASSERT_EQ(s.tilt_pulse_us, 1500);
    ASSERT_FALSE(s.failsafe);
    ASSERT_GT(s.t_device_us, last_t);
    last_t = s.t_device_us;
    for (int k = 0; k < 5; ++k) ASSERT_NEAR(s.ir[k].range_cm, 40.0, 4.0);
  }
  const auto rejected = (after.bad_crc + after.bad_length + after.unknown_type + after.overflow + after.bad_cobs) -
                        (before.bad_crc + before.bad_length + before.unknown_type + before.overflow + before.bad_cobs);
  EXPECT_GT(rejected, 50u);
  EXPECT_GT(samples.size(), 250u) << "most reports still arrive";
  EXPECT_LT(resumed, 60'000) << "valid traffic within a report period or two";
  ASSERT_TRUE(after.device_status.has_value());
  EXPECT_GT(after.device_status->rx_bad_crc + after.device_status->rx_bad_cobs + after.device_status->rx_overflow +
                after.device_status->rx_bad_length + after.device_status->rx_unknown_type,
            0) << "the firmware rejected corrupted host frames too";
  EXPECT_TRUE(after.connected);
  std::printf("8 s of 1%% bit flips + garbage: %zu reports delivered, %llu frames rejected by the host, "
              "first clean report %lld us after the faults stopped\n",
              samples.size(), static_cast<unsigned long long>(rejected), static_cast<long long>(resumed));
}

TEST_F(FirmwareInTheLoop, RecoversByItselfFromAFirmwareResetAndAPortReconnect) {
  start();
  const std::uint64_t hellos = link_->stats().hellos;
  sim_->send_line("reset");
  const Micros t_reset = monotonic_now_us();
  ASSERT_TRUE(wait_until([&] { return link_->stats().hellos > hellos; }, 2s));
  const std::size_t n = got_.size();
  ASSERT_TRUE(wait_until([&] { return got_.size() > n + 2 && link_->stats().configured; }, 2s));
  const Micros reset_recovery = monotonic_now_us() - t_reset;
  EXPECT_LT(reset_recovery, 1'000'000);

  const std::size_t from = sim_->line_count();
  sim_->send_line("disconnect 200");
  ASSERT_TRUE(sim_->wait_for([](const std::string& l) { return l.rfind("pty ", 0) == 0; }, 2s, from));
  const Micros t_back = monotonic_now_us();
  const std::size_t m = got_.size();
  ASSERT_TRUE(wait_until([&] { return got_.size() > m + 2; }, 2s));
  const Micros reconnect_recovery = monotonic_now_us() - t_back;
  EXPECT_LT(reconnect_recovery, 1'000'000);
  EXPECT_GE(link_->stats().disconnects, 1u);
  std::printf("recovery: %.0f ms after a firmware reset, %.0f ms after the port came back\n",
              static_cast<double>(reset_recovery) / 1000, static_cast<double>(reconnect_recovery) / 1000);
}

}  // namespace
}  // namespace percept
