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

void FrameChannels::reset(const cv::Mat& bgr) {
  bgr_ = bgr;
  have_grey_ = have_ycc_ = false;
}

const cv::Mat& FrameChannels::get(Channel c) {
  if (c == Channel::kGrey) {
    if (!have_grey_) cv::cvtColor(bgr_, grey_, cv::COLOR_BGR2GRAY);
    have_grey_ = true;
    return grey_;
  }
  if (!have_ycc_) {
    cv::cvtColor(bgr_, ycc_, cv::COLOR_BGR2YCrCb);
    cv::split(ycc_, planes_);
    have_ycc_ = true;
  }
  return planes_[c == Channel::kY ? 0 : c == Channel::kCr ? 1 : 2];
}

}  // namespace percept::vision
