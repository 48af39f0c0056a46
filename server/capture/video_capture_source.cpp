#include <stdexcept>

#include <opencv2/videoio.hpp>

#include "capture/frame_source.hpp"

namespace percept::capture {
namespace {

class VideoCaptureSource final : public FrameSource {
 public:
  VideoCaptureSource(const std::string& source, int w, int h) : name_(source) {
    const bool index = !source.empty() && source.find_first_not_of("0123456789") == std::string::npos;
    live_ = index || source.rfind("/dev/", 0) == 0 || source.find("://") != std::string::npos;
    const bool ok = index ? cap_.open(std::stoi(source), cv::CAP_V4L2) : cap_.open(source);
    if (!ok) throw std::runtime_error("camera: cannot open '" + source + "'");
    if (w > 0) cap_.set(cv::CAP_PROP_FRAME_WIDTH, w);
    if (h > 0) cap_.set(cv::CAP_PROP_FRAME_HEIGHT, h);
  }

  std::optional<CameraFrame> next(std::chrono::milliseconds) override {
    CameraFrame f;
    if (!cap_.read(f.image) || f.image.empty()) {
      // A file has ended; a device or stream may only have hiccuped: it has
      // ended after many failed reads in a row.
      if (!live_ || ++failures_ > 100) finished_ = true;
      return std::nullopt;
    }
    failures_ = 0;
    f.t_capture_us = monotonic_now_us();
    f.number = ++count_;
    return f;
  }
  bool finished() const override { return finished_; }
  std::string describe() const override { return "video:" + name_; }

 private:
  std::string name_;
  cv::VideoCapture cap_;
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
