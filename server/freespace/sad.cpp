#include "freespace/sad.hpp"

#include <algorithm>
#include <cstdlib>
#include <stdexcept>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace percept::freespace {
namespace {

void check(const cv::Mat& cell, const cv::Mat& templ, int row_step) {
  if (cell.type() != CV_8UC3 || templ.type() != CV_8UC3 || cell.size() != templ.size() || row_step < 1) {
    throw std::invalid_argument("free space: a cell and its template must be BGR images of one size");
  }
}

// Bytes [from, to) of one row, a byte at a time; `p` the paint colour (or
// null: the template's own bytes).
void tail(const std::uint8_t* a, const std::uint8_t* t, const std::uint8_t* p, int from, int to, int cut, CellSums& s) {
  for (int i = from; i < to; ++i) {
    const int dt = std::abs(a[i] - t[i]), pi = p ? p[i % 3] : t[i];
    const int lo = std::min<int>(t[i], pi), hi = std::max<int>(t[i], pi);
    const int near = a[i] < lo ? lo - a[i] : a[i] > hi ? a[i] - hi : 0;
    s.sad += static_cast<std::uint64_t>(dt);
    s.floor_sad += static_cast<std::uint64_t>(near);
    s.outliers += near > cut;
    s.carpet_outliers += dt > cut;
    s.intensity += a[i];
  }
  s.bytes += static_cast<std::uint64_t>(to - from);
}

}  // namespace

CellSums cell_sums_reference(const cv::Mat& cell, const cv::Mat& templ, const std::optional<cv::Vec3b>& paint,
                             std::uint8_t cut, int row_step) {
  check(cell, templ, row_step);
  CellSums s;
  const int bytes = cell.cols * 3;
  for (int r = 0; r < cell.rows; r += row_step) tail(cell.ptr(r), templ.ptr(r), paint ? paint->val : nullptr, 0, bytes, cut, s);
  return s;
}

CellSums cell_sums(const cv::Mat& cell, const cv::Mat& templ, const std::optional<cv::Vec3b>& paint, std::uint8_t cut,
                   int row_step) {
#if defined(__SSE2__)
  check(cell, templ, row_step);
  const int bytes = cell.cols * 3;
  const int wide = bytes & ~15;
  const __m128i zero = _mm_setzero_si128(), one = _mm_set1_epi8(1), vcut = _mm_set1_epi8(static_cast<char>(cut));
  // The paint's B, G, R repeat every 48 bytes: chunk k of a row starts on channel k % 3.
  alignas(16) std::uint8_t pattern[3][16];
  for (int k = 0; k < 3; ++k) {
    for (int b = 0; b < 16; ++b) pattern[k][b] = paint ? (*paint)[(16 * k + b) % 3] : 0;
  }
  const __m128i pat[3] = {_mm_load_si128(reinterpret_cast<const __m128i*>(pattern[0])),
                          _mm_load_si128(reinterpret_cast<const __m128i*>(pattern[1])),
                          _mm_load_si128(reinterpret_cast<const __m128i*>(pattern[2]))};
  __m128i sad = zero, floor = zero, out = zero, carpet = zero, sum = zero;
  CellSums s;
  for (int r = 0; r < cell.rows; r += row_step) {
    const std::uint8_t* a = cell.ptr(r);
    const std::uint8_t* t = templ.ptr(r);
    for (int i = 0, k = 0; i < wide; i += 16, k = k == 2 ? 0 : k + 1) {
      const __m128i va = _mm_loadu_si128(reinterpret_cast<const __m128i*>(a + i));
      const __m128i vt = _mm_loadu_si128(reinterpret_cast<const __m128i*>(t + i));
      const __m128i vp = paint ? pat[k] : vt;
      const __m128i lo = _mm_min_epu8(vt, vp), hi = _mm_max_epu8(vt, vp);
      const __m128i dt = _mm_or_si128(_mm_subs_epu8(va, vt), _mm_subs_epu8(vt, va));
      const __m128i near = _mm_or_si128(_mm_subs_epu8(lo, va), _mm_subs_epu8(va, hi));
      sad = _mm_add_epi64(sad, _mm_sad_epu8(dt, zero));
      floor = _mm_add_epi64(floor, _mm_sad_epu8(near, zero));
      out = _mm_add_epi64(out, _mm_sad_epu8(_mm_min_epu8(_mm_subs_epu8(near, vcut), one), zero));
      carpet = _mm_add_epi64(carpet, _mm_sad_epu8(_mm_min_epu8(_mm_subs_epu8(dt, vcut), one), zero));
      sum = _mm_add_epi64(sum, _mm_sad_epu8(va, zero));
    }
    s.bytes += static_cast<std::uint64_t>(wide);
    tail(a, t, paint ? paint->val : nullptr, wide, bytes, cut, s);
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
  return cell_sums_reference(cell, templ, paint, cut, row_step);
#endif
}

}  // namespace percept::freespace
