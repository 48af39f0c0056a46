#include "vision/detector/channel.hpp"

#include <opencv2/imgproc.hpp>

#include "settings/choice.hpp"
#include "vision/detector/colour_planes.hpp"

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
  have_planes_ = have_y_ = false;
}

const cv::Mat& FrameChannels::get(Channel c) {
  if (c == Channel::kY) {
    if (!have_y_) {
      cv::cvtColor(bgr_, ycc_, cv::COLOR_BGR2YCrCb);
      cv::extractChannel(ycc_, y_, 0);
    }
    have_y_ = true;
    return y_;
  }
  if (!have_planes_) colour_planes(bgr_, grey_, cr_, cb_);
  have_planes_ = true;
  return c == Channel::kGrey ? grey_ : c == Channel::kCr ? cr_ : cb_;
}

}  // namespace percept::vision
