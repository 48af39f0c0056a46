#include "perceptd/service.hpp"

#include <atomic>
#include <chrono>
#include <csignal>
#include <functional>
#include <memory>
#include <thread>
#include <utility>  // Boost 1.74 Asio uses std::exchange without including it

#include <boost/asio.hpp>
#include <spdlog/spdlog.h>

#include "net/server.hpp"
#include "perceptd/sources.hpp"
#include "perceptd/status_line.hpp"
#include "pipeline/latest_frame.hpp"
#include "pipeline/pipeline.hpp"
#include "vision/stage/vision_stage.hpp"

namespace percept::perceptd {

namespace asio = boost::asio;

namespace {

// The frame's own fields, from the context (before any stage adds to it).
void frame_header(pipeline::FrameContext& c, std::uint32_t robot_id) {
  auto& f = c.out;
  f.set_frame_number(c.camera.number);
  f.set_t_capture_us(c.camera.t_capture_us);
  f.set_robot_id(robot_id);
  f.set_image_width_px(static_cast<std::uint32_t>(c.camera.image.cols));
  f.set_image_height_px(static_cast<std::uint32_t>(c.camera.image.rows));
  if (c.head) {
    f.mutable_head()->set_pan_deg(static_cast<float>(c.head->pan_deg));
    f.mutable_head()->set_tilt_deg(static_cast<float>(c.head->tilt_deg));
  }
  if (c.ir) {
    for (std::size_t i = 0; i < c.ir->size(); ++i) {
      auto* r = f.add_ir();
      r->set_sensor(static_cast<std::uint32_t>(i + 1));
      r->set_range_cm(static_cast<float>((*c.ir)[i].range_cm));
      r->set_valid((*c.ir)[i].valid);
    }
  }
}

// Frames per second over the time since the last call.
class RateMeter {
 public:
  double rate(std::uint64_t count) {
    const Micros now = monotonic_now_us();
    const double r = now > since_us_ ? static_cast<double>(count - since_) * 1e6 / static_cast<double>(now - since_us_) : 0;
    since_us_ = now;
    since_ = count;
    return r;
  }

 private:
  Micros since_us_ = monotonic_now_us();
  std::uint64_t since_ = 0;
};

}  // namespace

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

  Sources sources(config_);
  capture::FrameSource* camera = sources.camera();
  pipeline::Pipeline stages;
  vision::VisionStage* vision = nullptr;
  if (camera) {
    auto v = std::make_unique<vision::VisionStage>(config_.vision, sources.intrinsics(), config_.head);
    vision = v.get();
    stages.add(std::move(v), config_.vision.enabled);
  }

  std::unique_ptr<net::Server> server;
  if (config_.net.enabled) {
    server = std::make_unique<net::Server>(io, config_.net, config_.robot_id,
                                           [&](double pan, double tilt) { return sources.move_head(pan, tilt); });
    server->start();
    spdlog::info("listening proto_port={} text_port={} udp_port={}{}", server->proto_port(), server->text_port(),
                 server->udp_port(),
                 config_.net.multicast.enabled
                     ? fmt::format(" multicast={}:{}", config_.net.multicast.group, config_.net.multicast.port)
                     : std::string());
  }

  // The camera thread only captures; the pipeline thread takes the newest.
  pipeline::LatestFrame handover;
  std::atomic<bool> running{true};
  std::atomic<std::uint64_t> frames{0}, processed{0};
  std::thread camera_thread, pipeline_thread;
  SeenObjects seen;
  if (camera) {
    camera_thread = std::thread([&] {
      while (running) {
        auto f = camera->next(std::chrono::milliseconds(100));
        if (!f) {
          if (!camera->finished()) continue;
          spdlog::info("camera finished source={} frames={} bad_frames={}", camera->describe(), frames.load(),
                       camera->rejected());
          if (config_.capture_stop_at_end) {
            asio::post(io, [&] {
              spdlog::info("stop reason=camera_finished");
              io.stop();
            });
          }
          break;
        }
        ++frames;
        handover.put(std::move(*f));
        sources.follow_scenario();
      }
    });
    pipeline_thread = std::thread([&] {
      while (running) {
        auto f = handover.take(std::chrono::milliseconds(100));
        if (!f) continue;
        pipeline::FrameContext ctx;
        ctx.camera = std::move(*f);
        sources.fill(ctx);
        frame_header(ctx, config_.robot_id);
        stages.run(ctx);
        seen.add(ctx.out);
        ++processed;
        if (server) server->publish(std::move(ctx.out));
      }
    });
  }

  RateMeter fps;
  const auto camera_state = [&]() -> std::string {
    if (!camera) return "camera=none";
    std::string out = fmt::format("camera={} frames={} bad_frames={} dropped={} fps={:.1f}", camera->describe(),
                                  frames.load(), camera->rejected(), handover.dropped(), fps.rate(frames.load()));
    if (const auto h = sources.head_now()) out += fmt::format(" head_deg={:.1f},{:.1f}", h->pan_deg, h->tilt_deg);
    out += stage_figures(stages.figures());
    if (vision) {
      const auto [counts, objects] = seen.take();
      out += fmt::format(" detect_errors={} seen={} objects={}", vision->errors(), counts, objects);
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
      spdlog::info("status uptime_s={:.1f} {} {} {}", static_cast<double>(monotonic_now_us() - start) / 1e6,
                   camera_state(), link_figures(sources.firmware()),
                   server ? net_figures(server->figures()) : std::string("net=off"));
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

  fps.rate(frames.load());
  spdlog::info("ready robot_id={} camera={} link={}", config_.robot_id, camera ? camera->describe() : "none",
               sources.firmware() ? sources.link_port() : "none");
  io.run();

  // Stop in order: capture, pipeline, network; then the sources (the link
  // before the simulated firmware) as `sources` goes out of scope.
  running = false;
  handover.close();
  if (camera_thread.joinable()) camera_thread.join();
  if (pipeline_thread.joinable()) pipeline_thread.join();
  if (server) {
    stats.frames_sent = server->figures().frames;
    server->stop();
  }
  stats.uptime_us = monotonic_now_us() - start;
  stats.frames = frames;
  stats.dropped_frames = handover.dropped();
  if (camera) stats.bad_frames = camera->rejected();
  if (vision) stats.detect_errors = vision->errors();
  return stats;
}

}  // namespace percept::perceptd
