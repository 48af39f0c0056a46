#include "vision/haar/integral_image.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>

#include <opencv2/core/hal/intrin.hpp>
#include <opencv2/imgproc.hpp>

#include "vision/haar/cpu_features.hpp"

#ifdef PERCEPT_AVX2_CODE
#include <immintrin.h>
#endif

namespace percept::vision {
namespace {

#ifdef PERCEPT_AVX2_CODE
// Running sums along eight lanes: each lane the sum of itself and those
// before it, plus `carry` (the row's sum so far, in every lane).
PERCEPT_AVX2 inline __m256i prefix8(__m256i v, __m256i carry) {
  v = _mm256_add_epi32(v, _mm256_slli_si256(v, 4));  // within each 128-bit half
  v = _mm256_add_epi32(v, _mm256_slli_si256(v, 8));
  // The low half's total into every lane of the high half.
  v = _mm256_add_epi32(v, _mm256_permute2x128_si256(_mm256_shuffle_epi32(v, 0xFF), v, 0x08));
  return _mm256_add_epi32(v, carry);
}

// Both tables in one pass, eight pixels at a time: the squares (madd of a
// pixel with itself, its upper half 0), both running sums, the row above
// added. The same whole numbers as cv::integral and the scalar squares
// (sums of squares wrap modulo 2^32 alike).
PERCEPT_AVX2 void tables_avx2(const cv::Mat& gray8, std::int32_t* sums, std::uint32_t* squares, int stride) {
  const __m256i last = _mm256_set1_epi32(7);
  for (int y = 0; y < gray8.rows; ++y) {
    const auto* px = gray8.ptr<std::uint8_t>(y);
    const std::ptrdiff_t up = static_cast<std::ptrdiff_t>(y) * stride + 1, row = up + stride;
    std::int32_t* s = sums + row;
    auto* q = reinterpret_cast<std::int32_t*>(squares + row);
    const std::int32_t* s_up = sums + up;
    const auto* q_up = reinterpret_cast<const std::int32_t*>(squares + up);
    s[-1] = 0;
    q[-1] = 0;
    __m256i carry_s = _mm256_setzero_si256(), carry_q = _mm256_setzero_si256();
    int x = 0;
    for (; x + 8 <= gray8.cols; x += 8) {
      const __m256i p = _mm256_cvtepu8_epi32(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(px + x)));
      const __m256i rs = prefix8(p, carry_s), rq = prefix8(_mm256_madd_epi16(p, p), carry_q);
      carry_s = _mm256_permutevar8x32_epi32(rs, last);
      carry_q = _mm256_permutevar8x32_epi32(rq, last);
      _mm256_storeu_si256(reinterpret_cast<__m256i*>(s + x),
                          _mm256_add_epi32(rs, _mm256_loadu_si256(reinterpret_cast<const __m256i*>(s_up + x))));
      _mm256_storeu_si256(reinterpret_cast<__m256i*>(q + x),
                          _mm256_add_epi32(rq, _mm256_loadu_si256(reinterpret_cast<const __m256i*>(q_up + x))));
    }
    auto row_s = static_cast<std::uint32_t>(_mm256_cvtsi256_si32(carry_s));
    auto row_q = static_cast<std::uint32_t>(_mm256_cvtsi256_si32(carry_q));
    for (; x < gray8.cols; ++x) {
      row_s += px[x];
      row_q += static_cast<std::uint32_t>(px[x]) * px[x];
      s[x] = static_cast<std::int32_t>(static_cast<std::uint32_t>(s_up[x]) + row_s);
      q[x] = static_cast<std::int32_t>(static_cast<std::uint32_t>(q_up[x]) + row_q);
    }
  }
}

#endif

}  // namespace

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
  // With AVX2, both tables in one pass of our own (tables_avx2: 103 -> 86
  // us for a 533x400 band). Else the sums by OpenCV's vectorised integral,
  // written straight into the table (a header on it of the image's size +
  // 1, so integral's create keeps it); the squares, which OpenCV would sum
  // in floating point, here.
  if (gray8.empty()) {  // cv::integral refuses it: the tables' one row of zeros
    std::fill(sum_.begin(), sum_.end(), 0);
    std::fill(sqsum_.begin(), sqsum_.end(), 0u);
    return;
  }
#ifdef PERCEPT_AVX2_CODE
  if (avx2_enabled()) {
    std::fill_n(sum_.begin(), stride_, 0);
    std::fill_n(sqsum_.begin(), stride_, 0u);
    tables_avx2(gray8, sum_.data(), sqsum_.data(), stride_);
    return;
  }
#endif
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
