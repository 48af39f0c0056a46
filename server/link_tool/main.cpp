// percept-link: talk to the firmware by hand. Opens the port, prints each
// IR reading in cm with its host timestamp, sets the head, shows the link's
// counters. Reads `head <pan_deg> <tilt_deg>`, `stats` and `quit` on stdin.

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <string>
#include <thread>

#include "cli/standard_options.hpp"
#include "link/link.hpp"
#include "logging/logging.hpp"

namespace po = boost::program_options;
using namespace percept;

namespace {

std::atomic<bool> g_stop{false};
void on_signal(int) { g_stop = true; }

void print_stats(const link::LinkStats& s) {
  std::printf("stats connected=%d configured=%d clock_synced=%d drift_ppm=%.1f best_rtt_us=%lld bytes_in=%llu "
              "bytes_out=%llu frames=%llu sensors=%llu bad_crc=%llu bad_length=%llu unknown_type=%llu "
              "overflow=%llu bad_cobs=%llu seq_gaps=%llu hellos=%llu opens=%llu disconnects=%llu",
              s.connected, s.configured, s.clock_synced, s.drift_ppm, static_cast<long long>(s.best_rtt_us),
              static_cast<unsigned long long>(s.bytes_in), static_cast<unsigned long long>(s.bytes_out),
              static_cast<unsigned long long>(s.frames), static_cast<unsigned long long>(s.sensors),
              static_cast<unsigned long long>(s.bad_crc), static_cast<unsigned long long>(s.bad_length),
              static_cast<unsigned long long>(s.unknown_type), static_cast<unsigned long long>(s.overflow),
              static_cast<unsigned long long>(s.bad_cobs), static_cast<unsigned long long>(s.seq_gaps),
              static_cast<unsigned long long>(s.hellos), static_cast<unsigned long long>(s.opens),
              static_cast<unsigned long long>(s.disconnects));
  if (s.device_status) {
    const auto& d = *s.device_status;
    std::printf(" device_rx_frames=%u device_rx_bad_crc=%u device_tx_dropped=%u failsafe=%u failsafe_count=%u", d.rx_frames,
                d.rx_bad_crc, d.tx_dropped, d.failsafe, d.failsafe_count);
  }
  std::printf("\n");
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  link::LinkConfig config;
  std::string log_level = "warn";
  settings::Registry registry;
  config.register_all(registry);
  registry.add_choice("log.level", &log_level, log_level_names(), "least severe log level shown");

  cli::StandardOptions standard;
  std::string port, head;
  double rate_hz = 10, duration_s = 0, stats_s = 0;
  po::options_description desc("Options");
  cli::add_standard_options(desc, standard);
  desc.add_options()
      ("port,p", po::value(&port)->value_name("PATH"), "serial port or pty (sets link.port)")
      ("head", po::value(&head)->value_name("PAN,TILT"), "set the head (degrees) once connected")
      ("rate", po::value(&rate_hz)->default_value(10.0)->value_name("HZ"),
       "print at most this many readings per second; 0: none")
      ("stats", po::value(&stats_s)->default_value(0.0)->value_name("SECONDS"),
       "print the link's counters this often; 0: only at exit")
      ("duration", po::value(&duration_s)->default_value(0.0)->value_name("SECONDS"),
       "stop after this long; 0: until Ctrl-C, `quit` or end of stdin");
  po::variables_map vm;
  if (auto code = cli::parse(argc, argv, "percept-link",
                             "Opens the firmware's serial port, prints IR readings in cm with host\n"
                             "timestamps (t_s s1..s5 pan_us tilt_us; '-' = out of range), sets the\n"
                             "head and shows link statistics. Stdin: head <pan> <tilt> | stats | quit.",
                             desc, standard, registry, vm)) {
    return *code;
  }
  if (!port.empty()) config.port = port;
  if (config.port.empty()) {
    std::cerr << "percept-link: no port: give --port PATH (or --set link.port=PATH)\n";
    return 2;
  }
  try {
    setup_logging("percept-link", log_level);
    link::Link link(config);
    std::atomic<std::int64_t> last_print{0};
    const std::int64_t period_us = rate_hz > 0 ? static_cast<std::int64_t>(1e6 / rate_hz) : -1;
    link.on_sample([&](const link::IrSample& s) {
      if (period_us < 0 || s.t_host_us - last_print < period_us) return;
      last_print = s.t_host_us;
      std::string line = std::to_string(static_cast<double>(s.t_host_us) / 1e6).substr(0, 16);
      char buf[32];
      for (const auto& r : s.ir) {
        if (r.valid) {
          std::snprintf(buf, sizeof buf, " %6.1f", r.range_cm);
        } else {
          std::snprintf(buf, sizeof buf, " %6s", "-");
        }
        line += buf;
      }
      std::snprintf(buf, sizeof buf, " %5u %5u", s.pan_pulse_us, s.tilt_pulse_us);
      line += buf;
      if (s.failsafe) line += " FAILSAFE";
      std::printf("%s\n", line.c_str());
      std::fflush(stdout);
    });
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    link.start();
    if (!head.empty()) {
      double pan = 0, tilt = 0;
      char comma = 0;
      std::istringstream in(head);
      if (!(in >> pan >> comma >> tilt) || comma != ',') {
        std::cerr << "percept-link: --head expects PAN,TILT in degrees, e.g. --head 10,-5\n";
        return 2;
      }
      link.set_head(pan, tilt);
    }
    std::thread input([&] {
      std::string line;
      while (!g_stop && std::getline(std::cin, line)) {
        std::istringstream in(line);
        std::string cmd;
        in >> cmd;
        double pan = 0, tilt = 0;
        if (cmd == "quit") break;
        if (cmd == "stats") {
          print_stats(link.stats());
        } else if (cmd == "head" && (in >> pan >> tilt)) {
          link.set_head(pan, tilt);
        } else if (!cmd.empty()) {
          std::printf("error: commands are head <pan_deg> <tilt_deg> | stats | quit\n");
        }
      }
      if (duration_s <= 0) g_stop = true;  // end of stdin ends an open-ended run
    });
    input.detach();
    const auto start = std::chrono::steady_clock::now();
    auto next_stats = start;
    while (!g_stop) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      const auto now = std::chrono::steady_clock::now();
      if (duration_s > 0 && now - start >= std::chrono::duration<double>(duration_s)) break;
      if (stats_s > 0 && now >= next_stats) {
        next_stats = now + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                               std::chrono::duration<double>(stats_s));
        print_stats(link.stats());
      }
    }
    link.stop();
    print_stats(link.stats());
  } catch (const std::exception& e) {
    std::cerr << "percept-link: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
