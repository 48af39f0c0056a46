#include "vision/haar/integral_image.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>

#include <opencv2/core/hal/intrin.hpp>
#include <opencv2/imgproc.hpp>


namespace percept::vision {

void IntegralImage::assign(const cv::Mat& gray8, int stride) {
  if (gray8.type() != CV_8UC1) throw std::invalid_argument("IntegralImage needs a single-channel 8-bit image");
  if (static_cast<double>(gray8.rows) * gray8.cols * 255 >= 2147483647.0) throw std::invalid_argument("IntegralImage: image too large");
  if (stride != 0 && stride < gray8.cols + 1) throw std::invalid_argument("IntegralImage: stride shorter than a row");
  stride_ = std::max(stride, gray8.cols + 1);
  cols_ = gray8.cols;
  rows_ = gray8.rows;
  const auto cells = static_cast<std::size_t>(rows_ + 1) * static_cast<std::size_t>(stride_);
  sum_.resize(cells + kSlack);
  sqsum_.resize(cells + kSlack);
  // The sums by OpenCV's vectorised integral, written straight into the
  // table (a header on it of the image's size + 1, so integral's create
  // keeps it); the squares, which OpenCV would sum in floating point, here.
  if (gray8.empty()) {  // cv::integral refuses it: the tables' one row of zeros
    std::fill(sum_.begin(), sum_.end(), 0);
    std::fill(sqsum_.begin(), sqsum_.end(), 0u);
    return;
  }
  cv::Mat sums(rows_ + 1, cols_ + 1, CV_32S, sum_.data(), static_cast<std::size_t>(stride_) * sizeof(std::int32_t));
  cv::integral(gray8, sums, CV_32S);
  CV_Assert(sums.data == reinterpret_cast<uchar*>(sum_.data()));
  std::fill_n(sqsum_.begin(), stride_, 0u);
  for (int y = 0; y < gray8.rows; ++y) {
    const auto* px = gray8.ptr<std::uint8_t>(y);
    const std::uint32_t* q_up = sqsum_.data() + static_cast<std::ptrdiff_t>(y) * stride_ + 1;
    std::uint32_t* q = sqsum_.data() + static_cast<std::ptrdiff_t>(y + 1) * stride_ + 1;
    q[-1] = 0;
    std::uint32_t row_q = 0;  // the row's squares so far
    int x = 0;
#if CV_SIMD128
    // Eight pixels at a time: their squares (16 bits hold 255^2), a prefix
    // sum inside each half by two shifted adds, then the row's running sum
    // carried in. Sums wrap modulo 2^32 as the scalar ones do.
    const cv::v_uint32x4 zero = cv::v_setzero_u32();
    cv::v_uint32x4 carry = zero;
    for (; x + 8 <= gray8.cols; x += 8) {
      const cv::v_uint16x8 p = cv::v_load_expand(px + x);
      cv::v_uint32x4 half[2];
      cv::v_expand(cv::v_mul_wrap(p, p), half[0], half[1]);
      for (int h = 0; h < 2; ++h) {
        cv::v_uint32x4 a = half[h];
        a += cv::v_extract<3>(zero, a);  // (0, a0, a1, a2)
        a += cv::v_extract<2>(zero, a);  // (0, 0, a0, a1)
        a += carry;
        carry = cv::v_broadcast_element<3>(a);
        cv::v_store(q + x + 4 * h, a + cv::v_load(q_up + x + 4 * h));
      }
    }
    row_q = carry.get0();
#endif
    for (; x < gray8.cols; ++x) {
      row_q += static_cast<std::uint32_t>(px[x]) * px[x];
      q[x] = q_up[x] + row_q;  // wraps modulo 2^32 on large images: see squared_sum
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
