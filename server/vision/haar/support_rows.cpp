#include "vision/haar/support_rows.hpp"

#include <cmath>
#include <stdexcept>

#include <Eigen/Core>

#include "vision/haar/cpu_features.hpp"

#ifdef PERCEPT_AVX2_CODE
#include <immintrin.h>
#endif

namespace percept::vision {
namespace {

// Half precision: 11 significant bits, normal from 2^-14, its step 2^-24
// below that, its largest value 65504.
constexpr int kHalfBits = 11, kHalfMinStepExponent = -24;
constexpr float kHalfMax = 65504.0f;

#ifdef PERCEPT_AVX2_CODE

// Halves of values already rounded to half precision: exact.
PERCEPT_AVX2_FMA void to_halves(const float* values, std::size_t count, std::uint16_t* out) {
  for (std::size_t k = 0; k < count; k += 8) {
    const __m128i h = _mm256_cvtps_ph(_mm256_loadu_ps(values + k), _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC);
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out + k), h);
  }
}

PERCEPT_AVX2_FMA float from_half(std::uint16_t h) { return _mm_cvtss_f32(_mm_cvtph_ps(_mm_cvtsi32_si128(h))); }

PERCEPT_AVX2_FMA inline float lane_sum(__m256 v) {
  const __m128 four = _mm_add_ps(_mm256_castps256_ps128(v), _mm256_extractf128_ps(v, 1));
  const __m128 two = _mm_add_ps(four, _mm_movehl_ps(four, four));
  return _mm_cvtss_f32(_mm_add_ss(two, _mm_movehdup_ps(two)));
}

PERCEPT_AVX2_FMA inline __m256 row_part(const std::uint16_t* r) {
  return _mm256_cvtph_ps(_mm_loadu_si128(reinterpret_cast<const __m128i*>(r)));
}

// Four rows share each load of x; their four sums are independent chains.
PERCEPT_AVX2_FMA void dots_of_halves(const std::uint16_t* rows, std::size_t n, std::size_t stride, const float* x, float* out) {
  std::size_t i = 0;
  for (; i + 4 <= n; i += 4) {
    const std::uint16_t* r = rows + i * stride;
    __m256 s0 = _mm256_setzero_ps(), s1 = s0, s2 = s0, s3 = s0;
    for (std::size_t j = 0; j < stride; j += 8) {
      const __m256 v = _mm256_loadu_ps(x + j);
      s0 = _mm256_fmadd_ps(row_part(r + j), v, s0);
      s1 = _mm256_fmadd_ps(row_part(r + stride + j), v, s1);
      s2 = _mm256_fmadd_ps(row_part(r + 2 * stride + j), v, s2);
      s3 = _mm256_fmadd_ps(row_part(r + 3 * stride + j), v, s3);
    }
    out[i] = lane_sum(s0);
    out[i + 1] = lane_sum(s1);
    out[i + 2] = lane_sum(s2);
    out[i + 3] = lane_sum(s3);
  }
  for (; i < n; ++i) {
    const std::uint16_t* r = rows + i * stride;
    __m256 s = _mm256_setzero_ps();
    for (std::size_t j = 0; j < stride; j += 8) s = _mm256_fmadd_ps(row_part(r + j), _mm256_loadu_ps(x + j), s);
    out[i] = lane_sum(s);
  }
}

#endif

}  // namespace

float round_to_half(float v) {
  if (std::isnan(v) || std::abs(v) > kHalfMax) throw std::invalid_argument("a value beyond half precision's range");
  if (v == 0) return v;
  int e = 0;
  std::frexp(v, &e);  // v = m 2^e, 0.5 <= |m| < 1
  const float step = std::ldexp(1.0f, std::max(e - kHalfBits, kHalfMinStepExponent));
  return std::nearbyint(v / step) * step;  // to nearest, ties to even (the default rounding)
}

SupportRows::SupportRows(const float* values, std::size_t n, std::size_t columns) : n_(n), stride_((columns + 7) / 8 * 8) {
  std::vector<float> rounded(n * stride_, 0.0f);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < columns; ++j) rounded[i * stride_ + j] = round_to_half(values[i * columns + j]);
  }
#ifdef PERCEPT_AVX2_CODE
  if (fma_enabled()) {
    halves_.resize(rounded.size());
    to_halves(rounded.data(), rounded.size(), halves_.data());
    return;
  }
#endif
  floats_ = std::move(rounded);
}

float SupportRows::half_to_float(std::size_t k) const {
#ifdef PERCEPT_AVX2_CODE
  return from_half(halves_[k]);
#else
  (void)k;
  return 0;  // never: halves are kept only where the processor converts them
#endif
}

void SupportRows::dots(const float* x, float* out) const {
#ifdef PERCEPT_AVX2_CODE
  if (!halves_.empty()) {
    dots_of_halves(halves_.data(), n_, stride_, x, out);
    return;
  }
#endif
  // By Eigen, whose matrix-vector product vectorises for the build's baseline.
  using Rows = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  const auto n = static_cast<Eigen::Index>(n_), s = static_cast<Eigen::Index>(stride_);
  Eigen::Map<Eigen::VectorXf>(out, n).noalias() = Eigen::Map<const Rows>(floats_.data(), n, s) * Eigen::Map<const Eigen::VectorXf>(x, s);
}

}  // namespace percept::vision
