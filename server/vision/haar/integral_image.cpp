#include "vision/haar/integral_image.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>


namespace percept::vision {

IntegralImage::IntegralImage(const cv::Mat& gray8) {
  if (gray8.type() != CV_8UC1) throw std::invalid_argument("IntegralImage needs a single-channel 8-bit image");
  if (static_cast<double>(gray8.rows) * gray8.cols * 255 >= 2147483647.0) throw std::invalid_argument("IntegralImage: image too large");
  sum_.create(gray8.rows + 1, gray8.cols + 1, CV_32S);
  sqsum_.create(gray8.rows + 1, gray8.cols + 1, CV_32S);
  std::fill_n(sum_.ptr<std::int32_t>(0), sum_.cols, 0);
  std::fill_n(sqsum_.ptr<std::uint32_t>(0), sqsum_.cols, 0u);
  for (int y = 0; y < gray8.rows; ++y) {
    const auto* px = gray8.ptr<std::uint8_t>(y);
    const auto* s_up = sum_.ptr<std::int32_t>(y);
    const auto* q_up = sqsum_.ptr<std::uint32_t>(y);
    auto* s = sum_.ptr<std::int32_t>(y + 1);
    auto* q = sqsum_.ptr<std::uint32_t>(y + 1);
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
