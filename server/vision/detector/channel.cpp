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

cv::Mat channel_of(const cv::Mat& bgr, Channel c, cv::Mat* ycc) {
  cv::Mat out;
  if (c == Channel::kGrey) {
    cv::cvtColor(bgr, out, cv::COLOR_BGR2GRAY);
    return out;
  }
  cv::Mat local;
  cv::Mat& y = ycc ? *ycc : local;
  if (y.empty()) cv::cvtColor(bgr, y, cv::COLOR_BGR2YCrCb);
  cv::extractChannel(y, out, c == Channel::kY ? 0 : c == Channel::kCr ? 1 : 2);
  return out;
}

}  // namespace percept::vision
