#include "perceptd/service.hpp"

#include <chrono>
#include <csignal>
#include <atomic>
#include <functional>
#include <thread>
#include <memory>
#include <map>
#include <mutex>
#include <set>
#include <string>
#include <utility>  // Boost 1.74 Asio uses std::exchange without including it

#include <boost/asio.hpp>
#include <spdlog/spdlog.h>

#include "capture/video_capture_source.hpp"
#include "link/link.hpp"
#include "live/sim_robot.hpp"
#include "frame_text/names.hpp"
#include "perceptd/vision_stage.hpp"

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

  // The simulated robot (firmware in simavr + simulated camera), a real
  // camera, or none.
  const camera::Intrinsics intrinsics = config_.camera.resized(static_cast<int>(config_.capture_width_px),
                                                              static_cast<int>(config_.capture_height_px));
  std::unique_ptr<sim::SimRobot> sim_robot;
  std::unique_ptr<capture::FrameSource> external;
  capture::FrameSource* source = nullptr;
  link::LinkConfig link_config = config_.link;
  if (config_.capture_source == "sim") {
    sim_robot = std::make_unique<sim::SimRobot>(config_.sim, intrinsics, config_.head);
    link_config.port = sim_robot->port();
    source = &sim_robot->camera();
  } else if (!config_.capture_source.empty()) {
    external = capture::open_video_capture(config_.capture_source, intrinsics.width_px, intrinsics.height_px);
    source = external.get();
  }

  // The IR/pan-tilt firmware, when a port is configured.
  std::unique_ptr<link::Link> firmware;
  if (!link_config.port.empty()) {
    firmware = std::make_unique<link::Link>(link_config);
    firmware->start();
  }
  // The head the camera is on: what the firmware reports it applies (or,
  // without firmware, the fixed pose when one is set).
  const auto head_pose = [&]() -> std::optional<std::pair<double, double>> {
    if (!firmware) {
      if (!config_.head_fixed) return std::nullopt;
      return std::pair{config_.head_fixed_pan_deg, config_.head_fixed_tilt_deg};
    }
    const auto s = firmware->latest();
    if (!s) return std::nullopt;
    return std::pair{link_config.firmware.pulse_to_deg(s->pan_pulse_us), link_config.firmware.pulse_to_deg(s->tilt_pulse_us)};
  };
  if (sim_robot) sim_robot->camera().set_head_source(head_pose);

  // The detector (throws naming a missing or wrong model file).
  std::unique_ptr<VisionStage> vision;
  if (source && config_.vision.enabled) vision = std::make_unique<VisionStage>(config_.vision, intrinsics, config_.head);

  // The camera thread (the paper's vision thread): each frame through the
  // detector into the latest outgoing frame.
  std::atomic<bool> capturing{source != nullptr};
  std::atomic<std::uint64_t> frames{0};
  std::mutex latest_mutex;
  v1::Frame latest;
  double detect_ms_sum = 0;
  std::uint64_t detect_frames = 0;
  std::map<std::string, int> seen;  // frames with each kind since the last status line
  std::thread camera_thread;
  if (source) {
    camera_thread = std::thread([&] {
      while (capturing) {
        const auto f = source->next(std::chrono::milliseconds(100));
        if (!f) {
          if (source->finished()) {
            spdlog::info("camera finished source={} frames={} bad_frames={}", source->describe(), frames.load(),
                         source->rejected());
            if (config_.capture_stop_at_end) {
              asio::post(io, [&] {
                spdlog::info("stop reason=camera_finished");
                io.stop();
              });
            }
            break;
          }
          continue;
        }
        ++frames;
        if (vision) {
          const Micros t0 = monotonic_now_us();
          v1::Frame out = vision->process(*f, head_pose());
          out.set_robot_id(config_.robot_id);
          const double ms = static_cast<double>(monotonic_now_us() - t0) / 1000.0;
          const std::lock_guard lock(latest_mutex);
          std::set<std::string> kinds;
          for (const auto& o : out.objects()) kinds.emplace(frame_text::kind_name(o.kind()));
          for (const auto& k : kinds) ++seen[k];
          latest = std::move(out);
          detect_ms_sum += ms;
          ++detect_frames;
        }
        if (sim_robot && firmware) {  // the scenario says where to look; the firmware moves the head there
          const auto [pan, tilt] = sim_robot->camera().scripted_head();
          firmware->set_head(pan, tilt);
        }
      }
    });
  }
  // The frame rate of each status line is over the time since the one
  // before (since "ready" for the first).
  Micros rate_since_us = 0;
  std::uint64_t rate_since_frames = 0;
  const auto camera_state = [&]() -> std::string {
    if (!source) return "camera=none";
    const Micros now = monotonic_now_us();
    const std::uint64_t taken = frames.load();
    const double fps = now > rate_since_us ? static_cast<double>(taken - rate_since_frames) * 1e6 /
                                                 static_cast<double>(now - rate_since_us)
                                           : 0.0;
    rate_since_us = now;
    rate_since_frames = taken;
    std::string out = fmt::format("camera={} frames={} bad_frames={} fps={:.1f}", source->describe(), taken,
                                  source->rejected(), fps);
    if (const auto h = head_pose()) out += fmt::format(" head_deg={:.1f},{:.1f}", h->first, h->second);
    if (vision) {
      const std::lock_guard lock(latest_mutex);
      std::string counts;
      for (const auto& [k, n] : seen) counts += fmt::format("{}{}:{}", counts.empty() ? "" : ",", k, n);
      out += fmt::format(" detect_ms={:.1f} detect_errors={} seen={} objects={}",
                         detect_frames ? detect_ms_sum / static_cast<double>(detect_frames) : 0.0, vision->errors(),
                         counts.empty() ? "none" : counts, describe_objects(latest));
      detect_ms_sum = 0;
      detect_frames = 0;
      seen.clear();
    }
    return out;
  };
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
      spdlog::info("status uptime_s={:.1f} {} {} clients=0", static_cast<double>(monotonic_now_us() - start) / 1e6,
                   camera_state(), link_state());
      arm_status();
    });
  };
  if (config_.status_interval_s > 0) arm_status();

  // The run's length counts from here, once everything is set up: reading
  // the models takes 0.5 s on an idle machine and several on a busy one.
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

  rate_since_us = monotonic_now_us();
  rate_since_frames = frames.load();
  spdlog::info("ready robot_id={} camera={} link={}", config_.robot_id, source ? source->describe() : "none",
               firmware ? link_config.port : "none");
  io.run();
  capturing = false;
  if (camera_thread.joinable()) camera_thread.join();
  if (firmware) firmware->stop();
  stats.uptime_us = monotonic_now_us() - start;
  stats.frames = frames;
  if (source) stats.bad_frames = source->rejected();
  if (vision) stats.detect_errors = vision->errors();
  return stats;
}

}  // namespace percept::perceptd
