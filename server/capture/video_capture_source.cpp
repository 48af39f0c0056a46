#include <atomic>
#include <stdexcept>

#include <opencv2/videoio.hpp>
#include <spdlog/spdlog.h>

#include "capture/conform_frame.hpp"
#include "capture/video_capture_source.hpp"

namespace percept::capture {
namespace {

class VideoCaptureSource final : public FrameSource {
 public:
  VideoCaptureSource(const std::string& source, int w, int h) : name_(source), size_(w, h) {
    if (w <= 0 || h <= 0) throw std::runtime_error("camera: capture.width_px and capture.height_px must be more than 0");
    const bool index = !source.empty() && source.find_first_not_of("0123456789") == std::string::npos;
    live_ = index || source.rfind("/dev/", 0) == 0 || source.find("://") != std::string::npos;
    const bool ok = index ? cap_.open(std::stoi(source), cv::CAP_V4L2) : cap_.open(source);
    if (!ok) throw std::runtime_error("camera: cannot open '" + source + "'");
    cap_.set(cv::CAP_PROP_FRAME_WIDTH, w);  // a device may give another size: conform_frame
    cap_.set(cv::CAP_PROP_FRAME_HEIGHT, h);
  }

  std::optional<CameraFrame> next(std::chrono::milliseconds) override {
    cv::Mat raw;  // a new buffer each frame: the one handed out before may still be in use
    if (!cap_.read(raw) || raw.empty()) {
      // A file has ended; a device or stream may only have hiccuped: it has
      // ended after many failed reads in a row.
      if (!live_ || ++failures_ > 100) finished_ = true;
      return std::nullopt;
    }
    failures_ = 0;
    const Micros t = monotonic_now_us();
    CameraFrame f;
    if (const std::string why = conform_frame(raw, size_, f.image); !why.empty()) {
      ++rejected_;
      if (why != last_rejection_) spdlog::warn("camera frame_refused source={} reason=\"{}\"", name_, why);
      last_rejection_ = why;  // said once until the reason changes; the count is in the status line
      return std::nullopt;
    }
    f.t_capture_us = t;  // OpenCV's drivers give no earlier time that is on our clock
    f.t_received_us = t;
    f.number = ++count_;
    return f;
  }
  bool finished() const override { return finished_; }
  bool live() const override { return live_; }
  std::uint64_t rejected() const override { return rejected_; }
  std::string describe() const override { return "video:" + name_; }

 private:
  std::string name_;
  cv::Size size_;
  cv::VideoCapture cap_;
  std::atomic<std::uint64_t> rejected_{0};
  std::string last_rejection_;
  std::uint64_t count_ = 0;
  bool finished_ = false;
  bool live_ = false;
  int failures_ = 0;
};

}  // namespace

std::unique_ptr<FrameSource> open_video_capture(const std::string& source, int w, int h) {
  return std::make_unique<VideoCaptureSource>(source, w, h);
}

}  // namespace percept::capture
