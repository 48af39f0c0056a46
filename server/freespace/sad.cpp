#include "freespace/sad.hpp"

#include <algorithm>
#include <cstdlib>
#include <stdexcept>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace percept::freespace {
namespace {

void check(const cv::Mat& cell, const cv::Mat& templ, const cv::Mat& lo, const cv::Mat& hi) {
  const auto same = [&](const cv::Mat& m) {
    return m.depth() == CV_8U && m.size() == cell.size() && m.channels() == cell.channels();
  };
  if (cell.depth() != CV_8U || !same(templ) || !same(lo) || !same(hi)) {
    throw std::invalid_argument("free space: a cell, its template and its floor box must be 8-bit images of one size and type");
  }
}

// Bytes [from, to) of one row, a byte at a time.
void tail(const std::uint8_t* a, const std::uint8_t* t, const std::uint8_t* lo, const std::uint8_t* hi, int from, int to,
          int cut, CellSums& s) {
  for (int i = from; i < to; ++i) {
    const int dt = std::abs(a[i] - t[i]);
    const int near = a[i] < lo[i] ? lo[i] - a[i] : a[i] > hi[i] ? a[i] - hi[i] : 0;
    s.sad += static_cast<std::uint64_t>(dt);
    s.floor_sad += static_cast<std::uint64_t>(near);
    s.outliers += near > cut;
    s.carpet_outliers += dt > cut;
    s.intensity += a[i];
  }
}

}  // namespace

CellSums cell_sums_reference(const cv::Mat& cell, const cv::Mat& templ, const cv::Mat& lo, const cv::Mat& hi,
                             std::uint8_t cut) {
  check(cell, templ, lo, hi);
  CellSums s;
  const int bytes = cell.cols * cell.channels();
  for (int r = 0; r < cell.rows; ++r) tail(cell.ptr(r), templ.ptr(r), lo.ptr(r), hi.ptr(r), 0, bytes, cut, s);
  return s;
}

CellSums cell_sums(const cv::Mat& cell, const cv::Mat& templ, const cv::Mat& lo, const cv::Mat& hi, std::uint8_t cut) {
#if defined(__SSE2__)
  check(cell, templ, lo, hi);
  const int bytes = cell.cols * cell.channels();
  const int wide = bytes & ~15;
  const __m128i zero = _mm_setzero_si128(), one = _mm_set1_epi8(1), vcut = _mm_set1_epi8(static_cast<char>(cut));
  __m128i sad = zero, floor = zero, out = zero, carpet = zero, sum = zero;
  CellSums s;
  for (int r = 0; r < cell.rows; ++r) {
    const std::uint8_t* a = cell.ptr(r);
    const std::uint8_t* t = templ.ptr(r);
    const std::uint8_t* l = lo.ptr(r);
    const std::uint8_t* h = hi.ptr(r);
    for (int i = 0; i < wide; i += 16) {
      const __m128i va = _mm_loadu_si128(reinterpret_cast<const __m128i*>(a + i));
      const __m128i vt = _mm_loadu_si128(reinterpret_cast<const __m128i*>(t + i));
      const __m128i vl = _mm_loadu_si128(reinterpret_cast<const __m128i*>(l + i));
      const __m128i vh = _mm_loadu_si128(reinterpret_cast<const __m128i*>(h + i));
      const __m128i dt = _mm_or_si128(_mm_subs_epu8(va, vt), _mm_subs_epu8(vt, va));
      const __m128i near = _mm_or_si128(_mm_subs_epu8(vl, va), _mm_subs_epu8(va, vh));
      sad = _mm_add_epi64(sad, _mm_sad_epu8(dt, zero));
      floor = _mm_add_epi64(floor, _mm_sad_epu8(near, zero));
      out = _mm_add_epi64(out, _mm_sad_epu8(_mm_min_epu8(_mm_subs_epu8(near, vcut), one), zero));
      carpet = _mm_add_epi64(carpet, _mm_sad_epu8(_mm_min_epu8(_mm_subs_epu8(dt, vcut), one), zero));
      sum = _mm_add_epi64(sum, _mm_sad_epu8(va, zero));
    }
    tail(a, t, l, h, wide, bytes, cut, s);
  }
  alignas(16) std::uint64_t lanes[2];
  const auto add = [&](__m128i v, std::uint64_t& to) {
    _mm_store_si128(reinterpret_cast<__m128i*>(lanes), v);
    to += lanes[0] + lanes[1];
  };
  add(sad, s.sad);
  add(floor, s.floor_sad);
  add(out, s.outliers);
  add(carpet, s.carpet_outliers);
  add(sum, s.intensity);
  return s;
#else
  return cell_sums_reference(cell, templ, lo, hi, cut);
#endif
}

}  // namespace percept::freespace
