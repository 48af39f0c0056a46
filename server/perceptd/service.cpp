#include "perceptd/service.hpp"

#include <chrono>
#include <csignal>
#include <functional>
#include <memory>
#include <string>
#include <utility>  // Boost 1.74 Asio uses std::exchange without including it

#include <boost/asio.hpp>
#include <spdlog/spdlog.h>

#include "link/link.hpp"

namespace percept::perceptd {

namespace asio = boost::asio;

RunStats Service::run(double duration_s) {
  asio::io_context io;
  RunStats stats;
  const Micros start = monotonic_now_us();

  asio::signal_set signals(io, SIGINT, SIGTERM);
  signals.async_wait([&](const boost::system::error_code& ec, int signo) {
    if (!ec) {
      spdlog::info("stop signal={}", signo);
      io.stop();
    }
  });

  asio::steady_timer deadline(io);
  if (duration_s > 0) {
    deadline.expires_after(std::chrono::microseconds(static_cast<Micros>(duration_s * 1e6)));
    deadline.async_wait([&](const boost::system::error_code& ec) {
      if (!ec) {
        spdlog::info("stop reason=duration duration_s={}", duration_s);
        io.stop();
      }
    });
  }

  // The IR/pan-tilt firmware, when a port is configured.
  std::unique_ptr<link::Link> firmware;
  if (!config_.link.port.empty()) {
    firmware = std::make_unique<link::Link>(config_.link);
    firmware->start();
  }
  const auto link_state = [&]() -> std::string {
    if (!firmware) return "link=none";
    const auto s = firmware->stats();
    std::string out = fmt::format("link={} reports={} rejected={}", s.connected ? "up" : "down", s.sensors,
                                  s.bad_crc + s.bad_length + s.unknown_type + s.overflow + s.bad_cobs);
    if (const auto ir = firmware->latest()) {
      out += " ir_cm=";
      for (std::size_t i = 0; i < ir->ir.size(); ++i) {
        out += (i ? "," : "") + (ir->ir[i].valid ? fmt::format("{:.1f}", ir->ir[i].range_cm) : std::string("-"));
      }
      out += fmt::format(" head_us={},{}{}", ir->pan_pulse_us, ir->tilt_pulse_us, ir->failsafe ? " failsafe" : "");
    }
    return out;
  };

  asio::steady_timer status(io);
  const auto interval = std::chrono::microseconds(static_cast<Micros>(config_.status_interval_s * 1e6));
  std::function<void()> arm_status = [&] {
    status.expires_after(interval);
    status.async_wait([&](const boost::system::error_code& ec) {
      if (ec) return;
      ++stats.status_lines;
      // Nothing feeds the pipeline yet: say so rather than pretend.
      spdlog::info("status uptime_s={:.1f} camera=none {} frames=0 clients=0",
                   static_cast<double>(monotonic_now_us() - start) / 1e6, link_state());
      arm_status();
    });
  };
  if (config_.status_interval_s > 0) arm_status();

  spdlog::info("ready robot_id={} pipeline={}", config_.robot_id, firmware ? "link" : "empty");
  io.run();
  if (firmware) firmware->stop();
  stats.uptime_us = monotonic_now_us() - start;
  return stats;
}

}  // namespace percept::perceptd
