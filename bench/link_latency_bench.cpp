// Latency from a sample's device timestamp to its delivery on the host:
// for each SENSORS report, t_received (host clock, when the Link decoded it)
// minus t_host (its device timestamp mapped through the clock sync). Runs
// against the real firmware in percept-avrsim (when built) and against the
// in-process mock device, side by side; prints a table and, with --json
// FILE, writes the figures as JSON.
//   link_latency_bench [--seconds S] [--json FILE]

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "link/link.hpp"
#include "process/child_process.hpp"
#include "support/mock_device.hpp"

namespace {

using namespace std::chrono_literals;
using percept::link::IrSample;

struct Result {
  std::string source;
  std::size_t samples = 0;
  double mean_us = 0, p50_us = 0, p99_us = 0, max_us = 0, rate_hz = 0;
};

Result measure(const std::string& source, const std::string& port, double seconds) {
  percept::link::LinkConfig cfg;
  cfg.port = port;
  percept::link::Link link(cfg);
  std::mutex m;
  std::vector<double> lat;
  bool recording = false;
  link.on_sample([&](const IrSample& s) {
    std::lock_guard lock(m);
    if (recording) lat.push_back(static_cast<double>(s.t_received_us - s.t_host_us));
  });
  link.start();
  for (int i = 0; i < 300 && !link.stats().clock_synced; ++i) std::this_thread::sleep_for(10ms);
  std::this_thread::sleep_for(1500ms);  // let the clock fit settle over several pings
  {
    std::lock_guard lock(m);
    recording = true;
  }
  const auto t0 = std::chrono::steady_clock::now();
  for (double done = 0; done < seconds; done = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()) {
    std::fprintf(stderr, "\r%s: %.0f/%.0f s", source.c_str(), done, seconds);
    std::this_thread::sleep_for(250ms);
  }
  std::fprintf(stderr, "\n");
  link.stop();
  Result r;
  r.source = source;
  std::lock_guard lock(m);
  if (lat.empty()) return r;
  std::sort(lat.begin(), lat.end());
  r.samples = lat.size();
  for (double v : lat) r.mean_us += v / static_cast<double>(lat.size());
  r.p50_us = lat[lat.size() / 2];
  r.p99_us = lat[std::min(lat.size() - 1, lat.size() * 99 / 100)];
  r.max_us = lat.back();
  r.rate_hz = static_cast<double>(lat.size()) / seconds;
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  double seconds = 5;
  std::string json;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--seconds") && i + 1 < argc) {
      seconds = std::atof(argv[++i]);
    } else if (!std::strcmp(argv[i], "--json") && i + 1 < argc) {
      json = argv[++i];
    } else {
      std::printf("usage: link_latency_bench [--seconds S (5)] [--json FILE]\n"
                  "Latency from a SENSORS report's device timestamp to its delivery on the host,\n"
                  "for the real firmware in percept-avrsim and for the mock device.\n");
      return std::strcmp(argv[i], "--help") == 0 ? 0 : 2;
    }
  }
  const auto dir = std::filesystem::temp_directory_path();
  std::vector<Result> results;
#ifdef PERCEPT_AVRSIM
  {
    const std::string port = (dir / ("percept-bench-avrsim-" + std::to_string(::getpid()))).string();
    percept::process::ChildProcess sim({PERCEPT_AVRSIM, "--set", "pty.link=" + port});
    if (sim.wait_for([](const std::string& l) { return l.rfind("pty ", 0) == 0; }, 5s)) {
      results.push_back(measure("firmware in simavr", port, seconds));
    }
    sim.send_line("quit");
  }
#endif
  {
    const std::string port = (dir / ("percept-bench-mock-" + std::to_string(::getpid()))).string();
    percept::testing::MockDevice dev(port);
    dev.stream({300, 300, 300, 300, 300}, 50);
    results.push_back(measure("mock device", port, seconds));
  }
  std::printf("%-20s %8s %8s %10s %10s %10s %10s\n", "source", "reports", "rate_hz", "mean_us", "p50_us", "p99_us",
              "max_us");
  for (const auto& r : results) {
    std::printf("%-20s %8zu %8.1f %10.0f %10.0f %10.0f %10.0f\n", r.source.c_str(), r.samples, r.rate_hz, r.mean_us,
                r.p50_us, r.p99_us, r.max_us);
  }
  if (!json.empty()) {
    std::ofstream out(json);
    out << "{\"benchmark\": \"link_latency\", \"unit\": \"us\", \"results\": [";
    for (std::size_t i = 0; i < results.size(); ++i) {
      const auto& r = results[i];
      out << (i ? ", " : "") << "{\"source\": \"" << r.source << "\", \"reports\": " << r.samples
          << ", \"rate_hz\": " << r.rate_hz << ", \"mean_us\": " << r.mean_us << ", \"p50_us\": " << r.p50_us
          << ", \"p99_us\": " << r.p99_us << ", \"max_us\": " << r.max_us << "}";
    }
    out << "]}\n";
  }
  return results.empty() ? 1 : 0;
}
