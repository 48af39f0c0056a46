#include "vision/detector/channel.hpp"


#include <opencv2/imgproc.hpp>

#include "settings/choice.hpp"

namespace percept::vision {

Channel parse_channel(const std::string& n) {
  return settings::parse_choice<Channel>(
      n, {{"grey", Channel::kGrey}, {"y", Channel::kY}, {"cr", Channel::kCr}, {"cb", Channel::kCb}}, "channel");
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
