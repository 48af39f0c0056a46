#include "perceptd/service.hpp"

#include <chrono>
#include <csignal>
#include <functional>
#include <utility>  // Boost 1.74 Asio uses std::exchange without including it

#include <boost/asio.hpp>
#include <spdlog/spdlog.h>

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

  asio::steady_timer status(io);
  const auto interval = std::chrono::microseconds(static_cast<Micros>(config_.status_interval_s * 1e6));
  std::function<void()> arm_status = [&] {
    status.expires_after(interval);
    status.async_wait([&](const boost::system::error_code& ec) {
      if (ec) return;
      ++stats.status_lines;
      // Nothing feeds the pipeline yet: say so rather than pretend.
      spdlog::info("status uptime_s={:.1f} camera=none link=none frames=0 clients=0",
                   static_cast<double>(monotonic_now_us() - start) / 1e6);
      arm_status();
    });
  };
  if (config_.status_interval_s > 0) arm_status();

  spdlog::info("ready robot_id={} pipeline=empty", config_.robot_id);
  io.run();
  stats.uptime_us = monotonic_now_us() - start;
  return stats;
}

}  // namespace percept::perceptd
