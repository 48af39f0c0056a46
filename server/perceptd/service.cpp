#include "perceptd/service.hpp"

#include <atomic>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <functional>
#include <memory>
#include <thread>
#include <utility>  // Boost 1.74 Asio uses std::exchange without including it

#include <boost/asio.hpp>
#include <spdlog/spdlog.h>

#include "calibration/calibration_stage.hpp"
#include "freespace/free_space_stage.hpp"
#include "fusion/fusion_stage.hpp"
#include "net/metrics_http.hpp"
#include "net/server.hpp"
#include "perceptd/metrics_text.hpp"
#include "perceptd/sources.hpp"
#include "perceptd/status_line.hpp"
#include "pipeline/latest_frame.hpp"
#include "pipeline/pipeline.hpp"
#include "tracking/track_stage.hpp"
#include "vision/stage/vision_stage.hpp"

namespace percept::perceptd {

namespace asio = boost::asio;

namespace {

// The frame's own fields, from the context (before any stage adds to it).
void frame_header(pipeline::FrameContext& c, std::uint32_t robot_id) {
  auto& f = c.out;
  f.set_frame_number(c.camera.number);
  f.set_t_capture_us(c.camera.t_capture_us);
  f.set_t_received_us(c.camera.t_received_us);
  f.set_robot_id(robot_id);
  f.set_image_width_px(static_cast<std::uint32_t>(c.camera.image.cols));
  f.set_image_height_px(static_cast<std::uint32_t>(c.camera.image.rows));
  if (c.head) {
    f.mutable_head()->set_pan_deg(static_cast<float>(c.head->pan_deg));
    f.mutable_head()->set_tilt_deg(static_cast<float>(c.head->tilt_deg));
  }
  if (c.field_pose) {
    f.mutable_field_pose()->set_x_cm(static_cast<float>(c.field_pose->x_cm));
    f.mutable_field_pose()->set_y_cm(static_cast<float>(c.field_pose->y_cm));
    f.mutable_field_pose()->set_heading_deg(static_cast<float>(c.field_pose->heading_deg));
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

// One run of the service: its parts, in the order they start (and stop in
// reverse), and the threads and timers that tie them together.
class Running {
 public:
  explicit Running(const Config& config) : config_(config), sources_(config), signals_(io_, SIGINT, SIGTERM) {
    if (sources_.camera()) add_stages();
    if (config_.net.enabled) start_network();
  }

  // detect -> free space -> calibrate -> fuse -> track (docs/pipeline.md).
  void add_stages() {
    auto v = std::make_unique<vision::VisionStage>(config_.vision, sources_.intrinsics(), config_.head);
    vision_ = v.get();
    stages_.add(std::move(v), config_.vision.enabled);
    if (config_.free_space.enabled) add_free_space();
    auto c = std::make_unique<calibration::CalibrationStage>(config_.calibration, config_.camera, config_.head,
                                                             vision_->models_dir());
    calibration_ = c.get();
    stages_.add(std::move(c), config_.calibration.enabled);
    auto f = std::make_unique<fusion::FusionStage>(config_.fusion, config_.ir_mounts);
    fusion_ = f.get();
    stages_.add(std::move(f), config_.fusion.enabled);
    auto t = std::make_unique<tracking::TrackStage>(config_.tracking, sources_.intrinsics(), config_.head);
    tracking_ = t.get();
    stages_.add(std::move(t), config_.tracking.enabled);
  }

  // The floor model is read now, so a missing or mismatched file stops
  // perceptd at start with its reason (unless a capture will make it).
  void add_free_space() {
    const auto& fs = config_.free_space;
    std::filesystem::path path(fs.model);
    if (path.is_relative()) path = std::filesystem::path(vision_->models_dir()) / path;
    freespace::FloorModel model;
    if (!fs.capture_at_start || std::filesystem::exists(path)) {
      auto m = freespace::load_floor_model(path.string());
      if (!m) throw std::runtime_error(m.error().message);
      model = std::move(m).value();
    }
    auto f = std::make_unique<freespace::FreeSpaceStage>(fs, std::move(model), sources_.intrinsics(), config_.head,
                                                          path.string());
    if (!fs.reassurance_dir.empty()) {
      std::filesystem::path dir(fs.reassurance_dir);
      if (dir.is_relative()) dir = std::filesystem::path(vision_->models_dir()) / dir;
      auto r = freespace::Reassurance::load(dir.string());
      if (!r) throw std::runtime_error(r.error().message);
      f->set_reassurance(std::move(r).value());
    }
    free_space_ = f.get();
    if (fs.capture_at_start) f->request_capture();
    stages_.add(std::move(f), true);
  }

  RunStats run(double duration_s) {
    signals_.async_wait([this](const boost::system::error_code& ec, int signo) {
      if (!ec) stop(fmt::format("signal={}", signo));
    });
    start_threads();
    if (config_.status_interval_s > 0) arm_status();
    // The run's length counts from here, once everything is set up: reading
    // the models takes 0.5 s on an idle machine and several on a busy one.
    if (duration_s > 0) {
      deadline_.expires_after(std::chrono::microseconds(static_cast<Micros>(duration_s * 1e6)));
      deadline_.async_wait([this, duration_s](const boost::system::error_code& ec) {
        if (!ec) stop(fmt::format("reason=duration duration_s={}", duration_s));
      });
    }
    fps_.rate(frames_.load());
    spdlog::info("ready robot_id={} camera={} link={}", config_.robot_id,
                 sources_.camera() ? sources_.camera()->describe() : "none",
                 sources_.firmware() ? sources_.link_port() : "none");
    io_.run();
    return shut_down();
  }

 private:
  void stop(const std::string& why) {
    spdlog::info("stop {}", why);
    io_.stop();
  }

  void start_network() {
    server_ = std::make_unique<net::Server>(io_, config_.net, config_.robot_id, [this](double pan, double tilt) {
      return sources_.move_head(pan, tilt);
    });
    server_->set_floor_capture([this]() -> std::string_view {
      if (!free_space_) return net::kErrNoFreeSpace;
      free_space_->request_capture();
      return {};
    });
    server_->start();
    const auto& m = config_.net.multicast;
    spdlog::info("listening proto_port={} text_port={} udp_port={}{}", server_->proto_port(), server_->text_port(),
                 server_->udp_port(), m.enabled ? fmt::format(" multicast={}:{}", m.group, m.port) : std::string());
    if (!config_.net.metrics_enabled) return;
    metrics_ = std::make_unique<net::MetricsHttp>(io_, [this] {
      const CameraCounters c{frames_.load(), sources_.camera() ? sources_.camera()->rejected() : 0,
                             handover_.dropped()};
      return metrics_text(config_.robot_id, c, stages_.figures(false), server_->figures(), server_->sessions(),
                          sources_.firmware());
    });
    metrics_->start(net::resolve_bind_address(config_.net.bind_address),
                    static_cast<std::uint16_t>(config_.net.metrics_port));
    spdlog::info("listening metrics_port={}", metrics_->port());
  }

  // The camera thread only captures; the pipeline thread takes the newest.
  void start_threads() {
    if (!sources_.camera()) return;
    camera_thread_ = std::thread([this] { capture_loop(); });
    pipeline_thread_ = std::thread([this] { pipeline_loop(); });
  }

  void capture_loop() {
    capture::FrameSource& camera = *sources_.camera();
    while (running_) {
      auto f = camera.next(std::chrono::milliseconds(100));
      if (f) {
        ++frames_;
        handover_.put(std::move(*f), !camera.live());
        sources_.follow_scenario();
        continue;
      }
      if (!camera.finished()) continue;
      spdlog::info("camera finished source={} frames={} bad_frames={}", camera.describe(), frames_.load(),
                   camera.rejected());
      handover_.close();  // the pipeline takes what is waiting, then ends
      return;
    }
  }

  void pipeline_loop() {
    for (;;) {
      auto f = handover_.take(std::chrono::milliseconds(100));
      if (!running_) return;
      if (!f) {
        if (!handover_.closed()) continue;
        if (config_.capture_stop_at_end) asio::post(io_, [this] { stop("reason=camera_finished"); });
        return;
      }
      pipeline::FrameContext ctx;
      ctx.camera = std::move(*f);
      sources_.fill(ctx);
      frame_header(ctx, config_.robot_id);
      stages_.run(ctx);
      seen_.add(ctx.out);
      if (server_) server_->publish(std::move(ctx.out));
    }
  }

  std::string camera_state() {
    capture::FrameSource* camera = sources_.camera();
    if (!camera) return "camera=none";
    std::string out = fmt::format("camera={} frames={} bad_frames={} dropped={} fps={:.1f}", camera->describe(),
                                  frames_.load(), camera->rejected(), handover_.dropped(), fps_.rate(frames_.load()));
    if (const auto h = sources_.head_now()) out += fmt::format(" head_deg={:.1f},{:.1f}", h->pan_deg, h->tilt_deg);
    out += stage_figures(stages_.figures());
    if (vision_) {
      const auto [counts, objects] = seen_.take();
      out += fmt::format(" detect_errors={} seen={} objects={}", vision_->errors(), counts, objects);
    }
    if (calibration_ && config_.calibration.enabled) out += fmt::format(" unplaced={}", calibration_->unplaced());
    if (fusion_ && config_.fusion.enabled) {
      const auto f = fusion_->counts();
      out += fmt::format(" fused={} fused_ir={} ir_obstacles={} fusion_bad={}", f.objects, f.with_ir, f.ir_obstacles, f.bad_inputs);
    }
    if (tracking_ && config_.tracking.enabled) out += tracking::status_figures(tracking_->figures());
    if (free_space_) out += freespace::status_figures(free_space_->figures());
    return out;
  }

  void arm_status() {
    status_.expires_after(std::chrono::microseconds(static_cast<Micros>(config_.status_interval_s * 1e6)));
    status_.async_wait([this](const boost::system::error_code& ec) {
      if (ec) return;
      ++stats_.status_lines;
      spdlog::info("status uptime_s={:.1f} {} {} {}", static_cast<double>(monotonic_now_us() - start_us_) / 1e6,
                   camera_state(), link_figures(sources_.firmware()),
                   server_ ? net_figures(server_->figures()) : std::string("net=off"));
      arm_status();
    });
  }

  // Stop in order: capture, pipeline, network; then the sources (the link
  // before the simulated firmware) when this object goes.
  RunStats shut_down() {
    running_ = false;
    handover_.close();
    if (camera_thread_.joinable()) camera_thread_.join();
    if (pipeline_thread_.joinable()) pipeline_thread_.join();
    if (metrics_) metrics_->stop();
    if (server_) {
      stats_.frames_sent = server_->figures().frames;
      server_->stop();
    }
    stats_.uptime_us = monotonic_now_us() - start_us_;
    stats_.frames = frames_;
    stats_.dropped_frames = handover_.dropped();
    if (sources_.camera()) stats_.bad_frames = sources_.camera()->rejected();
    if (vision_) stats_.detect_errors = vision_->errors();
    return stats_;
  }

  const Config& config_;
  const Micros start_us_ = monotonic_now_us();
  asio::io_context io_;
  Sources sources_;
  pipeline::Pipeline stages_;
  vision::VisionStage* vision_ = nullptr;
  calibration::CalibrationStage* calibration_ = nullptr;
  fusion::FusionStage* fusion_ = nullptr;
  tracking::TrackStage* tracking_ = nullptr;
  freespace::FreeSpaceStage* free_space_ = nullptr;
  std::unique_ptr<net::Server> server_;
  std::unique_ptr<net::MetricsHttp> metrics_;
  asio::signal_set signals_;
  asio::steady_timer status_{io_}, deadline_{io_};
  pipeline::LatestFrame handover_;
  std::atomic<bool> running_{true};
  std::atomic<std::uint64_t> frames_{0};
  std::thread camera_thread_, pipeline_thread_;
  SeenObjects seen_;
  RateMeter fps_;
  RunStats stats_;
};

}  // namespace

RunStats Service::run(double duration_s) { return Running(config_).run(duration_s); }

}  // namespace percept::perceptd
