#include "vision/detector/channel.hpp"

#include <stdexcept>

#include <opencv2/imgproc.hpp>

namespace percept::vision {

Channel parse_channel(const std::string& n) {
  if (n == "grey") return Channel::kGrey;
  if (n == "y") return Channel::kY;
  if (n == "cr") return Channel::kCr;
  if (n == "cb") return Channel::kCb;
  throw std::invalid_argument("unknown channel '" + n + "' (grey | y | cr | cb)");
}

cv::Mat channel_of(const cv::Mat& bgr, Channel c) {
  FrameChannels f(bgr);
  return f.get(c);
}

const cv::Mat& FrameChannels::get(Channel c) {
  if (c == Channel::kGrey) {
    if (grey_.empty()) cv::cvtColor(bgr_, grey_, cv::COLOR_BGR2GRAY);
    return grey_;
  }
  if (ycc_[0].empty()) {
    cv::Mat ycc;
    cv::cvtColor(bgr_, ycc, cv::COLOR_BGR2YCrCb);
    cv::split(ycc, ycc_);
  }
  return ycc_[c == Channel::kY ? 0 : c == Channel::kCr ? 1 : 2];
}

}  // namespace percept::vision
