#include "vision/haar/integral_image.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>


namespace percept::vision {

void IntegralImage::assign(const cv::Mat& gray8) {
  if (gray8.type() != CV_8UC1) throw std::invalid_argument("IntegralImage needs a single-channel 8-bit image");
  if (static_cast<double>(gray8.rows) * gray8.cols * 255 >= 2147483647.0) throw std::invalid_argument("IntegralImage: image too large");
  stride_ = gray8.cols + 1;
  rows_ = gray8.rows;
  const auto cells = static_cast<std::size_t>(rows_ + 1) * static_cast<std::size_t>(stride_);
  sum_.resize(cells);
  sqsum_.resize(cells);
  std::fill_n(sum_.begin(), stride_, 0);
  std::fill_n(sqsum_.begin(), stride_, 0u);
  for (int y = 0; y < gray8.rows; ++y) {
    const auto* px = gray8.ptr<std::uint8_t>(y);
    const std::int32_t* s_up = sum_.data() + static_cast<std::ptrdiff_t>(y) * stride_;
    const std::uint32_t* q_up = sqsum_.data() + static_cast<std::ptrdiff_t>(y) * stride_;
    std::int32_t* s = sum_.data() + static_cast<std::ptrdiff_t>(y + 1) * stride_;
    std::uint32_t* q = sqsum_.data() + static_cast<std::ptrdiff_t>(y + 1) * stride_;
    s[0] = 0;
    q[0] = 0;
    std::int32_t row_s = 0;
    std::uint32_t row_q = 0;
    for (int x = 0; x < gray8.cols; ++x) {
      row_s += px[x];
      row_q += static_cast<std::uint32_t>(px[x]) * px[x];
      s[x + 1] = s_up[x + 1] + row_s;
      q[x + 1] = q_up[x + 1] + row_q;  // wraps modulo 2^32 on large images: see squared_sum
    }
  }
}

double IntegralImage::stddev(const cv::Rect& r) const {
  const double n = static_cast<double>(r.area());
  const double s = static_cast<double>(sum(r));
  const double var = (squared_sum(r) * n - s * s) / (n * n);
  return var > 0 ? std::sqrt(var) : 0.0;
}

}  // namespace percept::vision
