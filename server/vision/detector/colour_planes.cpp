#include "vision/detector/colour_planes.hpp"

#include <array>
#include <cstdint>

#include <opencv2/imgproc.hpp>

#include "vision/haar/cpu_features.hpp"

#ifdef PERCEPT_AVX2_CODE
#include <immintrin.h>
#endif

namespace percept::vision {
namespace {

// OpenCV 4.6's fixed-point coefficients (imgproc, color_rgb and color_yuv).
constexpr int kGreyB = 3735, kGreyG = 19235, kGreyR = 9798, kGreyShift = 15;
constexpr int kYB = 1868, kYG = 9617, kYR = 4899, kCrR = 11682, kCbB = 9241, kYccShift = 14;

// By the library, for processors without AVX2: exact by definition.
void planes_by_opencv(const cv::Mat& bgr, cv::Mat& grey, cv::Mat& cr, cv::Mat& cb) {
  cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
  thread_local cv::Mat ycc;
  cv::cvtColor(bgr, ycc, cv::COLOR_BGR2YCrCb);
  cv::extractChannel(ycc, cr, 1);
  cv::extractChannel(ycc, cb, 2);
}

#ifdef PERCEPT_AVX2_CODE

std::uint8_t saturate(int v) { return static_cast<std::uint8_t>(v < 0 ? 0 : v > 255 ? 255 : v); }

// One pixel as OpenCV rounds it: (x + half) >> shift. The chroma offset,
// 128 << 14, is a whole number of steps, so it is added after the shift.
void planes_scalar(const std::uint8_t* p, int n, std::uint8_t* g, std::uint8_t* cr, std::uint8_t* cb) {
  for (int i = 0; i < n; ++i, p += 3) {
    const int b = p[0], gr = p[1], r = p[2];
    g[i] = static_cast<std::uint8_t>((b * kGreyB + gr * kGreyG + r * kGreyR + (1 << (kGreyShift - 1))) >> kGreyShift);
    const int y = (b * kYB + gr * kYG + r * kYR + (1 << (kYccShift - 1))) >> kYccShift;
    cr[i] = saturate((((r - y) * kCrR + (1 << (kYccShift - 1))) >> kYccShift) + 128);
    cb[i] = saturate((((b - y) * kCbB + (1 << (kYccShift - 1))) >> kYccShift) + 128);
  }
}

// pshufb masks that pick channel c of 16 pixels (48 bytes) out of the k-th
// 16 bytes, zero where that byte holds another channel or pixel.
using Masks = std::array<std::array<std::int8_t, 16>, 9>;
const Masks& channel_masks() {
  static const Masks masks = [] {
    Masks m{};
    for (int c = 0; c < 3; ++c) {
      for (int k = 0; k < 3; ++k) {
        for (int j = 0; j < 16; ++j) {
          const int source = 3 * j + c - 16 * k;
          m[static_cast<std::size_t>(3 * c + k)][static_cast<std::size_t>(j)] =
              static_cast<std::int8_t>(source >= 0 && source < 16 ? source : -128);
        }
      }
    }
    return m;
  }();
  return masks;
}

// The AVX2 path (PERCEPT_AVX2: cpu_features.hpp).

// a * ca + b * cb per 16-bit lane pair, as 32-bit lanes: the low and high
// halves of each 128-bit lane (unpack and madd stay inside lanes, and the
// pack that joins them restores the pixel order).
struct Wide {
  __m256i lo, hi;
};
PERCEPT_AVX2 inline Wide weighted(__m256i a, __m256i b, __m256i coefficients) {
  return {_mm256_madd_epi16(_mm256_unpacklo_epi16(a, b), coefficients),
          _mm256_madd_epi16(_mm256_unpackhi_epi16(a, b), coefficients)};
}

// 16 bytes of channel c from 48 bytes of pixels, widened to 16 bits.
PERCEPT_AVX2 inline __m256i channel16(const __m128i (&v)[3], const Masks& m, int c) {
  __m128i out = _mm_setzero_si128();
  for (int k = 0; k < 3; ++k) {
    const auto* mask = reinterpret_cast<const __m128i*>(m[static_cast<std::size_t>(3 * c + k)].data());
    out = _mm_or_si128(out, _mm_shuffle_epi8(v[k], _mm_loadu_si128(mask)));
  }
  return _mm256_cvtepu8_epi16(out);
}

// (b cb + g cg + r cr + half) >> shift: (b, g) and (r, 1) pairs against
// (cb, cg) and (cr, half), so the rounding half rides in a multiply-add.
PERCEPT_AVX2 inline __m256i luma(__m256i b, __m256i g, __m256i r, __m256i bg_coefficients, __m256i r_half, int shift) {
  const Wide s = weighted(b, g, bg_coefficients), t = weighted(r, _mm256_set1_epi16(1), r_half);
  const __m128i count = _mm_cvtsi32_si128(shift);
  return _mm256_packs_epi32(_mm256_sra_epi32(_mm256_add_epi32(s.lo, t.lo), count),
                            _mm256_sra_epi32(_mm256_add_epi32(s.hi, t.hi), count));
}

// ((d c + half) >> 14) + 128, d = colour - Y.
PERCEPT_AVX2 inline __m256i chroma(__m256i d, __m256i c_half) {
  const Wide s = weighted(d, _mm256_set1_epi16(1), c_half);
  const __m256i offset = _mm256_set1_epi32(128);
  return _mm256_packs_epi32(_mm256_add_epi32(_mm256_srai_epi32(s.lo, kYccShift), offset),
                            _mm256_add_epi32(_mm256_srai_epi32(s.hi, kYccShift), offset));
}

PERCEPT_AVX2 inline void store_bytes(std::uint8_t* out, __m256i v16) {  // saturated to 0..255
  const __m128i bytes = _mm_packus_epi16(_mm256_castsi256_si128(v16), _mm256_extracti128_si256(v16, 1));
  _mm_storeu_si128(reinterpret_cast<__m128i*>(out), bytes);
}

PERCEPT_AVX2 inline __m256i pair(int a, int b) {
  return _mm256_set1_epi32(static_cast<int>((static_cast<unsigned>(b) << 16) | static_cast<unsigned>(a)));
}

PERCEPT_AVX2 void planes_avx2(const std::uint8_t* p, int n, std::uint8_t* g, std::uint8_t* cr, std::uint8_t* cb, const Masks& m) {
  const __m256i grey_bg = pair(kGreyB, kGreyG), grey_r = pair(kGreyR, 1 << (kGreyShift - 1)), y_bg = pair(kYB, kYG),
                y_r = pair(kYR, 1 << (kYccShift - 1)), cr_half = pair(kCrR, 1 << (kYccShift - 1)),
                cb_half = pair(kCbB, 1 << (kYccShift - 1));
  int i = 0;
  for (; i + 16 <= n; i += 16) {
    const __m128i v[3] = {_mm_loadu_si128(reinterpret_cast<const __m128i*>(p + 3 * i)),
                          _mm_loadu_si128(reinterpret_cast<const __m128i*>(p + 3 * i + 16)),
                          _mm_loadu_si128(reinterpret_cast<const __m128i*>(p + 3 * i + 32))};
    const __m256i b = channel16(v, m, 0), gr = channel16(v, m, 1), r = channel16(v, m, 2);
    const __m256i y = luma(b, gr, r, y_bg, y_r, kYccShift);
    store_bytes(g + i, luma(b, gr, r, grey_bg, grey_r, kGreyShift));
    store_bytes(cr + i, chroma(_mm256_sub_epi16(r, y), cr_half));
    store_bytes(cb + i, chroma(_mm256_sub_epi16(b, y), cb_half));
  }
  planes_scalar(p + 3 * i, n - i, g + i, cr + i, cb + i);
}

#endif

}  // namespace

bool colour_planes_vectorised() { return avx2_enabled(); }

void colour_planes(const cv::Mat& bgr, cv::Mat& grey, cv::Mat& cr, cv::Mat& cb) {
  CV_Assert(bgr.type() == CV_8UC3);
#ifdef PERCEPT_AVX2_CODE
  if (colour_planes_vectorised()) {
    for (cv::Mat* plane : {&grey, &cr, &cb}) plane->create(bgr.size(), CV_8UC1);
    const Masks& masks = channel_masks();
    for (int row = 0; row < bgr.rows; ++row) {
      planes_avx2(bgr.ptr<std::uint8_t>(row), bgr.cols, grey.ptr<std::uint8_t>(row), cr.ptr<std::uint8_t>(row),
                  cb.ptr<std::uint8_t>(row), masks);
    }
    return;
  }
#endif
  planes_by_opencv(bgr, grey, cr, cb);
}

}  // namespace percept::vision
