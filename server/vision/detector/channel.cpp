#include "vision/detector/channel.hpp"

#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "settings/choice.hpp"
#include "vision/detector/colour_planes.hpp"
#include "vision/haar/area_resize.hpp"

namespace percept::vision {

Channel parse_channel(const std::string& n) {
  return settings::parse_choice<Channel>(
      n, {{"grey", Channel::kGrey}, {"y", Channel::kY}, {"cr", Channel::kCr}, {"cb", Channel::kCb}}, "channel");
}

cv::Mat channel_of(const cv::Mat& bgr, Channel c) {
  FrameChannels f(bgr);
  return f.get(c);
}

FrameChannels FrameChannels::of_planes(const cv::Mat& grey, const cv::Mat& cr, const cv::Mat& cb) {
  cv::Size size;
  for (const cv::Mat* p : {&grey, &cr, &cb}) {
    if (p->empty()) continue;
    if (p->type() != CV_8UC1 || (!size.empty() && p->size() != size)) {
      throw std::invalid_argument("FrameChannels::of_planes: 8-bit planes of one size");
    }
    size = p->size();
  }
  FrameChannels f;
  f.grey_ = grey;
  f.cr_ = cr;
  f.cb_ = cb;
  f.have_planes_ = true;
  return f;
}

void FrameChannels::reset(const cv::Mat& bgr) {
  bgr_ = bgr;
  have_planes_ = have_y_ = false;
  for (auto& plane : have_shrunk_) plane[0] = plane[1] = false;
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

const cv::Mat& FrameChannels::shrunk(Channel c, int factor) {
  if (c == Channel::kY || (factor != 2 && factor != 4)) throw std::invalid_argument("FrameChannels::shrunk: grey, Cr or Cb, by 2 or 4");
  const auto plane = static_cast<std::size_t>(c == Channel::kGrey ? 0 : c == Channel::kCr ? 1 : 2);
  const auto at = [&](std::size_t k) -> cv::Mat& { return shrunk_[plane][k]; };
  if (!have_shrunk_[plane][0]) {
    const cv::Mat& full = get(c);
    area_resize(full, at(0), {full.cols / 2, full.rows / 2});
    have_shrunk_[plane][0] = true;
  }
  if (factor == 4 && !have_shrunk_[plane][1]) {
    const cv::Mat& full = get(c);
    area_resize(at(0), at(1), {full.cols / 4, full.rows / 4});
    have_shrunk_[plane][1] = true;
  }
  return at(factor == 2 ? 0 : 1);
}

}  // namespace percept::vision
