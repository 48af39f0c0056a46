#include "vision/haar/integral_image.hpp"

#include <cmath>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

namespace percept::vision {

IntegralImage::IntegralImage(const cv::Mat& gray8) {
  if (gray8.type() != CV_8UC1) throw std::invalid_argument("IntegralImage needs a single-channel 8-bit image");
  cv::integral(gray8, sum_, sqsum_, CV_32S, CV_64F);
}

double IntegralImage::stddev(const cv::Rect& r) const {
  const double n = static_cast<double>(r.area());
  const double s = static_cast<double>(sum(r));
  const double var = (squared_sum(r) * n - s * s) / (n * n);
  return var > 0 ? std::sqrt(var) : 0.0;
}

}  // namespace percept::vision
